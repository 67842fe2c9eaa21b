//! `acsim gravity`: the JSON contract against published WGS-84 numbers, the table, and
//! bad input (one-line error naming the argument, exit code 2).

mod common;

use common::{acsim, json_of};

use serde_json::Value;

fn gravity_json(lat: &str, alt: &str) -> Value {
    json_of(&acsim(&[
        "gravity",
        "--lat-deg",
        lat,
        "--alt-ft",
        alt,
        "--json",
    ]))
}

const M_PER_FT: f64 = 0.3048;
// WGS-84 (NIMA TR8350.2): a, b, e², normal gravity at equator and pole, Somigliana's k,
// and m = ω² a² b / GM.
const A_M: f64 = 6_378_137.0;
const B_M: f64 = 6_356_752.314_2;
const E2: f64 = 0.006_694_379_990_14;
const F: f64 = 1.0 / 298.257_223_563;
const GAMMA_EQ: f64 = 9.780_325_335_9;
const K: f64 = 0.001_931_852_652_41;
const M: f64 = 0.003_449_786_506_84;

/// WGS-84 normal gravity at geodetic latitude and height (TR8350.2 eqs. 4-1 and 4-3, the
/// second-order free-air expansion), ft/s².
fn normal_gravity_fps2(lat_deg: f64, h_ft: f64) -> f64 {
    let s2 = lat_deg.to_radians().sin().powi(2);
    let g0 = GAMMA_EQ * (1.0 + K * s2) / (1.0 - E2 * s2).sqrt();
    let h = h_ft * M_PER_FT;
    let g = g0 * (1.0 - 2.0 / A_M * (1.0 + F + M - 2.0 * F * s2) * h + 3.0 * h * h / (A_M * A_M));
    g / M_PER_FT
}

#[test]
fn json_has_the_contract_keys_and_the_wgs84_values() {
    for (lat, lat_deg) in [("0", 0.0), ("45", 45.0), ("90", 90.0), ("-45", -45.0)] {
        for (alt, alt_ft) in [("0", 0.0), ("30000", 30_000.0)] {
            let v = gravity_json(lat, alt);
            let obj = v.as_object().expect("object");
            let mut keys: Vec<&str> = obj.keys().map(|k| k.as_str()).collect();
            keys.sort_unstable();
            assert_eq!(
                keys,
                [
                    "g_fps2",
                    "g_prime_fps2",
                    "geocentric_lat_deg",
                    "sea_level_radius_ft"
                ]
            );
            let get = |k: &str| v[k].as_f64().unwrap();
            let (g, gp) = (get("g_fps2"), get("g_prime_fps2"));
            // Apparent gravity vs WGS-84 normal gravity: J2 truncation, < 1.5e-5 relative.
            let want = normal_gravity_fps2(lat_deg, alt_ft);
            let rel = (gp - want) / want;
            eprintln!("lat {lat} alt {alt}: g' {gp} ft/s² vs normal gravity {want} ({rel:e})");
            assert!(
                rel.abs() < 1.5e-5,
                "lat {lat} alt {alt}: {gp} vs {want} ({rel:e})"
            );
            // The centrifugal term lowers g′ below g except on the axis.
            if lat_deg.abs() == 90.0 {
                assert!((g - gp).abs() < 1e-12 * g);
            } else {
                assert!(g > gp);
            }
            // Geocentric latitude 0 / ±44.8076 / 90 on the ellipsoid; slightly closer to
            // geodetic aloft.
            let lc = get("geocentric_lat_deg");
            let lc_want = (lat_deg.to_radians().tan() * (1.0 - E2))
                .atan()
                .to_degrees();
            if lat_deg.abs() == 45.0 {
                if alt_ft == 0.0 {
                    assert!((lc.abs() - 44.8076).abs() < 5e-5, "{lc}");
                    assert!((lc - lc_want).abs() < 1e-6);
                } else {
                    assert!(lc.abs() > lc_want.abs() && lc.abs() < 45.0);
                }
            } else {
                assert!((lc - lat_deg).abs() < 1e-12, "{lc}");
            }
            // Sea-level radius: a at the equator, b at the pole (WGS-84; DESIGN's
            // a = 2.092565e7 ft rounds 6 378 137 m by 3.7 ft).
            let r = get("sea_level_radius_ft");
            let r_want = match lat_deg.abs() as i32 {
                0 => A_M / M_PER_FT,
                90 => B_M / M_PER_FT,
                _ => {
                    let lc = lc.to_radians();
                    B_M / (1.0 - E2 * lc.cos().powi(2)).sqrt() / M_PER_FT
                }
            };
            assert!((r - r_want).abs() < 5.0, "lat {lat}: {r} vs {r_want}");
        }
    }
    // Published normal gravity at the equator and pole, m/s², at sea level.
    let eq = gravity_json("0", "0")["g_prime_fps2"].as_f64().unwrap() * M_PER_FT;
    assert!((eq - 9.780_325_335_9).abs() < 6e-5, "{eq}");
    let pole = gravity_json("90", "0")["g_prime_fps2"].as_f64().unwrap() * M_PER_FT;
    assert!((pole - 9.832_184_937_8).abs() < 1.5e-4, "{pole}");
}

#[test]
fn table_has_units() {
    let out = acsim(&["gravity", "--lat-deg", "45", "--alt-ft", "30000"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 6, "{text}");
    for want in ["ft/s^2", "deg", "apparent gravity g'", "sea-level radius"] {
        assert!(text.contains(want), "{want}: {text}");
    }
}

/// A bad-input error (see [`common::fails_with`]) that prints nothing on stdout.
fn fails_with(args: &[&str], arg: &str) {
    let out = common::fails_with(args, arg);
    assert!(out.stdout.is_empty());
}

#[test]
fn bad_input_is_a_one_line_error_with_exit_code_2() {
    for lat in ["95", "-90.5", "NaN", "north"] {
        fails_with(&["gravity", "--lat-deg", lat, "--alt-ft", "0"], "--lat-deg");
    }
    fails_with(&["gravity", "--alt-ft", "0", "--json"], "--lat-deg");
    fails_with(&["gravity", "--lat-deg", "10", "--json"], "--alt-ft");
    for alt in ["inf", "-2e7"] {
        fails_with(&["gravity", "--lat-deg", "10", "--alt-ft", alt], "--alt-ft");
    }
}
