//! The F-16's surface actuators, its default equipment: the lag 20.2/(s + 20.2) of Stevens &
//! Lewis Sec. 4.5 with the surfaces' deflection and rate limits.

use crate::model::actuator::Actuator;

/// The book's F-16 actuator time constant, s (the lag 20.2/(s + 20.2)).
pub const F16_TAU_S: f64 = 1.0 / 20.2;

/// F-16 elevator: ±25°, 60°/s.
pub const F16_ELEVATOR: Actuator = Actuator {
    tau_s: F16_TAU_S,
    rate_limit_per_s: 60.0,
    min: -25.0,
    max: 25.0,
};
/// F-16 aileron: ±21.5°, 80°/s.
pub const F16_AILERON: Actuator = Actuator {
    tau_s: F16_TAU_S,
    rate_limit_per_s: 80.0,
    min: -21.5,
    max: 21.5,
};
/// F-16 rudder: ±30°, 120°/s.
pub const F16_RUDDER: Actuator = Actuator {
    tau_s: F16_TAU_S,
    rate_limit_per_s: 120.0,
    min: -30.0,
    max: 30.0,
};

/// The F-16's channels in control order (throttle, elevator, aileron, rudder): the
/// throttle has no servo (the engine's own lag is a state of the model).
pub fn f16_actuators() -> Vec<Option<Actuator>> {
    vec![
        None,
        Some(F16_ELEVATOR),
        Some(F16_AILERON),
        Some(F16_RUDDER),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_file_carries_the_book_servos() {
        use crate::aircraft::f16_model::data::F16Data;
        assert_eq!(F16Data::embedded().actuators, f16_actuators());
    }

    #[test]
    fn small_steps_follow_the_exponential_and_large_ones_ramp_first() {
        let a = F16_ELEVATOR;
        // 1° step: below the knee (60 · 0.0495 = 2.97°): pure exponential.
        let x = a.position_after(0.0, 1.0, a.tau_s);
        assert!((x - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
        // 20° step: ramps at 60°/s for (20 − 2.97)/60 s, then decays.
        let t_ramp = (20.0 - 60.0 * a.tau_s) / 60.0;
        assert!((a.position_after(0.0, 20.0, 0.5 * t_ramp) - 30.0 * t_ramp).abs() < 1e-12);
        let x_knee = a.position_after(0.0, 20.0, t_ramp);
        assert!((x_knee - (20.0 - 60.0 * a.tau_s)).abs() < 1e-12);
        // Continuous in time at the knee, and the command is clipped to the limit.
        let eps = 1e-9;
        assert!((a.position_after(0.0, 20.0, t_ramp + eps) - x_knee).abs() < 1e-6);
        assert!(a.position_after(0.0, 90.0, 10.0) <= 25.0);
        assert!((a.position_after(0.0, 90.0, 10.0) - 25.0).abs() < 1e-12);
    }

    #[test]
    fn closed_form_matches_integrating_the_ode() {
        let a = F16_AILERON;
        let (x0, c) = (-5.0, 18.0);
        let n = 200_000;
        let t_end = 0.4;
        let h = t_end / n as f64;
        let mut x = x0;
        for _ in 0..n {
            // Midpoint rule on ẋ = sat((c − x)/τ).
            let k1 = a.rate(x, c);
            let k2 = a.rate(x + 0.5 * h * k1, c);
            x += h * k2;
        }
        assert!((x - a.position_after(x0, c, t_end)).abs() < 1e-6);
    }
}
