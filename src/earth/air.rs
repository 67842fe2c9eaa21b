//! The air a body flies through: its motion relative to the local air ([`AirRelative`]),
//! the turbulent [`Gust`] on top of the steady wind, and the wind's validation.
//!
//! The equations of motion form the velocity and body rates relative to the local air and
//! pass them to the airframe's loads (DESIGN §4.3: v_air = v_B − B·w).

use crate::error::DataError;

/// Air-relative motion of the airframe: what its aerodynamics and engine see (per lane for a
/// block of lanes, [`crate::math::lane::Lane`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirRelative<L = f64> {
    /// Airspeed (velocity relative to the local air), ft/s.
    pub vt_fps: L,
    /// Angle of attack of the air-relative velocity, rad.
    pub alpha_rad: L,
    /// Sideslip of the air-relative velocity, rad.
    pub beta_rad: L,
    /// Body roll rate relative to the air, rad/s.
    pub p_rps: L,
    /// Body pitch rate relative to the air, rad/s.
    pub q_rps: L,
    /// Body yaw rate relative to the air, rad/s.
    pub r_rps: L,
    /// Altitude above sea level (geodetic height on the round Earth), ft.
    pub alt_ft: L,
    /// Engine power state, % (the F-16's lag state; 0 for airframes without one).
    pub power_pct: L,
}

impl AirRelative<f64> {
    /// VT, α, β of a body-axis air-relative velocity `[u, v, w]`, ft/s (book eq. 2.3-6).
    #[inline]
    pub fn wind_axes(uvw_fps: [f64; 3]) -> (f64, f64, f64) {
        let [u, v, w] = uvw_fps;
        let vt = (u * u + v * v + w * w).sqrt();
        (vt, w.atan2(u), (v / vt).asin())
    }

    /// The motion relative to the local air from the body velocity `uvw_fps` and rates
    /// `pqr_rps` relative to the mean (steady-wind) air mass, in `gust`: the gust's velocity
    /// and rotation subtracted. At zero air-relative velocity VT, α and β are 0 (the loads
    /// then decide whether that is in their domain).
    #[inline]
    pub fn in_gust(
        uvw_fps: [f64; 3],
        pqr_rps: [f64; 3],
        gust: &Gust,
        alt_ft: f64,
        power_pct: f64,
    ) -> AirRelative {
        let gv = gust.velocity_body_fps;
        let air = [uvw_fps[0] - gv[0], uvw_fps[1] - gv[1], uvw_fps[2] - gv[2]];
        let (vt, alpha, beta) = if air == [0.0; 3] {
            (0.0, 0.0, 0.0)
        } else {
            AirRelative::wind_axes(air)
        };
        let gr = gust.rate_body_rps;
        AirRelative {
            vt_fps: vt,
            alpha_rad: alpha,
            beta_rad: beta,
            p_rps: pqr_rps[0] - gr[0],
            q_rps: pqr_rps[1] - gr[1],
            r_rps: pqr_rps[2] - gr[2],
            alt_ft,
            power_pct,
        }
    }
}

/// Body-axis velocity `[u, v, w]`, ft/s, from VT, α, β (book eq. 2.3-5).
#[inline]
pub fn body_velocity_fps(vt_fps: f64, alpha_rad: f64, beta_rad: f64) -> [f64; 3] {
    let (sa, ca) = libm::sincos(alpha_rad);
    let (sb, cb) = libm::sincos(beta_rad);
    [vt_fps * ca * cb, vt_fps * sb, vt_fps * sa * cb]
}

/// Turbulent motion of the air relative to the mean (steady-wind) air mass, body axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Gust {
    /// Gust velocity `[u_g, v_g, w_g]`, ft/s.
    pub velocity_body_fps: [f64; 3],
    /// Rotational gust `[p_g, q_g, r_g]`, rad/s.
    pub rate_body_rps: [f64; 3],
}

impl Gust {
    /// Still air.
    pub const ZERO: Gust = Gust {
        velocity_body_fps: [0.0; 3],
        rate_body_rps: [0.0; 3],
    };

    /// True when every component is exactly zero (the fast path of the models).
    #[inline]
    pub fn is_zero(&self) -> bool {
        self.velocity_body_fps == [0.0; 3] && self.rate_body_rps == [0.0; 3]
    }

    /// Validate: every component finite.
    pub fn checked(self) -> Result<Gust, DataError> {
        const NAMES: [&str; 6] = [
            "gust_u_fps",
            "gust_v_fps",
            "gust_w_fps",
            "gust_p_rps",
            "gust_q_rps",
            "gust_r_rps",
        ];
        let all = [self.velocity_body_fps, self.rate_body_rps].concat();
        DataError::finite_inputs(&NAMES, &all)?;
        Ok(self)
    }
}

/// Validate a steady wind (NED, ft/s): every component finite.
pub(crate) fn check_wind(wind_ned_fps: [f64; 3]) -> Result<[f64; 3], DataError> {
    const NAMES: [&str; 3] = ["wind_north_fps", "wind_east_fps", "wind_down_fps"];
    DataError::finite_inputs(&NAMES, &wind_ned_fps)?;
    Ok(wind_ned_fps)
}
