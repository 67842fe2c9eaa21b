//! Run-time CPU dispatch of the lane kernel: which vector instructions this CPU has, and
//! which the batch uses. One binary serves every x86-64 CPU (the build targets baseline
//! x86-64; the AVX2 and AVX-512 clones are compiled with `#[target_feature]` and chosen here
//! with `is_x86_feature_detected!`). Every level computes the same bits
//! ([`crate::math::lane`]).
//!
//! `ACSIM_SIMD=baseline|avx2|avx512` in the environment caps the level (for comparisons and
//! benchmarks); a level the CPU lacks is never chosen.

use std::fmt;
use std::str::FromStr;
use std::sync::OnceLock;

/// A vector-instruction level of the lane kernel, lowest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SimdLevel {
    /// Baseline x86-64 (SSE2) or any other CPU: blocks of 2 lanes.
    Baseline,
    /// AVX2: blocks of 4 lanes (256-bit registers).
    Avx2,
    /// AVX-512 (F + DQ + VL): blocks of 8 lanes (512-bit registers).
    Avx512,
}

impl SimdLevel {
    /// Every level, lowest first.
    pub const ALL: [SimdLevel; 3] = [SimdLevel::Baseline, SimdLevel::Avx2, SimdLevel::Avx512];

    /// The level's name: `baseline`, `avx2`, `avx512`.
    pub fn name(self) -> &'static str {
        match self {
            SimdLevel::Baseline => "baseline",
            SimdLevel::Avx2 => "avx2",
            SimdLevel::Avx512 => "avx512",
        }
    }

    /// f64 lanes per vector register at this level.
    pub fn lanes(self) -> usize {
        match self {
            SimdLevel::Baseline => 2,
            SimdLevel::Avx2 => 4,
            SimdLevel::Avx512 => 8,
        }
    }

    /// This CPU can run the level.
    pub fn is_supported(self) -> bool {
        match self {
            SimdLevel::Baseline => true,
            #[cfg(target_arch = "x86_64")]
            SimdLevel::Avx2 => std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(target_arch = "x86_64")]
            SimdLevel::Avx512 => {
                std::arch::is_x86_feature_detected!("avx512f")
                    && std::arch::is_x86_feature_detected!("avx512dq")
                    && std::arch::is_x86_feature_detected!("avx512vl")
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The highest level this CPU supports.
    pub fn detected() -> SimdLevel {
        *Self::ALL
            .iter()
            .rev()
            .find(|l| l.is_supported())
            .unwrap_or(&SimdLevel::Baseline)
    }

    /// The level the batch uses: the detected one, capped by `ACSIM_SIMD` when set (read
    /// once per process; an unknown value is ignored).
    pub fn active() -> SimdLevel {
        static ACTIVE: OnceLock<SimdLevel> = OnceLock::new();
        *ACTIVE.get_or_init(|| {
            let best = Self::detected();
            match std::env::var("ACSIM_SIMD")
                .ok()
                .and_then(|v| v.parse().ok())
            {
                Some(cap) => best.min(cap),
                None => best,
            }
        })
    }
}

impl fmt::Display for SimdLevel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown [`SimdLevel`] name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown SIMD level {0:?}: expected baseline, avx2 or avx512")]
pub struct UnknownSimdLevel(pub String);

impl FromStr for SimdLevel {
    type Err = UnknownSimdLevel;
    fn from_str(s: &str) -> Result<SimdLevel, UnknownSimdLevel> {
        SimdLevel::ALL
            .into_iter()
            .find(|l| l.name() == s.trim().to_ascii_lowercase())
            .ok_or_else(|| UnknownSimdLevel(s.to_string()))
    }
}

/// What this CPU offers the kernel and what was chosen.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CpuFeatures {
    /// The highest level the CPU supports.
    pub detected: SimdLevel,
    /// The level the batch uses ([`SimdLevel::active`]).
    pub active: SimdLevel,
    /// The instruction-set extensions looked for, and whether the CPU has each.
    pub flags: Vec<(&'static str, bool)>,
}

/// The CPU's features relevant to the kernel and the chosen level.
pub fn cpu_features() -> CpuFeatures {
    #[cfg(target_arch = "x86_64")]
    let flags = vec![
        ("sse2", std::arch::is_x86_feature_detected!("sse2")),
        ("avx", std::arch::is_x86_feature_detected!("avx")),
        ("avx2", std::arch::is_x86_feature_detected!("avx2")),
        ("fma", std::arch::is_x86_feature_detected!("fma")),
        ("avx512f", std::arch::is_x86_feature_detected!("avx512f")),
        ("avx512dq", std::arch::is_x86_feature_detected!("avx512dq")),
        ("avx512vl", std::arch::is_x86_feature_detected!("avx512vl")),
    ];
    #[cfg(not(target_arch = "x86_64"))]
    let flags = Vec::new();
    CpuFeatures {
        detected: SimdLevel::detected(),
        active: SimdLevel::active(),
        flags,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_parse_order_and_detect() {
        for l in SimdLevel::ALL {
            assert_eq!(l.name().parse::<SimdLevel>(), Ok(l));
        }
        assert!("AVX2".parse::<SimdLevel>().is_ok());
        assert!("sse9".parse::<SimdLevel>().is_err());
        assert!(SimdLevel::Baseline < SimdLevel::Avx2 && SimdLevel::Avx2 < SimdLevel::Avx512);
        let f = cpu_features();
        assert!(f.detected.is_supported() && f.active <= f.detected);
        #[cfg(target_arch = "x86_64")]
        assert_eq!(
            f.flags.iter().find(|(n, _)| *n == "avx2").map(|x| x.1),
            Some(SimdLevel::Avx2.is_supported())
        );
    }
}
