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
//! log call and no per-sample flush. The pose is where the aircraft says it is
//! ([`crate::Aircraft::pose`], carried by the trajectory): the flat-Earth models give NED
//! position and Euler angles (a missing one counts as zero, so the longitudinal transport
//! flies along north); a round-Earth flight gives its geodetic position, drawn by WGS-84
//! geodesy in the local NED frame on the ellipsoid below its first sample.
//!
//! An `.rrd` file is complete (has its footer, passes `rerun rrd verify`) only once its stream
//! is finalized: [`save_trajectory`] and [`LiveRecorder::finish`] do that; a stream from
//! [`save`] is finalized when its last handle is dropped.

mod layout;
mod live;
mod scene;

use std::f64::consts::PI;
use std::path::Path;
use std::time::Duration;

use re_sdk::sink::SinkFlushError;
use re_sdk::{ApplicationId, RecordingStreamBuilder, RecordingStreamError, SerializationError};

use crate::error::ModelError;
use crate::math::quaternion::Quaternion as AttitudeQuaternion;
use crate::sim::trajectory::Trajectory;
use layout::{check_times, send_events, Layout};
use scene::{send_scene, send_trail, Trail};

pub use live::LiveRecorder;
pub use re_sdk::sink::MemorySinkStorage;
pub use re_sdk::RecordingStream;
pub use scene::default_blueprint;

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

pub(crate) fn ser_err(entity: &str) -> impl FnOnce(SerializationError) -> RecordingError + '_ {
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
/// 3-2-1 Euler angles ψ (yaw), θ (pitch), φ (roll), rad: the book's quaternion of the
/// NED → body frame transformation ([`AttitudeQuaternion::from_euler_rad`]), written in
/// rerun's order. Its rotation matrix is the body-to-NED direction-cosine matrix.
pub fn attitude_quaternion(phi_rad: f64, theta_rad: f64, psi_rad: f64) -> [f64; 4] {
    let q = AttitudeQuaternion::from_euler_rad(phi_rad, theta_rad, psi_rad);
    [q.x, q.y, q.z, q.w]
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
    let mut layout = Layout::new(
        traj.state_info,
        traj.control_info,
        traj.output_info,
        traj.pose,
    );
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
}
