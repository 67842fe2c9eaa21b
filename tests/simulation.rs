//! `Simulation` behaviour (DESIGN.md §1, §9 and the FMU rules of §6): time is t0 + i·dt
//! exactly, bad input is rejected with a typed error and leaves the simulation as it was,
//! envelope exits and ground contact are events with the documented policies, a clone is a
//! bit-identical copy, and invalid step sizes are `SimError::InvalidStep`.

use acsim::f16_model::{F16Controls, F16State};
use acsim::free_body::{FreeBody, FreeBodyState};
use acsim::simulation::DEFAULT_GROUND_ALT_FT;
use acsim::{
    EnvelopePolicy, EventKind, Integrator, ModelError, SimConfig, SimError, Simulation, StepStatus,
    F16,
};

/// Near the book's level trim at 502 ft/s (Table 3.6-3), here at 10 000 ft so the flight
/// stays well clear of the ground for the tests that need it.
const X_CRUISE: F16State = [
    502.0, 0.03691, 0.0, 0.0, 0.03691, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 10_000.0, 9.0,
];
const U_TRIM: F16Controls = [0.1385, -0.7588, 0.0, 0.0];

fn sim_at(x: F16State, config: SimConfig) -> Simulation<F16> {
    Simulation::new(F16::new(), x, U_TRIM, 0.0, config).expect("valid start")
}

fn bits(x: &F16State) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn time_is_t0_plus_i_dt_exactly() {
    for (t0, dt, n) in [
        (0.0, 0.01, 1000u32),
        (1.5, 0.01, 1000),
        (0.0, 0.1, 100),
        (-3.0, 1.0 / 3.0, 30),
    ] {
        let mut sim =
            Simulation::new(F16::new(), X_CRUISE, U_TRIM, t0, SimConfig::default()).unwrap();
        assert_eq!(sim.time_s(), t0);
        assert_eq!(sim.t0_s(), t0);
        for i in 1..=n {
            assert_eq!(sim.step(dt).unwrap(), StepStatus::Running);
            assert_eq!(
                sim.time_s(),
                t0 + i as f64 * dt,
                "t0 {t0}, dt {dt}, step {i}"
            );
        }
    }
    // The brief's case written out: 1000 steps of 0.01 from 0.
    let mut sim = sim_at(X_CRUISE, SimConfig::default());
    for _ in 0..1000 {
        sim.step(0.01).unwrap();
    }
    assert_eq!(sim.time_s(), 0.0 + 1000_f64 * 0.01);
    // Accumulating would have drifted: the sum of 1000 x 0.01 is not 10.
    let summed = (0..1000).fold(0.0, |t, _| t + 0.01);
    assert_ne!(summed, 10.0);
}

#[test]
fn time_stays_exact_over_a_hundred_thousand_steps() {
    // The force-free body (no gravity, no rotation) flies straight: a cheap long run.
    let body = FreeBody::new(0.0, 0.0);
    let x0: FreeBodyState = [100.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let config = SimConfig {
        max_step_s: 0.001,
        ..SimConfig::default()
    };
    let mut sim = Simulation::new(body, x0, [], 0.25, config).unwrap();
    for i in 1..=100_000u32 {
        sim.step(0.001).unwrap();
        if i % 10_000 == 0 {
            assert_eq!(sim.time_s(), 0.25 + i as f64 * 0.001);
        }
    }
    assert_eq!(sim.time_s(), 0.25 + 100_000_f64 * 0.001);
    // North position: 100 ft/s for 100 s.
    assert!((sim.state()[9] - 10_000.0).abs() < 1e-6);
}

#[test]
fn time_after_a_change_of_step_is_close_to_the_sum() {
    let mut sim = sim_at(X_CRUISE, SimConfig::default());
    for _ in 0..100 {
        sim.step(0.01).unwrap();
    }
    for i in 1..=100 {
        sim.step(0.02).unwrap();
        let want = 100.0 * 0.01 + i as f64 * 0.02;
        assert!((sim.time_s() - want).abs() <= 1e-12, "{}", sim.time_s());
    }
}

#[test]
fn run_takes_duration_over_dt_steps() {
    let mut sim = sim_at(X_CRUISE, SimConfig::default());
    let mut seen = Vec::new();
    let n = sim
        .run(2.0, 0.1, |_, _| U_TRIM, |s| seen.push(s.time_s()))
        .unwrap();
    assert_eq!(n, 20);
    assert_eq!(seen.len(), 21);
    assert_eq!(sim.time_s(), 20.0 * 0.1);
    for (i, t) in seen.iter().enumerate() {
        assert_eq!(*t, i as f64 * 0.1);
    }
}

#[test]
fn a_nan_control_is_rejected_and_the_old_controls_kept() {
    let mut sim = sim_at(X_CRUISE, SimConfig::default());
    for (i, name) in ["throttle", "elevator_deg", "aileron_deg", "rudder_deg"]
        .iter()
        .enumerate()
    {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut u = [0.5, 1.0, 2.0, 3.0];
            u[i] = bad;
            let r = sim.set_controls(u);
            assert!(
                matches!(r, Err(ModelError::NonFinite { kind: "control", name: n, .. }) if n == *name),
                "{name} = {bad}: {r:?}"
            );
            assert_eq!(*sim.controls(), U_TRIM);
        }
    }
    // A finite control is taken.
    sim.set_controls([0.5, 1.0, 2.0, 3.0]).unwrap();
    assert_eq!(*sim.controls(), [0.5, 1.0, 2.0, 3.0]);
}

#[test]
fn a_bad_state_is_rejected_by_set_state() {
    let mut sim = sim_at(X_CRUISE, SimConfig::default());
    let mut x = X_CRUISE;
    x[0] = -1.0;
    assert!(matches!(
        sim.set_state(x),
        Err(ModelError::OutOfDomain { name: "vt_fps", .. })
    ));
    x[0] = f64::NAN;
    assert!(matches!(
        sim.set_state(x),
        Err(ModelError::NonFinite { name: "vt_fps", .. })
    ));
    assert_eq!(bits(sim.state()), bits(&X_CRUISE));
}

#[test]
fn a_step_that_fails_in_the_model_leaves_state_and_time_unchanged() {
    // Diving at -9 900 ft: within a second the altitude passes -10 000 ft, the lowest the model
    // accepts (the book's thrust-table index would leave its array there).
    let mut x = X_CRUISE;
    x[11] = -9_900.0;
    x[4] = -0.5; // theta: about 240 ft/s down
    let config = SimConfig {
        ground_alt_ft: None,
        ..SimConfig::default()
    };
    let mut sim = Simulation::new(F16::new(), x, U_TRIM, 2.0, config).unwrap();
    for _ in 0..5 {
        sim.step(0.01).unwrap();
    }
    let (before, t_before, events) = (*sim.state(), sim.time_s(), sim.events().len());
    assert!(before[11] > -10_000.0);
    let r = sim.step(1.0);
    match r {
        Err(SimError::Model {
            t_s,
            source: ModelError::OutOfDomain { name: "alt_ft", .. },
        }) => assert_eq!(t_s, t_before),
        other => panic!("expected a model error on alt_ft, got {other:?}"),
    }
    assert_eq!(bits(sim.state()), bits(&before));
    assert_eq!(sim.time_s(), t_before);
    assert_eq!(sim.events().len(), events);
    // The simulation still works with a step that stays in the domain.
    sim.step(0.01).unwrap();
    assert_eq!(sim.time_s(), 2.0 + 6.0 * 0.01);
}

#[test]
fn a_step_that_blows_up_leaves_state_and_time_unchanged() {
    // One Euler step of 1e308 s overflows the state (any rate above 1.8 per s): a NonFiniteState error, nothing committed.
    let config = SimConfig {
        integrator: Integrator::Euler,
        max_step_s: 1e308,
        ..SimConfig::default()
    };
    let mut sim = sim_at(X_CRUISE, config);
    sim.step(0.01).unwrap();
    let (before, t_before) = (*sim.state(), sim.time_s());
    let xd = sim.derivatives().unwrap().state_dot;
    let first_overflow = (0..13)
        .find(|&i| !(before[i] + 1e308 * xd[i]).is_finite())
        .expect("some rate is large enough to overflow");
    let r = sim.step(1e308);
    match r {
        Err(SimError::NonFiniteState { t_s, name }) => {
            assert_eq!(t_s, t_before);
            assert_eq!(name, acsim::f16_model::STATE_INFO[first_overflow].name);
        }
        other => panic!("expected NonFiniteState, got {other:?}"),
    }
    assert_eq!(bits(sim.state()), bits(&before));
    assert_eq!(sim.time_s(), t_before);
}

#[test]
fn an_elevator_beyond_its_limit_is_an_envelope_exit_event() {
    let mut sim = sim_at(X_CRUISE, SimConfig::default());
    assert!(sim.events().is_empty());
    sim.set_controls([0.1385, 30.0, 0.0, 0.0]).unwrap();
    assert_eq!(sim.step(0.01).unwrap(), StepStatus::Running);
    let exits: Vec<_> = sim
        .events()
        .iter()
        .filter(|e| matches!(e.kind, EventKind::EnvelopeExit { .. }))
        .collect();
    assert_eq!(exits.len(), 1, "{:?}", sim.events());
    assert_eq!(exits[0].t_s, 0.01);
    assert_eq!(
        exits[0].kind,
        EventKind::EnvelopeExit {
            name: "elevator_deg",
            value: 30.0,
            min: -25.0,
            max: 25.0
        }
    );
    assert!(exits[0].to_string().contains("elevator_deg"));
    // Report policy: the flight goes on; no second exit event while outside.
    for _ in 0..10 {
        assert_eq!(sim.step(0.01).unwrap(), StepStatus::Running);
    }
    assert_eq!(sim.events().len(), 1);
    // Back inside: a re-entry event.
    sim.set_controls(U_TRIM).unwrap();
    sim.step(0.01).unwrap();
    assert!(matches!(
        sim.events().last().unwrap().kind,
        EventKind::EnvelopeReentry {
            name: "elevator_deg",
            ..
        }
    ));
    assert!(sim.end_event().is_none());
}

#[test]
fn with_the_stop_policy_an_envelope_exit_ends_the_flight() {
    let config = SimConfig {
        envelope_policy: EnvelopePolicy::Stop,
        ..SimConfig::default()
    };
    let mut sim = sim_at(X_CRUISE, config);
    sim.step(0.01).unwrap();
    sim.set_controls([0.1385, -30.0, 0.0, 0.0]).unwrap();
    assert_eq!(sim.step(0.01).unwrap(), StepStatus::Ended);
    let end = sim.end_event().expect("ended").clone();
    assert!(matches!(
        end.kind,
        EventKind::EnvelopeExit {
            name: "elevator_deg",
            ..
        }
    ));
    assert_eq!(end.t_s, 2.0 * 0.01);
    let (state, t) = (*sim.state(), sim.time_s());
    for _ in 0..3 {
        match sim.step(0.01) {
            Err(SimError::Ended { t_s, reason }) => {
                assert_eq!(t_s, end.t_s);
                assert!(reason.contains("elevator_deg"), "{reason}");
            }
            other => panic!("expected Ended, got {other:?}"),
        }
    }
    assert_eq!(bits(sim.state()), bits(&state));
    assert_eq!(sim.time_s(), t);
    // A reset (set_state) clears the end of flight.
    sim.set_controls(U_TRIM).unwrap();
    sim.set_state(X_CRUISE).unwrap();
    assert!(sim.end_event().is_none());
    assert_eq!(sim.step(0.01).unwrap(), StepStatus::Running);
}

#[test]
fn alpha_beyond_45_deg_is_an_envelope_exit() {
    // At 44 deg alpha and pitching up at 1 rad/s, alpha passes 45 deg within a few steps.
    let mut x = X_CRUISE;
    x[0] = 300.0;
    x[1] = 44f64.to_radians();
    x[4] = 44f64.to_radians();
    x[7] = 1.0;
    let mut sim = Simulation::new(
        F16::new(),
        x,
        [0.5, -25.0, 0.0, 0.0],
        0.0,
        SimConfig::default(),
    )
    .unwrap();
    assert!(sim.events().is_empty());
    for _ in 0..100 {
        sim.step(0.01).unwrap();
        if !sim.events().is_empty() {
            break;
        }
    }
    let ev = sim.events().first().expect("an envelope exit");
    match ev.kind {
        EventKind::EnvelopeExit {
            name,
            value,
            min,
            max,
        } => {
            assert_eq!(name, "alpha_rad");
            assert!(value > max, "{value} vs {max}");
            assert!((max - 45f64.to_radians()).abs() < 1e-6);
            assert!((min + 10f64.to_radians()).abs() < 1e-6);
            assert_eq!(sim.state()[1], value);
        }
        ref k => panic!("expected alpha exit, got {k:?}"),
    }
}

/// Fly from `alt0` pitched 0.3 rad nose down (about 150 ft/s sink) until the flight ends;
/// check the end is the first step below `ground` and return the contact time.
fn fly_into_the_ground(alt0: f64, config: SimConfig, ground: f64) -> f64 {
    let mut x = X_CRUISE;
    x[11] = alt0;
    x[4] = -0.3;
    let mut sim = sim_at(x, config);
    let mut last_alt = x[11];
    let mut steps = 0;
    loop {
        let status = sim.step(0.01).unwrap();
        steps += 1;
        let alt = sim.state()[11];
        if status == StepStatus::Ended {
            assert!(alt < ground && last_alt >= ground, "{last_alt} -> {alt}");
            break;
        }
        assert!(alt >= ground);
        last_alt = alt;
        assert!(steps < 2000, "never reached the ground");
    }
    let t = sim.time_s();
    let end = sim.end_event().expect("ended").clone();
    assert_eq!(end.t_s, t);
    assert_eq!(
        end.kind,
        EventKind::GroundContact {
            alt_ft: sim.state()[11]
        }
    );
    assert_eq!(sim.events().last(), Some(&end));
    assert!(end.to_string().contains("ground"), "{end}");
    let state = *sim.state();
    match sim.step(0.01) {
        Err(SimError::Ended { t_s, .. }) => assert_eq!(t_s, t),
        other => panic!("expected Ended, got {other:?}"),
    }
    assert_eq!(sim.time_s(), t);
    assert_eq!(bits(sim.state()), bits(&state));
    t
}

#[test]
fn ground_contact_ends_the_flight() {
    // Ground at sea level, 50 ft up: contact after about 50 / 150 s.
    let config = SimConfig {
        ground_alt_ft: Some(0.0),
        ..SimConfig::default()
    };
    let t = fly_into_the_ground(50.0, config, 0.0);
    assert!((0.25..0.5).contains(&t), "contact at {t}");
}

#[test]
fn the_default_ground_is_below_sea_level() {
    // The default ground (-1000 ft) lets the book's sea-level conditions be flown and
    // perturbed below h = 0; the flight still ends on reaching it.
    assert_eq!(
        SimConfig::default().ground_alt_ft,
        Some(DEFAULT_GROUND_ALT_FT)
    );
    assert_eq!(DEFAULT_GROUND_ALT_FT, -1000.0);
    let t = fly_into_the_ground(0.0, SimConfig::default(), DEFAULT_GROUND_ALT_FT);
    assert!(t > 1.0, "contact at {t}");
}

#[test]
fn below_ground_is_allowed_when_ground_contact_is_off() {
    let mut x = X_CRUISE;
    x[11] = 20.0;
    x[4] = -0.3;
    let config = SimConfig {
        ground_alt_ft: None,
        ..SimConfig::default()
    };
    let mut sim = sim_at(x, config);
    for _ in 0..50 {
        assert_eq!(sim.step(0.01).unwrap(), StepStatus::Running);
    }
    assert!(sim.state()[11] < 0.0);
}

#[test]
fn a_clone_steps_bit_identically() {
    for integrator in [
        Integrator::Rk4,
        Integrator::Euler,
        Integrator::Rk2,
        Integrator::RK45_DEFAULT,
    ] {
        let config = SimConfig {
            integrator,
            ..SimConfig::default()
        };
        let mut x = X_CRUISE;
        x[6] = 0.2;
        x[7] = 0.05;
        x[2] = 0.03;
        let mut a = sim_at(x, config);
        for _ in 0..50 {
            a.step(0.02).unwrap();
        }
        let mut b = a.clone();
        for k in 0..300 {
            let u = [0.3, -2.0 + (k as f64 * 0.01).sin(), 1.0, -1.0];
            a.set_controls(u).unwrap();
            b.set_controls(u).unwrap();
            a.step(0.02).unwrap();
            b.step(0.02).unwrap();
            assert_eq!(bits(a.state()), bits(b.state()), "{}", integrator.name());
            assert_eq!(a.time_s().to_bits(), b.time_s().to_bits());
        }
        assert_eq!(a.events(), b.events());
        // And a fresh simulation from the same start reproduces the same numbers.
        let mut c = sim_at(x, config);
        let mut d = sim_at(x, config);
        for _ in 0..100 {
            c.step(0.05).unwrap();
            d.step(0.05).unwrap();
        }
        assert_eq!(bits(c.state()), bits(d.state()));
    }
}

#[test]
fn invalid_step_sizes_are_rejected() {
    let mut sim = sim_at(X_CRUISE, SimConfig::default());
    sim.step(0.01).unwrap();
    let (state, t) = (*sim.state(), sim.time_s());
    for dt in [0.0, -0.0, -0.01, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        match sim.step(dt) {
            Err(SimError::InvalidStep { name, value }) => {
                assert_eq!(name, "dt_s");
                assert!(value.to_bits() == dt.to_bits() || (value.is_nan() && dt.is_nan()));
            }
            other => panic!("dt {dt}: expected InvalidStep, got {other:?}"),
        }
        assert!(matches!(
            sim.run(1.0, dt, |_, _| U_TRIM, |_| {}),
            Err(SimError::InvalidStep { name: "dt_s", .. })
        ));
    }
    for d in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            sim.run(d, 0.01, |_, _| U_TRIM, |_| {}),
            Err(SimError::InvalidStep {
                name: "duration_s",
                ..
            })
        ));
    }
    assert_eq!(bits(sim.state()), bits(&state));
    assert_eq!(sim.time_s(), t);
}

#[test]
fn invalid_configurations_are_rejected() {
    let bad = [
        SimConfig {
            max_step_s: 0.0,
            ..SimConfig::default()
        },
        SimConfig {
            max_step_s: f64::NAN,
            ..SimConfig::default()
        },
        SimConfig {
            integrator: Integrator::Rk45 {
                rtol: -1e-6,
                atol: 1e-9,
            },
            ..SimConfig::default()
        },
        SimConfig {
            integrator: Integrator::Rk45 {
                rtol: 1e-6,
                atol: f64::NAN,
            },
            ..SimConfig::default()
        },
    ];
    for config in bad {
        assert!(
            matches!(
                Simulation::new(F16::new(), X_CRUISE, U_TRIM, 0.0, config),
                Err(SimError::InvalidStep { .. })
            ),
            "{config:?}"
        );
    }
    for g in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let config = SimConfig {
            ground_alt_ft: Some(g),
            ..SimConfig::default()
        };
        assert!(matches!(
            Simulation::new(F16::new(), X_CRUISE, U_TRIM, 0.0, config),
            Err(SimError::InvalidStep {
                name: "ground_alt_ft",
                ..
            })
        ));
    }
    assert!(matches!(
        Simulation::new(F16::new(), X_CRUISE, U_TRIM, f64::NAN, SimConfig::default()),
        Err(SimError::InvalidStep { name: "t0_s", .. })
    ));
    // A start where the model cannot be evaluated.
    let mut x = X_CRUISE;
    x[0] = 0.0;
    assert!(matches!(
        Simulation::new(F16::new(), x, U_TRIM, 0.0, SimConfig::default()),
        Err(SimError::Model {
            source: ModelError::OutOfDomain { name: "vt_fps", .. },
            ..
        })
    ));
}

#[test]
fn snapshot_restore_replays_bit_identically() {
    let f16 = acsim::F16::new();
    let x = [
        502.0, 0.03691, 0.0, 0.1, 0.03691, 0.0, 0.2, 0.0, 0.0, 0.0, 0.0, 1000.0, 9.0,
    ];
    let u = [0.1385, -0.7588, 1.0, 0.0];
    let mut sim =
        acsim::Simulation::new(f16.clone(), x, u, 0.0, acsim::SimConfig::default()).unwrap();
    for _ in 0..50 {
        sim.step(0.01).unwrap();
    }
    let snap = sim.snapshot();
    let mut a = sim.clone();
    // A fresh instance restored from the image continues exactly like the original.
    let mut b = acsim::Simulation::new(f16, x, u, 0.0, acsim::SimConfig::default()).unwrap();
    b.restore(&snap).unwrap();
    for _ in 0..100 {
        a.step(0.01).unwrap();
        b.step(0.01).unwrap();
    }
    assert_eq!(a.state(), b.state());
    assert_eq!(a.time_s().to_bits(), b.time_s().to_bits());
    assert_eq!(a.events(), b.events());
    // A corrupt image is rejected and leaves the simulation unchanged.
    let mut bad = snap.clone();
    bad.state[0] = f64::NAN;
    let before = *b.state();
    assert!(b.restore(&bad).is_err());
    assert_eq!(*b.state(), before);
    let mut bad = snap;
    bad.base_t_s = f64::INFINITY;
    assert!(b.restore(&bad).is_err());
}
