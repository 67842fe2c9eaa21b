//! The batch (issue 17): many F-16 flights stepped through the lane kernel at every SIMD
//! level this CPU has end exactly where their own `Simulation::step` (the scalar kernel)
//! takes them — every state, surface, time, event and error, bit for bit — over long seeded
//! random flights. Levels the CPU lacks are skipped, and the test says so.

use acsim::actuator::f16_actuators;
use acsim::math::cpu::{cpu_features, SimdLevel};
use acsim::sim::batch::step_all;
use acsim::turbulence::{Dryden, Severity};
use acsim::*;

/// xorshift64*: a reproducible stream of uniforms in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn between(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// `n` flights from trims over the envelope, randomly perturbed; a mix of c.g., wind,
/// actuators, sub-steps; one in turbulence and one with RK2 (the scalar path's rows).
fn fleet(n: usize, seed: u64) -> Vec<Simulation<F16>> {
    let mut rng = Rng(seed);
    let base = F16::new();
    (0..n)
        .map(|i| {
            let xcg = [0.25, 0.3, 0.35][i % 3];
            let wind = [rng.between(-30.0, 30.0), rng.between(-30.0, 30.0), 0.0];
            let ac = base
                .clone()
                .with_xcg(xcg)
                .unwrap()
                .with_wind_ned_fps(wind)
                .unwrap();
            let vt = rng.between(350.0, 900.0);
            let alt = rng.between(0.0, 40_000.0);
            let tp = trim(&ac, &TrimTarget::level(vt, alt), &TrimOptions::default()).unwrap();
            let mut x = tp.state;
            x[1] += rng.between(-0.05, 0.05);
            x[2] += rng.between(-0.05, 0.05);
            x[3] += rng.between(-0.5, 0.5);
            x[6] += rng.between(-0.3, 0.3);
            x[7] += rng.between(-0.1, 0.1);
            x[12] = rng.between(10.0, 95.0);
            let config = SimConfig {
                integrator: if i == 5 {
                    Integrator::Rk2
                } else {
                    Integrator::Rk4
                },
                max_step_s: if i % 4 == 3 { 0.02 } else { 0.01 },
                ..SimConfig::default()
            };
            let sim = Simulation::new(ac, x, tp.controls, 0.0, config).unwrap();
            let sim = if i % 2 == 0 {
                sim.with_actuators(f16_actuators()).unwrap()
            } else {
                sim
            };
            if i == 7 {
                let d = Dryden::new(Severity::Moderate, 30.0, 11).unwrap();
                sim.with_turbulence(Some(d)).unwrap()
            } else {
                sim
            }
        })
        .collect()
}

/// Random controls: throttle anywhere, surfaces up to (and sometimes past) their limits.
fn controls(rng: &mut Rng) -> [f64; 4] {
    [
        rng.between(0.0, 1.0),
        rng.between(-30.0, 30.0),
        rng.between(-25.0, 25.0),
        rng.between(-35.0, 35.0),
    ]
}

/// Random controls near a trim `u0` (held a while, so the flights stay in the air): the
/// throttle anywhere, the surfaces a few degrees off their trim.
fn near(rng: &mut Rng, u0: &[f64; 4]) -> [f64; 4] {
    [
        rng.between(0.0, 1.0),
        u0[1] + rng.between(-2.0, 2.0),
        u0[2] + rng.between(-3.0, 3.0),
        u0[3] + rng.between(-3.0, 3.0),
    ]
}

fn bits<const N: usize>(v: &[f64; N]) -> [u64; N] {
    v.map(f64::to_bits)
}

#[test]
fn every_level_flies_each_aircraft_exactly_as_its_own_step() {
    let f = cpu_features();
    eprintln!("CPU: detected {}, flags {:?}", f.detected, f.flags);
    let (n, steps, dt) = (37, 1500, 0.02);
    let mut ran = Vec::new();
    for level in SimdLevel::ALL {
        if !level.is_supported() {
            eprintln!("SKIPPED: this CPU lacks {level}; its lanes were not compared");
            continue;
        }
        let mut scalar = fleet(n, 42);
        let mut batch = fleet(n, 42);
        let mut rng = Rng(7);
        let trims: Vec<[f64; 4]> = scalar.iter().map(|s| *s.controls()).collect();
        let mut u = trims.clone();
        let (mut errors, mut ended, mut in_lanes, mut with_end) = (0, 0, 0, 0);
        for k in 0..steps {
            for (i, ui) in u.iter_mut().enumerate() {
                if k % (20 + i) == 0 {
                    // Flight 3 is flown hard over: it departs and ends in the domain error.
                    *ui = if i == 3 {
                        controls(&mut rng)
                    } else {
                        near(&mut rng, &trims[i])
                    };
                }
            }
            let mut want = Vec::with_capacity(n);
            for (s, ui) in scalar.iter_mut().zip(&u) {
                s.set_controls(*ui).unwrap();
                want.push(s.step(dt));
            }
            for (s, ui) in batch.iter_mut().zip(&u) {
                s.set_controls(*ui).unwrap();
            }
            let mut got: Vec<Option<Result<StepStatus, SimError>>> = vec![None; n];
            let mut ends = vec![None; n];
            let mut refs: Vec<&mut Simulation<F16>> = batch.iter_mut().collect();
            in_lanes += step_all(&mut refs, dt, level, |i, r, end| {
                got[i] = Some(r);
                ends[i] = end;
            });
            for i in 0..n {
                let (a, b) = (&scalar[i], &batch[i]);
                let g = got[i].take().expect("every flight reported");
                assert_eq!(
                    format!("{g:?}"),
                    format!("{:?}", want[i]),
                    "{level} flight {i} step {k}"
                );
                errors += usize::from(g.is_err());
                ended += usize::from(matches!(g, Ok(StepStatus::Ended)));
                assert_eq!(
                    bits(b.state()),
                    bits(a.state()),
                    "{level} flight {i} step {k}"
                );
                assert_eq!(
                    bits(b.surfaces()),
                    bits(a.surfaces()),
                    "{level} flight {i} step {k}"
                );
                assert_eq!(b.time_s().to_bits(), a.time_s().to_bits());
                assert_eq!(b.events(), a.events(), "{level} flight {i} step {k}");
                if let Some(e) = &ends[i] {
                    let d = b.derivatives().unwrap();
                    assert_eq!(bits(&e.state_dot), bits(&d.state_dot), "{level} {i} {k}");
                    assert_eq!(bits(&e.outputs), bits(&d.outputs), "{level} {i} {k}");
                    with_end += 1;
                }
            }
        }
        eprintln!(
            "{level}: {n} flights x {steps} steps identical ({in_lanes} steps in lanes, \
             {errors} step errors, {ended} ends)"
        );
        // The lanes carried nearly all of it (not the turbulent and the RK2 flight, nor the
        // failing one, whose failures match too).
        assert!(errors > 0 && errors < n * steps / 10, "{errors} errors");
        assert!(
            in_lanes > (n - 3) * steps * 9 / 10,
            "{in_lanes} steps in lanes"
        );
        assert_eq!(
            with_end, in_lanes,
            "every lane step reports its end derivative"
        );
        ran.push(level);
    }
    assert!(ran.contains(&SimdLevel::Baseline));
}

#[test]
fn the_batch_derivative_is_the_scalar_derivative_at_every_level() {
    use acsim::sim::batch::{derivatives_all, BatchError};
    let mut rng = Rng(99);
    let ac = F16::new().with_xcg(0.3).unwrap();
    let lo = [
        100.0, -0.3, -0.3, -3.0, -1.4, -9.0, -2.0, -2.0, -2.0, -1e5, -1e5, -5000.0, 0.0,
    ];
    let hi = [
        1500.0, 0.9, 0.3, 3.0, 1.4, 9.0, 2.0, 2.0, 2.0, 1e5, 1e5, 70000.0, 100.0,
    ];
    let n = 4099;
    let xs: Vec<[f64; 13]> = (0..n)
        .map(|_| core::array::from_fn(|k| rng.between(lo[k], hi[k])))
        .collect();
    let us: Vec<[f64; 4]> = (0..n).map(|_| controls(&mut rng)).collect();
    for level in SimdLevel::ALL {
        if !level.is_supported() {
            eprintln!("SKIPPED: this CPU lacks {level}; its lanes were not compared");
            continue;
        }
        let mut out = vec![([0.0; 13], [0.0; 6]); n];
        derivatives_all(&ac, &xs, &us, level, &mut out).unwrap();
        for i in 0..n {
            let d = ac.derivatives(&xs[i], &us[i]).unwrap();
            assert_eq!(bits(&out[i].0), bits(&d.state_dot), "{level} row {i}");
            assert_eq!(bits(&out[i].1), bits(&d.outputs), "{level} row {i}");
        }
        // A row outside the domain is the scalar's error, with its row.
        let mut bad = xs.clone();
        bad[1234][4] = 2.0; // θ beyond 90°
        let e = derivatives_all(&ac, &bad, &us, level, &mut out).unwrap_err();
        let want = ac.derivatives(&bad[1234], &us[1234]).unwrap_err();
        assert_eq!(
            e,
            BatchError::Model {
                row: 1234,
                source: want
            }
        );
        let e = derivatives_all(&ac, &xs, &us[1..], level, &mut out).unwrap_err();
        assert!(
            matches!(
                e,
                BatchError::Length {
                    what: "controls",
                    ..
                }
            ),
            "{e}"
        );
    }
}
