//! The F-16's aerodynamic coefficient build-up (Stevens & Lewis App. A, subroutine F and the
//! table functions CX, CY, CZ, CM, CL, CN, DLDA, DLDR, DNDA, DNDR, DAMP).

use super::data::F16Data;

/// CY per degree of sideslip (function CY).
const CY_BETA_PER_DEG: f64 = -0.02;
/// CY per unit aileron/20° (function CY).
const CY_AIL: f64 = 0.021;
/// CY per unit rudder/30° (function CY).
const CY_RDR: f64 = 0.086;
/// Degrees per radian used in CZ's sideslip term — the book writes 57.3, not RTOD.
const CZ_BETA_DEG_PER_RAD: f64 = 57.3;
/// CZ per unit elevator/25° (function CZ).
const CZ_EL: f64 = -0.19;
/// Aileron normalization (DAIL = AIL/20), as a multiplier.
const PER_AIL_NORM_DEG: f64 = 1.0 / 20.0;
/// Rudder normalization (DRDR = RDR/30), as a multiplier.
const PER_RDR_NORM_DEG: f64 = 1.0 / 30.0;
/// Elevator normalization in CZ (EL/25), as a multiplier.
const PER_EL_NORM_DEG: f64 = 1.0 / 25.0;

/// Total non-dimensional force and moment coefficients, body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// Axial force.
    pub cx: f64,
    /// Side force.
    pub cy: f64,
    /// Normal force.
    pub cz: f64,
    /// Rolling moment.
    pub cl: f64,
    /// Pitching moment (about the actual c.g.).
    pub cm: f64,
    /// Yawing moment (about the actual c.g.).
    pub cn: f64,
}

/// Inputs of the build-up; angles in degrees as the tables take them, rates in rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroInput {
    /// True airspeed, ft/s.
    pub vt_fps: f64,
    /// Angle of attack, deg.
    pub alpha_deg: f64,
    /// Sideslip, deg.
    pub beta_deg: f64,
    /// Roll rate, rad/s.
    pub p_rps: f64,
    /// Pitch rate, rad/s.
    pub q_rps: f64,
    /// Yaw rate, rad/s.
    pub r_rps: f64,
    /// Elevator, deg.
    pub elevator_deg: f64,
    /// Aileron, deg.
    pub aileron_deg: f64,
    /// Rudder, deg.
    pub rudder_deg: f64,
    /// c.g. position, fraction of c̄.
    pub xcg: f64,
}

/// The coefficient build-up of subroutine F, evaluated top to bottom as in the book.
#[inline]
pub fn coefficients(d: &F16Data, i: &AeroInput) -> Coefficients {
    let k = &d.constants;
    // Locate each shared axis once (the data loader guarantees the axes are shared).
    let a = d.cx.cols().locate(i.alpha_deg);
    let el = d.cx.rows().expect("validated 2-D").locate(i.elevator_deg);
    let abs_b = d.cl.rows().expect("validated 2-D").locate(i.beta_deg.abs());
    let b = d.dlda.rows().expect("validated 2-D").locate(i.beta_deg);
    // SIGN(1.0, BETA): +1 for beta >= 0.
    let sign_b = if i.beta_deg >= 0.0 { 1.0 } else { -1.0 };

    let dail = i.aileron_deg * PER_AIL_NORM_DEG;
    let drdr = i.rudder_deg * PER_RDR_NORM_DEG;

    let cxt = d.cx.at_2d(el, a);
    let cyt = CY_BETA_PER_DEG * i.beta_deg + CY_AIL * dail + CY_RDR * drdr;
    let cb = i.beta_deg / CZ_BETA_DEG_PER_RAD;
    let czt = d.cz0.at_1d(a) * (1.0 - cb * cb) + CZ_EL * (i.elevator_deg * PER_EL_NORM_DEG);
    let clt = sign_b * d.cl.at_2d(abs_b, a) + d.dlda.at_2d(b, a) * dail + d.dldr.at_2d(b, a) * drdr;
    let cmt = d.cm.at_2d(el, a);
    let cnt = sign_b * d.cn.at_2d(abs_b, a) + d.dnda.at_2d(b, a) * dail + d.dndr.at_2d(b, a) * drdr;

    // Damping (DAMP): D = [CXq, CYr, CYp, CZq, Clr, Clp, Cmq, Cnr, Cnp].
    let dmp = |n: usize| d.damping[n].at_1d(a);
    let tvt = 0.5 / i.vt_fps;
    let b2v = k.span_ft * tvt;
    let cq = k.mean_chord_ft * i.q_rps * tvt;
    let (p, r) = (i.p_rps, i.r_rps);

    let cxt = cxt + cq * dmp(0);
    let cyt = cyt + b2v * (dmp(1) * r + dmp(2) * p);
    let czt = czt + cq * dmp(3);
    let clt = clt + b2v * (dmp(4) * r + dmp(5) * p);
    // Moment transfer from the reference c.g. to the actual one.
    let dx = k.xcg_ref - i.xcg;
    let cmt = cmt + cq * dmp(6) + czt * dx;
    let cnt = cnt + b2v * (dmp(7) * r + dmp(8) * p) - cyt * dx * k.chord_over_span;

    Coefficients {
        cx: cxt,
        cy: cyt,
        cz: czt,
        cl: clt,
        cm: cmt,
        cn: cnt,
    }
}
