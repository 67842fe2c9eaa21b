//! The seeded random generator (SplitMix64 seeding, xoshiro256++, Marsaglia's polar normals)
//! and [`DrydenState`], the plain-data state that round-trips bit-exactly through words.

use super::{Gust, TurbulenceError};

/// SplitMix64 step (Steele, Lea & Flood 2014), used only to expand a seed.
pub(super) fn splitmix64(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// xoshiro256++ (Blackman & Vigna 2018).
pub(super) fn xoshiro_next(s: &mut [u64; 4]) -> u64 {
    let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
    let t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = s[3].rotate_left(45);
    result
}

/// Number of `u64` words of a saved [`DrydenState`].
pub const STATE_WORDS: usize = 21;
/// First word of a saved state ("DRYDEN" + format version 1).
pub const STATE_TAG: u64 = 0x4452_5944_454E_0001;

/// Names of the f64 words from index 6 on, for error messages.
pub(super) const F64_WORD_NAMES: [&str; 15] = [
    "cached_normal",
    "u_state",
    "p_state",
    "v_state[0]",
    "v_state[1]",
    "v_state[2]",
    "w_state[0]",
    "w_state[1]",
    "w_state[2]",
    "u_g_fps",
    "v_g_fps",
    "w_g_fps",
    "p_g_rps",
    "q_g_rps",
    "r_g_rps",
];

/// Everything of a [`Dryden`] generator that evolves: the normalized filter states, the
/// random generator and the last output. Plain data; see [`DrydenState::to_words`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrydenState {
    pub(super) rng: [u64; 4],
    pub(super) cached_normal: Option<f64>,
    /// Longitudinal shape state (unit variance).
    pub(super) u: f64,
    /// Roll shape state (unit variance).
    pub(super) p: f64,
    /// Lateral channel: two Dryden states and the `r_g` lag.
    pub(super) v: [f64; 3],
    /// Vertical channel: two Dryden states and the `q_g` lag.
    pub(super) w: [f64; 3],
    pub(super) gust: Gust,
}

impl DrydenState {
    /// The state at rest, with the generator seeded from `seed` through SplitMix64.
    pub fn seeded(seed: u64) -> Self {
        let mut x = seed;
        let rng = [
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
            splitmix64(&mut x),
        ];
        DrydenState {
            rng,
            cached_normal: None,
            u: 0.0,
            p: 0.0,
            v: [0.0; 3],
            w: [0.0; 3],
            gust: Gust::ZERO,
        }
    }

    /// The state as [`STATE_WORDS`] words, f64 values as their IEEE bits:
    /// `[tag, rng0..rng3, has_cached_normal (0|1), cached_normal, u, p, v0..v2, w0..w2,
    /// u_g, v_g, w_g, p_g, q_g, r_g]`.
    pub fn to_words(&self) -> Vec<u64> {
        let mut words = Vec::with_capacity(STATE_WORDS);
        words.push(STATE_TAG);
        words.extend_from_slice(&self.rng);
        words.push(u64::from(self.cached_normal.is_some()));
        let f = [
            self.cached_normal.unwrap_or(0.0),
            self.u,
            self.p,
            self.v[0],
            self.v[1],
            self.v[2],
            self.w[0],
            self.w[1],
            self.w[2],
            self.gust.velocity_body_fps[0],
            self.gust.velocity_body_fps[1],
            self.gust.velocity_body_fps[2],
            self.gust.rate_body_rps[0],
            self.gust.rate_body_rps[1],
            self.gust.rate_body_rps[2],
        ];
        words.extend(f.iter().map(|x| x.to_bits()));
        words
    }

    /// Restore a state saved by [`DrydenState::to_words`], bit for bit. Errors: wrong length,
    /// wrong tag, an all-zero generator, a flag other than 0/1, a non-finite value.
    pub fn from_words(words: &[u64]) -> Result<Self, TurbulenceError> {
        if words.len() != STATE_WORDS {
            return Err(TurbulenceError::StateLength {
                expected: STATE_WORDS,
                found: words.len(),
            });
        }
        if words[0] != STATE_TAG {
            return Err(TurbulenceError::StateTag {
                expected: STATE_TAG,
                found: words[0],
            });
        }
        let rng = [words[1], words[2], words[3], words[4]];
        if rng == [0; 4] {
            return Err(TurbulenceError::InvalidState {
                problem: "the xoshiro256++ words are all zero",
            });
        }
        let has_cached = match words[5] {
            0 => false,
            1 => true,
            _ => {
                return Err(TurbulenceError::InvalidState {
                    problem: "word 5 (has_cached_normal) must be 0 or 1",
                })
            }
        };
        let mut f = [0.0; 15];
        for (i, x) in f.iter_mut().enumerate() {
            *x = f64::from_bits(words[6 + i]);
            if !x.is_finite() {
                return Err(TurbulenceError::NonFiniteState {
                    index: 6 + i,
                    name: F64_WORD_NAMES[i],
                    value: *x,
                });
            }
        }
        Ok(DrydenState {
            rng,
            cached_normal: has_cached.then_some(f[0]),
            u: f[1],
            p: f[2],
            v: [f[3], f[4], f[5]],
            w: [f[6], f[7], f[8]],
            gust: Gust {
                velocity_body_fps: [f[9], f[10], f[11]],
                rate_body_rps: [f[12], f[13], f[14]],
            },
        })
    }

    /// The last output.
    pub fn gust(&self) -> Gust {
        self.gust
    }

    /// A standard normal by Marsaglia's polar method; the pair's second value is cached.
    pub(super) fn normal(&mut self) -> f64 {
        if let Some(z) = self.cached_normal.take() {
            return z;
        }
        loop {
            let a = uniform_pm1(xoshiro_next(&mut self.rng));
            let b = uniform_pm1(xoshiro_next(&mut self.rng));
            let s = a * a + b * b;
            if s > 0.0 && s < 1.0 {
                let m = (-2.0 * s.ln() / s).sqrt();
                self.cached_normal = Some(b * m);
                return a * m;
            }
        }
    }
}

/// Uniform on [−1, 1) from the top 53 bits.
pub(super) fn uniform_pm1(x: u64) -> f64 {
    ((x >> 11) as f64) * (2.0 / (1u64 << 53) as f64) - 1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xoshiro256pp_matches_the_reference_sequence() {
        // From the recurrence by hand with s = [1, 2, 3, 4]: rotl(5, 23) + 1, then
        // rotl(7 + 6·2⁴⁵, 23) + 7 = 7·2²³ + 6·2⁴ + 7.
        let mut s = [1, 2, 3, 4];
        assert_eq!(xoshiro_next(&mut s), 41_943_041);
        assert_eq!(xoshiro_next(&mut s), 58_720_359);
    }

    #[test]
    fn splitmix64_matches_the_reference_value() {
        let mut x = 0;
        assert_eq!(splitmix64(&mut x), 0xE220_A839_7B1D_CDAF);
    }
}
