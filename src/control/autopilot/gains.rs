//! The autopilot's gains: the struct the controller reads and [`GAINS`], the one table of
//! the 18 real gains (name, unit, default, description, check) that validation, the FMU's
//! parameters and Python iterate.

use crate::earth::atmosphere::RHO0_SLUG_PER_FT3;

/// The controller's gains (named parameters; the FMU exposes each one).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutopilotGains {
    /// Elevator per α deviation from trim, deg/deg.
    pub k_alpha: f64,
    /// Elevator per pitch-rate error `q − q_cmd`, deg per deg/s.
    pub kp_q_s: f64,
    /// Elevator per integrated pitch-rate error, deg per deg.
    pub ki_q: f64,
    /// Pitch-rate command per flight-path error, 1/s.
    pub k_gamma_ps: f64,
    /// Limit on the incremental load factor the pitch-rate command may ask for,
    /// `|q_cmd| ≤ g·dn_max_g/VT`, g.
    pub dn_max_g: f64,
    /// Climb-rate command per altitude error, 1/s.
    pub kp_alt_ps: f64,
    /// Climb-rate command per integrated altitude error, 1/s².
    pub ki_alt_ps2: f64,
    /// Climb-rate command limit, ft/s.
    pub hdot_max_fps: f64,
    /// Turn rate commanded per heading error, 1/s.
    pub k_heading_ps: f64,
    /// Bank-command limit, deg.
    pub bank_max_deg: f64,
    /// Aileron per bank-angle error `φ − φ_cmd`, deg/deg.
    pub k_phi: f64,
    /// Aileron per roll rate, deg per deg/s.
    pub k_p_s: f64,
    /// Rudder per washed-out yaw rate, deg per deg/s.
    pub k_r_s: f64,
    /// Yaw-damper washout time constant, s.
    pub washout_tau_s: f64,
    /// Rudder per sideslip, deg/deg.
    pub k_beta: f64,
    /// Throttle per airspeed error, 1/(ft/s).
    pub kp_vt_per_fps: f64,
    /// Throttle per integrated airspeed error, 1/ft.
    pub ki_vt_per_ft: f64,
    /// Scale the surface-loop gains by `qbar_ref_psf / q̄`.
    pub schedule_qbar: bool,
    /// Dynamic pressure at which the gains were designed, lbf/ft².
    pub qbar_ref_psf: f64,
    /// Back-calculation anti-windup on the integrators (off only for comparison).
    pub anti_windup: bool,
}

impl Default for AutopilotGains {
    /// The gains designed at VT = 502 ft/s, h = 0, xcg = 0.35 (see `docs/autopilot.md`):
    /// the defaults of [`GAINS`], with scheduling and anti-windup on.
    fn default() -> Self {
        let mut g = AutopilotGains {
            k_alpha: 0.0,
            kp_q_s: 0.0,
            ki_q: 0.0,
            k_gamma_ps: 0.0,
            dn_max_g: 0.0,
            kp_alt_ps: 0.0,
            ki_alt_ps2: 0.0,
            hdot_max_fps: 0.0,
            k_heading_ps: 0.0,
            bank_max_deg: 0.0,
            k_phi: 0.0,
            k_p_s: 0.0,
            k_r_s: 0.0,
            washout_tau_s: 0.0,
            k_beta: 0.0,
            kp_vt_per_fps: 0.0,
            ki_vt_per_ft: 0.0,
            schedule_qbar: true,
            qbar_ref_psf: 0.0,
            anti_windup: true,
        };
        for info in &GAINS {
            (info.set)(&mut g, info.default);
        }
        g
    }
}

/// How a gain is validated when an [`super::Autopilot`] is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GainCheck {
    /// Any finite number.
    Finite,
    /// A positive finite number.
    Positive,
    /// Checked by the control block it configures (a PI section, a limiter, the washout),
    /// which names it in its error.
    Block,
}

/// One real gain of [`AutopilotGains`].
#[derive(Debug, Clone, Copy)]
pub struct GainInfo {
    /// Field name with unit suffix (`kp_q_s`), also the FMU parameter `gain.<name>`.
    pub name: &'static str,
    /// Unit symbol (`1` for dimensionless).
    pub unit: &'static str,
    /// The designed value ([`AutopilotGains::default`]).
    pub default: f64,
    /// One-line description.
    pub description: &'static str,
    /// Its valid range.
    pub check: GainCheck,
    /// Read the gain.
    pub get: fn(&AutopilotGains) -> f64,
    /// Write the gain.
    pub set: fn(&mut AutopilotGains, f64),
}

/// The 18 real gains in field order.
pub const GAINS: [GainInfo; 18] = [
    GainInfo {
        name: "k_alpha",
        unit: "deg/deg",
        default: 0.5,
        description: "elevator per α deviation from trim",
        check: GainCheck::Finite,
        get: |g| g.k_alpha,
        set: |g, v| g.k_alpha = v,
    },
    GainInfo {
        name: "kp_q_s",
        unit: "deg/(deg/s)",
        default: 0.5,
        description: "elevator per pitch-rate error q − q_cmd",
        check: GainCheck::Finite,
        get: |g| g.kp_q_s,
        set: |g, v| g.kp_q_s = v,
    },
    GainInfo {
        name: "ki_q",
        unit: "deg/deg",
        default: 1.0,
        description: "elevator per integrated pitch-rate error",
        check: GainCheck::Block,
        get: |g| g.ki_q,
        set: |g, v| g.ki_q = v,
    },
    GainInfo {
        name: "k_gamma_ps",
        unit: "1/s",
        default: 1.0,
        description: "pitch-rate command per flight-path error",
        check: GainCheck::Finite,
        get: |g| g.k_gamma_ps,
        set: |g, v| g.k_gamma_ps = v,
    },
    GainInfo {
        name: "dn_max_g",
        unit: "g",
        default: 2.0,
        description: "limit on the incremental load factor the pitch-rate command may ask for",
        check: GainCheck::Positive,
        get: |g| g.dn_max_g,
        set: |g, v| g.dn_max_g = v,
    },
    GainInfo {
        name: "kp_alt_ps",
        unit: "1/s",
        default: 0.2,
        description: "climb-rate command per altitude error",
        check: GainCheck::Block,
        get: |g| g.kp_alt_ps,
        set: |g, v| g.kp_alt_ps = v,
    },
    GainInfo {
        name: "ki_alt_ps2",
        unit: "1/s^2",
        default: 0.0,
        description: "climb-rate command per integrated altitude error",
        check: GainCheck::Block,
        get: |g| g.ki_alt_ps2,
        set: |g, v| g.ki_alt_ps2 = v,
    },
    GainInfo {
        name: "hdot_max_fps",
        unit: "ft/s",
        default: 100.0,
        description: "climb-rate command limit",
        check: GainCheck::Block,
        get: |g| g.hdot_max_fps,
        set: |g, v| g.hdot_max_fps = v,
    },
    GainInfo {
        name: "k_heading_ps",
        unit: "1/s",
        default: 0.2,
        description: "turn rate commanded per heading error",
        check: GainCheck::Finite,
        get: |g| g.k_heading_ps,
        set: |g, v| g.k_heading_ps = v,
    },
    GainInfo {
        name: "bank_max_deg",
        unit: "deg",
        default: 30.0,
        description: "bank-command limit",
        check: GainCheck::Positive,
        get: |g| g.bank_max_deg,
        set: |g, v| g.bank_max_deg = v,
    },
    GainInfo {
        name: "k_phi",
        unit: "deg/deg",
        default: 0.5,
        description: "aileron per bank-angle error φ − φ_cmd",
        check: GainCheck::Finite,
        get: |g| g.k_phi,
        set: |g, v| g.k_phi = v,
    },
    GainInfo {
        name: "k_p_s",
        unit: "deg/(deg/s)",
        default: 0.2,
        description: "aileron per roll rate",
        check: GainCheck::Finite,
        get: |g| g.k_p_s,
        set: |g, v| g.k_p_s = v,
    },
    GainInfo {
        name: "k_r_s",
        unit: "deg/(deg/s)",
        default: 0.5,
        description: "rudder per washed-out yaw rate",
        check: GainCheck::Finite,
        get: |g| g.k_r_s,
        set: |g, v| g.k_r_s = v,
    },
    GainInfo {
        name: "washout_tau_s",
        unit: "s",
        default: 1.0,
        description: "yaw-damper washout time constant",
        check: GainCheck::Block,
        get: |g| g.washout_tau_s,
        set: |g, v| g.washout_tau_s = v,
    },
    GainInfo {
        name: "k_beta",
        unit: "deg/deg",
        default: 0.0,
        description: "rudder per sideslip",
        check: GainCheck::Finite,
        get: |g| g.k_beta,
        set: |g, v| g.k_beta = v,
    },
    GainInfo {
        name: "kp_vt_per_fps",
        unit: "1/(ft/s)",
        default: 0.02,
        description: "throttle per airspeed error",
        check: GainCheck::Block,
        get: |g| g.kp_vt_per_fps,
        set: |g, v| g.kp_vt_per_fps = v,
    },
    GainInfo {
        name: "ki_vt_per_ft",
        unit: "1/ft",
        default: 0.002,
        description: "throttle per integrated airspeed error",
        check: GainCheck::Block,
        get: |g| g.ki_vt_per_ft,
        set: |g, v| g.ki_vt_per_ft = v,
    },
    GainInfo {
        name: "qbar_ref_psf",
        unit: "lbf/ft^2",
        default: 0.5 * RHO0_SLUG_PER_FT3 * 502.0 * 502.0,
        description: "dynamic pressure at which the gains were designed",
        check: GainCheck::Positive,
        get: |g| g.qbar_ref_psf,
        set: |g, v| g.qbar_ref_psf = v,
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_reads_and_writes_every_gain_once() {
        let mut g = AutopilotGains::default();
        for (k, info) in GAINS.iter().enumerate() {
            assert_eq!((info.get)(&g), info.default, "{}", info.name);
            (info.set)(&mut g, 1000.0 + k as f64);
        }
        for (k, info) in GAINS.iter().enumerate() {
            assert_eq!((info.get)(&g), 1000.0 + k as f64, "{}", info.name);
        }
        let names: std::collections::BTreeSet<_> = GAINS.iter().map(|i| i.name).collect();
        assert_eq!(names.len(), GAINS.len());
    }
}
