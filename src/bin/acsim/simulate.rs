//! `acsim simulate`: fly the aircraft, optionally following a control schedule, and write
//! the trajectory as CSV.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use acsim::flat_quaternion::FlatQuaternion;
use acsim::round_earth::RoundEarth;
use acsim::schedule::ControlSchedule;
use acsim::turbulence::{Dryden, Severity};
use acsim::{
    Aircraft, EnvelopePolicy, Integrator, SimConfig, Simulation, StateVector, Trajectory, F16,
};
use clap::{Args, ValueEnum};

use crate::choice::{parse_vector, AircraftArgs, WithAircraft};
use crate::error::CliError;
use crate::trim_cmd::TrimConditionArgs;

/// Integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// Forward Euler.
    Euler,
    /// Heun (2nd order).
    Rk2,
    /// Classical Runge-Kutta (4th order).
    Rk4,
    /// Adaptive Dormand-Prince 5(4).
    Rk45,
}

/// Envelope-exit policy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EnvelopeArg {
    /// Report and keep flying.
    Report,
    /// Report and end the flight.
    Stop,
}

/// Equations of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EarthArg {
    /// The book's flat, non-rotating Earth.
    Flat,
    /// The round, rotating WGS-84 Earth with J2 gravity (F-16; quaternion attitude).
    Round,
}

/// Attitude representation on the flat Earth.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AttitudeArg {
    /// The book's Euler angles (singular at θ = ±90°).
    Euler,
    /// A quaternion (all attitudes; Euler angles become outputs). F-16 only.
    Quaternion,
}

/// Turbulence severity (MIL-F-8785C Dryden).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TurbulenceArg {
    /// Calm air.
    None,
    /// Light (W20 = 15 kt; 1e-2 exceedance aloft).
    Light,
    /// Moderate (W20 = 30 kt; 1e-3).
    Moderate,
    /// Severe (W20 = 45 kt; 1e-5).
    Severe,
}

/// Fly a time simulation and write the trajectory.
#[derive(Debug, Clone, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// Initial state, comma-separated, in the aircraft's state order (default: trim at the
    /// condition given by --vt-fps, --alt-ft, ...).
    #[arg(long, allow_hyphen_values = true)]
    pub state: Option<String>,
    /// Initial controls, comma-separated (default: the trim's).
    #[arg(long, allow_hyphen_values = true)]
    pub controls: Option<String>,
    #[command(flatten)]
    pub condition: TrimConditionArgs,
    /// Flight duration, s.
    #[arg(long, default_value_t = 10.0, allow_hyphen_values = true)]
    pub duration_s: f64,
    /// Step (and output) interval, s.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    pub dt_s: f64,
    /// Largest internal integration step, s (default: dt).
    #[arg(long, allow_hyphen_values = true)]
    pub max_step_s: Option<f64>,
    /// Integration method.
    #[arg(long, value_enum, default_value = "rk4")]
    pub integrator: IntegratorArg,
    /// Relative tolerance for rk45.
    #[arg(long, default_value_t = 1e-8, allow_hyphen_values = true)]
    pub rtol: f64,
    /// Absolute tolerance for rk45.
    #[arg(long, default_value_t = 1e-10, allow_hyphen_values = true)]
    pub atol: f64,
    /// Control schedule: CSV with header `t_s,<control names>`, zero-order hold.
    #[arg(long, value_name = "CSV")]
    pub schedule: Option<PathBuf>,
    /// The schedule holds increments added to the initial (e.g. trimmed) controls.
    #[arg(long, requires = "schedule")]
    pub schedule_relative: bool,
    /// What to do on leaving the data envelope.
    #[arg(long, value_enum, default_value = "report")]
    pub envelope: EnvelopeArg,
    /// Ground elevation, ft: the flight ends below it.
    #[arg(long, default_value_t = acsim::simulation::DEFAULT_GROUND_ALT_FT, allow_hyphen_values = true)]
    pub ground_alt_ft: f64,
    /// Write the trajectory to this CSV file.
    #[arg(long, value_name = "CSV")]
    pub out: Option<PathBuf>,
    /// Save the flight as a rerun recording (`.rrd`; open with `rerun FILE`).
    #[arg(long, value_name = "RRD")]
    pub rrd: Option<PathBuf>,
    /// Stream the flight to a running rerun viewer (default URL: the viewer's own default).
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = "")]
    pub connect: Option<String>,
    /// Equations of motion: the book's flat Earth or the round, rotating Earth. With
    /// `round`, --state is still given in the 13-state flat form and placed at
    /// --lat-deg/--lon-deg.
    #[arg(long, value_enum, default_value = "flat")]
    pub earth: EarthArg,
    /// Attitude representation on the flat Earth.
    #[arg(long, value_enum, default_value = "euler")]
    pub attitude: AttitudeArg,
    /// Geodetic latitude of the start, deg (round Earth).
    #[arg(long, default_value_t = 45.0, allow_hyphen_values = true)]
    pub lat_deg: f64,
    /// Longitude of the start, deg (round Earth).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub lon_deg: f64,
    /// Fly through the book's F-16 surface actuators (first-order lag 1/20.2 s; elevator
    /// ±25° 60°/s, aileron ±21.5° 80°/s, rudder ±30° 120°/s). The controls become commands;
    /// the CSV gains `surface_*` columns.
    #[arg(long)]
    pub actuators: bool,
    /// Dryden turbulence (MIL-F-8785C).
    #[arg(long, value_enum, default_value = "none")]
    pub turbulence: TurbulenceArg,
    /// Seed of the turbulence (same seed, same gusts).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// No progress line.
    #[arg(long)]
    pub quiet: bool,
}

/// `simulate` with a flat-Earth quaternion or round-Earth F-16: trim (or take --state) in
/// the book's flat form, convert, fly.
pub fn run_variant(args: &SimulateArgs) -> Result<String, CliError> {
    let f16 = match args.aircraft.build()? {
        crate::choice::AnyAircraft::F16(f) => *f,
        crate::choice::AnyAircraft::Transport(_) => {
            let flag = if args.earth == EarthArg::Round {
                "--earth"
            } else {
                "--attitude"
            };
            return Err(CliError::usage(
                flag,
                "the transport has longitudinal equations only; use --aircraft f16",
            ));
        }
    };
    let (x0, u0, start) = args.initial(&f16)?;
    match args.earth {
        EarthArg::Round => {
            let round = RoundEarth::new(f16);
            let x = round
                .state_from_flat(&x0, args.lat_deg, args.lon_deg, 0.0)
                .map_err(|e| CliError::usage("--lat-deg/--lon-deg", e.to_string()))?;
            let start = format!(
                "{start}, placed at {} deg N, {} deg E on the round Earth",
                args.lat_deg, args.lon_deg
            );
            args.fly(round, x, u0, start)
        }
        EarthArg::Flat => {
            let x = FlatQuaternion::<F16>::from_euler_state(&x0);
            args.fly(FlatQuaternion::new(f16), x, u0, start)
        }
    }
}

fn positive(arg: &str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(CliError::usage(
            arg,
            format!("must be a positive finite number, got {v}"),
        ))
    }
}

impl WithAircraft for &SimulateArgs {
    type Output = String;

    fn run<A: acsim::Trim>(self, a: A) -> Result<String, CliError> {
        let (x0, u0, start) = self.initial(&a)?;
        self.fly(a, x0, u0, start)
    }
}

impl SimulateArgs {
    /// The initial state and controls: --state/--controls, or a trim.
    fn initial<A: acsim::Trim>(&self, a: &A) -> Result<(A::State, A::Controls, String), CliError> {
        let (x0, mut u0, mut start) = match &self.state {
            Some(s) => (
                parse_vector("--state", s, a.state_info())?,
                A::Controls::zeros(),
                String::from("given state"),
            ),
            None => {
                let p = self.condition.trim(a)?;
                let what = format!(
                    "{} trim at {} ft/s, {} ft (residual {:.1e})",
                    p.target.kind.name(),
                    p.target.vt_fps,
                    p.target.alt_ft,
                    p.residual
                );
                (p.state, p.controls, what)
            }
        };
        match &self.controls {
            Some(c) => u0 = parse_vector("--controls", c, a.control_info())?,
            None if self.state.is_some() => {
                return Err(CliError::usage("--controls", "required with --state"));
            }
            None => {}
        }
        if self.state.is_none() && self.controls.is_some() {
            start += " with the given controls";
        }
        Ok((x0, u0, start))
    }

    /// Fly `a` from `(x0, u0)` and report.
    fn fly<A: Aircraft>(
        &self,
        a: A,
        x0: A::State,
        u0: A::Controls,
        start: String,
    ) -> Result<String, CliError> {
        let dt = positive("--dt-s", self.dt_s)?;
        let duration = positive("--duration-s", self.duration_s)?;
        let max_step = positive("--max-step-s", self.max_step_s.unwrap_or(dt))?;
        let integrator = match self.integrator {
            IntegratorArg::Euler => Integrator::Euler,
            IntegratorArg::Rk2 => Integrator::Rk2,
            IntegratorArg::Rk4 => Integrator::Rk4,
            IntegratorArg::Rk45 => Integrator::Rk45 {
                rtol: positive("--rtol", self.rtol)?,
                atol: positive("--atol", self.atol)?,
            },
        };
        let schedule = match &self.schedule {
            None => None,
            Some(p) => {
                let text = std::fs::read_to_string(p).map_err(|e| {
                    CliError::usage("--schedule", format!("cannot read {}: {e}", p.display()))
                })?;
                Some(
                    ControlSchedule::parse_csv(&text, a.control_info())
                        .map_err(|e| CliError::usage("--schedule", e.to_string()))?,
                )
            }
        };
        // Open the output before flying so a bad path fails fast.
        let out_file = match &self.out {
            None => None,
            Some(p) => Some(std::fs::File::create(p).map_err(|e| {
                CliError::usage("--out", format!("cannot create {}: {e}", p.display()))
            })?),
        };
        let config = SimConfig {
            integrator,
            max_step_s: max_step,
            envelope_policy: match self.envelope {
                EnvelopeArg::Report => EnvelopePolicy::Report,
                EnvelopeArg::Stop => EnvelopePolicy::Stop,
            },
            ground_alt_ft: Some(self.ground_alt_ft),
        };
        let mut sim = Simulation::new(a.clone(), x0, u0, 0.0, config)
            .map_err(|e| CliError::usage("--state/--controls", e.to_string()))?;
        if self.actuators {
            if a.name() != "f16" {
                return Err(CliError::usage(
                    "--actuators",
                    "the book's actuator data are for the F-16",
                ));
            }
            sim.set_actuators(acsim::actuator::f16_actuators())
                .map_err(|e| CliError::usage("--actuators", e.to_string()))?;
        }
        if self.turbulence != TurbulenceArg::None {
            let severity = match self.turbulence {
                TurbulenceArg::Light => Severity::Light,
                TurbulenceArg::Moderate => Severity::Moderate,
                _ => Severity::Severe,
            };
            let span = a.gust_span_ft().ok_or_else(|| {
                CliError::usage(
                    "--turbulence",
                    format!("the {} model does not take gusts", a.name()),
                )
            })?;
            let d = Dryden::new(severity, span, self.seed)
                .map_err(|e| CliError::usage("--turbulence", e.to_string()))?;
            sim.set_turbulence(Some(d))
                .map_err(|e| CliError::usage("--turbulence", e.to_string()))?;
        }
        let mut traj = Trajectory::new(&a);
        let started = Instant::now();
        let mut last_report = started;
        let quiet = self.quiet;
        let relative = self.schedule_relative;
        let mut record_err = None;
        let result = sim.run(
            duration,
            dt,
            |t, _| {
                let mut u = u0;
                match &schedule {
                    Some(s) if relative => s.apply_relative(t, u.as_mut_slice()),
                    Some(s) => s.apply(t, u.as_mut_slice()),
                    None => {}
                }
                u
            },
            |s| {
                if let Err(e) = traj.record(s) {
                    record_err.get_or_insert(e);
                }
                if !quiet && last_report.elapsed() > Duration::from_millis(500) {
                    last_report = Instant::now();
                    eprintln!(
                        "simulate: t = {:.2} / {:.2} s ({:.0} %)",
                        s.time_s(),
                        duration,
                        100.0 * s.time_s() / duration
                    );
                }
            },
        );
        let wall = started.elapsed();
        // Whatever happened, keep what was flown.
        if let (Some(f), Some(p)) = (out_file, &self.out) {
            traj.write_csv(std::io::BufWriter::new(f))
                .map_err(|e| CliError::Runtime(format!("--out: writing {}: {e}", p.display())))?;
        }
        let recorded = crate::record::write(&traj, self.rrd.as_deref(), self.connect.as_deref())?;
        if let Some(e) = record_err {
            return Err(CliError::Runtime(format!("recording outputs: {e}")));
        }
        let steps = result.map_err(|e| CliError::Runtime(format!("simulation stopped: {e}")))?;
        Ok(format!(
            "start: {start}\n{}{recorded}",
            summary(&sim, &traj, steps, dt, integrator, wall, self.out.as_ref())
        ))
    }
}

fn summary<A: Aircraft>(
    sim: &Simulation<A>,
    traj: &Trajectory,
    steps: u64,
    dt: f64,
    integrator: Integrator,
    wall: Duration,
    out: Option<&PathBuf>,
) -> String {
    let mut s = format!(
        "flew {:.3} s of {} ({} steps of {} s, {}) in {:.3} s wall\n",
        sim.time_s() - sim.t0_s(),
        sim.aircraft().name(),
        steps,
        dt,
        integrator.name(),
        wall.as_secs_f64()
    );
    let x = sim.state().as_slice();
    let finals: Vec<String> = sim
        .aircraft()
        .state_info()
        .iter()
        .zip(x)
        .map(|(v, xi)| format!("{} = {:.4}", v.name, xi))
        .collect();
    s += &format!("final: {}\n", finals.join(", "));
    for e in sim.events() {
        s += &format!("event: {e}\n");
    }
    if let Some(end) = sim.end_event() {
        s += &format!("flight ended: {end}\n");
    }
    if let Some(p) = out {
        s += &format!("wrote {} ({} rows)\n", p.display(), traj.len());
    }
    s
}
