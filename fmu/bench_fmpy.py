"""Cost of one fmi2DoStep (F-16, 100 Hz, one RK4 sub-step) as a Python master sees it, side
by side with the native core, all measured in this run:

- native (the baseline of the ratios): the core's simulation step itself, no recording, through
  the Python package: `acsim.Simulation` set up as the FMU's default scenario (F-16, xcg 0.3,
  trimmed wings-level at 600 ft/s and 10 000 ft, RK4, no actuators, calm air, internal step
  0.01 s), controls held at trim, timed as `Simulation.step(N * 0.01)`: N RK4 steps of 0.01 s in
  one native call (best of 5), per step. The per-call bookkeeping of a step (envelope and ground
  checks) then runs once per N steps, so this is the integration cost; the next two rows bracket
  it with one `Simulation.step(0.01)` per Python call, raw and minus the Python->native call
  overhead (a loop of the `time_s` getter, measured here).
- CLI:         `acsim simulate` flying 600 s, its reported wall time per step; this includes
               the CLI's trajectory recording (shown for reference, not the baseline)
- ctypes:      the FMU's fmi2DoStep called through a bare ctypes function pointer
- FMU2Slave:   fmpy's FMU2Slave.doStep
- cycle:       FMU2Slave setReal(4 inputs) + doStep + getReal(13 states)
- simulate_fmu: fmpy's simulate_fmu per communication step (incl. its recorder)

Usage: python fmu/bench_fmpy.py [--fmu target/fmu/F16.fmu] [--acsim target/release/acsim]
"""

from __future__ import annotations

import argparse
import ctypes
import os
import re
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

import acsim

REPO = Path(__file__).resolve().parents[1]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
DT = 0.01


def best_ns(n: int, f, repeat: int = 5) -> float:  # noqa: ANN001
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        f(n)
        best = min(best, (time.perf_counter() - t) * 1e9 / n)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", type=Path, default=TARGET / "fmu" / "F16.fmu")
    ap.add_argument("--acsim", type=Path, default=TARGET / "release" / "acsim")
    ap.add_argument("--steps", type=int, default=20_000)
    a = ap.parse_args()

    # Native: the CLI flies 600 s (60 000 steps) and reports its wall time.
    out = subprocess.run([str(a.acsim), "simulate", "--aircraft", "f16", "--xcg", "0.3", "--vt-fps", "600",
                          "--alt-ft", "10000", "--duration-s", "600", "--dt-s", str(DT), "--integrator", "rk4",
                          "--quiet"], capture_output=True, text=True, check=True)
    m = re.search(r"\((\d+) steps of .*?\) in ([0-9.]+) s wall", out.stdout)
    assert m, out.stdout
    cli_ns = float(m.group(2)) * 1e9 / int(m.group(1))

    # Native: the step itself, without recording, in the FMU's default scenario.
    trim = acsim.F16(xcg=0.3).trim(vt_fps=600.0, alt_ft=10_000.0)
    assert trim.kind == "wings_level", trim.kind

    def new_sim() -> acsim.Simulation:
        return acsim.Simulation(acsim.F16(xcg=0.3), trim.state, trim.controls, integrator="rk4", max_step_s=DT)

    sim = new_sim()
    native_ns = best_ns(a.steps, lambda n: sim.step(n * DT))  # n RK4 steps of DT in one native call
    assert not sim.ended
    per_call = new_sim()

    def call_steps(n: int) -> None:
        step = per_call.step
        for _ in range(n):
            step(DT)

    def getter_calls(n: int) -> None:
        for _ in range(n):
            per_call.time_s  # noqa: B018

    call_ns = best_ns(a.steps, call_steps)
    overhead_ns = best_ns(a.steps, getter_calls)

    d = Path(tempfile.mkdtemp(prefix="acsim-bench-"))
    try:
        unzipped = extract(str(a.fmu), str(d))
        md = read_model_description(unzipped)
        by_name = {v.name: v.valueReference for v in md.modelVariables}
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="F16", instanceName="bench")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        k = [0]

        def slave_steps(n: int) -> None:
            for _ in range(n):
                fmu.doStep(k[0] * DT, DT)
                k[0] += 1

        raw = fmu.dll.fmi2DoStep
        raw.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        raw.restype = ctypes.c_int
        comp = fmu.component

        def raw_steps(n: int) -> None:
            for _ in range(n):
                assert raw(comp, k[0] * DT, DT, 1) == 0
                k[0] += 1

        inputs = [by_name[f"input.{c}"] for c in ("throttle", "elevator_deg", "aileron_deg", "rudder_deg")]
        states = [v.valueReference for v in md.modelVariables if v.name.startswith("state.")]
        u = fmu.getReal([by_name[f"trim.{c}"] for c in ("throttle", "elevator_deg", "aileron_deg", "rudder_deg")])

        def cycles(n: int) -> None:
            for _ in range(n):
                fmu.setReal(inputs, u)
                fmu.doStep(k[0] * DT, DT)
                fmu.getReal(states)
                k[0] += 1

        raw_ns = best_ns(a.steps, raw_steps)
        slave_ns = best_ns(a.steps, slave_steps)
        cycle_ns = best_ns(a.steps, cycles)
        fmu.terminate()
        fmu.freeInstance()

        t = time.perf_counter()
        r = simulate_fmu(str(a.fmu), stop_time=60.0, output_interval=DT, output=["state.vt_fps"])
        sim_ns = (time.perf_counter() - t) * 1e9 / (len(r) - 1)
    finally:
        shutil.rmtree(d, ignore_errors=True)

    print(f"F-16, dt = {DT} s, RK4 (one sub-step); ns per step, ratio to native (this run):")
    print(f"  native = Simulation.step, {a.steps} steps in one native call, no recording (best of 5)")
    for name, ns in [("native Simulation.step, N in one call", native_ns),
                     ("Simulation.step per Python call", call_ns),
                     ("  same minus call overhead", call_ns - overhead_ns),
                     ("CLI wall time per step incl. recording", cli_ns),
                     ("fmi2DoStep via bare ctypes", raw_ns),
                     ("fmpy FMU2Slave.doStep", slave_ns), ("fmpy setReal(4)+doStep+getReal(13)", cycle_ns),
                     ("fmpy simulate_fmu, per step", sim_ns)]:
        print(f"  {name:38s} {ns:10.0f} ns  {ns / native_ns:7.1f} x")
    print(f"  (Python->native call overhead, time_s getter: {overhead_ns:.0f} ns)")


if __name__ == "__main__":
    main()
