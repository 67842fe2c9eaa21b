//! The quaternion flat-Earth and the round, rotating Earth equations of motion (issue 7,
//! DESIGN §4.2), checked against the book's flat-Earth Euler form, against predictions
//! from the terms that differ, and against invariants of motion.

use std::sync::Arc;

use acsim::flat_quaternion::{self, FlatQuaternion};
use acsim::free_body::FreeBody;
use acsim::geodesy::{
    eci_to_ecef, meridian_radius_ft, prime_vertical_radius_ft, EARTH_RATE_RPS,
    EQUATORIAL_RADIUS_FT, GM_FT3PS2, J2,
};
use acsim::gravity::gravity_at;
use acsim::quaternion::Quaternion;
use acsim::round_earth::{self, out, RoundEarth, RoundEarthTerms};
use acsim::*;

const DT: f64 = 0.01;

/// The F-16 at xcg 0.3 with a chosen gravity constant and engine momentum.
fn f16_with(g_fps2: f64, hx: f64) -> F16 {
    let mut d = (*F16Data::embedded()).clone();
    d.constants.g_fps2 = g_fps2;
    d.constants.engine_momentum_slug_ft2_ps = hx;
    F16::from_data(Arc::new(d)).with_xcg(0.3).unwrap()
}

fn level_trim(f16: &F16, vt: f64, alt: f64) -> TrimPoint<F16> {
    trim(f16, &TrimTarget::level(vt, alt), &TrimOptions::default()).unwrap()
}

#[test]
fn quaternion_form_has_the_euler_forms_derivatives() {
    // The book's check-case point (Table 3.5-2), evaluated by both forms.
    let f16 = F16::new().with_xcg(0.4).unwrap();
    let x = [
        500.0, 0.5, -0.2, -1.0, 1.0, -1.0, 0.7, -0.8, 0.9, 1000.0, 900.0, 10000.0, 90.0,
    ];
    let u = [0.9, 20.0, -15.0, -20.0];
    let d = f16.derivatives(&x, &u).unwrap();
    let fq = FlatQuaternion::new(f16.clone());
    let xq = FlatQuaternion::<F16>::from_euler_state(&x);
    let dq = fq.derivatives(&xq, &u).unwrap();
    use acsim::rigid_body::idx as e;
    use flat_quaternion::idx as q;
    let pairs = [
        (e::VT, q::VT),
        (e::ALPHA, q::ALPHA),
        (e::BETA, q::BETA),
        (e::P, q::P),
        (e::Q, q::Q),
        (e::R, q::R),
        (e::NORTH, q::NORTH),
        (e::EAST, q::EAST),
        (e::ALT, q::ALT),
        (12, q::POWER),
    ];
    for (ie, iq) in pairs {
        let (a, b) = (d.state_dot[ie], dq.state_dot[iq]);
        assert!(
            (a - b).abs() <= 1e-12 * a.abs().max(1.0),
            "{ie}: {a} vs {b}"
        );
    }
    for i in 0..6 {
        assert!((d.outputs[i] - dq.outputs[i]).abs() <= 1e-12 * d.outputs[i].abs().max(1.0));
    }
    for (k, ie) in [e::PHI, e::THETA, e::PSI].into_iter().enumerate() {
        assert!((dq.outputs[6 + k] - x[ie]).abs() < 1e-14);
    }
    // q̇ is the chain rule of the Euler rates (eq. 1.4-4) through q(φ, θ, ψ).
    let h = 1e-6;
    let at = |s: f64| {
        Quaternion::from_euler_rad(
            x[e::PHI] + s * d.state_dot[e::PHI],
            x[e::THETA] + s * d.state_dot[e::THETA],
            x[e::PSI] + s * d.state_dot[e::PSI],
        )
        .to_array()
    };
    let (qp, qm) = (at(h), at(-h));
    for i in 0..4 {
        let fd = (qp[i] - qm[i]) / (2.0 * h);
        assert!((fd - dq.state_dot[q::Q0 + i]).abs() < 1e-8, "q{i}");
    }
}

#[test]
fn a_vertical_loop_goes_through_theta_90_with_the_quaternion() {
    // No engine momentum: a purely longitudinal loop passes θ = 90° exactly.
    let f16 = f16_with(32.17, 0.0);
    let tp = level_trim(&f16, 800.0, 10000.0);
    let mut pull = tp.controls;
    pull[0] = 1.0;
    pull[1] -= 8.0;
    let xq = FlatQuaternion::<F16>::from_euler_state(&tp.state);
    let mut sq = Simulation::new(
        FlatQuaternion::new(f16.clone()),
        xq,
        pull,
        0.0,
        SimConfig::default(),
    )
    .unwrap();
    let mut se = Simulation::new(f16, tp.state, pull, 0.0, SimConfig::default()).unwrap();
    let mut euler_failed_at = None;
    let (mut max_theta, mut pitch_turned) = (0.0f64, 0.0);
    let mut inverted = false;
    for k in 0..1500 {
        sq.step(DT).unwrap();
        pitch_turned += sq.state()[flat_quaternion::idx::Q] * DT;
        let o = sq.derivatives().unwrap().outputs;
        max_theta = max_theta.max(o[7]);
        inverted |= o[6].abs() > 179.0_f64.to_radians() && o[7].abs() < 0.05;
        if euler_failed_at.is_none() {
            match se.step(DT) {
                Ok(_) => {
                    let xe = se.state();
                    // Away from the singularity the two forms fly the same loop.
                    if xe[4] < 80.0_f64.to_radians() && xe[4] > -1.0 {
                        let xs = FlatQuaternion::<F16>::to_euler_state(sq.state());
                        for i in [0, 1, 4, 7, 11] {
                            let tol = 1e-7 * xe[i].abs().max(1.0);
                            assert!((xe[i] - xs[i]).abs() < tol, "t {k}: state {i}");
                        }
                    }
                }
                Err(SimError::Model { source, .. }) => {
                    assert!(source.to_string().contains("theta_rad"), "{source}");
                    euler_failed_at = Some(k);
                }
                Err(e) => panic!("{e}"),
            }
        }
    }
    // The Euler form stops at the vertical; the quaternion form goes over the top.
    let k = euler_failed_at.expect("the Euler form reaches θ = 90°");
    assert!(k > 100 && k < 600, "{k}");
    assert!(
        max_theta > 89.9_f64.to_radians(),
        "{}",
        max_theta.to_degrees()
    );
    assert!(inverted, "the aircraft is inverted at the top of the loop");
    assert!(pitch_turned > 1.2 * core::f64::consts::PI);
    let norm = Quaternion::from_array(sq.state()[3..7].try_into().unwrap()).norm();
    assert!((norm - 1.0).abs() < 1e-15);
}

#[test]
fn quaternion_norm_drifts_less_than_1e_12_in_an_hour() {
    // An hour of a steady 3°/s coordinated turn: the quaternion rotates all the time.
    let f16 = F16::new().with_xcg(0.3).unwrap();
    let target = TrimTarget::level(600.0, 10000.0).with_kind(TrimKind::Turn {
        turn_rate_rps: 3.0_f64.to_radians(),
    });
    let tp = trim(&f16, &target, &TrimOptions::default()).unwrap();
    let xq = FlatQuaternion::<F16>::from_euler_state(&tp.state);
    let cfg = SimConfig {
        max_step_s: 0.02,
        ..SimConfig::default()
    };
    let mut sim = Simulation::new(FlatQuaternion::new(f16), xq, tp.controls, 0.0, cfg).unwrap();
    let mut worst = 0.0f64;
    for _ in 0..36_000 {
        sim.step(0.1).unwrap();
        let n = Quaternion::from_array(sim.state()[3..7].try_into().unwrap()).norm();
        worst = worst.max((n - 1.0).abs());
    }
    assert!(worst < 1e-12, "{worst:e}");
    // And it flew the turn: 3°/s for an hour.
    assert!((sim.time_s() - 3600.0).abs() < 1e-9);
}

/// Round-Earth runs at geodetic (lat, lon) beside the flat run of the same aircraft
/// (whose gravity is set to the local g′): the differences after `t` seconds as
/// (north, east, height) in ft.
fn round_minus_flat(
    lat_deg: f64,
    terms: RoundEarthTerms,
    schedule: impl Fn(f64, [f64; 4]) -> [f64; 4],
    t_end: f64,
) -> ([f64; 3], f64) {
    let (lon_deg, h0, vt) = (10.0, 10000.0, 600.0);
    let gp = gravity_at(lat_deg, h0).unwrap().g_prime_fps2;
    let f16 = f16_with(gp, 160.0);
    let tp = level_trim(&f16, vt, h0);
    let re = RoundEarth::with_terms(f16.clone(), terms);
    let xr = re
        .state_from_flat(&tp.state, lat_deg, lon_deg, 0.0)
        .unwrap();
    let mut sr = Simulation::new(re, xr, tp.controls, 0.0, SimConfig::default()).unwrap();
    let mut sf = Simulation::new(f16, tp.state, tp.controls, 0.0, SimConfig::default()).unwrap();
    let n = (t_end / DT).round() as usize;
    for k in 0..n {
        let u = schedule(k as f64 * DT, tp.controls);
        sr.set_controls(u).unwrap();
        sf.set_controls(u).unwrap();
        sr.step(DT).unwrap();
        sf.step(DT).unwrap();
    }
    let o = sr.derivatives().unwrap().outputs;
    let xf = sf.state();
    let lat0 = lat_deg.to_radians();
    let north = (o[out::LAT] - lat_deg).to_radians() * (meridian_radius_ft(lat0) + h0);
    let east = (o[out::LON] - lon_deg).to_radians()
        * (prime_vertical_radius_ft(lat0) + h0)
        * o[out::LAT].to_radians().cos();
    (
        [north - xf[9], east - xf[10], o[out::ALT] - xf[11]],
        o[out::VT] - xf[0],
    )
}

#[test]
fn round_and_flat_earth_differ_by_coriolis_and_curvature() {
    let t = 20.0;
    let vt: f64 = 600.0;
    let r = EQUATORIAL_RADIUS_FT;
    // Predictions for 20 s of level flight heading north:
    // - Coriolis −2 ω_E × v deflects the path east by ω_E V sinλ t² (to the right in the
    //   north, to the left in the south); the airframe's side force resists it, so the
    //   aircraft moves by at most that much;
    // - curvature: the trim's lift exceeds what the curved path needs by V²/R, which lifts
    //   the aircraft by up to V² t² / (2R) above the flat run (3.4 ft here).
    let curvature = vt * vt * t * t / (2.0 * r);
    let level = |_: f64, u: [f64; 4]| u;
    for lat in [45.0_f64, -45.0] {
        let coriolis = EARTH_RATE_RPS * vt * lat.to_radians().sin() * t * t;
        let (full, _) = round_minus_flat(lat, RoundEarthTerms::default(), level, t);
        let (still, dvt) = round_minus_flat(lat, RoundEarthTerms { rotation: false }, level, t);
        let ratio = full[1] / coriolis;
        assert!(
            (0.6..=1.0).contains(&ratio),
            "lat {lat}: east {} vs {coriolis}",
            full[1]
        );
        // Without rotation the deflection vanishes; the curvature term stays.
        assert!(still[1].abs() < 1e-3 * coriolis.abs(), "{}", still[1]);
        for d in [full, still] {
            assert!(
                d[2] > 0.3 * curvature && d[2] < 1.5 * curvature,
                "dh {}",
                d[2]
            );
            assert!(
                d[0].abs() < 0.5 * curvature + 0.2 * coriolis.abs(),
                "dN {}",
                d[0]
            );
        }
        // The climb trades airspeed for height: |ΔV| ≲ g Δh / V.
        assert!(dvt.abs() < 1.5 * 32.2 * curvature / vt, "{dvt}");
    }
}

#[test]
fn a_20_s_manoeuvre_agrees_within_the_derived_bound() {
    // Elevator doublet, then an aileron roll and back: the same inputs on both Earths.
    let manoeuvre = |t: f64, mut u: [f64; 4]| {
        if (1.0..2.0).contains(&t) {
            u[1] -= 2.0;
        } else if (2.0..3.0).contains(&t) {
            u[1] += 2.0;
        }
        if (5.0..7.0).contains(&t) {
            u[2] += 3.0;
        } else if (9.0..11.0).contains(&t) {
            u[2] -= 3.0;
        }
        u
    };
    let (t, vt, lat) = (20.0, 600.0_f64, 45.0_f64);
    let coriolis = 2.0 * EARTH_RATE_RPS * vt * t * t / 2.0; // any heading: |2ω×v| ≤ 2ωV
    let curvature = vt * vt * t * t / (2.0 * EQUATORIAL_RADIUS_FT);
    let (d, dvt) = round_minus_flat(lat, RoundEarthTerms::default(), manoeuvre, t);
    let horizontal = (d[0] * d[0] + d[1] * d[1]).sqrt();
    assert!(
        horizontal < coriolis + curvature,
        "{horizontal} vs {}",
        coriolis + curvature
    );
    assert!(d[2].abs() < coriolis + 1.5 * curvature, "{}", d[2]);
    assert!(dvt.abs() < 2.0 * EARTH_RATE_RPS * vt * t, "{dvt}");
    // Without rotation only curvature is left, and the difference shrinks.
    let (s, _) = round_minus_flat(lat, RoundEarthTerms { rotation: false }, manoeuvre, t);
    let hs = (s[0] * s[0] + s[1] * s[1]).sqrt();
    assert!(hs < 0.2 * horizontal, "{hs} vs {horizontal}");
}

#[test]
fn initialization_round_trips_through_the_outputs() {
    let f16 = F16::new()
        .with_xcg(0.3)
        .unwrap()
        .with_wind_ned_fps([20.0, -10.0, 2.0])
        .unwrap();
    let re = RoundEarth::new(f16);
    let x = [
        550.0, 0.08, 0.02, 0.3, 0.2, 2.0, 0.1, 0.05, -0.02, 0.0, 0.0, 12_000.0, 60.0,
    ];
    for (lat, lon, angle) in [(0.0, 0.0, 0.0), (52.5, -120.0, 1.3), (-89.0, 170.0, 5.0)] {
        let xr = re.state_from_flat(&x, lat, lon, angle).unwrap();
        let o = re.derivatives(&xr, &[0.5, 0.0, 0.0, 0.0]).unwrap().outputs;
        assert!((o[out::LAT] - lat).abs() < 1e-10 && (o[out::LON] - lon).abs() < 1e-9);
        assert!((o[out::ALT] - 12_000.0).abs() < 1e-6);
        // Air-relative VT, α, β and the Euler angles relative to local NED come back.
        for (i, j) in [(out::VT, 0), (out::ALPHA, 1), (out::BETA, 2)] {
            assert!((o[i] - x[j]).abs() < 1e-9 * x[j].abs().max(1.0), "{i}");
        }
        for k in 0..3 {
            assert!((o[out::PHI + k] - x[3 + k]).abs() < 1e-12, "euler {k}");
        }
        // Ground velocity = air-relative velocity + wind.
        let b = Quaternion::from_euler_rad(x[3], x[4], x[5]);
        let air = b.rotate_inverse(acsim::earth::air::body_velocity_fps(x[0], x[1], x[2]));
        for (k, w) in [20.0, -10.0, 2.0].into_iter().enumerate() {
            assert!((o[out::V_NORTH + k] - (air[k] + w)).abs() < 1e-9);
        }
    }
}

/// J2 gravitational potential, ft²/s² (g = ∇U).
fn potential(p: [f64; 3]) -> f64 {
    let r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    let r = r2.sqrt();
    let a2 = EQUATORIAL_RADIUS_FT * EQUATORIAL_RADIUS_FT;
    GM_FT3PS2 / r * (1.0 - J2 * a2 / r2 * (3.0 * p[2] * p[2] / r2 - 1.0) / 2.0)
}

#[test]
fn force_free_body_keeps_energy_polar_momentum_and_spin_invariants() {
    // A tumbling body on a ballistic arc: only J2 gravity acts. In ECI the field is
    // static and symmetric about the spin axis, so ½|v_I|² − U and (p × v_I)_z are
    // constant; torque-free, |H| = |Jω| and ½ωᵀJω are constant too.
    let body = FreeBody::new(32.17, 0.0);
    let re = RoundEarth::new(body.clone());
    let flat = [
        900.0, 0.3, 0.1, 0.2, 0.6, 1.0, 0.9, -0.4, 0.7, 0.0, 0.0, 30_000.0, 0.0,
    ];
    let x0 = re.state_from_flat(&flat, 30.0, 40.0, 0.7).unwrap();
    let cfg = SimConfig {
        ground_alt_ft: None,
        ..SimConfig::default()
    };
    let sim = Simulation::new(re, x0, [], 0.0, cfg).unwrap();
    let [jx, jy, jz, jxz] = body.inertia_slug_ft2;
    let invariants = |x: &[f64; 15]| {
        let p = [x[0], x[1], x[2]];
        let q = Quaternion::from_array(x[6..10].try_into().unwrap());
        let v_rel = q.rotate_inverse([x[3], x[4], x[5]]);
        let v = [
            v_rel[0] - EARTH_RATE_RPS * p[1],
            v_rel[1] + EARTH_RATE_RPS * p[0],
            v_rel[2],
        ];
        let energy = 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - potential(p);
        let hz = p[0] * v[1] - p[1] * v[0];
        let w = [x[10], x[11], x[12]];
        let h = [jx * w[0] - jxz * w[2], jy * w[1], -jxz * w[0] + jz * w[2]];
        let hmag = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
        let erot = 0.5 * (w[0] * h[0] + w[1] * h[1] + w[2] * h[2]);
        [energy, hz, hmag, erot]
    };
    let run = |dt: f64| {
        let mut sim = sim.clone();
        let i0 = invariants(sim.state());
        let mut worst = [0.0f64; 4];
        for _ in 0..(60.0 / dt).round() as usize {
            sim.step(dt).unwrap();
            let i = invariants(sim.state());
            for k in 0..4 {
                worst[k] = worst[k].max(((i[k] - i0[k]) / i0[k]).abs());
            }
        }
        worst
    };
    let worst = run(DT);
    assert!(worst[0] < 1e-11, "energy {:e}", worst[0]);
    assert!(worst[2] < 5e-11 && worst[3] < 5e-11, "{worst:?}");
    // The polar angular momentum is exact in the model (the field is axisymmetric); what
    // drifts is RK4's attitude error rotating v_B's inertial image, fourth order in dt.
    assert!(worst[1] < 5e-9, "h_z {:e}", worst[1]);
    let finer = run(DT / 2.0);
    assert!(
        finer[1] < worst[1] / 10.0,
        "h_z {:e} -> {:e}",
        worst[1],
        finer[1]
    );
}

#[test]
fn a_body_at_rest_on_the_rotating_earth_feels_g_prime() {
    // At rest relative to the Earth (v_B = 0, ω_B = B ω_E) a free body accelerates at g′,
    // along the local vertical: the weight a scale on the ground would read.
    let re = RoundEarth::new(FreeBody::new(32.17, 0.0));
    for lat in [0.0, 30.0, 45.0, 60.0, -75.0, 89.0] {
        for h in [0.0, 30_000.0] {
            let mut flat = [0.0; 13];
            flat[11] = h;
            let x = re.state_from_flat(&flat, lat, 25.0, 0.4).unwrap();
            let d = re.derivatives(&x, &[]).unwrap();
            let vdot = [d.state_dot[3], d.state_dot[4], d.state_dot[5]];
            let g_prime = gravity_at(lat, h).unwrap().g_prime_fps2;
            let mag = (vdot[0] * vdot[0] + vdot[1] * vdot[1] + vdot[2] * vdot[2]).sqrt();
            assert!((mag - g_prime).abs() < 1e-12 * g_prime, "lat {lat} h {h}");
            // Level attitude: body axes are NED, so the acceleration is down the ellipsoid
            // normal, up to the deflection of the J2 field's plumb line: ≤ 6.3e-6 rad at sea
            // level (J2 truncation) plus its curvature with height, 0.17″ sin 2λ per km
            // (Heiskanen & Moritz, Physical Geodesy, Sec. 5-6).
            let h_km = h * 0.3048e-3;
            let bound = 7e-6 + 1.1 * 8.2e-7 * h_km * (2.0 * lat.to_radians()).sin().abs();
            let horizontal = vdot[0].hypot(vdot[1]) / g_prime;
            assert!(
                horizontal < bound,
                "lat {lat} h {h}: {horizontal:e} vs {bound:e}"
            );
            assert!(vdot[2] > 0.0);
            // The position stays put relative to the Earth.
            let pd = [d.state_dot[0], d.state_dot[1], d.state_dot[2]];
            let v_ecef = eci_to_ecef(
                [
                    pd[0] + EARTH_RATE_RPS * x[1],
                    pd[1] - EARTH_RATE_RPS * x[0],
                    pd[2],
                ],
                x[14],
            );
            assert!(v_ecef.iter().all(|v| v.abs() < 1e-6), "{v_ecef:?}");
            // A free-falling accelerometer reads nothing.
            assert!(d.outputs[out::AN].abs() < 1e-15);
        }
    }
}

#[test]
fn trimmed_flight_in_a_steady_wind_keeps_airspeed_and_drifts_with_it() {
    let f16 = F16::new().with_xcg(0.3).unwrap();
    let tp = level_trim(&f16, 600.0, 10000.0);
    let wind = [30.0, -40.0, 0.0];
    let fly = |w: [f64; 3]| {
        let re = RoundEarth::new(f16.clone().with_wind_ned_fps(w).unwrap());
        let x = re.state_from_flat(&tp.state, 40.0, -100.0, 0.0).unwrap();
        let mut sim = Simulation::new(re, x, tp.controls, 0.0, SimConfig::default()).unwrap();
        for _ in 0..1000 {
            sim.step(DT).unwrap();
        }
        sim.derivatives().unwrap().outputs
    };
    let (calm, windy) = (fly([0.0; 3]), fly(wind));
    // Airspeed and α are the wind-free run's (the air mass is the reference)...
    assert!((windy[out::VT] - calm[out::VT]).abs() < 0.05, "vt");
    assert!((windy[out::ALPHA] - calm[out::ALPHA]).abs() < 1e-4, "alpha");
    // ...and the ground velocity is the wind-free one plus the wind.
    for k in 0..3 {
        let d = windy[out::V_NORTH + k] - calm[out::V_NORTH + k];
        assert!((d - wind[k]).abs() < 0.05, "v{k}: {d}");
    }
    assert_eq!(round_earth::STATE_INFO.len(), 15);
}
