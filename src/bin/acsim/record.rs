//! `--rrd` / `--connect`: hand a flown trajectory to the core's rerun recorder.

use std::path::Path;

use acsim::Trajectory;

use crate::error::CliError;

/// Save `traj` to `rrd` and/or stream it to a viewer at `connect` (`""` = the default URL).
/// Returns the summary lines to print.
#[cfg(feature = "rerun")]
pub fn write(
    traj: &Trajectory,
    rrd: Option<&Path>,
    connect: Option<&str>,
) -> Result<String, CliError> {
    use acsim::recording;
    let mut said = String::new();
    if let Some(path) = rrd {
        recording::save_trajectory(path, traj, recording::DEFAULT_APPLICATION_ID)
            .map_err(|e| CliError::Runtime(format!("--rrd: writing {}: {e}", path.display())))?;
        said += &format!(
            "wrote {} (open with: rerun {})\n",
            path.display(),
            path.display()
        );
    }
    if let Some(url) = connect {
        let url = if url.is_empty() {
            recording::DEFAULT_CONNECT_URL
        } else {
            url
        };
        let rec = recording::connect(url, recording::DEFAULT_APPLICATION_ID)
            .map_err(|e| CliError::Runtime(format!("--connect: {e}")))?;
        recording::log_trajectory(&rec, traj)
            .and_then(|()| recording::finalize(&rec))
            .map_err(|e| CliError::Runtime(format!("--connect: streaming to {url}: {e}")))?;
        said += &format!("streamed the flight to the viewer at {url}\n");
    }
    Ok(said)
}

/// Without the `rerun` feature the flags exist but say how to get them.
#[cfg(not(feature = "rerun"))]
pub fn write(
    _traj: &Trajectory,
    rrd: Option<&Path>,
    connect: Option<&str>,
) -> Result<String, CliError> {
    let arg = if rrd.is_some() {
        "--rrd"
    } else if connect.is_some() {
        "--connect"
    } else {
        return Ok(String::new());
    };
    Err(CliError::usage(
        arg,
        "this acsim was built without rerun support (cargo build --release --features rerun)",
    ))
}
