//! Accelerometers away from the c.g. (DESIGN §4.3): f(r) = F/m + ω̇ × r + ω × (ω × r).

use acsim::sensors::{accelerometer_fps2, normal_load_factor_at_g, normal_load_factor_g};
use acsim::{Aircraft, F16};

#[test]
fn a_spinning_body_reads_the_centripetal_acceleration() {
    // Spin about body z at 2 rad/s, no force: a point 3 ft out along x feels ω² r inward.
    let f = accelerometer_fps2([0.0; 3], [0.0, 0.0, 2.0], [0.0; 3], [3.0, 0.0, 0.0]);
    assert_eq!(f, [-12.0, 0.0, 0.0]);
    // Angular acceleration about y at 1 rad/s²: the nose point (x = 15 ft) accelerates up
    // (−z) at 15 ft/s².
    let f = accelerometer_fps2([0.0; 3], [0.0; 3], [0.0, 1.0, 0.0], [15.0, 0.0, 0.0]);
    assert_eq!(f, [0.0, 0.0, -15.0]);
    assert_eq!(normal_load_factor_g(f, 32.17), 15.0 / 32.17);
}

#[test]
fn the_pilot_station_load_factor_adds_pitch_acceleration_and_roll_yaw_coupling() {
    // The book's check case (Table 3.5-2): large rates and accelerations. With the pilot at
    // x = 15 ft: an_pilot = an + 15 (q̇ − p r) / g  (from ω̇ × r and ω × (ω × r), z row).
    let f16 = F16::new().with_xcg(0.4).unwrap();
    let x = [
        500.0, 0.5, -0.2, -1.0, 1.0, -1.0, 0.7, -0.8, 0.9, 1000.0, 900.0, 10000.0, 90.0,
    ];
    let d = f16.derivatives(&x, &[0.9, 20.0, -15.0, -20.0]).unwrap();
    let (p, r, qdot) = (x[6], x[8], d.state_dot[7]);
    let expected = d.outputs[0] + 15.0 * (qdot - p * r) / 32.17;
    assert!(
        (d.outputs[5] - expected).abs() < 1e-12,
        "{} vs {expected}",
        d.outputs[5]
    );
    // At the c.g. the two agree.
    let at_cg = f16.clone().with_pilot_station_ft([0.0; 3]).unwrap();
    let d0 = at_cg.derivatives(&x, &[0.9, 20.0, -15.0, -20.0]).unwrap();
    assert_eq!(d0.outputs[5], d0.outputs[0]);
    assert!(f16.with_pilot_station_ft([f64::NAN, 0.0, 0.0]).is_err());
}

#[test]
fn the_z_row_shortcut_equals_the_full_accelerometer() {
    // normal_load_factor_at_g (what the models use) is the z row of accelerometer_fps2.
    let cases = [
        (
            [1.0, -2.0, -30.0],
            [0.7, -0.8, 0.9],
            [3.0, -1.0, 2.0],
            [15.0, 0.5, -2.0],
        ),
        (
            [0.0, 0.0, -32.17],
            [0.0, 0.3, 0.0],
            [0.0, 1.5, 0.0],
            [15.0, 0.0, 0.0],
        ),
        (
            [5.0, 1.0, 4.0],
            [-2.0, 0.1, 1.3],
            [0.2, -0.4, 9.0],
            [-3.0, 7.0, 1.0],
        ),
    ];
    for (f, w, wd, r) in cases {
        let full = normal_load_factor_g(accelerometer_fps2(f, w, wd, r), 32.17);
        let short = normal_load_factor_at_g(f[2], w, wd, r, 32.17);
        assert!(
            (full - short).abs() < 1e-13 * full.abs().max(1.0),
            "{full} vs {short}"
        );
    }
}
