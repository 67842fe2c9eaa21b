"""Write the FMI Cross-Check layout of the acsim FMUs (issue 16, item 5) and check it.

    python fmu/cross_check.py --fmu-dir target/fmu --out target/cross-check

writes, for every model and interface it offers (Co-Simulation: F16, Transport, F16Round,
Autopilot; Model Exchange: F16, Transport, F16Round),

    <out>/fmus/2.0/{cs,me}/linux64/acsim/<version>/<Model>/
        <Model>.fmu        the FMU as `make fmu` wrote it
        <Model>_in.csv     the input signals (every input of the model, by its name)
        <Model>_ref.csv    the reference result, start to stop, columns named as in
                           modelDescription.xml
        <Model>_ref.opt    StepSize, StartTime, StopTime, RelTol
        README.md          what the experiment is and how the reference was made

following the rules of https://github.com/modelica/fmi-cross-check (the layout fmpy's
`fmpy.cross_check.validate_vendor_repo` checks). The reference of both interfaces is the
Co-Simulation FMU flown by fmpy with a fine internal step (RK4, 1 ms), so the Model Exchange
folder's reference is an independent check of CVode on the Model Exchange interface.

With `--check` (what `make cross-check` runs), it then validates the tree with
`validate_repo` and simulates every FMU in it as a cross-check importer does (its `_in.csv`,
its `_ref.opt`), comparing with `_ref.csv` by `fmpy.cross_check.validate_result`, and exits 1
on any problem.
"""

from __future__ import annotations

import argparse
import math
import shutil
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import validate_repo
from fmpy.util import read_csv, read_ref_opt_file

TOOL = "acsim"
# 0.02 s: a whole number of the autopilot's samples (its DoStep refuses other steps).
START_S, STOP_S, STEP_S, REL_TOL = 0.0, 10.0, 0.02, 1e-8
# The signals each reference holds (names from modelDescription.xml).
SIGNALS = {
    "F16": ["state.vt_fps", "state.alpha_rad", "state.theta_rad", "state.q_rps",
            "state.alt_ft", "state.phi_rad", "output.an_g"],
    "Transport": ["state.vt_fps", "state.alpha_rad", "state.theta_rad", "state.q_rps",
                  "state.alt_ft", "output.thrust_lbf"],
    "F16Round": ["state.u_fps", "state.w_fps", "state.q_rps", "output.alt_ft",
                 "output.theta_rad", "output.lat_deg"],
    "Autopilot": ["command.throttle", "command.elevator_deg", "command.aileron_deg",
                  "command.rudder_deg"],
}
INTERFACES = {"cs": ["F16", "Transport", "F16Round", "Autopilot"],
              "me": ["F16", "Transport", "F16Round"]}


def version() -> str:
    cargo = Path(__file__).resolve().parent / "Cargo.toml"
    for line in cargo.read_text().splitlines():
        if line.startswith("version"):
            return line.split("=")[1].strip().strip('"')
    raise RuntimeError(f"no version in {cargo}")


def trimmed_inputs(fmu: Path) -> dict[str, float]:
    """The inputs' values after initialization (the trimmed controls for an aircraft)."""
    md = read_model_description(str(fmu))
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    r = simulate_fmu(str(fmu), stop_time=STEP_S, output_interval=STEP_S, output=inputs)
    return {n: float(r[n][0]) for n in inputs}


def input_signals(model: str, fmu: Path) -> np.ndarray:
    """The experiment's inputs: the trim (or the inputs' start values) plus a step pulse —
    for the aircraft +1° of elevator from 1 s to 3 s, for the autopilot +1 000 ft of altitude
    command from 1 s — each step written as two rows at the same time (the cross-check
    rules' discontinuity), so that a Co-Simulation master holding the inputs over a step and a
    Model Exchange one handling the time events see the same signal."""
    base = trimmed_inputs(fmu)
    grid = np.round(np.arange(START_S, STOP_S + STEP_S / 2, STEP_S), 10)
    on, off = (1.0, 3.0) if model != "Autopilot" else (1.0, STOP_S + 1.0)
    t = np.sort(np.concatenate([grid, [on, off][: 1 + (off <= STOP_S)]]))
    # Rows at a step's time: the first before it, the second after it.
    after = np.zeros(t.shape, dtype=bool)
    after[1:] = t[1:] == t[:-1]
    level = ((t > on) | ((t == on) & after)) & ((t < off) | ((t == off) & ~after))
    name, amount = (("input.elevator_deg", 1.0) if model != "Autopilot" else ("alt_cmd_ft", 1000.0))
    out = np.zeros(t.shape, dtype=[("time", float)] + [(n, float) for n in base])
    out["time"] = t
    for n, v in base.items():
        out[n] = v
    out[name] = base[name] + amount * level
    return out


def write_csv(path: Path, table: np.ndarray) -> None:
    """A cross-check CSV: a header of unquoted names, then one row per time, full precision."""
    names = table.dtype.names
    with path.open("w") as f:
        f.write(",".join(names) + "\n")
        for row in table:
            f.write(",".join(f"{row[n]:.17g}" for n in names) + "\n")


def reference(fmu: Path, inputs: np.ndarray, signals: list[str]) -> np.ndarray:
    """The reference: the Co-Simulation FMU with a 1 ms internal step (aircraft)."""
    md = read_model_description(str(fmu))
    start = {"solver.internal_step_s": 0.001} if any(
        v.name == "solver.internal_step_s" for v in md.modelVariables) else {}
    return simulate_fmu(str(fmu), fmi_type="CoSimulation", start_time=START_S, stop_time=STOP_S,
                        output_interval=STEP_S, input=inputs, start_values=start,
                        output=signals)


README = """# acsim {version}: {model} ({kind})

Exported by acsim-fmu {version} (`make cross-check`, `fmu/cross_check.py`), linux64.
Experiment: {start} s to {stop} s, output step {step} s, relative tolerance {tol}
(`{model}_ref.opt`); default parameters; inputs from `{model}_in.csv`: {what}.
Reference (`{model}_ref.csv`): the Co-Simulation interface of this FMU flown by fmpy with
its internal step at 1 ms (RK4), the inputs applied at every output step.
"""


def write(fmu_dir: Path, out: Path) -> list[Path]:
    ver = version()
    made = []
    refs: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    if out.exists():
        shutil.rmtree(out)
    for kind, models in INTERFACES.items():
        for model in models:
            src = fmu_dir / f"{model}.fmu"
            if model not in refs:
                inputs = input_signals(model, src)
                refs[model] = (inputs, reference(src, inputs, SIGNALS[model]))
            inputs, ref = refs[model]
            d = out / "fmus" / "2.0" / kind / "linux64" / TOOL / ver / model
            d.mkdir(parents=True)
            shutil.copy(src, d / f"{model}.fmu")
            write_csv(d / f"{model}_in.csv", inputs)
            write_csv(d / f"{model}_ref.csv", ref)
            (d / f"{model}_ref.opt").write_text(
                f"StepSize,{STEP_S}\nStartTime,{START_S}\nStopTime,{STOP_S}\nRelTol,{REL_TOL}\n")
            what = ("the trimmed controls and +1 deg of elevator from 1 s to 3 s"
                    if model != "Autopilot" else
                    "the inputs' start values and +1 000 ft of altitude command from 1 s")
            (d / "README.md").write_text(README.format(
                version=ver, model=model, kind={"cs": "Co-Simulation", "me": "Model Exchange"}[kind],
                start=START_S, stop=STOP_S, step=STEP_S, tol=REL_TOL, what=what))
            made.append(d)
    return made


def check(out: Path) -> list[str]:
    """The tree's problems: fmpy's repository validation, then every FMU simulated from its
    own files and compared with its reference."""
    _fmus, _results, found = validate_repo(str(out))
    problems = [str(p) for p in found]
    for ref_csv in sorted(out.glob("fmus/2.0/*/linux64/*/*/*/*_ref.csv")):
        d, model = ref_csv.parent, ref_csv.parent.name
        kind = d.parts[-5]
        opts = read_ref_opt_file(str(d / f"{model}_ref.opt"))
        ref = read_csv(str(ref_csv))
        inputs = read_csv(str(d / f"{model}_in.csv"))
        fmi_type = {"cs": "CoSimulation", "me": "ModelExchange"}[kind]
        res = simulate_fmu(str(d / f"{model}.fmu"), fmi_type=fmi_type,
                           start_time=opts["StartTime"], stop_time=opts["StopTime"],
                           output_interval=opts["StepSize"], relative_tolerance=opts["RelTol"],
                           input=inputs, output=list(ref.dtype.names[1:]))
        problem = validate_result(res, ref, opts["StartTime"], opts["StopTime"])
        # Away from the input's steps (where an output with direct feedthrough jumps and a
        # sample may be taken on either side; a Model Exchange result also holds the event rows).
        steps = inputs["time"][1:][np.diff(inputs["time"]) == 0]
        away = ~np.isin(ref["time"], steps)
        worst = max(float(np.max(np.abs(np.interp(ref["time"], res["time"], res[n]) - ref[n])[away])
                          / max(np.ptp(ref[n]), 1e-12)) for n in ref.dtype.names[1:])
        print(f"  {kind}/{model}: {'ok' if problem is None else problem} "
              f"(largest deviation away from the input steps: {worst:.1e} of the signal's range)")
        if problem is not None:
            problems.append(f"{kind}/{model}: {problem}")
    return problems


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--fmu-dir", type=Path, default=Path("target/fmu"))
    p.add_argument("--out", type=Path, default=Path("target/cross-check"))
    p.add_argument("--check", action="store_true", help="validate and simulate the tree")
    a = p.parse_args(argv)
    made = write(a.fmu_dir, a.out)
    print(f"cross-check: wrote {len(made)} model folders under {a.out}/fmus/2.0")
    if a.check:
        problems = check(a.out)
        for q in problems:
            print(f"PROBLEM: {q}", file=sys.stderr)
        if problems:
            return 1
        print("cross-check: fmpy's validate_repo and every simulation against its reference: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
