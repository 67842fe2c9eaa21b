//! Round-Earth building blocks against numbers from outside the code: the published WGS-84
//! normal gravity (Somigliana), WGS-84 radii and geocentric latitude, exact round trips of
//! the frame transforms, and the quaternion kinematics against closed-form rotations.

use std::f64::consts::{FRAC_PI_2, PI};

use acsim::geodesy::{
    ecef_to_eci, ecef_to_eci_velocity, ecef_to_geodetic, ecef_to_ned_dcm, eci_to_ecef,
    eci_to_ecef_velocity, geocentric_latitude_rad, geodetic_to_ecef, meridian_radius_ft,
    ned_to_ecef_dcm, prime_vertical_radius_ft, sea_level_radius_ft, EARTH_RATE_RPS,
    ECCENTRICITY_SQ, EQUATORIAL_RADIUS_FT, POLAR_RADIUS_FT,
};
use acsim::gravity::{apparent_gravity_ecef_fps2, gravitation_ecef_fps2, gravity_at};
use acsim::Quaternion;

/// 1 ft = 0.3048 m exactly.
const M_PER_FT: f64 = 0.3048;

// WGS-84 normal gravity (NIMA TR8350.2, 3rd ed., Table 3.4 / eq. 4-1), m/s², and the
// ellipsoid's own e² and Somigliana constant k = b γ_p / (a γ_e) − 1.
const GAMMA_EQ_MPS2: f64 = 9.780_325_335_9;
const GAMMA_POLE_MPS2: f64 = 9.832_184_937_8;
const SOMIGLIANA_K: f64 = 0.001_931_852_652_41;
const WGS84_E2: f64 = 0.006_694_379_990_14;

/// Somigliana's closed-form normal gravity at geodetic latitude φ on the ellipsoid, m/s².
fn somigliana_mps2(lat_rad: f64) -> f64 {
    let s2 = lat_rad.sin().powi(2);
    GAMMA_EQ_MPS2 * (1.0 + SOMIGLIANA_K * s2) / (1.0 - WGS84_E2 * s2).sqrt()
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Difference of two angles, wrapped to (−π, π].
fn ang_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    if d > PI {
        d - 2.0 * PI
    } else {
        d
    }
}

fn lats_deg() -> Vec<f64> {
    let mut v: Vec<f64> = (-12..=12).map(|i| 7.5 * i as f64).collect();
    v.extend([-89.9999, 89.9999, -1e-9, 1e-9, 44.9, 60.123_456]);
    v
}

fn lons_deg() -> Vec<f64> {
    (-12..=12).map(|i| 15.0 * i as f64).collect()
}

const HEIGHTS_FT: [f64; 8] = [-30_000.0, -1_000.0, 0.0, 1.0, 30_000.0, 1e5, 1e6, 3e6];

// ---------------------------------------------------------------- gravity vs WGS-84

/// J2-only truncation error of g′ at sea level against the WGS-84 normal gravity.
///
/// Expected size: the J4 term of the WGS-84 field (J4 ≈ −2.37e-6, the order of J2²) and
/// the mismatch between the J2-only level surface and the ellipsoid (Clairaut:
/// f ≈ 3/2 J2 + m/2 = 3.358e-3 vs f = 3.353e-3) both act at the 1e-6 … 1e-5 relative level;
/// DESIGN's GM in ft³/s² is also 7.6e-7 below the SI value converted. Measured:
/// −5.59e-6 at the equator, −1.312e-5 at the poles (the worst latitude). Bounds: 6e-6 at
/// the equator, 1.5e-5 everywhere.
#[test]
fn sea_level_apparent_gravity_matches_somigliana_to_j2_truncation() {
    let mut worst = 0.0_f64;
    for i in 0..=180 {
        let lat_deg = -90.0 + i as f64;
        let got_mps2 = gravity_at(lat_deg, 0.0).unwrap().g_prime_fps2 * M_PER_FT;
        let want = somigliana_mps2(lat_deg.to_radians());
        let rel = (got_mps2 - want) / want;
        worst = worst.max(rel.abs());
        assert!(
            rel.abs() < 1.5e-5,
            "lat {lat_deg}: {got_mps2} vs {want} ({rel:e})"
        );
    }
    let eq = gravity_at(0.0, 0.0).unwrap().g_prime_fps2 * M_PER_FT;
    let pole = gravity_at(90.0, 0.0).unwrap().g_prime_fps2 * M_PER_FT;
    let rel_eq = (eq - GAMMA_EQ_MPS2) / GAMMA_EQ_MPS2;
    let rel_pole = (pole - GAMMA_POLE_MPS2) / GAMMA_POLE_MPS2;
    eprintln!(
        "g' equator {eq:.10} m/s² ({rel_eq:e}), pole {pole:.10} ({rel_pole:e}), worst {worst:e}"
    );
    assert!(rel_eq.abs() < 6e-6, "equator {eq} ({rel_eq:e})");
    assert!(rel_pole.abs() < 1.5e-5, "pole {pole} ({rel_pole:e})");
    // g′ at 45° ≈ 9.806 m/s² (Somigliana 9.80620).
    let g45 = gravity_at(45.0, 0.0).unwrap().g_prime_fps2 * M_PER_FT;
    assert!((g45 - 9.806).abs() < 1e-3, "{g45}");
}

#[test]
fn gravity_grows_toward_the_poles_and_is_symmetric() {
    let mut prev = (0.0, 0.0);
    for i in 0..=900 {
        let lat = 0.1 * i as f64;
        let n = gravity_at(lat, 0.0).unwrap();
        let s = gravity_at(-lat, 0.0).unwrap();
        assert!((n.g_fps2 - s.g_fps2).abs() <= 1e-15 * n.g_fps2, "lat {lat}");
        assert!((n.g_prime_fps2 - s.g_prime_fps2).abs() <= 1e-15 * n.g_prime_fps2);
        assert_eq!(n.geocentric_lat_deg, -s.geocentric_lat_deg);
        if i > 0 {
            assert!(n.g_fps2 > prev.0, "g not increasing at {lat}");
            assert!(n.g_prime_fps2 > prev.1, "g' not increasing at {lat}");
        }
        prev = (n.g_fps2, n.g_prime_fps2);
    }
}

/// The field falls off as (r0/r)² apart from the J2 term, which falls as (a/r)⁴: so
/// `g r²` changes by at most 3 J2 (a/r0)² ≈ 3.3e-3 relative between any two heights.
#[test]
fn gravity_falls_off_as_inverse_square() {
    for lat_deg in [0.0, 30.0, 45.0, 80.0, 90.0] {
        let lat = f64::to_radians(lat_deg);
        let p0 = geodetic_to_ecef(lat, 0.0, 0.0);
        let g0 = norm(gravitation_ecef_fps2(p0));
        let mut prev = g0;
        for h in [1e3, 3e4, 1e5, 1e6, 3e6, 1e8] {
            let p = geodetic_to_ecef(lat, 0.0, h);
            let g = norm(gravitation_ecef_fps2(p));
            assert!(g < prev, "lat {lat_deg} h {h}");
            prev = g;
            let ratio = g * dot(p, p) / (g0 * dot(p0, p0));
            assert!((ratio - 1.0).abs() < 3.3e-3, "lat {lat_deg} h {h}: {ratio}");
        }
        // Far away the J2 term is gone: pure GM/r².
        let p = geodetic_to_ecef(lat, 0.0, 1e11);
        let g = norm(gravitation_ecef_fps2(p));
        let pm = acsim::geodesy::GM_FT3PS2 / dot(p, p);
        assert!((g / pm - 1.0).abs() < 1e-9);
    }
}

/// At sea level g′ is (nearly) anti-parallel to the geodetic up direction: the plumb line
/// of the J2-only field deviates from the WGS-84 ellipsoid normal by about one arc-second
/// (the J2-only level surface is not exactly the ellipsoid; the missing J4 term acts at the
/// same order). Measured on a 0.5° grid: max 6.34e-6 rad (1.31″) near ±66.5°; bound 7e-6 rad.
#[test]
fn apparent_gravity_is_along_the_ellipsoid_normal() {
    let mut worst = (0.0_f64, 0.0);
    for lat_deg in (-180..=180).map(|i| 0.5 * i as f64).chain(lats_deg()) {
        for lon_deg in [-120.0, 0.0, 37.0] {
            let (lat, lon) = (f64::to_radians(lat_deg), f64::to_radians(lon_deg));
            let gp = apparent_gravity_ecef_fps2(geodetic_to_ecef(lat, lon, 0.0));
            let down = {
                let c = ned_to_ecef_dcm(lat, lon);
                [c[0][2], c[1][2], c[2][2]]
            };
            let cos = dot(gp, down) / norm(gp);
            let sin = {
                let c = [
                    gp[1] * down[2] - gp[2] * down[1],
                    gp[2] * down[0] - gp[0] * down[2],
                    gp[0] * down[1] - gp[1] * down[0],
                ];
                norm(c) / norm(gp)
            };
            let angle = sin.atan2(cos);
            if angle > worst.0 {
                worst = (angle, lat_deg);
            }
        }
    }
    eprintln!(
        "max plumb-line deflection {:e} rad at {}°",
        worst.0, worst.1
    );
    assert!(worst.0 < 7e-6, "{worst:?}");
}

// ---------------------------------------------------------------- geodesy

#[test]
fn known_points() {
    let a = EQUATORIAL_RADIUS_FT;
    let b = POLAR_RADIUS_FT;
    // WGS-84 a = 6 378 137 m, b = 6 356 752.314 m (DESIGN's a = 2.092565e7 ft rounds a).
    assert!((a * M_PER_FT - 6_378_137.0).abs() < 2.0);
    assert!((b * M_PER_FT - 6_356_752.314).abs() < 2.0);
    for lon in [-PI, -1.0, 0.0, 2.5] {
        let r = norm(geodetic_to_ecef(0.0, lon, 0.0));
        assert!((r - a).abs() <= 1e-8, "{r}");
    }
    for lat in [FRAC_PI_2, -FRAC_PI_2] {
        let p = geodetic_to_ecef(lat, 0.7, 0.0);
        assert!((norm(p) - b).abs() <= 1e-8);
        assert!((p[2].abs() - b).abs() <= 1e-8);
    }
    // Geocentric latitude of 45° geodetic: atan((1 − e²) tan 45°) = 44.8076°.
    let lc = geocentric_latitude_rad(f64::to_radians(45.0), 0.0).to_degrees();
    assert!((lc - 44.8076).abs() < 5e-5, "{lc}");
    assert!((45.0 - lc - 0.1924).abs() < 5e-5);
    let s = gravity_at(45.0, 0.0).unwrap();
    assert!((s.geocentric_lat_deg - lc).abs() < 1e-12);
    // Sea-level radius at the point equals its distance from the centre.
    let r45 = norm(geodetic_to_ecef(f64::to_radians(45.0), 0.0, 0.0));
    assert!(
        (s.sea_level_radius_ft - r45).abs() < 1e-7,
        "{}",
        s.sea_level_radius_ft - r45
    );
    assert!((sea_level_radius_ft(0.0) - a).abs() < 1e-8);
    assert!((sea_level_radius_ft(FRAC_PI_2) - b).abs() < 1e-8);
    // Radii of curvature: N = M = a²/b at the poles, N = a and M = b²/a at the equator.
    assert!((prime_vertical_radius_ft(0.0) - a).abs() < 1e-8);
    assert!((meridian_radius_ft(0.0) - b * b / a).abs() < 1e-7);
    assert!((meridian_radius_ft(FRAC_PI_2) - a * a / b).abs() < 1e-7);
    assert!((prime_vertical_radius_ft(FRAC_PI_2) - a * a / b).abs() < 1e-7);
    // e² from the WGS-84 defining f = 1/298.257223563 is 0.00669437999; ours, from the
    // rounded f = 1/298.257, is larger by 5.0e-9.
    assert!((ECCENTRICITY_SQ - WGS84_E2 - 5.0e-9).abs() < 1e-10);
}

/// The meridian radius is the rate of northward distance per radian of latitude, by
/// finite differences of the ECEF position along a meridian.
#[test]
fn meridian_radius_is_the_arc_length_rate() {
    for lat_deg in [0.0, 30.0, 60.0, 89.0] {
        let lat = f64::to_radians(lat_deg);
        let d = 1e-6;
        let ds = dist(
            geodetic_to_ecef(lat + d, 0.3, 0.0),
            geodetic_to_ecef(lat - d, 0.3, 0.0),
        );
        let m = meridian_radius_ft(lat);
        assert!((ds / (2.0 * d) / m - 1.0).abs() < 1e-8, "lat {lat_deg}");
    }
}

#[test]
fn geodetic_ecef_eci_round_trips() {
    let (mut w_pos, mut w_lat, mut w_lon, mut w_h, mut w_eci) =
        (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    let angles = [0.0, 1.234, -2.9, EARTH_RATE_RPS * 86_400.0 * 37.3];
    for lat_deg in lats_deg() {
        for lon_deg in lons_deg() {
            for h in HEIGHTS_FT {
                let (lat, lon) = (f64::to_radians(lat_deg), f64::to_radians(lon_deg));
                let p = geodetic_to_ecef(lat, lon, h);
                let (lat2, lon2, h2) = ecef_to_geodetic(p);
                let p2 = geodetic_to_ecef(lat2, lon2, h2);
                w_pos = w_pos.max(dist(p, p2));
                w_lat = w_lat.max((lat2 - lat).abs());
                w_h = w_h.max((h2 - h).abs());
                if lat_deg.abs() < 90.0 {
                    // Longitude is undefined on the axis; elsewhere its error scales as
                    // 1/cos(lat).
                    w_lon = w_lon.max(ang_diff(lon2, lon).abs() * lat.cos());
                }
                for th in angles {
                    let back = eci_to_ecef(ecef_to_eci(p, th), th);
                    w_eci = w_eci.max(dist(p, back));
                }
            }
        }
    }
    eprintln!(
        "round trips: pos {w_pos:e} ft, lat {w_lat:e} rad, lon·cos(lat) {w_lon:e} rad, h {w_h:e} ft, eci {w_eci:e} ft"
    );
    assert!(w_pos <= 1e-8, "{w_pos}");
    assert!(w_h <= 1e-8, "{w_h}");
    assert!(w_lat <= 1e-12 && w_lon <= 1e-12, "{w_lat} {w_lon}");
    assert!(w_eci <= 1e-8, "{w_eci}");
}

/// Points well off the ellipsoid in any direction (ECEF → geodetic → ECEF), including the
/// spin axis and points near the centre's half-way mark.
#[test]
fn ecef_points_far_inside_and_outside() {
    let a = EQUATORIAL_RADIUS_FT;
    let mut worst = 0.0_f64;
    for r_frac in [0.5, 0.9, 0.999, 1.0, 1.001, 1.5, 10.0] {
        for k in 0..=36 {
            let t = -FRAC_PI_2 + PI * k as f64 / 36.0;
            let p = [
                r_frac * a * t.cos() * 0.6,
                r_frac * a * t.cos() * 0.8,
                r_frac * a * t.sin(),
            ];
            let (lat, lon, h) = ecef_to_geodetic(p);
            let back = geodetic_to_ecef(lat, lon, h);
            worst = worst.max(dist(p, back) / (r_frac * a));
        }
    }
    eprintln!("far points: worst relative position error {worst:e}");
    assert!(worst < 1e-15, "{worst}");
}

#[test]
fn eci_is_ecef_turned_by_the_earth_angle() {
    let th = 0.3;
    let p = ecef_to_eci([1.0, 0.0, 2.0], th);
    assert!((p[0] - th.cos()).abs() < 1e-16 && (p[1] - th.sin()).abs() < 1e-16 && p[2] == 2.0);
    // A point fixed on the Earth moves in ECI at ω_E × p; one at rest in ECI moves
    // westward in ECEF.
    let pe = geodetic_to_ecef(0.5, 1.0, 1000.0);
    let vi = ecef_to_eci_velocity(pe, [0.0; 3], th);
    let pi = ecef_to_eci(pe, th);
    let want = [-EARTH_RATE_RPS * pi[1], EARTH_RATE_RPS * pi[0], 0.0];
    assert!(dist(vi, want) < 1e-12);
    // Velocity round trip, and agreement with a finite difference of the moving frame.
    let ve = [120.0, -40.0, 7.0];
    let vi = ecef_to_eci_velocity(pe, ve, th);
    let ve2 = eci_to_ecef_velocity(ecef_to_eci(pe, th), vi, th);
    assert!(dist(ve, ve2) < 1e-9);
    let dt = 1e-3;
    let pos_i = |t: f64| {
        let pe_t = [pe[0] + ve[0] * t, pe[1] + ve[1] * t, pe[2] + ve[2] * t];
        ecef_to_eci(pe_t, th + EARTH_RATE_RPS * t)
    };
    let (f, b) = (pos_i(dt), pos_i(-dt));
    let fd = [
        (f[0] - b[0]) / (2.0 * dt),
        (f[1] - b[1]) / (2.0 * dt),
        (f[2] - b[2]) / (2.0 * dt),
    ];
    assert!(dist(fd, vi) < 1e-4, "{:?} vs {:?}", fd, vi);
}

#[test]
fn ned_dcm_is_orthonormal_and_points_down_the_normal() {
    for lat_deg in lats_deg() {
        for lon_deg in [-180.0, -45.0, 0.0, 100.0] {
            let (lat, lon) = (f64::to_radians(lat_deg), f64::to_radians(lon_deg));
            let c = ned_to_ecef_dcm(lat, lon);
            let ct = ecef_to_ned_dcm(lat, lon);
            for i in 0..3 {
                for j in 0..3 {
                    let cct: f64 = (0..3).map(|k| c[i][k] * ct[k][j]).sum();
                    let id = if i == j { 1.0 } else { 0.0 };
                    assert!((cct - id).abs() < 1e-15);
                    assert_eq!(ct[i][j], c[j][i]);
                }
            }
            // Down = −(∂p/∂h): the column of C for "down" against the ECEF height gradient.
            let up = {
                let (p1, p0) = (
                    geodetic_to_ecef(lat, lon, 1.0),
                    geodetic_to_ecef(lat, lon, 0.0),
                );
                [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]]
            };
            for k in 0..3 {
                assert!((c[k][2] + up[k]).abs() < 1e-8);
            }
            // North = direction of increasing latitude.
            let dn = {
                let d = 1e-7;
                let (p1, p0) = (
                    geodetic_to_ecef(lat + d, lon, 0.0),
                    geodetic_to_ecef(lat - d, lon, 0.0),
                );
                let v = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
                let n = norm(v);
                [v[0] / n, v[1] / n, v[2] / n]
            };
            if lat_deg.abs() < 89.0 {
                assert!(dist(dn, [c[0][0], c[1][0], c[2][0]]) < 1e-6);
            }
        }
    }
}

// ---------------------------------------------------------------- quaternions

/// The book's 3-2-1 Euler DCM as the product R_x(φ) R_y(θ) R_z(ψ) (eq. 1.3-20).
fn euler_dcm(phi: f64, theta: f64, psi: f64) -> [[f64; 3]; 3] {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    let rx = [[1.0, 0.0, 0.0], [0.0, cf, sf], [0.0, -sf, cf]];
    let ry = [[ct, 0.0, -st], [0.0, 1.0, 0.0], [st, 0.0, ct]];
    let rz = [[cp, sp, 0.0], [-sp, cp, 0.0], [0.0, 0.0, 1.0]];
    matmul(&rx, &matmul(&ry, &rz))
}

fn matmul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

fn max_diff(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> f64 {
    let mut d = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            d = d.max((a[i][j] - b[i][j]).abs());
        }
    }
    d
}

fn q_dist(a: Quaternion, b: Quaternion) -> f64 {
    // q and −q are the same rotation.
    let d = |s: f64| {
        let v = [a.w - s * b.w, a.x - s * b.x, a.y - s * b.y, a.z - s * b.z];
        v.iter().map(|x| x * x).sum::<f64>().sqrt()
    };
    d(1.0).min(d(-1.0))
}

fn euler_grid() -> Vec<(f64, f64, f64)> {
    let mut g = Vec::new();
    let phis = [-179.0, -135.0, -90.0, -30.0, 0.0, 10.0, 90.0, 150.0, 179.9];
    let thetas = [-89.999, -89.0, -60.0, -10.0, 0.0, 5.0, 45.0, 89.0, 89.999];
    let psis = [-179.5, -120.0, -45.0, 0.0, 30.0, 90.0, 135.0, 180.0];
    for &f in &phis {
        for &t in &thetas {
            for &p in &psis {
                g.push((f64::to_radians(f), f64::to_radians(t), f64::to_radians(p)));
            }
        }
    }
    g
}

#[test]
fn euler_quaternion_euler_round_trip() {
    let mut worst = 0.0_f64;
    let mut worst_near_90 = 0.0_f64;
    for (phi, theta, psi) in euler_grid() {
        let q = Quaternion::from_euler_rad(phi, theta, psi);
        assert!((q.norm() - 1.0).abs() < 1e-15);
        let (f2, t2, p2) = q.to_euler_rad();
        let e = ang_diff(f2, phi)
            .abs()
            .max((t2 - theta).abs())
            .max(ang_diff(p2, psi).abs());
        if theta.to_degrees().abs() > 89.5 {
            worst_near_90 = worst_near_90.max(e);
        } else {
            worst = worst.max(e);
        }
    }
    eprintln!("Euler round trip: {worst:e} rad (|θ| ≤ 89°), {worst_near_90:e} rad (θ = ±89.999°)");
    assert!(worst < 5e-14, "{worst}");
    // At 89.999° cos θ = 1.7e-5, so φ and ψ are conditioned 1/cos θ worse.
    assert!(worst_near_90 < 1e-10, "{worst_near_90}");
}

#[test]
fn quaternion_dcm_is_the_books_euler_dcm() {
    let mut worst = 0.0_f64;
    for (phi, theta, psi) in euler_grid() {
        let q = Quaternion::from_euler_rad(phi, theta, psi);
        worst = worst.max(max_diff(&q.to_dcm(), &euler_dcm(phi, theta, psi)));
    }
    eprintln!("quat DCM vs Euler DCM: {worst:e}");
    assert!(worst <= 1e-15, "{worst}");
}

#[test]
fn dcm_quaternion_dcm_round_trip() {
    let mut worst_m = 0.0_f64;
    let mut worst_q = 0.0_f64;
    // Include the Shepperd branches: rotations of 180° about each axis (tr B = −1).
    let mut grid = euler_grid();
    grid.extend([
        (PI, 0.0, 0.0),
        (0.0, 0.0, PI),
        (PI, 0.0, PI),
        (0.0, FRAC_PI_2, 0.0),
    ]);
    for (phi, theta, psi) in grid {
        let m = euler_dcm(phi, theta, psi);
        let q = Quaternion::from_dcm(&m);
        assert!(q.w >= 0.0);
        worst_m = worst_m.max(max_diff(&q.to_dcm(), &m));
        worst_q = worst_q.max(q_dist(q, Quaternion::from_euler_rad(phi, theta, psi)));
    }
    eprintln!("DCM→quat→DCM {worst_m:e}, quat vs from_euler {worst_q:e}");
    assert!(worst_m < 2e-15, "{worst_m}");
    assert!(worst_q < 2e-15, "{worst_q}");
}

#[test]
fn composition_preserves_norm_and_matches_dcm_products() {
    let qa = Quaternion::from_euler_rad(0.3, -0.4, 1.2);
    let qb = Quaternion::from_euler_rad(-2.0, 0.9, -0.1);
    // a → b then b → c: q_ac = q_ab ⊗ q_bc, B_ac = B_bc B_ab.
    let m = matmul(&qb.to_dcm(), &qa.to_dcm());
    assert!(max_diff(&(qa * qb).to_dcm(), &m) < 1e-15);
    // Rotating with the product equals rotating twice.
    let v = [3.0, -1.0, 0.5];
    let r1 = (qa * qb).rotate(v);
    let r2 = qb.rotate(qa.rotate(v));
    assert!(dist(r1, r2) < 1e-14);
    assert!(dist(qa.rotate_inverse(qa.rotate(v)), v) < 1e-14);
    assert!(q_dist(qa * qa.conjugate(), Quaternion::IDENTITY) < 1e-16);
    // A long chain stays unit (to rounding) and |q ⊗ p| = |q| |p| for any quaternions.
    let mut q = Quaternion::IDENTITY;
    for k in 0..10_000 {
        let s = k as f64;
        q = q * Quaternion::from_euler_rad(0.01 * s.sin(), 0.02, -0.03 * s.cos());
    }
    assert!((q.norm() - 1.0).abs() < 1e-12, "{}", q.norm() - 1.0);
    let (p, r) = (
        Quaternion::new(1.0, -2.0, 3.0, 0.5),
        Quaternion::new(-0.3, 0.2, 4.0, 1.0),
    );
    assert!(((p * r).norm() - p.norm() * r.norm()).abs() < 1e-14);
    assert!((Quaternion::new(2.0, 0.0, 0.0, 0.0).normalized().w - 1.0).abs() == 0.0);
}

/// Rotation at a constant body rate ω about a fixed axis: q(t) = q0 ⊗ exp(ω t / 2) with
/// exp(ω t/2) = (cos(|ω|t/2), sin(|ω|t/2) ω/|ω|). The kinematics must equal its time
/// derivative (finite difference) and integrate back to it.
#[test]
fn kinematics_match_a_fixed_axis_rotation() {
    let q0 = Quaternion::from_euler_rad(0.2, -0.5, 2.0);
    let omega = [0.3, -0.7, 1.1];
    let wn = norm(omega);
    let axis = [omega[0] / wn, omega[1] / wn, omega[2] / wn];
    let q_at = |t: f64| q0 * Quaternion::from_axis_angle_rad(axis, wn * t);
    for t in [0.0, 0.4, 3.0] {
        let q = q_at(t);
        let qd = q.derivative(omega);
        let h = 1e-5;
        let (f, b) = (q_at(t + h).to_array(), q_at(t - h).to_array());
        for i in 0..4 {
            let fd = (f[i] - b[i]) / (2.0 * h);
            assert!((fd - qd[i]).abs() < 1e-10, "t {t} i {i}: {fd} vs {}", qd[i]);
        }
        // ½ q ⊗ (0, ω), and d‖q‖²/dt = 0.
        let alt = q * Quaternion::new(0.0, omega[0], omega[1], omega[2]);
        let alt = alt.to_array();
        for i in 0..4 {
            assert!((0.5 * alt[i] - qd[i]).abs() < 1e-16);
        }
        let qa = q.to_array();
        assert!((0..4).map(|i| qa[i] * qd[i]).sum::<f64>().abs() < 1e-16);
    }
    // RK4 over 10 s at 1 ms reproduces the closed form.
    let (dt, n) = (1e-3, 10_000);
    let mut q = q0.to_array();
    let f = |q: [f64; 4]| Quaternion::from_array(q).derivative(omega);
    let add = |q: [f64; 4], d: [f64; 4], s: f64| {
        [
            q[0] + s * d[0],
            q[1] + s * d[1],
            q[2] + s * d[2],
            q[3] + s * d[3],
        ]
    };
    for _ in 0..n {
        let k1 = f(q);
        let k2 = f(add(q, k1, 0.5 * dt));
        let k3 = f(add(q, k2, 0.5 * dt));
        let k4 = f(add(q, k3, dt));
        for i in 0..4 {
            q[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    let err = q_dist(Quaternion::from_array(q), q_at(dt * n as f64));
    eprintln!("RK4 10 s quaternion error {err:e}");
    assert!(err < 1e-11, "{err}");
}

/// The Euler-angle rates of the book's eq. 1.4-4, pushed through the chain rule of
/// `from_euler_rad`, give the same q̇ as the quaternion kinematics (away from θ = ±90°).
#[test]
fn euler_rate_kinematics_agree_with_quaternion_kinematics() {
    let omega = [0.4, -0.25, 0.8];
    let [p, q, r] = omega;
    for (phi, theta, psi) in euler_grid() {
        if theta.to_degrees().abs() > 89.5 {
            continue;
        }
        let (sf, cf) = phi.sin_cos();
        let phi_dot = p + theta.tan() * (q * sf + r * cf);
        let theta_dot = q * cf - r * sf;
        let psi_dot = (q * sf + r * cf) / theta.cos();
        let h = 1e-6;
        let at = |s: f64| {
            Quaternion::from_euler_rad(phi + s * phi_dot, theta + s * theta_dot, psi + s * psi_dot)
                .to_array()
        };
        let (fq, bq) = (at(h), at(-h));
        let qd = Quaternion::from_euler_rad(phi, theta, psi).derivative(omega);
        for i in 0..4 {
            let fd = (fq[i] - bq[i]) / (2.0 * h);
            let scale = 1.0 + psi_dot.abs();
            assert!(
                (fd - qd[i]).abs() < 1e-8 * scale,
                "θ {theta}: {fd} vs {}",
                qd[i]
            );
        }
    }
}
