"""The engineers' Python API: check-case derivatives, trim and linearize against the CLI."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import acsim  # noqa: E402  (make test builds and installs the wheel)

ROOT = Path(__file__).resolve().parents[2]


def cli() -> str:
    for d in (os.environ.get("CARGO_TARGET_DIR"), str(ROOT / "target")):
        if d and (Path(d) / "release" / "acsim").exists():
            return str(Path(d) / "release" / "acsim")
    found = shutil.which("acsim")
    if found is None:
        pytest.fail("the acsim CLI is not built (cargo build --release --features rerun)")
    return found


def cli_json(*args: str) -> dict:
    out = subprocess.run([cli(), *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def test_check_case_derivatives_equal_the_book():
    case = json.loads((ROOT / "tests/data/f16_model.json").read_text())["check_cases"]["table_3_5_2"]
    f16 = acsim.F16(xcg=case["xcg"])
    xd, outputs = f16.derivatives(np.array(case["x"]), np.array(case["u"]))
    expected = np.array(case["xd_expected"])
    np.testing.assert_allclose(xd, expected, rtol=1e-6)
    assert xd.shape == (13,) and outputs.shape == (6,)


def test_names_come_from_the_core():
    assert acsim.STATE_NAMES[0] == "vt_fps" and len(acsim.STATE_NAMES) == 13
    assert acsim.F16.state_names == acsim.STATE_NAMES
    assert acsim.CONTROL_NAMES == ["throttle", "elevator_deg", "aileron_deg", "rudder_deg"]


@pytest.mark.parametrize(
    "kwargs, args",
    [
        ({"vt_fps": 502.0, "alt_ft": 0.0}, ["--vt-fps", "502", "--alt-ft", "0"]),
        (
            {"vt_fps": 600.0, "alt_ft": 10_000.0, "turn_rate_rps": 0.1},
            ["--vt-fps", "600", "--alt-ft", "10000", "--turn-rate-rps", "0.1"],
        ),
    ],
)
def test_trim_matches_cli(kwargs, args):
    ref = cli_json("trim", *args)
    t = acsim.F16().trim(**kwargs)
    # The CLI's JSON objects are keyed by the same names (in sorted order).
    np.testing.assert_array_equal(t.state, [ref["state"][k] for k in acsim.STATE_NAMES])
    np.testing.assert_array_equal(t.controls, [ref["controls"][k] for k in acsim.CONTROL_NAMES])
    np.testing.assert_array_equal(t.outputs, [ref["outputs"][k] for k in acsim.OUTPUT_NAMES])
    assert sorted(ref["state"]) == sorted(acsim.STATE_NAMES)
    assert (t.kind, t.iterations) == (ref["kind"], ref["iterations"])


def test_linearize_matches_cli():
    ref = cli_json("linearize", "--vt-fps", "502", "--alt-ft", "0")
    f16 = acsim.F16()
    t = f16.trim(502.0, 0.0)
    lm = f16.linearize(t.state, t.controls)
    for m in "abcd":
        np.testing.assert_array_equal(getattr(lm, m), np.array(ref[m]), err_msg=m)
    assert lm.state_names == ref["state_names"] and lm.output_names == ref["output_names"]
    for part in acsim.LinearModel.partition_names:
        sub = lm.partition(part)
        np.testing.assert_array_equal(sub.a, np.array(ref[part]["a"]))
        assert sub.input_names == ref[part]["input_names"]


def test_to_control_when_installed():
    control = pytest.importorskip("control")
    f16 = acsim.F16()
    t = f16.trim(502.0, 0.0)
    ss = acsim.to_control(f16.linearize(t.state, t.controls).partition("longitudinal"))
    assert isinstance(ss, control.StateSpace)


def test_simulation_step_run_get_set_state():
    f16 = acsim.F16(xcg=0.3)
    t = f16.trim(500.0, 10_000.0)
    sim = acsim.Simulation(f16, t.state, t.controls, max_step_s=0.01)
    assert sim.step(0.1) is True and sim.time_s == pytest.approx(0.1)
    x = sim.get_state()
    assert x[9] == pytest.approx(50.0, rel=1e-6)  # 0.1 s north at 500 ft/s
    np.testing.assert_allclose(np.delete(x, 9), np.delete(t.state, 9), rtol=1e-6, atol=1e-6)
    traj = sim.run(2.0, 0.05)
    assert len(traj) == 41 and traj.states.shape == (41, 13)
    assert traj.column_names[:2] == ["t_s", "vt_fps"]
    np.testing.assert_array_equal(traj.column("alt_ft"), traj.states[:, 11])
    x = sim.get_state()
    x[11] = 5000.0
    sim.set_state(x)
    assert sim.get_state()[11] == 5000.0


def test_bad_input_is_value_error_with_core_message():
    f16 = acsim.F16()
    with pytest.raises(ValueError, match="xcg"):
        acsim.F16(xcg=2.0)
    with pytest.raises(ValueError, match="state: expected 13 values, got 3"):
        f16.derivatives(np.zeros(3), np.zeros(4))
    x = np.array(acsim.F16().trim(502.0, 0.0).state)
    x[1] = np.nan
    with pytest.raises(ValueError, match="alpha_rad"):
        f16.derivatives(x, np.zeros(4))
    with pytest.raises(ValueError, match="no trim"):
        f16.trim(vt_fps=50.0, alt_ft=0.0)
    with pytest.raises(ValueError, match="integrator"):
        acsim.Simulation(f16, x, np.zeros(4), integrator="rk9")


def test_trajectory_save_rrd(tmp_path):
    assert acsim.HAS_RERUN, "the wheel must include the rerun recorder (env feature `rerun`)"
    from test_env_gym import read_back

    f16 = acsim.F16(xcg=0.3)
    t = f16.trim(500.0, 10_000.0)
    traj = acsim.Simulation(f16, t.state, t.controls).run(3.0, 0.1, controls=t.controls + [0, -1, 0.5, 0])
    path = tmp_path / "flight.rrd"
    traj.save_rrd(str(path))
    read_back(path, traj.to_csv(), tmp_path)
