//! Round, rotating Earth equations of motion (Stevens & Lewis Sec. 1.7–1.9 and 2.4;
//! DESIGN §4.2) driven by the same [`Airframe`] loads as the flat-Earth model.
//!
//! State (15): ECI position **p** (z on the spin axis), body-axis velocity **v_B** relative
//! to the Earth (the rotating atmosphere), attitude quaternion ECI → body, body rates
//! **ω_B** relative to inertial space, the engine power state, and the Earth rotation angle
//! (ECEF ↔ ECI, rate ω_E — a state so that the model stays time-invariant):
//!
//! - ṗ = Bᵀ v_B + ω_E × p
//! - v̇_B = F_B/m − (ω_B + B ω_E) × v_B + B [g(p) − ω_E × (ω_E × p)]  (J2 gravity)
//! - ω̇_B = J⁻¹ (T_B − ω_B × (J ω_B + h))  (the c1…c9 form, [`angular_acceleration`])
//! - q̇ = ½ q ⊗ (0, ω_B), normalized after each step.
//!
//! The aerodynamics see the velocity and rates relative to the local air:
//! v_air = v_B − B·w − gust, ω_air = ω_B − B ω_E − gust rate, with the steady wind **w**
//! given in NED (DESIGN §4.3). Outputs include geodetic latitude, longitude and height, NED
//! velocity and Euler angles relative to the local NED frame.

use crate::dynamics::flat_quaternion::{check_quaternion, normalize_quaternion_at, quaternion_at};
use crate::dynamics::rigid_body::{angular_acceleration, idx as flat_idx};
use crate::dynamics::sensors::normal_load_factor_at_g;
use crate::earth::air::{body_velocity_fps, AirRelative};
use crate::earth::geodesy::{
    ecef_to_eci, ecef_to_geodetic, eci_to_ecef, geodetic_to_ecef, meridian_radius_ft,
    ned_to_ecef_dcm, prime_vertical_radius_ft, EARTH_RATE_RPS,
};
use crate::earth::gravity::gravitation_ecef_fps2;
use crate::error::{DataError, ModelError};
use crate::math::quaternion::{Dcm, Quaternion};
use crate::math::vec3::{add, cross, mat_mul, mat_t_vec, mat_vec, norm, sub, transpose};
use crate::model::aircraft::{
    check_finite, check_open_domain, var, Aircraft, Derivatives, EnvelopeLimit, VarInfo, VarKind,
};
use crate::model::airframe::Airframe;
use crate::model::loads::loads_then;
use crate::model::loads::Loads;
use crate::model::pose::PoseSource;

/// State indices of [`RoundEarth`].
pub mod idx {
    /// ECI position x, ft (y, z follow).
    pub const PX: usize = 0;
    /// Body velocity relative to the Earth, u, ft/s (v, w follow).
    pub const U: usize = 3;
    /// Attitude quaternion ECI → body, scalar part (q1..q3 follow).
    pub const Q0: usize = 6;
    /// Body roll rate (inertial), rad/s (q, r follow).
    pub const P: usize = 10;
    /// Engine power state, %.
    pub const POWER: usize = 13;
    /// Earth rotation angle, rad.
    pub const EARTH_ANGLE: usize = 14;
}

/// Output indices of [`RoundEarth`].
pub mod out {
    /// Normal load factor at the c.g., g.
    pub const AN: usize = 0;
    /// Airspeed, ft/s.
    pub const VT: usize = 6;
    /// Angle of attack, rad.
    pub const ALPHA: usize = 7;
    /// Sideslip, rad.
    pub const BETA: usize = 8;
    /// Geodetic latitude, deg.
    pub const LAT: usize = 9;
    /// Longitude, deg.
    pub const LON: usize = 10;
    /// Geodetic height, ft.
    pub const ALT: usize = 11;
    /// Velocity north (relative to the Earth), ft/s (east, down follow).
    pub const V_NORTH: usize = 12;
    /// Roll angle relative to local NED, rad (θ, ψ follow).
    pub const PHI: usize = 15;
}

/// State vector (15).
pub type RoundState = [f64; 15];
/// Outputs (18).
pub type RoundOutputs = [f64; 18];

/// The state variables.
pub const STATE_INFO: [VarInfo; 15] = [
    var(
        "x_eci_ft",
        "ft",
        "ECI position x (equator, Greenwich at angle 0)",
    ),
    var("y_eci_ft", "ft", "ECI position y"),
    var("z_eci_ft", "ft", "ECI position z (spin axis, north)"),
    var("u_fps", "ft/s", "body x velocity relative to the Earth"),
    var("v_fps", "ft/s", "body y velocity relative to the Earth"),
    var("w_fps", "ft/s", "body z velocity relative to the Earth"),
    var("quat0", "1", "attitude quaternion ECI->body, scalar part"),
    var("quat1", "1", "attitude quaternion, i component"),
    var("quat2", "1", "attitude quaternion, j component"),
    var("quat3", "1", "attitude quaternion, k component"),
    var("p_rps", "rad/s", "body roll rate (inertial)"),
    var("q_rps", "rad/s", "body pitch rate (inertial)"),
    var("r_rps", "rad/s", "body yaw rate (inertial)"),
    var("power_pct", "%", "engine power (lag state, 0..100)"),
    var("earth_angle_rad", "rad", "Earth rotation angle ECEF->ECI"),
];

/// The outputs.
pub const OUTPUT_INFO: [VarInfo; 18] = loads_then(&[
    var("vt_fps", "ft/s", "airspeed (relative to the local air)"),
    var("alpha_rad", "rad", "angle of attack"),
    var("beta_rad", "rad", "sideslip angle"),
    var("lat_deg", "deg", "geodetic latitude"),
    var("lon_deg", "deg", "longitude"),
    var("alt_ft", "ft", "geodetic height above the WGS-84 ellipsoid"),
    var(
        "v_north_fps",
        "ft/s",
        "velocity north, relative to the Earth",
    ),
    var("v_east_fps", "ft/s", "velocity east, relative to the Earth"),
    var("v_down_fps", "ft/s", "velocity down, relative to the Earth"),
    var("phi_rad", "rad", "roll angle relative to local NED"),
    var("theta_rad", "rad", "pitch angle relative to local NED"),
    var("psi_rad", "rad", "yaw angle relative to local NED"),
]);

/// Which of the round-Earth terms to include: all of them for flight, fewer in tests that
/// attribute the difference from the flat-Earth model to each term.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RoundEarthTerms {
    /// Earth rotation in the Coriolis and kinematic terms (off: ω_E = 0 there, ECI = ECEF).
    /// The gravity field stays the apparent gravity g′ = g − ω_E × (ω_E × p) either way:
    /// the WGS-84 ellipsoid is a level surface of g′, so removing its centripetal part
    /// would tilt "down" by up to 0.1° and say nothing about rotation.
    pub rotation: bool,
}

impl Default for RoundEarthTerms {
    fn default() -> Self {
        RoundEarthTerms { rotation: true }
    }
}

/// An [`Airframe`] flown over the round, rotating WGS-84 Earth.
#[derive(Debug, Clone)]
pub struct RoundEarth<A> {
    airframe: A,
    terms: RoundEarthTerms,
    envelope: Vec<EnvelopeLimit>,
}

/// Everything one evaluation derives from the state before the loads.
struct Kinematics {
    b: Dcm,
    lat_rad: f64,
    lon_rad: f64,
    h_ft: f64,
    c_ned_to_ecef: Dcm,
    omega_e_body: [f64; 3],
    /// Body velocity relative to the mean (steady-wind) air mass, ft/s.
    v_mean_air: [f64; 3],
}

/// Rotation about z by `angle`: ECEF → ECI components.
fn rot_z(angle: f64) -> Dcm {
    let (s, c) = angle.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

impl<A: Airframe> RoundEarth<A> {
    /// The airframe over the round, rotating Earth with every term.
    pub fn new(airframe: A) -> Self {
        RoundEarth::with_terms(airframe, RoundEarthTerms::default())
    }

    /// The airframe with a chosen set of round-Earth terms.
    pub fn with_terms(airframe: A, terms: RoundEarthTerms) -> Self {
        // VT, α, β are outputs here (states 0..2 of the wind-axis models).
        let envelope = airframe
            .air_envelope()
            .iter()
            .filter_map(|l| {
                let var = match l.var {
                    VarKind::State(i) if i < 3 => VarKind::Output(out::VT + i),
                    VarKind::State(_) | VarKind::Output(_) => return None,
                    c @ VarKind::Control(_) => c,
                };
                Some(EnvelopeLimit { var, ..*l })
            })
            .collect();
        RoundEarth {
            airframe,
            terms,
            envelope,
        }
    }

    /// The airframe.
    pub fn airframe(&self) -> &A {
        &self.airframe
    }

    /// The terms in use.
    pub fn terms(&self) -> RoundEarthTerms {
        self.terms
    }

    fn earth_rate_rps(&self) -> f64 {
        if self.terms.rotation {
            EARTH_RATE_RPS
        } else {
            0.0
        }
    }

    /// The round-Earth state at geodetic latitude/longitude (deg) equal to a state of the
    /// book's 13-state flat form: its altitude becomes the geodetic height, north/east a
    /// local offset; its Euler angles are relative to local NED; its air-relative VT, α, β
    /// plus the wind give v_B; its body rates are relative to NED, to which the local
    /// frame's own rotation (Earth rate plus transport rate) is added.
    pub fn state_from_flat(
        &self,
        x: &[f64; 13],
        lat_deg: f64,
        lon_deg: f64,
        earth_angle_rad: f64,
    ) -> Result<RoundState, DataError> {
        use flat_idx as f;
        for (name, v, lim) in [
            ("lat_deg", lat_deg, 90.0),
            ("lon_deg", lon_deg, 360.0),
            ("earth_angle_rad", earth_angle_rad, 1e12),
        ] {
            if !(v.is_finite() && v.abs() <= lim) {
                let problem = format!("must be finite with magnitude at most {lim}");
                return Err(DataError::input(name, v, problem));
            }
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(DataError::input(
                &format!("state[{i}]"),
                x[i],
                "must be finite",
            ));
        }
        let (lat, lon) = (lat_deg.to_radians(), lon_deg.to_radians());
        let h = x[f::ALT];
        let c = ned_to_ecef_dcm(lat, lon);
        let p_ecef = add(
            geodetic_to_ecef(lat, lon, h),
            mat_vec(&c, [x[f::NORTH], x[f::EAST], 0.0]),
        );
        let p_eci = ecef_to_eci(p_ecef, earth_angle_rad);
        // ECI → NED, then NED → body.
        let c_eci_to_ned = mat_mul(&transpose(&c), &transpose(&rot_z(earth_angle_rad)));
        let q_en = Quaternion::from_dcm(&c_eci_to_ned);
        let q_nb = Quaternion::from_euler_rad(x[f::PHI], x[f::THETA], x[f::PSI]);
        let q = (q_en * q_nb).normalized();
        let b_nb = q_nb.to_dcm();
        let v_air = body_velocity_fps(x[f::VT], x[f::ALPHA], x[f::BETA]);
        let wind_b = mat_vec(&b_nb, self.airframe.wind_ned_fps());
        let v_b = add(v_air, wind_b);
        // Local frame rotation: Earth rate plus transport rate, in NED (book eq. 1.9-x).
        let v_ned = mat_t_vec(&b_nb, v_b);
        let we = self.earth_rate_rps();
        let (sl, cl) = lat.sin_cos();
        let rn = prime_vertical_radius_ft(lat) + h;
        let rm = meridian_radius_ft(lat) + h;
        let omega_ned = [
            we * cl + v_ned[1] / rn,
            -v_ned[0] / rm,
            -we * sl - v_ned[1] * sl / (cl.max(1e-12) * rn),
        ];
        let omega_b = add([x[f::P], x[f::Q], x[f::R]], mat_vec(&b_nb, omega_ned));
        let mut s = [0.0; 15];
        s[idx::PX..idx::PX + 3].copy_from_slice(&p_eci);
        s[idx::U..idx::U + 3].copy_from_slice(&v_b);
        s[idx::Q0..idx::Q0 + 4].copy_from_slice(&q.to_array());
        s[idx::P..idx::P + 3].copy_from_slice(&omega_b);
        s[idx::POWER] = x[12];
        s[idx::EARTH_ANGLE] = earth_angle_rad;
        Ok(s)
    }

    fn kinematics(&self, x: &RoundState) -> Result<Kinematics, ModelError> {
        let b = check_quaternion(quaternion_at(x, idx::Q0))?.to_dcm();
        let p_eci = [x[0], x[1], x[2]];
        check_open_domain(
            "eci_radius_ft",
            norm(p_eci),
            0.5 * crate::earth::geodesy::EQUATORIAL_RADIUS_FT,
            f64::INFINITY,
        )?;
        let angle = x[idx::EARTH_ANGLE];
        let (lat, lon, h) = ecef_to_geodetic(eci_to_ecef(p_eci, angle));
        let c = ned_to_ecef_dcm(lat, lon);
        let omega_e_body = mat_vec(&b, [0.0, 0.0, self.earth_rate_rps()]);
        let wind_eci = mat_vec(&rot_z(angle), mat_vec(&c, self.airframe.wind_ned_fps()));
        let v_b = [x[idx::U], x[idx::U + 1], x[idx::U + 2]];
        Ok(Kinematics {
            v_mean_air: sub(v_b, mat_vec(&b, wind_eci)),
            b,
            lat_rad: lat,
            lon_rad: lon,
            h_ft: h,
            c_ned_to_ecef: c,
            omega_e_body,
        })
    }

    fn loads(
        &self,
        x: &RoundState,
        k: &Kinematics,
        u: &A::Controls,
    ) -> Result<(AirRelative, Loads), ModelError> {
        // The airframe's loads reject VT = 0 if they need airspeed; a body at rest has none.
        let w = [x[idx::P], x[idx::P + 1], x[idx::P + 2]];
        let air = AirRelative::in_gust(
            k.v_mean_air,
            sub(w, k.omega_e_body),
            &self.airframe.gust(),
            k.h_ft,
            x[idx::POWER],
        );
        let loads = self.airframe.loads(&air, u)?;
        Ok((air, loads))
    }
}

impl<A: Airframe> Aircraft for RoundEarth<A> {
    type State = RoundState;
    type Controls = A::Controls;
    type Outputs = RoundOutputs;
    crate::model::airframe::airframe_forwards!();

    fn state_info(&self) -> &'static [VarInfo] {
        &STATE_INFO
    }
    fn output_info(&self) -> &'static [VarInfo] {
        &OUTPUT_INFO
    }
    fn envelope(&self) -> &[EnvelopeLimit] {
        &self.envelope
    }
    fn altitude_index(&self) -> Option<usize> {
        None
    }
    fn altitude_ft(&self, x: &RoundState) -> f64 {
        let p = eci_to_ecef([x[0], x[1], x[2]], x[idx::EARTH_ANGLE]);
        if p.iter().all(|v| v.is_finite()) {
            ecef_to_geodetic(p).2
        } else {
            f64::NAN
        }
    }
    fn airspeed_fps(&self, x: &RoundState) -> f64 {
        let gust = self.airframe.gust().velocity_body_fps;
        self.kinematics(x)
            .map_or(f64::NAN, |k| norm(sub(k.v_mean_air, gust)))
    }
    fn pose(&self) -> Option<PoseSource> {
        Some(PoseSource::Geodetic {
            lat_deg: VarKind::Output(out::LAT),
            lon_deg: VarKind::Output(out::LON),
            h_ft: VarKind::Output(out::ALT),
            euler_rad: [
                VarKind::Output(out::PHI),
                VarKind::Output(out::PHI + 1),
                VarKind::Output(out::PHI + 2),
            ],
        })
    }
    fn project_state(&self, x: &mut RoundState) {
        normalize_quaternion_at(x, idx::Q0);
    }

    fn derivatives(
        &self,
        x: &RoundState,
        u: &A::Controls,
    ) -> Result<Derivatives<RoundState, RoundOutputs>, ModelError> {
        check_finite("state", x, &STATE_INFO)?;
        check_finite("control", u, self.airframe.control_info())?;
        let k = self.kinematics(x)?;
        let (air, loads) = self.loads(x, &k, u)?;
        let mp = self.airframe.mass_properties();
        let f = loads.specific_force_fps2(mp);

        let we = self.earth_rate_rps();
        let omega_e = [0.0, 0.0, we];
        let p_eci = [x[0], x[1], x[2]];
        let v_b = [x[idx::U], x[idx::U + 1], x[idx::U + 2]];
        let w = [x[idx::P], x[idx::P + 1], x[idx::P + 2]];
        // Apparent gravity: J2 mass attraction (symmetric about the spin axis, so the ECEF
        // formula holds in ECI) minus the centripetal acceleration of the true Earth rate.
        let spin = [0.0, 0.0, EARTH_RATE_RPS];
        let g_app = sub(
            gravitation_ecef_fps2(p_eci),
            cross(spin, cross(spin, p_eci)),
        );
        let coriolis = cross(add(w, k.omega_e_body), v_b);
        let v_dot = add(sub(f, coriolis), mat_vec(&k.b, g_app));
        let w_dot = angular_acceleration(w, &loads.fm, mp);
        let p_dot = add(mat_t_vec(&k.b, v_b), cross(omega_e, p_eci));
        let q_dot = quaternion_at(x, idx::Q0).derivative(w);

        let mut xd = [0.0; 15];
        xd[idx::PX..idx::PX + 3].copy_from_slice(&p_dot);
        xd[idx::U..idx::U + 3].copy_from_slice(&v_dot);
        xd[idx::Q0..idx::Q0 + 4].copy_from_slice(&q_dot);
        xd[idx::P..idx::P + 3].copy_from_slice(&w_dot);
        xd[idx::POWER] = loads.power_dot_pct_ps;
        xd[idx::EARTH_ANGLE] = we;

        // Outputs: NED velocity and attitude relative to the local level frame.
        let angle = x[idx::EARTH_ANGLE];
        let r_ecef_to_eci = rot_z(angle);
        let v_ecef = mat_t_vec(&r_ecef_to_eci, mat_t_vec(&k.b, v_b));
        let v_ned = mat_t_vec(&k.c_ned_to_ecef, v_ecef);
        let b_ned = mat_mul(&k.b, &mat_mul(&r_ecef_to_eci, &k.c_ned_to_ecef));
        let (phi, theta, psi) = Quaternion::from_dcm(&b_ned).to_euler_rad();
        let g0 = mp.g_fps2;
        let an_pilot =
            normal_load_factor_at_g(f[2], w, w_dot, self.airframe.pilot_station_ft(), g0);
        let [an, alat, mach, qbar, thrust, an_pilot] = loads.outputs(f, g0, an_pilot);
        let outputs = [
            an,
            alat,
            mach,
            qbar,
            thrust,
            an_pilot,
            air.vt_fps,
            air.alpha_rad,
            air.beta_rad,
            k.lat_rad.to_degrees(),
            k.lon_rad.to_degrees(),
            k.h_ft,
            v_ned[0],
            v_ned[1],
            v_ned[2],
            phi,
            theta,
            psi,
        ];
        Ok(Derivatives {
            state_dot: xd,
            outputs,
        })
    }
}
