//! The F-16's subroutine F written once over [`Lane`]: one aircraft (`f64`, what
//! [`crate::Aircraft::derivatives`] runs for the CLI, the FMU, trim and the single env) or a
//! block of aircraft side by side ([`crate::math::lane::Lanes`], what the batch runs), so every
//! lane of a block computes exactly what the scalar path computes.
//!
//! Order of one evaluation (Stevens & Lewis App. A): air data ([`air_data`]), engine
//! ([`engine`]), aerodynamic coefficients ([`aero::coefficients`]), body forces and moments,
//! the flat-Earth equations of motion ([`flat_earth`]), the outputs.

use super::{aero, ctrl, engine, F16, MIN_ALT_FT, POWER, RTOD};
use crate::dynamics::rigid_body::{flat_earth, idx};
use crate::dynamics::sensors::normal_load_factor_at_g;
use crate::earth::air::AirRelative;
use crate::earth::atmosphere::{air_data, MAX_ALT_FT};
use crate::math::lane::{Lane, Mask};
use crate::model::loads::{ForcesMoments, Loads};

/// What varies between the aircraft of a block: the c.g. and the steady wind. (Everything
/// else — data set, mass properties, pilot station — is shared, [`F16::same_kernel`].)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneParams<L> {
    /// c.g. position, fraction of c̄.
    pub xcg: L,
    /// Steady wind `[north, east, down]`, ft/s.
    pub wind_ned_fps: [L; 3],
}

impl F16 {
    /// This aircraft's [`LaneParams`] (its c.g. and wind).
    pub fn lane_params(&self) -> LaneParams<f64> {
        LaneParams {
            xcg: self.xcg,
            wind_ned_fps: self.wind_ned_fps,
        }
    }

    /// `self` and `other` differ at most in [`LaneParams`], so one block can hold both: the
    /// same data set (the same shared tables), inertia form, pilot station, and no gust.
    pub fn same_kernel(&self, other: &F16) -> bool {
        std::sync::Arc::ptr_eq(&self.data, &other.data)
            && self.mass == other.mass
            && self.pilot_station_ft == other.pilot_station_ft
            && !self.gusty
            && !other.gusty
    }

    /// The gust is exactly zero (the lane kernel flies calm air only; a gusty aircraft takes
    /// the scalar path).
    pub fn is_calm(&self) -> bool {
        !self.gusty
    }

    /// Air data, engine and aerodynamic coefficients of subroutine F, dimensionalized, once
    /// VT > 0 and the altitude are known to be in the domain.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(super) fn loads_lanes<L: Lane>(&self, a: &AirRelative<L>, u: &[L; 4], xcg: L) -> Loads<L> {
        let d = &*self.data;
        let k = &d.constants;
        let air = air_data(a.vt_fps, a.alt_ft, k.rho0_slug_per_ft3);
        let cpow = engine::commanded_power_pct(u[ctrl::THROTTLE]);
        let power_dot = engine::power_rate_pct_ps(a.power_pct, cpow);
        let thrust = engine::thrust_lbf(d, a.power_pct, a.alt_ft, air.mach);

        let c = aero::coefficients(
            d,
            &aero::AeroInput {
                vt_fps: a.vt_fps,
                alpha_deg: a.alpha_rad * RTOD,
                beta_deg: a.beta_rad * RTOD,
                p_rps: a.p_rps,
                q_rps: a.q_rps,
                r_rps: a.r_rps,
                elevator_deg: u[ctrl::ELEVATOR],
                aileron_deg: u[ctrl::AILERON],
                rudder_deg: u[ctrl::RUDDER],
                xcg,
            },
        );

        let qs = air.qbar_psf * k.wing_area_ft2;
        let qsb = qs * k.span_ft;
        Loads {
            fm: ForcesMoments {
                fx_lbf: qs * c.cx + thrust,
                fy_lbf: qs * c.cy,
                fz_lbf: qs * c.cz,
                l_ftlbf: qsb * c.cl,
                m_ftlbf: qs * k.mean_chord_ft * c.cm,
                n_ftlbf: qsb * c.cn,
            },
            power_dot_pct_ps: power_dot,
            mach: air.mach,
            qbar_psf: air.qbar_psf,
            thrust_lbf: thrust,
        }
    }

    /// The state rates and outputs from the loads: the flat-Earth equations of motion, the
    /// wind added to the ground track, the load factors.
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub(super) fn rates_lanes<L: Lane>(
        &self,
        x: &[L; 13],
        loads: &Loads<L>,
        wind_ned_fps: [L; 3],
    ) -> ([L; 13], [L; 6]) {
        let rb = flat_earth(x, &loads.fm, &self.mass);
        let mut xd = [L::splat(0.0); 13];
        xd[..12].copy_from_slice(&rb.xdot);
        xd[POWER] = loads.power_dot_pct_ps;
        // Ground track = air-relative velocity + the air mass's (altitude is positive up).
        let [wn, we, wd] = wind_ned_fps;
        xd[idx::NORTH] = xd[idx::NORTH] + wn;
        xd[idx::EAST] = xd[idx::EAST] + we;
        xd[idx::ALT] = xd[idx::ALT] - wd;
        let g = self.mass.g_fps2;
        let an_pilot = normal_load_factor_at_g(
            rb.az_fps2,
            [x[idx::P], x[idx::Q], x[idx::R]],
            [xd[idx::P], xd[idx::Q], xd[idx::R]],
            self.pilot_station_ft,
            g,
        );
        let outputs = loads.outputs([L::splat(0.0), rb.ay_fps2, rb.az_fps2], g, an_pilot);
        (xd, outputs)
    }

    /// The derivative of a block of calm-air aircraft (each lane's c.g. and wind in `p`), and
    /// the lanes where it is valid: state and controls finite, VT > 0, |β| and |θ| below
    /// 90°, the altitude inside the model's (the scalar [`crate::Aircraft::derivatives`]
    /// returns an error exactly where a lane is invalid; the values of invalid lanes are
    /// meaningless).
    #[cfg_attr(not(debug_assertions), inline(always))]
    pub fn derivatives_lanes<L: Lane>(
        &self,
        x: &[L; 13],
        u: &[L; 4],
        p: &LaneParams<L>,
    ) -> ([L; 13], [L; 6], L::Mask) {
        let loads = self.loads_lanes(&calm_air(x), u, p.xcg);
        let (xd, y) = self.rates_lanes(x, &loads, p.wind_ned_fps);
        (xd, y, in_domain(x, u))
    }
}

/// The air-relative motion in calm air: the state's own airspeed, angles and rates (they are
/// relative to the steady air mass).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn calm_air<L: Lane>(x: &[L; 13]) -> AirRelative<L> {
    AirRelative {
        vt_fps: x[idx::VT],
        alpha_rad: x[idx::ALPHA],
        beta_rad: x[idx::BETA],
        p_rps: x[idx::P],
        q_rps: x[idx::Q],
        r_rps: x[idx::R],
        alt_ft: x[idx::ALT],
        power_pct: x[POWER],
    }
}

/// The lanes where the derivative is defined (the checks of [`crate::Aircraft::derivatives`]
/// for calm air).
#[cfg_attr(not(debug_assertions), inline(always))]
pub fn in_domain<L: Lane>(x: &[L; 13], u: &[L; 4]) -> L::Mask {
    let half_pi = L::splat(core::f64::consts::FRAC_PI_2);
    let mut ok = within(x[idx::VT], L::splat(0.0), L::splat(f64::INFINITY))
        .and(within(x[idx::BETA], -half_pi, half_pi))
        .and(within(x[idx::THETA], -half_pi, half_pi))
        .and(within(
            x[idx::ALT],
            L::splat(MIN_ALT_FT),
            L::splat(MAX_ALT_FT),
        ));
    for v in x.iter().chain(u) {
        ok = ok.and(v.is_finite());
    }
    ok
}

/// `lo < v < hi` (the open domains of [`in_domain`]).
#[cfg_attr(not(debug_assertions), inline(always))]
fn within<L: Lane>(v: L, lo: L, hi: L) -> L::Mask {
    v.gt(lo).and(v.lt(hi))
}
