"""Build the `F16Autopilot` system model: `F16.fmu` flown by `Autopilot.fmu`, composed
with fmpy's own container-FMU builder (`fmpy.container_fmu`, fmpy 0.3.32) into one FMI 2.0
Co-Simulation FMU that a user runs with one `fmpy.simulate_fmu(...)` call.

The container is a Jacobi master with a fixed step (here the autopilot's 0.02 s sample
time): at each communication point it copies every connection, then steps every component
over the same interval. The autopilot computes its commands in `fmi2DoStep` and outputs
them one sample later (no direct feedthrough), so the loop does not depend on the order of
the connections; `acsim::autopilot::closed_loop` flies exactly this loop (see
`fmu/README.md`, "System model").

Usage:
    python fmu/system.py --f16 target/fmu/F16.fmu --autopilot target/fmu/Autopilot.fmu \
        --out target/fmu/F16Autopilot.fmu

Container variables (value references follow this order, 0 is time):
    inputs      alt_cmd_ft, heading_cmd_deg, vt_cmd_fps          → the autopilot's commands
    parameters  vt_fps, alt_ft, xcg (the F-16's initial trim and the autopilot's feed-forward
                trim, set together), actuators (true), turbulence_severity, turbulence_seed,
                recording_path (the F-16's rerun recording)
    outputs     f16.state.*, f16.surface.*, f16.output.*, autopilot.command.*,
                autopilot.controller.*
"""

from __future__ import annotations

import argparse
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
from attrs import evolve
from fmpy import read_model_description
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Configuration, Connection
from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable

REPO = Path(__file__).resolve().parents[1]

#: The master's communication step = the autopilot's sample time, s.
STEP_S = 0.02
#: Default stop time: the demo command sequence (demo/autopilot_commands.csv), s.
STOP_TIME_S = 160.0


def connections() -> list[tuple[str, str]]:
    """The connections, read from their one definition in `fmu/src/models/system.rs`."""
    text = (REPO / "fmu" / "src" / "models" / "system.rs").read_text(encoding="utf-8")
    block = text[text.index("pub const CONNECTIONS") : text.index("];", text.index("pub const CONNECTIONS"))]
    pairs = re.findall(r'\("([\w.]+)",\s*"([\w.]+)"\)', block)
    if len(pairs) != 15:
        raise RuntimeError(f"expected 15 connections in fmu/src/models/system.rs, found {len(pairs)}")
    return pairs


def _var(name: str, causality: str, type_: str = "Real", start: str | None = None,
         variability: str | None = None, description: str | None = None) -> ModelVariable:
    if variability is None:
        variability = {"parameter": "fixed", "input": "continuous", "output": "continuous"}[causality]
    initial = {"parameter": "exact", "output": "calculated"}.get(causality)
    return ModelVariable(name=name, type=type_, causality=causality, variability=variability,
                         initial=initial, start=start, description=description)


def build(f16_fmu: Path, autopilot_fmu: Path, out: Path, stop_time_s: float = STOP_TIME_S) -> Path:
    """Write the container FMU `out` from the two component FMUs."""
    md = {"f16": read_model_description(f16_fmu), "autopilot": read_model_description(autopilot_fmu)}
    comps = {name: Component(name=name, filename=Path(path), modelDescription=md[name])
             for name, path in (("f16", f16_fmu), ("autopilot", autopilot_fmu))}
    cvars = {name: {v.name: v for v in m.modelVariables} for name, m in md.items()}

    # fmpy 0.3.32 writes a connection's type as the variable's FMI 2 type name ("Real"), which
    # its container binary does not parse (it expects "Float64", as fmpy already maps for the
    # container's own variables): connect copies typed "Float64" (the binary then calls
    # fmi2GetReal/fmi2SetReal on the FMI 2 components).
    def f64(v: ModelVariable) -> ModelVariable:
        return evolve(v, type="Float64") if v.type == "Real" else v

    conns = []
    for src, dst in connections():
        a, b = ("autopilot", "f16") if src.startswith("command.") else ("f16", "autopilot")
        conns.append(Connection(comps[a], [f64(cvars[a][src])], comps[b], [f64(cvars[b][dst])]))

    mappings: dict[ModelVariable, list] = {}
    model_variables = [ModelVariable(name="time", type="Real", causality="independent",
                                     variability="continuous", description="simulation time")]

    def expose(v: ModelVariable, targets: list[tuple[str, str]]) -> None:
        model_variables.append(v)
        mappings[v] = [(comps[c], cvars[c][n]) for c, n in targets]

    f16_start = {v.name: v.start for v in md["f16"].modelVariables}
    for name, desc in (("alt_cmd_ft", "commanded altitude, ft"),
                       ("heading_cmd_deg", "commanded heading, deg"),
                       ("vt_cmd_fps", "commanded true airspeed, ft/s")):
        # Discrete: fmpy then holds each input value between the signal's rows instead of
        # interpolating, which would round a constant (1 − w)·a + w·a away from a.
        start = cvars["autopilot"][name].start
        expose(_var(name, "input", start=start, variability="discrete", description=desc),
               [("autopilot", name)])
    for name, f16_name, ap_name, desc in (
        ("vt_fps", "initial.vt_fps", "trim.vt_fps", "initial trimmed airspeed and feed-forward trim, ft/s"),
        ("alt_ft", "initial.alt_ft", "trim.alt_ft", "initial trimmed altitude and feed-forward trim, ft"),
        ("xcg", "aircraft.xcg", "trim.xcg", "c.g. position, fraction of the mean chord"),
    ):
        expose(_var(name, "parameter", start=f16_start[f16_name], description=desc),
               [("f16", f16_name), ("autopilot", ap_name)])
    expose(_var("actuators", "parameter", "Boolean", start="true",
                description="fly with the F-16 servo actuators"), [("f16", "aircraft.actuators")])
    expose(_var("turbulence_severity", "parameter", "Integer", start="0",
                description="Dryden turbulence: 0 none, 1 light, 2 moderate, 3 severe"),
           [("f16", "turbulence.severity")])
    expose(_var("turbulence_seed", "parameter", "Integer", start="1",
                description="seed of the turbulence generator"), [("f16", "turbulence.seed")])
    expose(_var("recording_path", "parameter", "String", start="",
                description="the F-16's rerun recording (.rrd); empty = off"),
           [("f16", "recording.path")])
    for v in md["f16"].modelVariables:
        if v.causality == "output" and v.name.split(".")[0] in ("state", "surface", "output", "deg"):
            expose(_var(f"f16.{v.name}", "output", description=v.description), [("f16", v.name)])
    for v in md["autopilot"].modelVariables:
        if v.causality == "output":
            expose(_var(f"autopilot.{v.name}", "output", variability="discrete",
                        description=v.description), [("autopilot", v.name)])

    model_description = ModelDescription(
        fmiVersion="2.0",
        modelName="F16Autopilot",
        instantiationToken="",
        description="acsim F-16 (F16.fmu, with actuators) flown by the acsim autopilot "
                    "(Autopilot.fmu); fmpy container FMU, Jacobi master with a 0.02 s step",
        generationTool="acsim fmu/system.py with fmpy.container_fmu",
        defaultExperiment=DefaultExperiment(startTime="0", stopTime=f"{stop_time_s:g}",
                                            stepSize=f"{STEP_S:g}"),
        coSimulation=CoSimulation(fixedInternalStepSize=STEP_S),
        modelVariables=model_variables,
    )
    config = Configuration(parallelDoStep=False, modelDescription=model_description,
                           components=list(comps.values()), connections=conns,
                           variableMappings=mappings)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="acsim-container-"))
    try:
        create_container_fmu(config, work, work / out.name)
        complete_model_structure(work / out.name)
        shutil.move(str(work / out.name), out)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return out


def model_structure(description_xml: str) -> str:
    """The ``<ModelStructure>`` of a Co-Simulation model description: every output in
    ``Outputs``, and in ``InitialUnknowns`` every output with ``initial`` calculated or
    approx (FMI 2.0 Sec. 2.2.8). No ``dependencies`` attributes: each unknown may depend on
    every known, which is what the container's outputs do (they are its components' outputs
    after a Jacobi step)."""
    root = ET.fromstring(description_xml)
    outputs, initial = [], []
    for index, v in enumerate(root.iter("ScalarVariable"), start=1):
        if v.get("causality") == "output":
            outputs.append(index)
            if v.get("initial", "calculated") in ("calculated", "approx"):
                initial.append(index)
    lines = ["  <ModelStructure>", "    <Outputs>"]
    lines += [f'      <Unknown index="{i}"/>' for i in outputs]
    lines += ["    </Outputs>", "    <InitialUnknowns>"]
    lines += [f'      <Unknown index="{i}"/>' for i in initial]
    lines += ["    </InitialUnknowns>", "  </ModelStructure>"]
    return "\n".join(lines)


def complete_model_structure(fmu: Path) -> None:
    """Replace the empty ``<ModelStructure/>`` fmpy 0.3.32's container builder writes (which a
    strict importer refuses: 36 outputs, 0 in the model structure) with the complete one."""
    fmu = Path(fmu)
    with zipfile.ZipFile(fmu) as z:
        entries = [(info, z.read(info)) for info in z.infolist()]
    text = next(data for info, data in entries if info.filename == "modelDescription.xml").decode()
    empty = re.search(r"[ \t]*<ModelStructure\s*/>|[ \t]*<ModelStructure>\s*</ModelStructure>", text)
    if empty is None:
        raise ValueError(f"{fmu}: expected an empty <ModelStructure/> from fmpy's container builder")
    text = text[: empty.start()] + model_structure(text) + text[empty.end() :]
    tmp = fmu.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for info, data in entries:
            z.writestr(info, text.encode() if info.filename == "modelDescription.xml" else data)
    tmp.replace(fmu)


def read_commands(path: Path) -> np.ndarray:
    """The command schedule CSV (`t_s,alt_cmd_ft,heading_cmd_deg,vt_cmd_fps`, `#` comments)."""
    rows = [line for line in Path(path).read_text(encoding="utf-8").splitlines()
            if line.strip() and not line.lstrip().startswith("#")]
    header = [h.strip() for h in rows[0].split(",")]
    if header != ["t_s", "alt_cmd_ft", "heading_cmd_deg", "vt_cmd_fps"]:
        raise ValueError(f"{path}: header {header}")
    return np.array([[float(x) for x in r.split(",")] for r in rows[1:]])


def command_signal(commands: np.ndarray, stop_time_s: float) -> np.ndarray:
    """fmpy's input signal for the container: each command held from its time on (each
    change is a pair of rows at the same time, fmpy's way of writing a step)."""
    rows = [tuple(commands[0])]
    for c in commands[1:]:
        rows.append((c[0], *rows[-1][1:]))
        rows.append(tuple(c))
    rows.append((max(stop_time_s, rows[-1][0]) + 1.0, *rows[-1][1:]))
    return np.array(rows, dtype=[("time", "f8"), ("alt_cmd_ft", "f8"),
                                 ("heading_cmd_deg", "f8"), ("vt_cmd_fps", "f8")])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--f16", type=Path, required=True)
    ap.add_argument("--autopilot", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--stop-time-s", type=float, default=STOP_TIME_S)
    a = ap.parse_args()
    print(f"wrote {build(a.f16, a.autopilot, a.out, a.stop_time_s)}")


if __name__ == "__main__":
    main()
