//! Static saturation and a slew-rate limiter.

use super::error::{limits, positive, ControlError};

/// Clamp to `[min, max]` (stateless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Saturation {
    /// Lower limit.
    pub min: f64,
    /// Upper limit.
    pub max: f64,
}

impl Saturation {
    /// Limits `min < max` (either may be infinite).
    pub fn new(min: f64, max: f64) -> Result<Saturation, ControlError> {
        let (min, max) = limits("saturation", min, max)?;
        Ok(Saturation { min, max })
    }

    /// The clamped value.
    #[inline]
    pub fn apply(&self, u: f64) -> f64 {
        u.clamp(self.min, self.max)
    }
}

/// A slew-rate limiter: the output moves toward the input by at most `rate_max_per_s · dt_s`
/// per sample (e.g. the actuator rate limits of Stevens & Lewis Sec. 4.5: 60 °/s elevator).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateLimiter {
    /// Largest rate of change, output units per s.
    pub rate_max_per_s: f64,
    /// Sample time, s.
    pub dt_s: f64,
}

/// The rate limiter's state: its last output.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RateLimiterState {
    /// The last output.
    pub y: f64,
}

impl RateLimiter {
    /// A limiter with rate `rate_max_per_s` (> 0) at sample time `dt_s` (> 0).
    pub fn new(rate_max_per_s: f64, dt_s: f64) -> Result<RateLimiter, ControlError> {
        Ok(RateLimiter {
            rate_max_per_s: positive("rate_max_per_s", rate_max_per_s)?,
            dt_s: positive("dt_s", dt_s)?,
        })
    }

    /// One sample: output and next state.
    #[inline]
    pub fn step(&self, state: &RateLimiterState, u: f64) -> (f64, RateLimiterState) {
        let d = self.rate_max_per_s * self.dt_s;
        let y = state.y + (u - state.y).clamp(-d, d);
        (y, RateLimiterState { y })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturation_clamps_and_validates() {
        let s = Saturation::new(-25.0, 25.0).unwrap();
        assert_eq!(
            (s.apply(30.0), s.apply(-30.0), s.apply(3.0)),
            (25.0, -25.0, 3.0)
        );
        assert!(Saturation::new(1.0, 1.0).is_err());
        assert!(Saturation::new(f64::NAN, 1.0).is_err());
    }

    #[test]
    fn rate_limiter_ramps_then_tracks() {
        let r = RateLimiter::new(60.0, 0.01).unwrap();
        let mut s = RateLimiterState::default();
        let mut y = 0.0;
        for _ in 0..10 {
            (y, s) = r.step(&s, 25.0);
        }
        assert!((y - 6.0).abs() < 1e-12);
        for _ in 0..100 {
            (y, s) = r.step(&s, 25.0);
        }
        assert_eq!(y, 25.0);
        assert!(RateLimiter::new(0.0, 0.01).is_err());
    }
}
