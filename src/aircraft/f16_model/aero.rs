//! The F-16's aerodynamic coefficient build-up (Stevens & Lewis App. A, subroutine F and the
//! table functions CX, CY, CZ, CM, CL, CN, DLDA, DLDR, DNDA, DNDR, DAMP).

use super::data::F16Data;
use crate::math::lane::Lane;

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

/// Total non-dimensional force and moment coefficients, body axes (per lane for a block).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients<L = f64> {
    /// Axial force.
    pub cx: L,
    /// Side force.
    pub cy: L,
    /// Normal force.
    pub cz: L,
    /// Rolling moment.
    pub cl: L,
    /// Pitching moment (about the actual c.g.).
    pub cm: L,
    /// Yawing moment (about the actual c.g.).
    pub cn: L,
}

/// Inputs of the build-up; angles in degrees as the tables take them, rates in rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroInput<L = f64> {
    /// True airspeed, ft/s.
    pub vt_fps: L,
    /// Angle of attack, deg.
    pub alpha_deg: L,
    /// Sideslip, deg.
    pub beta_deg: L,
    /// Roll rate, rad/s.
    pub p_rps: L,
    /// Pitch rate, rad/s.
    pub q_rps: L,
    /// Yaw rate, rad/s.
    pub r_rps: L,
    /// Elevator, deg.
    pub elevator_deg: L,
    /// Aileron, deg.
    pub aileron_deg: L,
    /// Rudder, deg.
    pub rudder_deg: L,
    /// c.g. position, fraction of c̄.
    pub xcg: L,
}

/// The coefficient build-up of subroutine F, evaluated top to bottom as in the book, for one
/// condition or a block of lanes.
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn coefficients<L: Lane>(d: &F16Data, i: &AeroInput<L>) -> Coefficients<L> {
    let k = &d.constants;
    // Locate each shared axis once (the data loader guarantees the axes are shared).
    let a = d.cx.cols().locate(i.alpha_deg);
    let el = d.cx.rows().expect("validated 2-D").locate(i.elevator_deg);
    let abs_b = d.cl.rows().expect("validated 2-D").locate(i.beta_deg.abs());
    let b = d.dlda.rows().expect("validated 2-D").locate(i.beta_deg);
    // SIGN(1.0, BETA): +1 for beta >= 0.
    let sign_b = L::select(i.beta_deg.ge(L::splat(0.0)), L::splat(1.0), L::splat(-1.0));

    let dail = i.aileron_deg * PER_AIL_NORM_DEG;
    let drdr = i.rudder_deg * PER_RDR_NORM_DEG;

    let cxt = d.cx.at_2d(el, a);
    let cyt = i.beta_deg * CY_BETA_PER_DEG + dail * CY_AIL + drdr * CY_RDR;
    let cb = i.beta_deg / CZ_BETA_DEG_PER_RAD;
    let czt = d.cz0.at_1d(a) * (L::splat(1.0) - cb * cb) + i.elevator_deg * PER_EL_NORM_DEG * CZ_EL;
    let clt = sign_b * d.cl.at_2d(abs_b, a) + d.dlda.at_2d(b, a) * dail + d.dldr.at_2d(b, a) * drdr;
    let cmt = d.cm.at_2d(el, a);
    let cnt = sign_b * d.cn.at_2d(abs_b, a) + d.dnda.at_2d(b, a) * dail + d.dndr.at_2d(b, a) * drdr;

    // Damping (DAMP): D = [CXq, CYr, CYp, CZq, Clr, Clp, Cmq, Cnr, Cnp].
    let t = &d.damping;
    let dmp = [
        t[0].at_1d(a),
        t[1].at_1d(a),
        t[2].at_1d(a),
        t[3].at_1d(a),
        t[4].at_1d(a),
        t[5].at_1d(a),
        t[6].at_1d(a),
        t[7].at_1d(a),
        t[8].at_1d(a),
    ];
    let tvt = L::splat(0.5) / i.vt_fps;
    let b2v = tvt * k.span_ft;
    let cq = i.q_rps * k.mean_chord_ft * tvt;
    let (p, r) = (i.p_rps, i.r_rps);

    let cxt = cxt + cq * dmp[0];
    let cyt = cyt + b2v * (dmp[1] * r + dmp[2] * p);
    let czt = czt + cq * dmp[3];
    let clt = clt + b2v * (dmp[4] * r + dmp[5] * p);
    // Moment transfer from the reference c.g. to the actual one.
    let dx = L::splat(k.xcg_ref) - i.xcg;
    let cmt = cmt + cq * dmp[6] + czt * dx;
    let cnt = cnt + b2v * (dmp[7] * r + dmp[8] * p) - cyt * dx * k.chord_over_span;

    Coefficients {
        cx: cxt,
        cy: cyt,
        cz: czt,
        cl: clt,
        cm: cmt,
        cn: cnt,
    }
}
