//! The F-16 autopilot: gain justification on the linear model (closed-loop poles, loop
//! margins at the book's condition) and closed-loop nonlinear simulations across the
//! envelope (altitude, heading and airspeed steps; no limit cycle; anti-windup).

use acsim::autopilot::analysis::analyze;
use acsim::autopilot::{Autopilot, AutopilotInputs, AutopilotState};
use acsim::f16_model::{ctrl, out};
use acsim::{trim, SimConfig, Simulation, TrimOptions, TrimTarget, F16};
use nalgebra::Complex;

/// A flight condition: VT ft/s, altitude ft, xcg.
#[derive(Debug, Clone, Copy)]
struct Cond {
    vt_fps: f64,
    alt_ft: f64,
    xcg: f64,
}

const CONDITIONS: [Cond; 3] = [
    Cond {
        vt_fps: 400.0,
        alt_ft: 5000.0,
        xcg: 0.35,
    },
    Cond {
        vt_fps: 600.0,
        alt_ft: 10_000.0,
        xcg: 0.35,
    },
    Cond {
        vt_fps: 800.0,
        alt_ft: 20_000.0,
        xcg: 0.3,
    },
];

const DT_SIM_S: f64 = 0.01;
const AP_EVERY: usize = 2; // autopilot at 50 Hz

/// Commands after the step at t = 0 (relative to the trim: Δalt ft, heading deg, ΔVT ft/s).
#[derive(Debug, Clone, Copy)]
struct Cmd {
    d_alt_ft: f64,
    heading_deg: f64,
    d_vt_fps: f64,
    psi0_deg: f64,
}

#[derive(Debug, Default)]
struct Run {
    t: Vec<f64>,
    alt: Vec<f64>,
    psi_deg: Vec<f64>,
    vt: Vec<f64>,
    q_dps: Vec<f64>,
    u: Vec<[f64; 4]>,
}

fn trimmed(c: Cond, psi0_deg: f64) -> (F16, acsim::TrimPoint<F16>) {
    let f16 = F16::new().with_xcg(c.xcg).unwrap();
    let mut target = TrimTarget::level(c.vt_fps, c.alt_ft);
    target.psi_rad = psi0_deg.to_radians();
    let tp = trim(&f16, &target, &TrimOptions::default()).unwrap();
    (f16, tp)
}

fn fly(c: Cond, cmd: Cmd, duration_s: f64) -> Run {
    fly_with(c, |_| cmd, duration_s, |_| {})
}

/// Fly with commands `cmd_at(t_s)` and the autopilot modified by `tweak`.
fn fly_with(
    c: Cond,
    cmd_at: impl Fn(f64) -> Cmd,
    duration_s: f64,
    tweak: impl Fn(&mut Autopilot),
) -> Run {
    let (f16, tp) = trimmed(c, cmd_at(0.0).psi0_deg);
    let mut ap = Autopilot::for_trim(&tp, DT_SIM_S * AP_EVERY as f64).unwrap();
    tweak(&mut ap);
    // The book's servos (20.2/(s + 20.2) with position and rate limits) between the
    // autopilot's commands and the surfaces.
    let mut sim = Simulation::new(f16, tp.state, tp.controls, 0.0, SimConfig::default())
        .unwrap()
        .with_actuators(acsim::actuator::f16_actuators())
        .unwrap();
    let mut s = AutopilotState::default();
    let mut u_cmd = tp.controls;
    let mut run = Run::default();
    let n = (duration_s / DT_SIM_S).round() as usize;
    for k in 0..=n {
        let x = *sim.state();
        if k % AP_EVERY == 0 {
            let cmd = cmd_at(k as f64 * DT_SIM_S);
            let an = sim.derivatives().unwrap().outputs[out::AN];
            let inp = AutopilotInputs::from_f16_state(
                &x,
                an,
                c.alt_ft + cmd.d_alt_ft,
                cmd.heading_deg,
                c.vt_fps + cmd.d_vt_fps,
            );
            let (o, s2) = ap.step(&s, &inp).unwrap();
            s = s2;
            u_cmd = o.to_f16_controls();
        }
        run.t.push(k as f64 * DT_SIM_S);
        run.alt.push(x[11]);
        run.psi_deg.push(x[5].to_degrees());
        run.vt.push(x[0]);
        run.q_dps.push(x[7].to_degrees());
        run.u.push(*sim.surfaces());
        if k == n {
            break;
        }
        sim.set_controls(u_cmd).unwrap();
        sim.step(DT_SIM_S).unwrap();
    }
    run
}

/// Settling time into `target ± band` (last exit), s, and overshoot past the target in the
/// direction of the step from `start`.
fn settle(t: &[f64], y: &[f64], start: f64, target: f64, band: f64) -> (f64, f64) {
    let last_out = y.iter().rposition(|v| (v - target).abs() > band);
    let ts = last_out.map_or(0.0, |i| {
        if i + 1 < t.len() {
            t[i + 1]
        } else {
            f64::INFINITY
        }
    });
    let dir = (target - start).signum();
    let over = y.iter().map(|v| dir * (v - target)).fold(0.0, f64::max);
    (ts, over)
}

/// Peak-to-peak of `y` over the last `window_s` seconds.
fn p2p(t: &[f64], y: impl Iterator<Item = f64> + Clone, window_s: f64) -> f64 {
    let t_end = *t.last().unwrap();
    let v: Vec<f64> = y
        .zip(t)
        .filter(|(_, ti)| **ti >= t_end - window_s)
        .map(|(v, _)| v)
        .collect();
    v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
}

fn unwrap_deg(psi: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(psi.len());
    let mut off = 0.0;
    for (i, p) in psi.iter().enumerate() {
        if i > 0 {
            let d = p - psi[i - 1];
            if d > 180.0 {
                off -= 360.0;
            } else if d < -180.0 {
                off += 360.0;
            }
        }
        out.push(p + off);
    }
    out
}

const fn cmd(d_alt_ft: f64, heading_deg: f64, d_vt_fps: f64, psi0_deg: f64) -> Cmd {
    Cmd {
        d_alt_ft,
        heading_deg,
        d_vt_fps,
        psi0_deg,
    }
}

/// After settling: the last 10 s of q, elevator, aileron and rudder move less than this
/// (peak to peak, deg/s and deg) — no limit cycle.
const QUIET_P2P: f64 = 0.05;

fn assert_quiet(r: &Run, what: &str) {
    let q = p2p(&r.t, r.q_dps.iter().cloned(), 10.0);
    assert!(
        q < QUIET_P2P,
        "{what}: q peak-to-peak {q} deg/s over the last 10 s"
    );
    for (i, name) in [
        (ctrl::ELEVATOR, "elevator"),
        (ctrl::AILERON, "aileron"),
        (ctrl::RUDDER, "rudder"),
    ] {
        let v = p2p(&r.t, r.u.iter().map(|u| u[i]), 10.0);
        assert!(
            v < QUIET_P2P,
            "{what}: {name} peak-to-peak {v} deg over the last 10 s"
        );
    }
}

fn max_dev(y: &[f64], y0: f64) -> f64 {
    y.iter().map(|v| (v - y0).abs()).fold(0.0, f64::max)
}

/// Altitude steps: into ±20 ft within 25 s (+1000 ft) and 35 s (+2000 ft; the climb is at
/// the 100 ft/s climb-rate limit), overshoot ≤ 20 ft, airspeed within 40 ft/s.
#[test]
fn altitude_steps_settle_at_every_condition() {
    for c in CONDITIONS {
        for (d_alt, ts_max, dur) in [(1000.0, 25.0, 45.0), (2000.0, 35.0, 55.0)] {
            let r = fly(c, cmd(d_alt, 0.0, 0.0, 0.0), dur);
            let (ts, os) = settle(&r.t, &r.alt, c.alt_ft, c.alt_ft + d_alt, 20.0);
            let dvt = max_dev(&r.vt, c.vt_fps);
            println!("{c:?} alt +{d_alt}: settling {ts:.1} s, overshoot {os:.2} ft, max |ΔVT| {dvt:.1} ft/s");
            assert!(ts <= ts_max, "{c:?} +{d_alt} ft: settling {ts} s");
            assert!(os <= 20.0, "{c:?} +{d_alt} ft: overshoot {os} ft");
            assert!(
                dvt <= 40.0,
                "{c:?} +{d_alt} ft: airspeed excursion {dvt} ft/s"
            );
            assert_quiet(&r, "altitude step");
        }
    }
}

/// Heading step 0 → 90°: into ±1° within the time of a 90° turn at the 30° bank limit
/// (ψ̇ = g tan 30°/VT) plus 25 s; overshoot ≤ 1°; altitude held within 30 ft.
#[test]
fn heading_step_settles_at_every_condition() {
    for c in CONDITIONS {
        let turn_s = 90.0 / (32.17 * 30f64.to_radians().tan() / c.vt_fps).to_degrees();
        let r = fly(c, cmd(0.0, 90.0, 0.0, 0.0), turn_s + 40.0);
        let psi = unwrap_deg(&r.psi_deg);
        let (ts, os) = settle(&r.t, &psi, 0.0, 90.0, 1.0);
        let dh = max_dev(&r.alt, c.alt_ft);
        println!("{c:?} heading 0→90°: settling {ts:.1} s (turn at the bank limit {turn_s:.1} s), overshoot {os:.2}°, max |Δh| {dh:.1} ft");
        assert!(ts <= turn_s + 25.0, "{c:?}: heading settling {ts} s");
        assert!(os <= 1.0, "{c:?}: heading overshoot {os}°");
        assert!(dh <= 30.0, "{c:?}: altitude excursion {dh} ft in the turn");
        assert_quiet(&r, "heading step");
    }
}

/// Heading 350° → 10°: the short way (right, through north), into ±1° within 25 s.
#[test]
fn heading_wraps_around_north_the_short_way() {
    for c in CONDITIONS {
        let r = fly(c, cmd(0.0, 10.0, 0.0, 350.0), 50.0);
        let psi = unwrap_deg(&r.psi_deg);
        let start = psi[0];
        let (ts, os) = settle(&r.t, &psi, start, start + 20.0, 1.0);
        let min = psi.iter().cloned().fold(f64::MAX, f64::min);
        println!("{c:?} heading 350→10°: settling {ts:.1} s, overshoot {os:.2}°");
        assert!(min >= start - 0.5, "{c:?}: turned the long way (min {min})");
        assert!(
            ts <= 25.0 && os <= 1.0,
            "{c:?}: settling {ts} s, overshoot {os}°"
        );
        assert_quiet(&r, "heading wrap");
    }
}

/// Airspeed step +100 ft/s (the throttle saturates at full afterburner): into ±2 ft/s
/// within 35 s, overshoot ≤ 2 ft/s, altitude held within 30 ft.
#[test]
fn airspeed_step_settles_at_every_condition() {
    for c in CONDITIONS {
        let r = fly(c, cmd(0.0, 0.0, 100.0, 0.0), 50.0);
        let (ts, os) = settle(&r.t, &r.vt, c.vt_fps, c.vt_fps + 100.0, 2.0);
        let dh = max_dev(&r.alt, c.alt_ft);
        println!(
            "{c:?} VT +100 ft/s: settling {ts:.1} s, overshoot {os:.2} ft/s, max |Δh| {dh:.1} ft"
        );
        assert!(ts <= 35.0, "{c:?}: airspeed settling {ts} s");
        assert!(os <= 2.0, "{c:?}: airspeed overshoot {os} ft/s");
        assert!(dh <= 30.0, "{c:?}: altitude excursion {dh} ft");
        assert_quiet(&r, "airspeed step");
    }
}

/// Command +400 ft/s for 10 s (far beyond what full thrust reaches in that time: the
/// throttle sits at its limit), then +100 ft/s. With back-calculation the throttle comes
/// off as soon as the error reverses; without anti-windup the wound-up integrator holds it
/// at full afterburner and the airspeed keeps rising far past the new command.
#[test]
fn anti_windup_recovers_from_throttle_saturation() {
    let c = CONDITIONS[0];
    let t_switch = 10.0;
    let target = c.vt_fps + 100.0;
    let at = |t: f64| cmd(0.0, 0.0, if t < t_switch { 400.0 } else { 100.0 }, 0.0);
    let peak_after = |r: &Run| {
        r.vt.iter()
            .zip(&r.t)
            .filter(|(_, t)| **t >= t_switch)
            .map(|(v, _)| v - target)
            .fold(f64::MIN, f64::max)
    };
    let with = fly_with(c, at, 70.0, |_| {});
    let without = fly_with(c, at, 70.0, |ap| ap.gains.anti_windup = false);
    let (pw, pn) = (peak_after(&with), peak_after(&without));
    let (tw, _) = settle(&with.t, &with.vt, target + pw, target, 5.0);
    let (tn, _) = settle(&without.t, &without.vt, target + pn, target, 5.0);
    println!(
        "anti-windup: peak {pw:.1} ft/s above the new command, into ±5 ft/s at {tw:.1} s; \
         without: {pn:.1} ft/s, {tn:.1} s"
    );
    assert!(
        pn > pw + 30.0,
        "windup must be measurably worse: {pn} vs {pw}"
    );
    // With anti-windup the throttle comes back below its trim value as soon as the error
    // reverses (the airspeed still rises a little while the engine's power lag spools
    // down); the wound-up integrator keeps it above for many seconds.
    let back_below_trim = |r: &Run| {
        let trim = r.u[0][ctrl::THROTTLE];
        r.u.iter()
            .zip(&r.t)
            .find(|(u, t)| **t >= t_switch && u[ctrl::THROTTLE] <= trim)
            .map_or(f64::INFINITY, |(_, t)| t - t_switch)
    };
    let (bw, bn) = (back_below_trim(&with), back_below_trim(&without));
    println!(
        "throttle back below trim {bw:.2} s after the switch with anti-windup, {bn:.2} s without"
    );
    assert!(bw < 0.5 && bn > 3.0, "{bw} s, {bn} s");
    assert!(
        tw < tn && tw < 60.0,
        "settling with anti-windup {tw} s, without {tn} s"
    );
}

fn damping(l: &Complex<f64>) -> f64 {
    -l.re / l.norm()
}

/// The gain justification of docs/autopilot.md at the book's condition (VT 502 ft/s, h 0,
/// xcg 0.35): the open-loop pitch divergence is stabilized; every closed-loop pole is in the
/// left half-plane; the CAS's oscillatory pair has ζ ≥ 0.5; the elevator loop has ≥ 45° of
/// phase margin and ≥ 6 dB of gain-reduction margin (the plant is unstable, so there is a
/// lower gain limit); the other loops ≥ 45°. The same holds at every simulated condition.
#[test]
fn linear_design_at_the_nominal_condition() {
    let nominal = Cond {
        vt_fps: 502.0,
        alt_ft: 0.0,
        xcg: 0.35,
    };
    for c in std::iter::once(nominal).chain(CONDITIONS) {
        let (f16, tp) = trimmed(c, 0.0);
        let ap = Autopilot::for_trim(&tp, 0.02).unwrap();
        let an = analyze(&f16, &tp, &ap).unwrap();
        let fmt = |v: &[Complex<f64>]| {
            v.iter()
                .map(|l| format!("{:.3}{:+.3}j", l.re, l.im))
                .collect::<Vec<_>>()
                .join(", ")
        };
        println!(
            "{c:?}\n open loop: {}\n CAS: {}\n longitudinal: {}\n lateral: {}",
            fmt(&an.open_loop_longitudinal),
            fmt(&an.cas),
            fmt(&an.longitudinal),
            fmt(&an.lateral)
        );
        for (name, m) in [
            ("elevator", an.elevator),
            ("throttle", an.throttle),
            ("aileron", an.aileron),
            ("rudder", an.rudder),
        ] {
            let m = m.unwrap_or_else(|| panic!("{c:?}: {name} loop unstable"));
            println!(
                " {name}: GM +{:.1} / {:.1} dB, PM {:.1}° at {:.2} rad/s",
                m.gain_margin_upper_db, m.gain_margin_lower_db, m.phase_margin_deg, m.crossover_rps
            );
            assert!(
                m.phase_margin_deg >= 45.0,
                "{c:?} {name}: PM {}",
                m.phase_margin_deg
            );
            assert!(
                m.gain_margin_upper_db >= 6.0 && m.gain_margin_lower_db <= -6.0,
                "{c:?} {name}: {m:?}"
            );
        }
        if c.xcg == 0.35 && c.vt_fps == 502.0 {
            assert!(
                an.open_loop_longitudinal.iter().any(|l| l.re > 0.05),
                "split short period"
            );
        }
        // The CAS alone has one root at 0: its integrator integrates q = θ̇, so
        // z_q − k·ki·θ is invariant without an attitude loop.
        for l in &an.cas {
            assert!(l.re < 1e-9, "{c:?}: CAS pole {l}");
        }
        for l in an.longitudinal.iter().chain(&an.lateral) {
            assert!(l.re < -1e-3, "{c:?}: closed-loop pole {l}");
        }
        let sp = an
            .cas
            .iter()
            .filter(|l| l.im > 0.5)
            .map(damping)
            .fold(1.0, f64::min);
        assert!(sp >= 0.5, "{c:?}: CAS damping {sp}");
        let all = an
            .longitudinal
            .iter()
            .chain(&an.lateral)
            .filter(|l| l.im > 0.0)
            .map(damping)
            .fold(1.0, f64::min);
        assert!(all >= 0.2, "{c:?}: least closed-loop damping {all}");
    }
}

/// NaN inputs are rejected with a typed error naming the input; the state is unchanged
/// (the caller keeps its own copy: the step is pure).
#[test]
fn nan_input_is_rejected() {
    let (_, tp) = trimmed(CONDITIONS[1], 0.0);
    let ap = Autopilot::for_trim(&tp, 0.02).unwrap();
    let s = AutopilotState::from_array([1.0, 2.0, 0.1, 0.5]);
    let mut i = AutopilotInputs::from_f16_state(&tp.state, 1.0, 10_000.0, 0.0, 600.0);
    i.q_rps = f64::NAN;
    let e = ap.step(&s, &i).unwrap_err();
    assert!(e.to_string().contains("q_rps"), "{e}");
    assert_eq!(s.to_array(), [1.0, 2.0, 0.1, 0.5]);
    // At the trim with zero state the commands are the trim controls.
    let i = AutopilotInputs::from_f16_state(&tp.state, 1.0, 10_000.0, 0.0, 600.0);
    let (o, _) = ap.step(&AutopilotState::default(), &i).unwrap();
    for (a, b) in o.to_f16_controls().iter().zip(&tp.controls) {
        assert!((a - b).abs() < 1e-6, "{a} vs {b}");
    }
}
