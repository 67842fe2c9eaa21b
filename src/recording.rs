//! rerun recordings of flights (DESIGN §8): the one recorder that the CLI, the FMU and the
//! Python package share.
//!
//! A recording has a `sim_time` timeline (a duration, in seconds from zero) and:
//! - `plots/<name>`: a [`Scalars`] time series for every state, control and output, named from
//!   the aircraft's variable tables. Angles are shown in degrees and rates in deg/s, and the
//!   name says so (`alpha_rad` → `plots/alpha_deg`, `p_rps` → `plots/p_dps`); everything else
//!   keeps its name and unit (`plots/vt_fps`, `plots/alt_ft`, `plots/an_g`);
//! - `world/aircraft`: the pose as a [`Transform3D`], translation in metres in a local
//!   north-east-down world (`world` has [`ViewCoordinates::FRD`]: X north, Y east, Z down) and
//!   the attitude as a quaternion from the 3-2-1 Euler angles (ψ, θ, φ), body → NED;
//! - `world/aircraft/body`: a static [`Mesh3D`] of a fighter-like body in body axes
//!   (x forward, y right, z down), drawn [`RecordOptions::body_scale`] times its true size so it
//!   stays visible next to a trail kilometres long;
//! - `world/trail`: the flown path as a [`LineStrips3D`], decimated to at most
//!   [`RecordOptions::max_trail_points`] points;
//! - `events`: the simulation's events (envelope exits and re-entries, ground contact) as
//!   [`TextLog`] entries at their times;
//! - a blueprint (a default viewer layout): the 3-D view and the event log beside a grid of the
//!   key plots.
//!
//! Everything is sent column-wise with `send_columns`: a whole [`Trajectory`] at once
//! ([`log_trajectory`]), a live flight in batches ([`LiveRecorder`]); there is no per-sample
//! log call and no per-sample flush. The pose is found from variable *names*, not from the
//! aircraft type: `north_ft` (or `range_ft`), `east_ft`, `alt_ft`, `phi_rad`, `theta_rad`,
//! `psi_rad`, among the states and then the outputs (the quaternion and round-Earth models
//! give Euler angles as outputs); a missing one counts as zero, so the longitudinal
//! transport flies along north. A round-Earth flight (outputs `lat_deg`, `lon_deg`) is drawn
//! in a local north/east frame at its first sample.
//!
//! An `.rrd` file is complete (has its footer, passes `rerun rrd verify`) only once its stream
//! is finalized: [`save_trajectory`] and [`LiveRecorder::finish`] do that; a stream from
//! [`save`] is finalized when its last handle is dropped.

use std::f64::consts::PI;
use std::path::Path;
use std::time::Duration;

use re_sdk::blueprint::{
    Blueprint, ContainerLike, Grid, Horizontal, Spatial3DView, TextLogView, TimeSeriesView,
    Vertical,
};
use re_sdk::log::TimeColumn;
use re_sdk::sink::SinkFlushError;
use re_sdk::{ApplicationId, RecordingStreamBuilder, RecordingStreamError, SerializationError};
use re_sdk_types::archetypes::{
    LineStrips3D, Mesh3D, Scalars, TextLog, Transform3D, ViewCoordinates,
};
use re_sdk_types::components::{Color, Radius, TextLogLevel};
use re_sdk_types::datatypes::{Quaternion, Rgba32};

use crate::aircraft::{Aircraft, VarInfo};
use crate::error::ModelError;
use crate::simulation::{Event, EventKind, Simulation};
use crate::trajectory::Trajectory;
use crate::vector::StateVector;

pub use re_sdk::sink::MemorySinkStorage;
pub use re_sdk::RecordingStream;

/// Name of the timeline every temporal row is logged on (a duration, s).
pub const TIMELINE: &str = "sim_time";

/// Application id used when the caller has no better one.
pub const DEFAULT_APPLICATION_ID: &str = "acsim";

/// Where a running viewer listens by default (`rerun` started with no arguments).
pub const DEFAULT_CONNECT_URL: &str = re_sdk::DEFAULT_CONNECT_URL;

/// Entity of the aircraft pose.
pub const AIRCRAFT_ENTITY: &str = "world/aircraft";
/// Entity of the body shape (a child of the pose).
pub const BODY_ENTITY: &str = "world/aircraft/body";
/// Entity of the flown path.
pub const TRAIL_ENTITY: &str = "world/trail";
/// Entity of the text log of events.
pub const EVENTS_ENTITY: &str = "events";
/// Entity of the world frame (carries the view coordinates).
pub const WORLD_ENTITY: &str = "world";
/// Parent of the time-series entities.
pub const PLOTS_ENTITY: &str = "plots";

/// Feet to metres (exact, by definition of the international foot).
pub const M_PER_FT: f64 = 0.3048;

/// How long [`LiveRecorder::finish`] and [`save_trajectory`] wait for the sink to drain.
const FLUSH_TIMEOUT: Duration = Duration::from_secs(60);

/// Why a recording failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RecordingError {
    /// The rerun stream could not be created or rejected data (bad URL, file not writable,
    /// inconsistent columns).
    #[error("rerun recording stream: {0}")]
    Stream(#[from] Box<RecordingStreamError>),
    /// rerun could not serialize a component.
    #[error("serializing `{entity}` for rerun: {source}")]
    Serialization {
        /// Entity being logged.
        entity: String,
        /// The serializer's error.
        #[source]
        source: Box<SerializationError>,
    },
    /// No viewer or server answered at the URL.
    #[error("no rerun viewer reachable at {url}: {source} (start one with `rerun`)")]
    Connect {
        /// The URL tried.
        url: String,
        /// The sink's report.
        #[source]
        source: SinkFlushError,
    },
    /// The sink did not take the data (e.g. the viewer went away), or not in time.
    #[error("flushing the rerun recording: {0}")]
    Flush(#[from] SinkFlushError),
    /// A sample or trajectory has the wrong number of values.
    #[error("{what}: expected {expected} values, got {got}")]
    Shape {
        /// Which data (`states`, `controls`, `outputs`, or a trajectory column group).
        what: &'static str,
        /// Number of values expected.
        expected: usize,
        /// Number of values given.
        got: usize,
    },
    /// A sample time is NaN or infinite.
    #[error("sample {index}: time t_s = {t_s} is not finite")]
    NonFiniteTime {
        /// Index of the sample.
        index: usize,
        /// The offending time, s.
        t_s: f64,
    },
    /// The application id is empty.
    #[error("the rerun application id must not be empty")]
    EmptyApplicationId,
    /// The model could not be evaluated for the outputs of a live sample.
    #[error("evaluating outputs for the recording: {0}")]
    Model(#[from] ModelError),
}

impl From<RecordingStreamError> for RecordingError {
    fn from(e: RecordingStreamError) -> Self {
        RecordingError::Stream(Box::new(e))
    }
}

fn ser_err(entity: &str) -> impl FnOnce(SerializationError) -> RecordingError + '_ {
    move |e| RecordingError::Serialization {
        entity: entity.to_owned(),
        source: Box::new(e),
    }
}

/// Presentation settings of a recording.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordOptions {
    /// Factor by which the body shape is drawn larger than the aircraft (1 = true size,
    /// ≈ 15 m long). The pose (translation) is always true.
    pub body_scale: f32,
    /// Most points in the trail line strip (≥ 2); longer flights are decimated evenly, always
    /// keeping the first and the latest point.
    pub max_trail_points: usize,
    /// Send the default viewer layout (see [`default_blueprint`]) with the recording.
    pub blueprint: bool,
}

impl Default for RecordOptions {
    fn default() -> Self {
        RecordOptions {
            body_scale: 20.0,
            max_trail_points: 2000,
            blueprint: true,
        }
    }
}

/// The plotted name of a variable and the factor from its own unit to the plotted one:
/// `*_rad` → `*_deg` (× 180/π), `*_rps` → `*_dps` (× 180/π), anything else unchanged (× 1).
pub fn plot_name(var_name: &str) -> (String, f64) {
    if let Some(stem) = var_name.strip_suffix("_rad") {
        (format!("{stem}_deg"), 180.0 / PI)
    } else if let Some(stem) = var_name.strip_suffix("_rps") {
        (format!("{stem}_dps"), 180.0 / PI)
    } else {
        (var_name.to_owned(), 1.0)
    }
}

/// The entity path of a variable's time series, e.g. `plots/alpha_deg` for `alpha_rad`.
pub fn plot_path(var_name: &str) -> String {
    format!("{PLOTS_ENTITY}/{}", plot_name(var_name).0)
}

/// The attitude quaternion `[x, y, z, w]` that rotates body axes into NED axes, from the
/// 3-2-1 Euler angles ψ (yaw), θ (pitch), φ (roll), rad: q = q_z(ψ) · q_y(θ) · q_x(φ), the
/// usual aerospace half-angle formula. Its rotation matrix is the body-to-NED direction-cosine
/// matrix (the transpose of the NED-to-body matrix of the flat-Earth equations).
pub fn attitude_quaternion(phi_rad: f64, theta_rad: f64, psi_rad: f64) -> [f64; 4] {
    let (sf, cf) = (0.5 * phi_rad).sin_cos();
    let (st, ct) = (0.5 * theta_rad).sin_cos();
    let (sp, cp) = (0.5 * psi_rad).sin_cos();
    [
        sf * ct * cp - cf * st * sp,
        cf * st * cp + sf * ct * sp,
        cf * ct * sp - sf * st * cp,
        cf * ct * cp + sf * st * sp,
    ]
}

/// Where a variable lives in a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Group {
    State,
    Control,
    Output,
}

/// One time series: its entity, the variable it comes from and the unit factor.
#[derive(Debug, Clone)]
struct Plot {
    path: String,
    group: Group,
    index: usize,
    scale: f64,
}

/// Where a pose variable lives: a state or an output (quaternion and round-Earth models
/// give Euler angles, height and latitude/longitude as outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Src {
    State(usize),
    Output(usize),
}

impl Src {
    fn get(self, x: &[f64], y: &[f64]) -> f64 {
        match self {
            Src::State(i) => x[i],
            Src::Output(i) => y[i],
        }
    }
}

/// Feet per degree of latitude/longitude on a sphere of the WGS-84 equatorial radius: the
/// local picture of a round-Earth flight (positions relative to its first sample).
const FT_PER_DEG: f64 = crate::geodesy::EQUATORIAL_RADIUS_FT * core::f64::consts::PI / 180.0;

/// The pose variables that exist, found by name among the states, then the outputs.
#[derive(Debug, Clone, Copy, Default)]
struct PoseIndex {
    north: Option<Src>,
    east: Option<Src>,
    alt: Option<Src>,
    phi: Option<Src>,
    theta: Option<Src>,
    psi: Option<Src>,
    /// Round Earth: latitude and longitude (deg), drawn relative to `origin_deg`.
    lat_lon: Option<(Src, Src)>,
    origin_deg: (f64, f64),
}

impl PoseIndex {
    fn from_layout(states: &[VarInfo], outputs: &[VarInfo]) -> Option<PoseIndex> {
        let find = |name: &str| {
            states
                .iter()
                .position(|v| v.name == name)
                .map(Src::State)
                .or_else(|| outputs.iter().position(|v| v.name == name).map(Src::Output))
        };
        let p = PoseIndex {
            north: find("north_ft").or_else(|| find("range_ft")),
            east: find("east_ft"),
            alt: find("alt_ft"),
            phi: find("phi_rad"),
            theta: find("theta_rad"),
            psi: find("psi_rad"),
            lat_lon: find("lat_deg").zip(find("lon_deg")),
            origin_deg: (0.0, 0.0),
        };
        let any = [p.north, p.east, p.alt, p.phi, p.theta, p.psi]
            .iter()
            .any(Option::is_some);
        any.then_some(p)
    }

    /// The same index with the round-Earth origin at sample `(x, y)`.
    fn anchored(mut self, x: &[f64], y: &[f64]) -> PoseIndex {
        if let Some((lat, lon)) = self.lat_lon {
            self.origin_deg = (lat.get(x, y), lon.get(x, y));
        }
        self
    }

    /// Position in metres, NED (down = −altitude).
    fn position_m(&self, x: &[f64], y: &[f64]) -> [f32; 3] {
        let get = |s: Option<Src>| s.map_or(0.0, |s| s.get(x, y));
        let (north, east) = match (self.north, self.lat_lon) {
            (None, Some((lat, lon))) => {
                let (lat0, lon0) = self.origin_deg;
                (
                    (lat.get(x, y) - lat0) * FT_PER_DEG,
                    (lon.get(x, y) - lon0) * FT_PER_DEG * lat0.to_radians().cos(),
                )
            }
            _ => (get(self.north), get(self.east)),
        };
        [
            (north * M_PER_FT) as f32,
            (east * M_PER_FT) as f32,
            (-get(self.alt) * M_PER_FT) as f32,
        ]
    }

    fn quaternion(&self, x: &[f64], y: &[f64]) -> [f32; 4] {
        let get = |s: Option<Src>| s.map_or(0.0, |s| s.get(x, y));
        attitude_quaternion(get(self.phi), get(self.theta), get(self.psi)).map(|c| c as f32)
    }
}

/// How the variables of one aircraft map to entities.
#[derive(Debug, Clone)]
struct Layout {
    n_states: usize,
    n_controls: usize,
    n_outputs: usize,
    plots: Vec<Plot>,
    pose: Option<PoseIndex>,
}

impl Layout {
    fn new(states: &[VarInfo], controls: &[VarInfo], outputs: &[VarInfo]) -> Layout {
        let mut plots = Vec::new();
        for (group, info) in [
            (Group::State, states),
            (Group::Control, controls),
            (Group::Output, outputs),
        ] {
            for (index, v) in info.iter().enumerate() {
                let (name, scale) = plot_name(v.name);
                plots.push(Plot {
                    path: format!("{PLOTS_ENTITY}/{name}"),
                    group,
                    index,
                    scale,
                });
            }
        }
        Layout {
            n_states: states.len(),
            n_controls: controls.len(),
            n_outputs: outputs.len(),
            plots,
            pose: PoseIndex::from_layout(states, outputs),
        }
    }

    fn has_plot(&self, path: &str) -> bool {
        self.plots.iter().any(|p| p.path == path)
    }

    /// Check row-major sample blocks of `n` samples against this layout.
    fn check_rows(
        &self,
        n: usize,
        states: &[f64],
        controls: &[f64],
        outputs: &[f64],
    ) -> Result<(), RecordingError> {
        for (what, data, width) in [
            ("states", states, self.n_states),
            ("controls", controls, self.n_controls),
            ("outputs", outputs, self.n_outputs),
        ] {
            if data.len() != n * width {
                return Err(RecordingError::Shape {
                    what,
                    expected: n * width,
                    got: data.len(),
                });
            }
        }
        Ok(())
    }

    /// Send `t.len()` samples (row-major blocks, already checked) as columns.
    fn send_rows(
        &self,
        rec: &RecordingStream,
        t: &[f64],
        states: &[f64],
        controls: &[f64],
        outputs: &[f64],
    ) -> Result<(), RecordingError> {
        let n = t.len();
        if n == 0 {
            return Ok(());
        }
        let time = TimeColumn::new_duration_secs(TIMELINE, t.iter().copied());
        for plot in &self.plots {
            let (data, width) = match plot.group {
                Group::State => (states, self.n_states),
                Group::Control => (controls, self.n_controls),
                Group::Output => (outputs, self.n_outputs),
            };
            let values = (0..n).map(|k| data[k * width + plot.index] * plot.scale);
            let columns = Scalars::new(values)
                .columns_of_unit_batches()
                .map_err(ser_err(&plot.path))?;
            rec.send_columns(plot.path.as_str(), [time.clone()], columns)?;
        }
        if let Some(pose) = &self.pose {
            let rows = (0..n).map(|k| {
                (
                    &states[k * self.n_states..(k + 1) * self.n_states],
                    &outputs[k * self.n_outputs..(k + 1) * self.n_outputs],
                )
            });
            let translations: Vec<[f32; 3]> =
                rows.clone().map(|(x, y)| pose.position_m(x, y)).collect();
            let quaternions = rows.map(|(x, y)| Quaternion::from_xyzw(pose.quaternion(x, y)));
            let columns = Transform3D::update_fields()
                .with_many_translation(translations)
                .with_many_quaternion(quaternions)
                .columns_of_unit_batches()
                .map_err(ser_err(AIRCRAFT_ENTITY))?;
            rec.send_columns(AIRCRAFT_ENTITY, [time], columns)?;
        }
        Ok(())
    }
}

/// Check that every time is finite.
fn check_times(t: &[f64], offset: usize) -> Result<(), RecordingError> {
    match t.iter().position(|t| !t.is_finite()) {
        Some(i) => Err(RecordingError::NonFiniteTime {
            index: offset + i,
            t_s: t[i],
        }),
        None => Ok(()),
    }
}

/// Severity shown for an event in the viewer's log.
fn event_level(kind: &EventKind) -> &'static str {
    match kind {
        EventKind::EnvelopeExit { .. } => TextLogLevel::WARN,
        EventKind::EnvelopeReentry { .. } => TextLogLevel::INFO,
        EventKind::GroundContact { .. } => TextLogLevel::ERROR,
    }
}

/// Send events as text-log rows at their times.
fn send_events(rec: &RecordingStream, events: &[Event]) -> Result<(), RecordingError> {
    if events.is_empty() {
        return Ok(());
    }
    if let Some(i) = events.iter().position(|e| !e.t_s.is_finite()) {
        return Err(RecordingError::NonFiniteTime {
            index: i,
            t_s: events[i].t_s,
        });
    }
    let time = TimeColumn::new_duration_secs(TIMELINE, events.iter().map(|e| e.t_s));
    let columns = TextLog::update_fields()
        .with_many_text(events.iter().map(|e| e.to_string()))
        .with_many_level(events.iter().map(|e| event_level(&e.kind)))
        .columns_of_unit_batches()
        .map_err(ser_err(EVENTS_ENTITY))?;
    rec.send_columns(EVENTS_ENTITY, [time], columns)?;
    Ok(())
}

/// Evenly decimated flown path: keeps every `stride`-th position, doubling the stride
/// whenever the kept points exceed the limit, plus the latest position.
#[derive(Debug, Clone)]
struct Trail {
    kept: Vec<[f32; 3]>,
    latest: Option<[f32; 3]>,
    stride: usize,
    seen: usize,
    max_points: usize,
}

impl Trail {
    fn new(max_points: usize) -> Trail {
        Trail {
            kept: Vec::new(),
            latest: None,
            stride: 1,
            seen: 0,
            max_points: max_points.max(2),
        }
    }

    fn push(&mut self, p: [f32; 3]) {
        if self.seen % self.stride == 0 {
            self.kept.push(p);
            // With stride 1 the latest point is always kept; otherwise leave it a place.
            let max_kept = if self.stride == 1 {
                self.max_points
            } else {
                self.max_points - 1
            };
            if self.kept.len() > max_kept {
                self.kept = self.kept.iter().copied().step_by(2).collect();
                self.stride *= 2;
            }
        }
        self.seen += 1;
        self.latest = Some(p);
    }

    /// The path: the kept points and, if it was not kept, the latest one.
    fn points(&self) -> Vec<[f32; 3]> {
        let mut pts = self.kept.clone();
        let last_kept = self.seen > 0 && (self.seen - 1) % self.stride == 0;
        if let (Some(p), false) = (self.latest, last_kept) {
            pts.push(p);
        }
        pts
    }
}

/// Log the trail, temporal at `t_s`, or static when `t_s` is `None`.
fn send_trail(
    rec: &RecordingStream,
    trail: &Trail,
    t_s: Option<f64>,
) -> Result<(), RecordingError> {
    let pts = trail.points();
    if pts.is_empty() {
        return Ok(());
    }
    let strips = LineStrips3D::new([pts])
        .with_radii([Radius::new_ui_points(1.5)])
        .with_colors([Color::from_rgb(255, 170, 0)]);
    match t_s {
        None => rec.log_static(TRAIL_ENTITY, &strips)?,
        Some(t) => {
            let time = TimeColumn::new_duration_secs(TIMELINE, [t]);
            let columns = strips
                .columns_of_unit_batches()
                .map_err(ser_err(TRAIL_ENTITY))?;
            rec.send_columns(TRAIL_ENTITY, [time], columns)?;
        }
    }
    Ok(())
}

/// Triangles of a simple fighter-like body in body axes (x forward, y right, z down), metres,
/// true size ≈ an F-16 (15 m long, 9.5 m span): a diamond-section fuselage, a cropped-delta
/// wing, horizontal tail and fin. Flat parts are single-sided triangles; rerun draws both
/// faces.
fn body_triangles() -> Vec<[[f32; 3]; 3]> {
    let mut tris = Vec::new();
    // Fuselage: nose tip, two diamond sections, tail tip.
    let nose = [7.5, 0.0, 0.0];
    let tail = [-7.5, 0.0, -0.3];
    let section =
        |x: f32, r: f32, z0: f32| [[x, 0.0, z0 - r], [x, r, z0], [x, 0.0, z0 + r], [x, -r, z0]];
    let front = section(3.5, 0.7, 0.0);
    let back = section(-5.0, 0.6, -0.1);
    for i in 0..4 {
        let j = (i + 1) % 4;
        tris.push([nose, front[i], front[j]]);
        tris.push([front[i], back[i], back[j]]);
        tris.push([front[i], back[j], front[j]]);
        tris.push([back[i], tail, back[j]]);
    }
    // Wing (each side a quad: root LE, tip LE, tip TE, root TE).
    for s in [1.0f32, -1.0] {
        let (rle, tle, tte, rte) = (
            [1.5, 0.0, 0.0],
            [-2.8, 4.7 * s, 0.0],
            [-3.9, 4.7 * s, 0.0],
            [-4.2, 0.0, 0.0],
        );
        tris.push([rle, tle, tte]);
        tris.push([rle, tte, rte]);
        // Horizontal tail.
        let (rle, tle, tte, rte) = (
            [-5.2, 0.0, 0.0],
            [-6.9, 2.8 * s, 0.0],
            [-7.6, 2.8 * s, 0.0],
            [-7.6, 0.0, 0.0],
        );
        tris.push([rle, tle, tte]);
        tris.push([rle, tte, rte]);
    }
    // Fin (up is −z).
    let (rle, tle, tte, rte) = (
        [-4.3, 0.0, -0.6],
        [-6.6, 0.0, -3.4],
        [-7.4, 0.0, -3.4],
        [-7.5, 0.0, -0.6],
    );
    tris.push([rle, tle, tte]);
    tris.push([rle, tte, rte]);
    tris
}

/// The body mesh, scaled by `scale`, with per-face normals.
fn body_mesh(scale: f32) -> Mesh3D {
    let tris = body_triangles();
    let mut positions = Vec::with_capacity(3 * tris.len());
    let mut normals = Vec::with_capacity(3 * tris.len());
    for [a, b, c] in &tris {
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2])
            .sqrt()
            .max(f32::MIN_POSITIVE);
        for p in [a, b, c] {
            positions.push(p.map(|c| c * scale));
            normals.push(n.map(|c| c / len));
        }
    }
    let indices: Vec<[u32; 3]> = (0..tris.len() as u32)
        .map(|i| [3 * i, 3 * i + 1, 3 * i + 2])
        .collect();
    Mesh3D::new(positions)
        .with_vertex_normals(normals)
        .with_triangle_indices(indices)
        .with_albedo_factor(Rgba32::from_rgb(160, 170, 185))
}

/// The default layout: the 3-D view over the event log on the left, a grid of the key
/// plots (those present among the variables) on the right.
pub fn default_blueprint(
    states: &[VarInfo],
    controls: &[VarInfo],
    outputs: &[VarInfo],
) -> Blueprint {
    blueprint_for(&Layout::new(states, controls, outputs))
}

fn blueprint_for(layout: &Layout) -> Blueprint {
    const GROUPS: [(&str, &[&str]); 8] = [
        ("airspeed (ft/s)", &["vt_fps"]),
        ("altitude (ft)", &["alt_ft"]),
        ("α, β (deg)", &["alpha_deg", "beta_deg"]),
        ("load factor (g)", &["an_g", "alat_g"]),
        ("Euler angles (deg)", &["phi_deg", "theta_deg", "psi_deg"]),
        ("body rates (deg/s)", &["p_dps", "q_dps", "r_dps"]),
        ("throttle (0..1)", &["throttle"]),
        (
            "surfaces (deg)",
            &["elevator_deg", "aileron_deg", "rudder_deg"],
        ),
    ];
    let plots: Vec<ContainerLike> = GROUPS
        .iter()
        .filter_map(|(title, names)| {
            let paths: Vec<String> = names
                .iter()
                .map(|n| format!("{PLOTS_ENTITY}/{n}"))
                .filter(|p| layout.has_plot(p))
                .map(|p| format!("/{p}"))
                .collect();
            (!paths.is_empty()).then(|| {
                TimeSeriesView::new(*title)
                    .with_origin(format!("/{PLOTS_ENTITY}"))
                    .with_contents(paths)
                    .into()
            })
        })
        .collect();
    let left = Vertical::new([
        Spatial3DView::new("flight")
            .with_origin(format!("/{WORLD_ENTITY}"))
            .into(),
        TextLogView::new("events")
            .with_origin(format!("/{EVENTS_ENTITY}"))
            .into(),
    ])
    .with_row_shares([4.0, 1.0]);
    Blueprint::new(
        Horizontal::new([left.into(), Grid::new(plots).with_grid_columns(2).into()])
            .with_column_shares([1.0, 1.0]),
    )
}

/// Static parts of the scene: NED view coordinates, the body shape, and the blueprint.
fn send_scene(
    rec: &RecordingStream,
    layout: &Layout,
    opts: &RecordOptions,
) -> Result<(), RecordingError> {
    rec.log_static(WORLD_ENTITY, &ViewCoordinates::FRD())?;
    if layout.pose.is_some() {
        rec.log_static(BODY_ENTITY, &body_mesh(opts.body_scale))?;
    }
    if opts.blueprint {
        blueprint_for(layout).send(
            rec,
            re_sdk::blueprint::BlueprintActivation {
                make_active: true,
                make_default: true,
            },
        )?;
    }
    Ok(())
}

/// Log a whole trajectory to `rec` with [`RecordOptions::default`]; see the module docs for
/// what is logged.
pub fn log_trajectory(rec: &RecordingStream, traj: &Trajectory) -> Result<(), RecordingError> {
    log_trajectory_with(rec, traj, &RecordOptions::default())
}

/// Log a whole trajectory to `rec`: plots and pose column-wise on [`TIMELINE`], the trail
/// (static: the flight is known), events, the scene and (if asked) the blueprint.
///
/// Fails, having logged nothing, if the trajectory's data do not match its variable tables
/// or a time is not finite.
pub fn log_trajectory_with(
    rec: &RecordingStream,
    traj: &Trajectory,
    opts: &RecordOptions,
) -> Result<(), RecordingError> {
    let mut layout = Layout::new(traj.state_info, traj.control_info, traj.output_info);
    let n = traj.len();
    layout.check_rows(n, &traj.states, &traj.controls, &traj.outputs)?;
    if n > 0 {
        layout.pose = layout
            .pose
            .map(|p| p.anchored(traj.state(0), traj.output(0)));
    }
    check_times(&traj.t_s, 0)?;
    if let Some(i) = traj.events.iter().position(|e| !e.t_s.is_finite()) {
        return Err(RecordingError::NonFiniteTime {
            index: i,
            t_s: traj.events[i].t_s,
        });
    }
    send_scene(rec, &layout, opts)?;
    layout.send_rows(rec, &traj.t_s, &traj.states, &traj.controls, &traj.outputs)?;
    if let Some(pose) = &layout.pose {
        let mut trail = Trail::new(opts.max_trail_points);
        for k in 0..n {
            trail.push(pose.position_m(traj.state(k), traj.output(k)));
        }
        send_trail(rec, &trail, None)?;
    }
    send_events(rec, &traj.events)
}

fn builder(application_id: &str) -> Result<RecordingStreamBuilder, RecordingError> {
    let id =
        ApplicationId::try_new(application_id).map_err(|_| RecordingError::EmptyApplicationId)?;
    // The caller asked for this recording explicitly: the `RERUN=off` environment switch
    // must not silently produce nothing.
    Ok(RecordingStreamBuilder::new(id).enabled(true))
}

/// A stream writing to the `.rrd` file at `path` (created or truncated). The file is
/// complete when the stream's last handle is dropped or [`LiveRecorder::finish`] is called.
pub fn save(
    path: impl AsRef<Path>,
    application_id: &str,
) -> Result<RecordingStream, RecordingError> {
    Ok(builder(application_id)?.save(path.as_ref())?)
}

/// A stream to a running viewer (or `rerun --serve-grpc`) at `url`, e.g.
/// [`DEFAULT_CONNECT_URL`] = `rerun+http://127.0.0.1:9876/proxy`.
///
/// Waits (rerun gives up after about 5 s) until the connection is up and fails with
/// [`RecordingError::Connect`] if nobody listens: rerun's gRPC client queues at most 100
/// messages before it blocks the sender, so streaming into the void would stall the
/// simulation. A viewer that goes away mid-flight can still stall it once that queue is full.
pub fn connect(url: &str, application_id: &str) -> Result<RecordingStream, RecordingError> {
    let rec = builder(application_id)?.connect_grpc_opts(url)?;
    rec.flush_with_timeout(FLUSH_TIMEOUT)
        .map_err(|source| RecordingError::Connect {
            url: url.to_owned(),
            source,
        })?;
    Ok(rec)
}

/// A stream kept in memory, and its storage (e.g. for tests: `storage.take()` returns the
/// messages, flushing the stream first).
pub fn memory(
    application_id: &str,
) -> Result<(RecordingStream, MemorySinkStorage), RecordingError> {
    Ok(builder(application_id)?.memory()?)
}

/// Make sure everything sent on `rec` has reached its sink and complete file sinks (write
/// the footer) while keeping other sinks open.
pub fn finalize(rec: &RecordingStream) -> Result<(), RecordingError> {
    rec.flush_with_timeout(FLUSH_TIMEOUT)?;
    rec.finalize_deferred_sinks();
    Ok(())
}

/// Write `traj` to a complete `.rrd` file at `path` (see [`log_trajectory`]).
pub fn save_trajectory(
    path: impl AsRef<Path>,
    traj: &Trajectory,
    application_id: &str,
) -> Result<(), RecordingError> {
    let rec = save(path, application_id)?;
    log_trajectory(&rec, traj)?;
    finalize(&rec)
}

/// Records a live simulation: buffers samples and sends them column-wise in batches of
/// [`LiveRecorder::batch_size`] samples, updating the (decimated) trail at each batch.
///
/// The samples go to the recording at a flush: when a batch is full, on
/// [`LiveRecorder::flush`], on [`LiveRecorder::finish`], or (errors then ignored) on drop.
#[derive(Debug)]
pub struct LiveRecorder {
    rec: RecordingStream,
    layout: Layout,
    batch_size: usize,
    t_s: Vec<f64>,
    states: Vec<f64>,
    controls: Vec<f64>,
    outputs: Vec<f64>,
    events: Vec<Event>,
    trail: Trail,
    samples: usize,
    events_seen: usize,
}

impl LiveRecorder {
    /// Default number of samples per batch.
    pub const DEFAULT_BATCH_SIZE: usize = 256;

    /// A recorder for variables named by the three tables; logs the scene (and the
    /// blueprint) at once.
    pub fn new(
        rec: RecordingStream,
        states: &[VarInfo],
        controls: &[VarInfo],
        outputs: &[VarInfo],
        opts: &RecordOptions,
    ) -> Result<LiveRecorder, RecordingError> {
        let layout = Layout::new(states, controls, outputs);
        send_scene(&rec, &layout, opts)?;
        Ok(LiveRecorder {
            rec,
            layout,
            batch_size: Self::DEFAULT_BATCH_SIZE,
            t_s: Vec::new(),
            states: Vec::new(),
            controls: Vec::new(),
            outputs: Vec::new(),
            events: Vec::new(),
            trail: Trail::new(opts.max_trail_points),
            samples: 0,
            events_seen: 0,
        })
    }

    /// A recorder for the variables of `aircraft`.
    pub fn for_aircraft<A: Aircraft>(
        rec: RecordingStream,
        aircraft: &A,
        opts: &RecordOptions,
    ) -> Result<LiveRecorder, RecordingError> {
        LiveRecorder::new(
            rec,
            aircraft.state_info(),
            aircraft.control_info(),
            aircraft.output_info(),
            opts,
        )
    }

    /// The same recorder sending every `n` samples (at least 1).
    pub fn with_batch_size(mut self, n: usize) -> LiveRecorder {
        self.batch_size = n.max(1);
        self
    }

    /// Samples per batch.
    pub fn batch_size(&self) -> usize {
        self.batch_size
    }

    /// Samples pushed so far (sent or buffered).
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The stream this recorder writes to.
    pub fn stream(&self) -> &RecordingStream {
        &self.rec
    }

    /// Buffer one sample (time, s; state, controls and outputs in their own units); sends
    /// the batch when it is full. A sample of the wrong length or with a non-finite time is
    /// rejected and nothing is buffered.
    pub fn push(
        &mut self,
        t_s: f64,
        state: &[f64],
        controls: &[f64],
        outputs: &[f64],
    ) -> Result<(), RecordingError> {
        self.layout.check_rows(1, state, controls, outputs)?;
        if !t_s.is_finite() {
            return Err(RecordingError::NonFiniteTime {
                index: self.samples,
                t_s,
            });
        }
        self.t_s.push(t_s);
        self.states.extend_from_slice(state);
        self.controls.extend_from_slice(controls);
        self.outputs.extend_from_slice(outputs);
        if self.samples == 0 {
            self.layout.pose = self.layout.pose.map(|p| p.anchored(state, outputs));
        }
        if let Some(pose) = &self.layout.pose {
            self.trail.push(pose.position_m(state, outputs));
        }
        self.samples += 1;
        if self.t_s.len() >= self.batch_size {
            self.flush()?;
        }
        Ok(())
    }

    /// Buffer an event (sent with the next batch). Non-finite times are rejected.
    pub fn push_event(&mut self, event: &Event) -> Result<(), RecordingError> {
        if !event.t_s.is_finite() {
            return Err(RecordingError::NonFiniteTime {
                index: self.events_seen,
                t_s: event.t_s,
            });
        }
        self.events.push(event.clone());
        self.events_seen += 1;
        Ok(())
    }

    /// Buffer the simulation's current sample (outputs evaluated there) and the events not
    /// yet seen — the live counterpart of [`Trajectory::record`].
    pub fn record<A: Aircraft>(&mut self, sim: &Simulation<A>) -> Result<(), RecordingError> {
        let d = sim.derivatives()?;
        let new_events = &sim.events()[self.events_seen.min(sim.events().len())..];
        for e in new_events {
            self.events.push(e.clone());
        }
        self.events_seen += new_events.len();
        self.push(
            sim.time_s(),
            sim.state().as_slice(),
            sim.controls().as_slice(),
            d.outputs.as_slice(),
        )
    }

    /// Send the buffered samples and events now (the trail is updated to the latest sample).
    pub fn flush(&mut self) -> Result<(), RecordingError> {
        let sent = self.layout.send_rows(
            &self.rec,
            &self.t_s,
            &self.states,
            &self.controls,
            &self.outputs,
        );
        let last_t = self.t_s.last().copied();
        self.t_s.clear();
        self.states.clear();
        self.controls.clear();
        self.outputs.clear();
        sent?;
        if let (Some(t), Some(_)) = (last_t, &self.layout.pose) {
            send_trail(&self.rec, &self.trail, Some(t))?;
        }
        let events = std::mem::take(&mut self.events);
        send_events(&self.rec, &events)
    }

    /// Send what is buffered, wait for the sink to take it, and complete a file sink (its
    /// footer is written; see [`finalize`]).
    pub fn finish(mut self) -> Result<(), RecordingError> {
        self.flush()?;
        finalize(&self.rec)
    }
}

impl Drop for LiveRecorder {
    fn drop(&mut self) {
        if !self.t_s.is_empty() || !self.events.is_empty() {
            // Best effort: a drop cannot report errors; `finish` does.
            let _ = self.flush();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plot_names_convert_angles_and_rates() {
        assert_eq!(plot_name("alpha_rad"), ("alpha_deg".to_owned(), 180.0 / PI));
        assert_eq!(plot_name("p_rps"), ("p_dps".to_owned(), 180.0 / PI));
        assert_eq!(plot_name("vt_fps"), ("vt_fps".to_owned(), 1.0));
        assert_eq!(plot_name("elevator_deg"), ("elevator_deg".to_owned(), 1.0));
        assert_eq!(plot_path("theta_rad"), "plots/theta_deg");
    }

    /// Rotate v by unit quaternion q = [x, y, z, w].
    fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
        let [x, y, z, w] = q;
        let u = [x, y, z];
        let cross = |a: [f64; 3], b: [f64; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let t = cross(u, v).map(|c| 2.0 * c);
        let c = cross(u, t);
        [0, 1, 2].map(|i| v[i] + w * t[i] + c[i])
    }

    #[test]
    fn quaternion_matches_the_body_to_ned_direction_cosines() {
        // Columns of the body-to-NED direction-cosine matrix of the 3-2-1 rotation: the body
        // axes expressed in NED.
        for &(phi, theta, psi) in &[
            (0.3, -0.4, 1.2),
            (-1.1, 0.7, -2.5),
            (0.0, 0.0, PI / 2.0),
            (2.0, 1.2, 0.1),
        ] {
            let q = attitude_quaternion(phi, theta, psi);
            let norm: f64 = q.iter().map(|c| c * c).sum();
            assert!((norm - 1.0).abs() < 1e-12);
            let (sf, cf) = f64::sin_cos(phi);
            let (st, ct) = f64::sin_cos(theta);
            let (sp, cp) = f64::sin_cos(psi);
            // Body x (nose) in NED.
            let x_n = [ct * cp, ct * sp, -st];
            // Body y (right wing) in NED.
            let y_n = [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct];
            // Body z (down) in NED.
            let z_n = [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct];
            for (body, want) in [
                ([1.0, 0.0, 0.0], x_n),
                ([0.0, 1.0, 0.0], y_n),
                ([0.0, 0.0, 1.0], z_n),
            ] {
                let got = rotate(q, body);
                for i in 0..3 {
                    assert!((got[i] - want[i]).abs() < 1e-12, "{got:?} vs {want:?}");
                }
            }
        }
    }

    #[test]
    fn trail_keeps_first_and_latest_and_stays_under_the_limit() {
        for n in [1usize, 2, 10, 1999, 2000, 2001, 4097, 100_000] {
            let mut trail = Trail::new(2000);
            for k in 0..n {
                trail.push([k as f32, 0.0, 0.0]);
            }
            let pts = trail.points();
            assert!(pts.len() <= 2000, "n = {n}: {} points", pts.len());
            assert_eq!(pts[0][0], 0.0);
            assert_eq!(pts[pts.len() - 1][0], (n - 1) as f32);
            if n <= 2000 {
                assert_eq!(pts.len(), n);
            } else {
                assert!(pts.len() > 1000, "n = {n}: {} points", pts.len());
            }
            // Strictly increasing, evenly spaced apart from the latest point.
            assert!(pts.windows(2).all(|w| w[1][0] > w[0][0]));
        }
    }
}
