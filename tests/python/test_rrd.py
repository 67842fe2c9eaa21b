"""The demo's rerun recording, read back with rerun's own reader (DESIGN §8).

Checks a recording written by `acsim` against the CSV of the same flight, value by value:
time series (with the unit conversions in their names), the aircraft pose, the timeline, the
static scene and the blueprint; and that `rerun rrd verify` accepts the file.

Inputs (environment):
    ACSIM_RRD  the recording (default demo/out/flight.rrd, relative to the repository root)
    ACSIM_CSV  the same flight as CSV, header `t_s,<states>,<controls>,<outputs>`
               (default demo/out/flight.csv)

Needs `rerun-sdk==0.36.3` (the writer's version), numpy and pytest. rerun's analytics are
switched off and its configuration kept in a temporary directory.
"""

from __future__ import annotations

import atexit
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

# Before importing rerun: its configuration (and the analytics opt-out) lives in a temporary
# directory, never in the user's home.
_RERUN_HOME = Path(tempfile.mkdtemp(prefix="acsim-rerun-"))
atexit.register(shutil.rmtree, _RERUN_HOME, ignore_errors=True)
RERUN_ENV = {
    **os.environ,
    "XDG_CONFIG_HOME": str(_RERUN_HOME / "config"),
    "XDG_DATA_HOME": str(_RERUN_HOME / "data"),
    "XDG_CACHE_HOME": str(_RERUN_HOME / "cache"),
}
os.environ.update({k: RERUN_ENV[k] for k in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME")})

import numpy as np  # noqa: E402
import pyarrow as pa  # noqa: E402
import pytest  # noqa: E402
import rerun  # noqa: E402
from rerun.experimental import RrdReader  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
RRD = Path(os.environ.get("ACSIM_RRD", REPO / "demo" / "out" / "flight.rrd"))
CSV = Path(os.environ.get("ACSIM_CSV", REPO / "demo" / "out" / "flight.csv"))
M_PER_FT = 0.3048
DEG_PER_RAD = 180.0 / math.pi


def rerun_cli(*args: str) -> subprocess.CompletedProcess[str]:
    """Run the `rerun` CLI of this interpreter's rerun-sdk, with the temporary config."""
    exe = Path(sys.executable).with_name("rerun")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "rerun"]
    return subprocess.run(
        [*cmd, *args], env=RERUN_ENV, capture_output=True, text=True, timeout=120, check=False
    )


@pytest.fixture(scope="module", autouse=True)
def analytics_off() -> None:
    out = rerun_cli("analytics", "disable")
    assert out.returncode == 0, out.stderr
    config = rerun_cli("analytics", "config")
    assert '"analytics_enabled": false' in config.stdout, config.stdout
    assert str(_RERUN_HOME) in config.stdout, "config kept in the temporary directory"


@pytest.fixture(scope="module")
def flight() -> dict[str, np.ndarray]:
    """The CSV columns by name."""
    assert CSV.is_file(), f"no CSV at {CSV} (set ACSIM_CSV)"
    with CSV.open(newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=np.float64)
    assert header[0] == "t_s" and len(data) > 1
    return {name: data[:, i] for i, name in enumerate(header)}


@pytest.fixture(scope="module")
def chunks() -> list[rerun.experimental.Chunk]:
    """All chunks of the file's recording store."""
    assert RRD.is_file(), f"no recording at {RRD} (set ACSIM_RRD)"
    return RrdReader(RRD).stream().to_chunks()


def entity(chunks, path: str) -> list[pa.RecordBatch]:
    return [c.to_record_batch() for c in chunks if c.entity_path == path]


def series(chunks, path: str, component: str) -> tuple[np.ndarray, list]:
    """(sim_time in ns, per-row values) of an entity's temporal rows, in time order."""
    times, values = [], []
    for rb in entity(chunks, path):
        if "sim_time" not in rb.schema.names or component not in rb.schema.names:
            continue
        times.extend(rb.column("sim_time").cast(pa.int64()).to_pylist())
        values.extend(rb.column(component).to_pylist())
    assert times, f"{path}: no temporal {component} rows"
    order = np.argsort(times, kind="stable")
    return np.array(times)[order], [values[i] for i in order]


def scalars(chunks, path: str) -> tuple[np.ndarray, np.ndarray]:
    t, v = series(chunks, path, "Scalars:scalars")
    assert all(len(row) == 1 for row in v), f"{path}: one scalar per row"
    return t, np.array([row[0] for row in v])


def plot_name(var: str) -> tuple[str, float]:
    """The recorder's naming: `_rad` → `_deg`, `_rps` → `_dps` (× 180/π), others as is."""
    if var.endswith("_rad"):
        return var[: -len("_rad")] + "_deg", DEG_PER_RAD
    if var.endswith("_rps"):
        return var[: -len("_rps")] + "_dps", DEG_PER_RAD
    return var, 1.0


def test_verify_accepts_the_file() -> None:
    out = rerun_cli("rrd", "verify", str(RRD))
    # `rrd verify` exits 0 even for a file that is not a recording: read its report.
    assert out.returncode == 0, out.stderr
    assert "1 file verified" in out.stdout + out.stderr, out.stdout + out.stderr


def test_one_recording_and_a_blueprint() -> None:
    reader = RrdReader(RRD)
    assert len(reader.recordings()) == 1
    assert len(reader.blueprints()) == 1
    bp = reader.stream(store=reader.blueprints()[0]).to_chunks()
    kinds = {c.entity_path.split("/")[1] for c in bp}
    assert {"viewport", "container", "view"} <= kinds


@pytest.mark.parametrize("var", ["alpha_rad", "vt_fps", "alt_ft", "an_g", "theta_rad", "q_rps"])
def test_key_series_equal_the_csv(chunks, flight, var: str) -> None:
    name, scale = plot_name(var)
    t_ns, got = scalars(chunks, f"/plots/{name}")
    want_t = np.round(flight["t_s"] * 1e9).astype(np.int64)
    np.testing.assert_array_equal(t_ns, want_t)
    want = flight[var] * scale
    np.testing.assert_allclose(got, want, rtol=1e-15, atol=0.0)
    if scale == 1.0:
        np.testing.assert_array_equal(got, flight[var])


def test_every_csv_column_has_its_series(chunks, flight) -> None:
    n = len(flight["t_s"])
    for var in flight:
        if var == "t_s":
            continue
        name, scale = plot_name(var)
        _, got = scalars(chunks, f"/plots/{name}")
        assert len(got) == n, name
        np.testing.assert_allclose(got, flight[var] * scale, rtol=1e-15, atol=0.0, err_msg=name)


def test_pose_is_ned_metres_and_the_attitude_quaternion(chunks, flight) -> None:
    n = len(flight["t_s"])
    zeros = np.zeros(n)
    north = flight.get("north_ft", flight.get("range_ft"))
    assert north is not None
    east, alt = flight.get("east_ft", zeros), flight["alt_ft"]
    t_ns, trans = series(chunks, "/world/aircraft", "Transform3D:translation")
    np.testing.assert_array_equal(t_ns, np.round(flight["t_s"] * 1e9).astype(np.int64))
    got = np.array([row[0] for row in trans], dtype=np.float32)
    want = np.stack([north * M_PER_FT, east * M_PER_FT, -alt * M_PER_FT], axis=1).astype(np.float32)
    np.testing.assert_array_equal(got, want)

    _, quat = series(chunks, "/world/aircraft", "Transform3D:quaternion")
    q = np.array([row[0] for row in quat], dtype=np.float64)
    phi, theta, psi = (flight.get(k, zeros) for k in ("phi_rad", "theta_rad", "psi_rad"))
    # The quaternion rotates body axes into NED: its image of the body x axis is the nose
    # direction [cos θ cos ψ, cos θ sin ψ, −sin θ].
    x, y, z, w = q.T
    nose = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)], axis=1)
    want_nose = np.stack([np.cos(theta) * np.cos(psi), np.cos(theta) * np.sin(psi), -np.sin(theta)], axis=1)
    np.testing.assert_allclose(nose, want_nose, atol=2e-6)
    # Its image of the body y axis (right wing) has down component sin φ cos θ.
    right_down = 2 * (y * z + w * x)
    np.testing.assert_allclose(right_down, np.sin(phi) * np.cos(theta), atol=2e-6)


def test_static_scene(chunks, flight) -> None:
    (world,) = entity(chunks, "/world")
    # ViewCoordinates FRD: X forward (north), Y right (east), Z down (ViewDir 5, 3, 2).
    assert world.column("ViewCoordinates:xyz").to_pylist() == [[[5, 3, 2]]]
    (body,) = entity(chunks, "/world/aircraft/body")
    assert len(body.column("Mesh3D:vertex_positions").to_pylist()[0]) >= 3

    # The trail: static for a whole trajectory, temporal (growing) for a live recording;
    # either way its latest version spans the whole flight.
    trail = [rb for rb in entity(chunks, "/world/trail") if "LineStrips3D:strips" in rb.schema.names]
    assert trail
    if any("sim_time" in rb.schema.names for rb in trail):
        _, strips = series(chunks, "/world/trail", "LineStrips3D:strips")
        strip = strips[-1][0]
    else:
        strip = trail[-1].column("LineStrips3D:strips").to_pylist()[-1][0]
    assert 2 <= len(strip) <= 2000
    north = flight.get("north_ft", flight.get("range_ft"))
    assert strip[0][0] == pytest.approx(north[0] * M_PER_FT, rel=1e-6, abs=1e-6)
    assert strip[-1][0] == pytest.approx(north[-1] * M_PER_FT, rel=1e-6, abs=1e-6)
    assert strip[-1][2] == pytest.approx(-flight["alt_ft"][-1] * M_PER_FT, rel=1e-6)


def test_events_are_text_log_rows_on_the_timeline(chunks, flight) -> None:
    batches = entity(chunks, "/events")
    if not batches:
        # No event rows is right only if the flight never left the F-16's data envelope.
        deg = flight["alpha_rad"] * DEG_PER_RAD
        assert deg.min() >= -10.0 and deg.max() <= 45.0
        assert np.abs(flight["beta_rad"] * DEG_PER_RAD).max() <= 30.0
        for name, limit in (("elevator_deg", 25.0), ("aileron_deg", 21.5), ("rudder_deg", 30.0)):
            assert np.abs(flight[name]).max() <= limit, name
        assert flight["alt_ft"].min() >= -1000.0
        return
    t_ns, texts = series(chunks, "/events", "TextLog:text")
    t_end = round(flight["t_s"][-1] * 1e9)
    assert all(0 <= t <= t_end for t in t_ns)
    for t, (text,) in zip(t_ns, texts):
        assert text.startswith(f"t = {t / 1e9:.3f} s: "), text
