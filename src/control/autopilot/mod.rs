//! An F-16 autopilot in the style of Stevens & Lewis 3rd ed. Ch. 4: a pitch-rate command
//! augmentation system (CAS) with α feedback as the inner loop, flight-path and altitude-hold
//! outer loops, a roll-attitude loop under a heading-hold loop, a washed-out yaw damper with
//! sideslip feedback, and an auto-throttle — all around the trim as feed-forward.
//!
//! Sampled at `dt_s`; every block is a [`crate::control`] block stepped statelessly, so the
//! whole controller state is [`AutopilotState`] (plain data, [`AutopilotState::to_array`]).
//!
//! ## Structure (signals in the units of their names)
//!
//! **Longitudinal.** Altitude error → PI → climb-rate command `ḣ_cmd` (limited ±`hdot_max_fps`)
//! → flight-path command `γ_cmd = asin(ḣ_cmd/VT)` → pitch-rate command
//! `q_cmd = k_gamma·(γ_cmd − γ) + (g/VT) sin φ tan φ cos θ` (the first term limited to
//! `±g·dn_max_g/VT`, an incremental load factor; the second term is the pitch rate of a
//! level coordinated turn, so banking does not sink the aircraft) → pitch-rate CAS:
//! `elevator = δe_trim + k_alpha·Δα + PI(q − q_cmd)` (book Sec. 4.5–4.6: α feedback restores
//! the static stability the relaxed-stability F-16 lacks at xcg 0.35, the PI on pitch-rate
//! error gives type-1 tracking of q). `γ` and `ḣ` are computed from the measured VT, α, β,
//! φ, θ with the flat-Earth navigation equation (no wind).
//!
//! **Lateral-directional.** Heading error (wrapped to ±180°: the shortest turn) →
//! bank command `φ_cmd = atan(k_heading·Δψ·VT/g)` (a coordinated turn at the rate
//! `k_heading·Δψ`, limited ±`bank_max_deg`) → roll-attitude loop
//! `aileron = δa_trim + k_phi·(φ − φ_cmd) + k_p·p`. Rudder: yaw damper
//! `k_r·washout(r)` (Sec. 4.7: the washout keeps it from opposing steady turns) plus
//! sideslip feedback `k_beta·β` for turn coordination.
//!
//! **Auto-throttle.** `throttle = throttle_trim + PI(VT_cmd − VT)`, limited 0..1.
//!
//! Surface commands are clamped to the F-16 limits (elevator ±25°, aileron ±21.5°, rudder
//! ±30°, throttle 0..1); the three integrators use back-calculation anti-windup against those
//! limits (and against the climb-rate limit; the altitude integrator is idle with the default
//! `ki_alt_ps2 = 0`, see `docs/autopilot.md`), switchable off for comparison.
//!
//! **Gain scheduling.** With `schedule_qbar`, the surface-loop gains are multiplied by
//! `qbar_ref_psf/q̄` (limited 0.4..2.5), so the loop gains through the control derivatives
//! (∝ q̄) stay near their design values over the envelope.
//!
//! ## Gains and their justification
//!
//! [`AutopilotGains::default`] is designed at the book's condition (VT = 502 ft/s, h = 0,
//! xcg = 0.35, where the open-loop short period has split into a pitch divergence at
//! +0.098 1/s) on the linear model augmented with the actuators 20.2/(s + 20.2). See
//! `docs/autopilot.md` and [`analysis`] for the closed-loop poles and margins, asserted in
//! `tests/autopilot.rs`.

pub mod analysis;
pub mod closed_loop;
mod gains;

pub use gains::{AutopilotGains, GainCheck, GainInfo, GAINS};

use crate::aircraft::f16_model::{ctrl, F16};
use crate::analysis::trim::TrimPoint;
use crate::control::{
    AntiWindup, ControlError, Discretization, FilterState, Pid, PidState, Washout,
};
use crate::dynamics::rigid_body::idx;
use crate::earth::atmosphere::{air_data, RHO0_SLUG_PER_FT3};

/// Elevator limit, deg (F-16 data range).
pub const ELEVATOR_MAX_DEG: f64 = 25.0;
/// Aileron limit, deg.
pub const AILERON_MAX_DEG: f64 = 21.5;
/// Rudder limit, deg.
pub const RUDDER_MAX_DEG: f64 = 30.0;
/// Gravity used by the guidance laws, ft/s² (the model's g).
pub const G_FPS2: f64 = 32.17;

/// The trim used as feed-forward: the controls and α at the design condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimFeedForward {
    /// Throttle at trim, 0..1.
    pub throttle: f64,
    /// Elevator at trim, deg.
    pub elevator_deg: f64,
    /// Aileron at trim, deg.
    pub aileron_deg: f64,
    /// Rudder at trim, deg.
    pub rudder_deg: f64,
    /// Angle of attack at trim, rad.
    pub alpha_rad: f64,
}

/// The autopilot: sample time, gains and trim feed-forward (plain data).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Autopilot {
    /// Sample time, s.
    pub dt_s: f64,
    /// Gains.
    pub gains: AutopilotGains,
    /// Trim feed-forward.
    pub trim: TrimFeedForward,
}

/// Measured aircraft variables and pilot commands for one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutopilotInputs {
    /// True airspeed, ft/s.
    pub vt_fps: f64,
    /// Angle of attack, rad.
    pub alpha_rad: f64,
    /// Sideslip, rad.
    pub beta_rad: f64,
    /// Roll angle, rad.
    pub phi_rad: f64,
    /// Pitch angle, rad.
    pub theta_rad: f64,
    /// Heading (yaw angle), rad.
    pub psi_rad: f64,
    /// Roll rate, rad/s.
    pub p_rps: f64,
    /// Pitch rate, rad/s.
    pub q_rps: f64,
    /// Yaw rate, rad/s.
    pub r_rps: f64,
    /// Altitude, ft.
    pub alt_ft: f64,
    /// Normal load factor, g (monitored only: the CAS feeds back q and α).
    pub an_g: f64,
    /// Commanded altitude, ft.
    pub alt_cmd_ft: f64,
    /// Commanded heading, deg (any value; the error is wrapped to ±180°).
    pub heading_cmd_deg: f64,
    /// Commanded true airspeed, ft/s.
    pub vt_cmd_fps: f64,
}

impl AutopilotInputs {
    /// The measured variables from an F-16 state and normal load factor, with commands.
    pub fn from_f16_state(
        x: &crate::aircraft::f16_model::F16State,
        an_g: f64,
        alt_cmd_ft: f64,
        heading_cmd_deg: f64,
        vt_cmd_fps: f64,
    ) -> AutopilotInputs {
        AutopilotInputs {
            vt_fps: x[idx::VT],
            alpha_rad: x[idx::ALPHA],
            beta_rad: x[idx::BETA],
            phi_rad: x[idx::PHI],
            theta_rad: x[idx::THETA],
            psi_rad: x[idx::PSI],
            p_rps: x[idx::P],
            q_rps: x[idx::Q],
            r_rps: x[idx::R],
            alt_ft: x[idx::ALT],
            an_g,
            alt_cmd_ft,
            heading_cmd_deg,
            vt_cmd_fps,
        }
    }

    fn as_array(&self) -> [(&'static str, f64); 14] {
        [
            ("vt_fps", self.vt_fps),
            ("alpha_rad", self.alpha_rad),
            ("beta_rad", self.beta_rad),
            ("phi_rad", self.phi_rad),
            ("theta_rad", self.theta_rad),
            ("psi_rad", self.psi_rad),
            ("p_rps", self.p_rps),
            ("q_rps", self.q_rps),
            ("r_rps", self.r_rps),
            ("alt_ft", self.alt_ft),
            ("an_g", self.an_g),
            ("alt_cmd_ft", self.alt_cmd_ft),
            ("heading_cmd_deg", self.heading_cmd_deg),
            ("vt_cmd_fps", self.vt_cmd_fps),
        ]
    }
}

/// Surface and throttle commands (clamped to the F-16 limits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutopilotOutputs {
    /// Throttle, 0..1.
    pub throttle: f64,
    /// Elevator, deg.
    pub elevator_deg: f64,
    /// Aileron, deg.
    pub aileron_deg: f64,
    /// Rudder, deg.
    pub rudder_deg: f64,
}

impl AutopilotOutputs {
    /// As an F-16 control vector (throttle, elevator, aileron, rudder).
    pub fn to_f16_controls(&self) -> crate::aircraft::f16_model::F16Controls {
        let mut u = [0.0; 4];
        u[ctrl::THROTTLE] = self.throttle;
        u[ctrl::ELEVATOR] = self.elevator_deg;
        u[ctrl::AILERON] = self.aileron_deg;
        u[ctrl::RUDDER] = self.rudder_deg;
        u
    }
}

/// The controller's memory: three integrators and the washout (plain data; all zero at
/// the trim).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AutopilotState {
    /// Altitude-loop integral term, ft/s of climb-rate command.
    pub alt_integral_fps: f64,
    /// Pitch-CAS integral term, deg of elevator.
    pub q_integral_deg: f64,
    /// Auto-throttle integral term, throttle fraction.
    pub vt_integral: f64,
    /// Yaw-damper washout state, deg/s.
    pub washout_dps: f64,
}

impl AutopilotState {
    /// Number of values in the flattened state.
    pub const LEN: usize = 4;
    /// Names of the flattened values, in [`AutopilotState::to_array`] order.
    pub const NAMES: [&'static str; 4] = [
        "alt_integral_fps",
        "q_integral_deg",
        "vt_integral",
        "washout_dps",
    ];

    /// The state as an array (for FMU get/set state and serialization).
    pub fn to_array(&self) -> [f64; 4] {
        [
            self.alt_integral_fps,
            self.q_integral_deg,
            self.vt_integral,
            self.washout_dps,
        ]
    }

    /// The state from [`AutopilotState::to_array`]'s layout.
    pub fn from_array(a: [f64; 4]) -> AutopilotState {
        AutopilotState {
            alt_integral_fps: a[0],
            q_integral_deg: a[1],
            vt_integral: a[2],
            washout_dps: a[3],
        }
    }
}

/// Wrap an angle to (−180°, 180°].
pub fn wrap_deg(a_deg: f64) -> f64 {
    let w = (a_deg + 180.0).rem_euclid(360.0) - 180.0;
    if w == -180.0 {
        180.0
    } else {
        w
    }
}

/// Climb rate `ḣ = VT (cos α cos β sin θ − sin β sin φ cos θ − sin α cos β cos φ cos θ)`:
/// the vertical component of the flat-Earth navigation equation (no wind; the book's
/// rate-of-climb constraint, Stevens & Lewis Sec. 3.6), ft/s.
pub fn climb_rate_fps(
    vt_fps: f64,
    alpha_rad: f64,
    beta_rad: f64,
    phi_rad: f64,
    theta_rad: f64,
) -> f64 {
    let (sa, ca) = alpha_rad.sin_cos();
    let (sb, cb) = beta_rad.sin_cos();
    let (sp, cp) = phi_rad.sin_cos();
    let (st, ct) = theta_rad.sin_cos();
    vt_fps * (ca * cb * st - sb * sp * ct - sa * cb * cp * ct)
}

/// The blocks built from the gains at one sample (cheap: a few divisions).
struct Blocks {
    alt: Pid,
    q: Pid,
    vt: Pid,
    washout: Washout,
    surface_scale: f64,
}

impl Autopilot {
    /// An autopilot with the given parts; validated.
    pub fn new(
        dt_s: f64,
        gains: AutopilotGains,
        trim: TrimFeedForward,
    ) -> Result<Autopilot, ControlError> {
        let ap = Autopilot { dt_s, gains, trim };
        for (name, v) in [
            ("throttle", trim.throttle),
            ("elevator_deg", trim.elevator_deg),
            ("aileron_deg", trim.aileron_deg),
            ("rudder_deg", trim.rudder_deg),
            ("alpha_rad", trim.alpha_rad),
        ] {
            crate::control::finite(name, v)?;
        }
        let g = &gains;
        for check in [GainCheck::Finite, GainCheck::Positive] {
            for info in GAINS.iter().filter(|i| i.check == check) {
                let v = (info.get)(g);
                match check {
                    GainCheck::Finite => crate::control::finite(info.name, v)?,
                    _ => crate::control::positive(info.name, v)?,
                };
            }
        }
        ap.blocks(g.qbar_ref_psf)?;
        Ok(ap)
    }

    /// The default gains with the trim at `tp` as feed-forward.
    pub fn for_trim(tp: &TrimPoint<F16>, dt_s: f64) -> Result<Autopilot, ControlError> {
        Autopilot::new(
            dt_s,
            AutopilotGains::default(),
            TrimFeedForward::from_trim(tp),
        )
    }

    /// The surface-gain factor `qbar_ref/q̄` (1 without scheduling).
    pub fn surface_scale(&self, qbar_psf: f64) -> f64 {
        if self.gains.schedule_qbar {
            (self.gains.qbar_ref_psf / qbar_psf).clamp(0.4, 2.5)
        } else {
            1.0
        }
    }

    fn blocks(&self, qbar_psf: f64) -> Result<Blocks, ControlError> {
        let g = &self.gains;
        let k = self.surface_scale(qbar_psf);
        let aw = |kt: f64| {
            if g.anti_windup {
                AntiWindup::BackCalculation {
                    tracking_gain_rps: kt,
                }
            } else {
                AntiWindup::None
            }
        };
        let dt = self.dt_s;
        let hmax = crate::control::positive("hdot_max_fps", g.hdot_max_fps)?;
        Ok(Blocks {
            alt: Pid::pi(g.kp_alt_ps, g.ki_alt_ps2, dt, -hmax, hmax, aw(1.0))?,
            q: Pid::pi(
                k * g.kp_q_s,
                k * g.ki_q,
                dt,
                -ELEVATOR_MAX_DEG,
                ELEVATOR_MAX_DEG,
                aw(2.0),
            )?,
            vt: Pid::pi(g.kp_vt_per_fps, g.ki_vt_per_ft, dt, 0.0, 1.0, aw(1.0))?,
            washout: Washout::new(g.washout_tau_s, dt, Discretization::Tustin)?,
            surface_scale: k,
        })
    }

    /// One sample: the commands and the next state. Non-finite inputs are rejected with
    /// [`ControlError::NonFiniteInput`] (the caller's state is untouched).
    pub fn step(
        &self,
        state: &AutopilotState,
        inputs: &AutopilotInputs,
    ) -> Result<(AutopilotOutputs, AutopilotState), ControlError> {
        for (name, value) in inputs.as_array() {
            if !value.is_finite() {
                return Err(ControlError::NonFiniteInput { name, value });
            }
        }
        if inputs.vt_fps <= 0.0 {
            return Err(ControlError::InvalidParameter {
                name: "vt_fps",
                value: inputs.vt_fps,
                problem: "airspeed must be positive",
            });
        }
        let i = inputs;
        let g = &self.gains;
        let qbar = air_data(i.vt_fps, i.alt_ft.max(-10_000.0), RHO0_SLUG_PER_FT3).qbar_psf;
        let b = self.blocks(qbar)?;
        let k = b.surface_scale;
        let deg = f64::to_degrees;

        // Longitudinal: altitude → climb rate → flight path → pitch rate → elevator.
        let alt_pi = PidState {
            integral: state.alt_integral_fps,
            ..PidState::default()
        };
        let (hdot_cmd, alt_pi) = b.alt.step(&alt_pi, i.alt_cmd_ft - i.alt_ft, 0.0);
        let hdot = climb_rate_fps(i.vt_fps, i.alpha_rad, i.beta_rad, i.phi_rad, i.theta_rad);
        let gamma = (hdot / i.vt_fps).clamp(-1.0, 1.0).asin();
        let gamma_cmd = (hdot_cmd / i.vt_fps).clamp(-1.0, 1.0).asin();
        let turn_q = G_FPS2 / i.vt_fps * i.phi_rad.sin() * i.phi_rad.tan() * i.theta_rad.cos();
        let q_max = G_FPS2 * g.dn_max_g / i.vt_fps;
        let q_cmd = (g.k_gamma_ps * (gamma_cmd - gamma)).clamp(-q_max, q_max) + turn_q;
        let q_pi = PidState {
            integral: state.q_integral_deg,
            ..PidState::default()
        };
        let ff = self.trim.elevator_deg + k * g.k_alpha * deg(i.alpha_rad - self.trim.alpha_rad);
        let (elevator, q_pi) = b.q.step(&q_pi, deg(i.q_rps - q_cmd), ff);

        // Lateral: heading → bank → aileron; yaw damper and sideslip → rudder.
        let dpsi = wrap_deg(i.heading_cmd_deg - deg(i.psi_rad)).to_radians();
        let bank_max = g.bank_max_deg.to_radians();
        let phi_cmd = (g.k_heading_ps * dpsi * i.vt_fps / G_FPS2)
            .atan()
            .clamp(-bank_max, bank_max);
        let aileron = (self.trim.aileron_deg
            + k * (g.k_phi * deg(i.phi_rad - phi_cmd) + g.k_p_s * deg(i.p_rps)))
        .clamp(-AILERON_MAX_DEG, AILERON_MAX_DEG);
        let (r_hp, washout) = b.washout.step(
            &FilterState {
                x: state.washout_dps,
            },
            deg(i.r_rps),
        );
        let rudder = (self.trim.rudder_deg + k * (g.k_r_s * r_hp + g.k_beta * deg(i.beta_rad)))
            .clamp(-RUDDER_MAX_DEG, RUDDER_MAX_DEG);

        // Auto-throttle.
        let vt_pi = PidState {
            integral: state.vt_integral,
            ..PidState::default()
        };
        let (throttle, vt_pi) =
            b.vt.step(&vt_pi, i.vt_cmd_fps - i.vt_fps, self.trim.throttle);

        Ok((
            AutopilotOutputs {
                throttle,
                elevator_deg: elevator,
                aileron_deg: aileron,
                rudder_deg: rudder,
            },
            AutopilotState {
                alt_integral_fps: alt_pi.integral,
                q_integral_deg: q_pi.integral,
                vt_integral: vt_pi.integral,
                washout_dps: washout.x,
            },
        ))
    }
}

impl TrimFeedForward {
    /// The feed-forward from an F-16 trim.
    pub fn from_trim(tp: &TrimPoint<F16>) -> TrimFeedForward {
        TrimFeedForward {
            throttle: tp.controls[ctrl::THROTTLE],
            elevator_deg: tp.controls[ctrl::ELEVATOR],
            aileron_deg: tp.controls[ctrl::AILERON],
            rudder_deg: tp.controls[ctrl::RUDDER],
            alpha_rad: tp.state[idx::ALPHA],
        }
    }
}
