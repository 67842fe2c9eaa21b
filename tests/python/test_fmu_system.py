"""The F16Autopilot system model (issue 8): `F16.fmu` + `Autopilot.fmu` composed with fmpy's
container-FMU builder, built and run here, against the core's closed-loop reference.

- every FMU `make fmu` writes (the components, the other models and the F16Autopilot
  container) passes `fmpy validate` and `fmutool -check`; the container's ModelStructure
  lists every output (fmpy's builder leaves it empty, which strict importers refuse);
- the container is built from the packaged FMUs (`fmu/system.py`) and flown with one
  `fmpy.simulate_fmu` call through the demo command sequence (climb 2000 ft, turn 90°,
  speed up 100 ft/s; `demo/autopilot_commands.csv`);
- the run equals `acsim::autopilot::closed_loop` (the `closed-loop-reference` binary)
  exactly, in every state, surface and command at every sample: the container copies
  doubles, both sides run the same Rust code on the same numbers in the same order (Jacobi
  master, autopilot output one sample later; the commands are discrete inputs, which fmpy
  holds rather than interpolates), and Rust does no floating-point contraction, so there is
  no source of even one ulp of difference. (Interpolated continuous command inputs did
  differ by ~1e-14, from fmpy's (1 − w)·a + w·a — which is why the inputs are discrete.)
  The CSV is written with shortest round-trip formatting, so parsing it loses nothing;
- the commands are reached; the F-16's `recording.path` passes through the container.

Inputs (environment):
    ACSIM_FMU_DIR        folder with F16.fmu and Autopilot.fmu (default $CARGO_TARGET_DIR/fmu
                         or target/fmu, from `make fmu`)
    ACSIM_REFERENCE_BIN  the closed-loop-reference binary (default <target>/release/, from
                         `make build`)
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "fmu"))
_bytecode, sys.dont_write_bytecode = sys.dont_write_bytecode, True
import system  # noqa: E402  (fmu/system.py: the container builder)

sys.dont_write_bytecode = _bytecode
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
FMU_DIR = Path(os.environ.get("ACSIM_FMU_DIR", TARGET / "fmu"))
F16_FMU = FMU_DIR / "F16.fmu"
AUTOPILOT_FMU = FMU_DIR / "Autopilot.fmu"
REFERENCE_BIN = Path(os.environ.get("ACSIM_REFERENCE_BIN", TARGET / "release" / "closed-loop-reference"))
COMMANDS = REPO / "demo" / "autopilot_commands.csv"
STOP_S = 160.0


@pytest.fixture(scope="module")
def container(tmp_path_factory: pytest.TempPathFactory) -> Path:
    for f in (F16_FMU, AUTOPILOT_FMU):
        assert f.is_file(), f"no FMU at {f}: run `make fmu` (or set ACSIM_FMU_DIR)"
    return system.build(F16_FMU, AUTOPILOT_FMU, tmp_path_factory.mktemp("system") / "F16Autopilot.fmu")


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> np.ndarray:
    assert REFERENCE_BIN.is_file(), f"no {REFERENCE_BIN}: run `make build`"
    out = tmp_path_factory.mktemp("reference") / "reference.csv"
    subprocess.run([str(REFERENCE_BIN), "--commands", str(COMMANDS), "--duration-s", str(STOP_S),
                    "--out", str(out)], check=True, capture_output=True)
    return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


@pytest.fixture(scope="module")
def flown(container: Path, reference: np.ndarray) -> tuple[np.ndarray, float]:
    signal = system.command_signal(system.read_commands(COMMANDS), STOP_S)
    # Every reference column the container outputs (the commands are its inputs).
    outputs = [n for n in reference.dtype.names
               if n.startswith(("f16.", "autopilot.command."))]
    t0 = time.perf_counter()
    r = simulate_fmu(str(container), stop_time=STOP_S, output_interval=system.STEP_S,
                     input=signal, output=outputs)
    return r, time.perf_counter() - t0


@pytest.mark.parametrize("fmu", [F16_FMU, AUTOPILOT_FMU], ids=["F16", "Autopilot"])
def test_components_pass_fmpy_validate_and_fmutool_check(fmu: Path) -> None:
    assert validate_fmu(str(fmu)) == []
    exe = Path(sys.executable).with_name("fmutool")
    out = subprocess.run([str(exe), "-input", str(fmu), "-check"], capture_output=True, text=True,
                         check=False)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert "No semantic error against the FMI-2 standard." in text, text
    assert "ERROR" not in text, text


MADE_FMUS = sorted(FMU_DIR.glob("*.fmu"))


@pytest.mark.parametrize("fmu", MADE_FMUS, ids=[f.stem for f in MADE_FMUS])
def test_every_fmu_make_fmu_writes_passes_fmpy_validate_and_fmutool_check(fmu: Path) -> None:
    test_components_pass_fmpy_validate_and_fmutool_check(fmu)


def test_make_fmu_wrote_the_container_and_its_components() -> None:
    names = {f.name for f in MADE_FMUS}
    assert {"F16.fmu", "F16Round.fmu", "Transport.fmu", "Autopilot.fmu", "F16Autopilot.fmu"} <= names


def test_container_model_structure_lists_every_output(container: Path) -> None:
    assert validate_fmu(str(container)) == []
    md = read_model_description(str(container))
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert len(outputs) == 36
    assert [u.variable for u in md.outputs] == outputs
    assert [u.variable for u in md.initialUnknowns] == outputs


def test_container_declares_the_commands_parameters_and_outputs(container: Path) -> None:
    md = read_model_description(str(container))
    by = {v.name: v for v in md.modelVariables}
    for name in ("alt_cmd_ft", "heading_cmd_deg", "vt_cmd_fps"):
        assert by[name].causality == "input" and by[name].variability == "discrete"
    for name in ("vt_fps", "alt_ft", "xcg", "actuators", "recording_path"):
        assert by[name].causality == "parameter"
    assert by["actuators"].start in ("true", True)
    for name in ("f16.state.alt_ft", "f16.surface.elevator_deg", "autopilot.command.elevator_deg"):
        assert by[name].causality == "output"
    assert float(md.defaultExperiment.stepSize) == pytest.approx(system.STEP_S)


def test_composition_reproduces_the_core_closed_loop(flown: tuple[np.ndarray, float],
                                                     reference: np.ndarray) -> None:
    r, wall_s = flown
    assert len(r) == len(reference), (len(r), len(reference))
    assert np.allclose(r["time"], reference["time"], rtol=0, atol=1e-9)
    worst = (0.0, "")
    for name in r.dtype.names:
        if name == "time":
            continue
        a, b = r[name], reference[name]
        scale = max(1.0, float(np.max(np.abs(b))))
        err = float(np.max(np.abs(a - b))) / scale
        worst = max(worst, (err, name))
    print(f"\nF16Autopilot under fmpy: {len(r)} samples in {wall_s:.2f} s; "
          f"largest relative difference from the core reference {worst[0]:.3g} ({worst[1]})")
    assert worst[0] == 0.0, worst


def test_the_commands_are_reached(flown: tuple[np.ndarray, float]) -> None:
    r, _ = flown
    t = r["time"]
    at = lambda name, ts: float(np.interp(ts, t, r[name]))  # noqa: E731
    assert at("f16.state.alt_ft", 40.0) == pytest.approx(12_000.0, abs=30.0)
    assert np.degrees(at("f16.state.psi_rad", 100.0)) == pytest.approx(90.0, abs=2.0)
    assert at("f16.state.vt_fps", STOP_S) == pytest.approx(700.0, abs=5.0)
    assert at("f16.state.alt_ft", STOP_S) == pytest.approx(12_000.0, abs=30.0)
    # Actuators on: the surfaces lag the commands and stay within their limits.
    assert np.max(np.abs(r["f16.surface.elevator_deg"])) <= 25.0
    lag = np.max(np.abs(r["f16.surface.elevator_deg"] - r["autopilot.command.elevator_deg"]))
    assert lag > 1e-3


def test_recording_path_passes_through_the_container(container: Path, tmp_path: Path) -> None:
    rrd = tmp_path / "system.rrd"
    simulate_fmu(str(container), stop_time=1.0, output_interval=system.STEP_S,
                 start_values={"recording_path": str(rrd)}, output=["f16.state.alt_ft"])
    assert rrd.is_file() and rrd.stat().st_size > 1000


def test_the_readme_system_example_runs(container: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    text = (REPO / "fmu" / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## System model"):]
    start = section.index("```python\n") + len("```python\n")
    code = section[start:section.index("```\n", start)]
    monkeypatch.chdir(REPO)
    scope: dict = {}
    exec(compile(code.replace("target/fmu/", f"{FMU_DIR}/"), "fmu/README.md", "exec"), scope)
    r = scope["r"]
    assert r["f16.state.vt_fps"][-1] == pytest.approx(700.0, abs=5.0)
