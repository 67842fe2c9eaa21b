"""Fly the autopilot command sequence through the F16Autopilot system model under fmpy.

One `fmpy.simulate_fmu` call runs the container FMU (F16.fmu with actuators, flown by
Autopilot.fmu; see fmu/system.py) through the commands of `demo/autopilot_commands.csv`
(climb 2000 ft, turn 90°, speed up 100 ft/s) and writes into the output folder:

    autopilot.csv   time, commands, states, surfaces and surface commands
    autopilot.png   commands vs responses (altitude, heading, airspeed) and the surfaces
    autopilot.rrd   the F-16 FMU's own rerun recording (its `recording.path` parameter,
                    passed through the container's `recording_path`)

Usage:
    python fmu/demo_autopilot.py --fmu target/fmu/F16Autopilot.fmu \
        --commands demo/autopilot_commands.csv --out demo/out
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
_bytecode, sys.dont_write_bytecode = sys.dont_write_bytecode, True
import system  # noqa: E402

sys.dont_write_bytecode = _bytecode

COMMANDS = ["alt_cmd_ft", "heading_cmd_deg", "vt_cmd_fps"]
STATES = ["vt_fps", "alpha_rad", "beta_rad", "phi_rad", "theta_rad", "psi_rad", "p_rps", "q_rps",
          "r_rps", "north_ft", "east_ft", "alt_ft", "power_pct"]
CONTROLS = ["throttle", "elevator_deg", "aileron_deg", "rudder_deg"]


def fly(fmu: Path, commands: Path, stop_time_s: float, rrd: Path | None) -> np.ndarray:
    """The flight: one simulate_fmu call on the container."""
    signal = system.command_signal(system.read_commands(commands), stop_time_s)
    outputs = (COMMANDS + [f"f16.state.{s}" for s in STATES]
               + [f"f16.surface.{c}" for c in CONTROLS]
               + [f"autopilot.command.{c}" for c in CONTROLS] + ["f16.output.an_g"])
    start = {"recording_path": str(rrd)} if rrd else {}
    return simulate_fmu(str(fmu), stop_time=stop_time_s, output_interval=system.STEP_S,
                        input=signal, output=outputs, start_values=start)


def plot(r: np.ndarray, png: Path) -> None:
    t = r["time"]
    fig, ax = plt.subplots(5, 1, figsize=(10, 13), sharex=True)
    ax[0].plot(t, r["f16.state.alt_ft"], label="altitude")
    ax[0].plot(t, r["alt_cmd_ft"], "--", label="command")
    ax[0].set_ylabel("altitude, ft")
    ax[1].plot(t, np.degrees(np.unwrap(r["f16.state.psi_rad"])), label="heading")
    ax[1].plot(t, r["heading_cmd_deg"], "--", label="command")
    ax[1].plot(t, np.degrees(r["f16.state.phi_rad"]), ":", label="bank")
    ax[1].set_ylabel("deg")
    ax[2].plot(t, r["f16.state.vt_fps"], label="airspeed")
    ax[2].plot(t, r["vt_cmd_fps"], "--", label="command")
    ax[2].set_ylabel("VT, ft/s")
    for c, color in zip(CONTROLS[1:], ("C0", "C1", "C2")):
        ax[3].plot(t, r[f"f16.surface.{c}"], color=color, label=f"{c} (position)")
        ax[3].plot(t, r[f"autopilot.command.{c}"], "--", color=color, lw=0.8, label="command")
    ax[3].set_ylabel("surfaces, deg")
    ax[4].plot(t, r["f16.surface.throttle"], label="throttle")
    ax[4].plot(t, r["f16.output.an_g"] / 10, label="AN / 10, g")
    ax[4].set_xlabel("time, s")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(loc="best", fontsize=8)
    fig.suptitle("acsim F16Autopilot (fmpy container: F16.fmu + Autopilot.fmu): "
                 "climb 2000 ft, turn 90°, +100 ft/s")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=Path, required=True, help="the F16Autopilot container FMU")
    ap.add_argument("--commands", type=Path, required=True, help="command schedule CSV")
    ap.add_argument("--out", type=Path, required=True, help="output folder")
    ap.add_argument("--stop-time-s", type=float, default=system.STOP_TIME_S)
    ap.add_argument("--no-rrd", action="store_true", help="no rerun recording")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    rrd = None if a.no_rrd else a.out / "autopilot.rrd"
    t0 = time.perf_counter()
    r = fly(a.fmu, a.commands, a.stop_time_s, rrd)
    wall = time.perf_counter() - t0
    csv = a.out / "autopilot.csv"
    np.savetxt(csv, np.column_stack([r[n] for n in r.dtype.names]), delimiter=",",
               header=",".join(r.dtype.names), comments="", fmt="%.17g")
    plot(r, a.out / "autopilot.png")
    last = r[-1]
    print(f"flew {last['time']:.0f} s ({len(r)} samples) in {wall:.2f} s: altitude "
          f"{last['f16.state.alt_ft']:.1f} ft, heading {np.degrees(last['f16.state.psi_rad']):.2f} deg, "
          f"VT {last['f16.state.vt_fps']:.2f} ft/s")
    print(f"wrote {csv}, {a.out / 'autopilot.png'}" + (f", {rrd}" if rrd else ""))


if __name__ == "__main__":
    main()
