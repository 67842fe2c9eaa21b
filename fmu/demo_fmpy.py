"""Fly the demo scenario through the F-16 FMU under fmpy and compare it with the native run.

The schedule (demo/scenario.csv: increments on the trimmed controls, zero-order hold) becomes
an fmpy input signal; the trimmed controls come from the native run's first row (they equal
the FMU's `trim.*` outputs). Writes the FMU's flight as CSV (same header as `acsim simulate
--out`: t_s, states, controls, outputs), its rerun recording (the FMU's `recording.path`
parameter) and a plot of both flights.

Usage:
    python fmu/demo_fmpy.py --fmu target/fmu/F16.fmu --native demo/out/flight.csv \
        --schedule demo/scenario.csv --csv demo/out/fmu_flight.csv \
        --rrd demo/out/fmu_flight.rrd --png demo/out/fmu_vs_native.png
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

STATES = ["vt_fps", "alpha_rad", "beta_rad", "phi_rad", "theta_rad", "psi_rad", "p_rps",
          "q_rps", "r_rps", "north_ft", "east_ft", "alt_ft", "power_pct"]
CONTROLS = ["throttle", "elevator_deg", "aileron_deg", "rudder_deg"]
OUTPUTS = ["an_g", "alat_g", "mach", "qbar_psf", "thrust_lbf"]


def read_csv(path: Path) -> dict[str, np.ndarray]:
    """A CSV with a header row, as columns by name."""
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    data = np.array(rows[1:], dtype=np.float64)
    return {name: data[:, i] for i, name in enumerate(rows[0])}


def schedule_signal(schedule: Path, trim: dict[str, float], stop_s: float,
                    held: dict[str, float] | None = None) -> np.ndarray:
    """The schedule as an fmpy input signal: the four controls, plus every other FMU input
    (`held`, by variable name) at a constant value. A repeated time marks each step change
    (fmpy applies the right-hand value from that time on, as the CLI does)."""
    held = held or {}
    lines = [ln for ln in schedule.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    header = [h.strip() for h in lines[0].split(",")]
    if header[0] != "t_s":
        raise SystemExit(f"{schedule}: first column must be t_s, not {header[0]!r}")
    unknown = [h for h in header[1:] if h not in CONTROLS]
    if unknown:
        raise SystemExit(f"{schedule}: unknown columns {unknown}; the schedule sets {CONTROLS}")
    dtype = [("time", np.float64)] + [(f"input.{c}", np.float64) for c in CONTROLS] \
        + [(name, np.float64) for name in held]
    fixed = tuple(held.values())
    current = dict(trim)
    rows: list[tuple[float, ...]] = []
    for ln in lines[1:]:
        cells = [float(x) for x in ln.split(",")]
        t = cells[0]
        if rows:
            rows.append((t, *[current[c] for c in CONTROLS], *fixed))
        for name, dv in zip(header[1:], cells[1:]):
            current[name] = trim[name] + dv
        rows.append((t, *[current[c] for c in CONTROLS], *fixed))
    rows.append((stop_s, *[current[c] for c in CONTROLS], *fixed))
    return np.array(rows, dtype=dtype)


def held_inputs(fmu: Path) -> dict[str, float]:
    """The FMU's inputs that the schedule does not set (the steady wind), at their start values,
    so that fmpy is given every input and warns of none."""
    from fmpy import read_model_description

    scheduled = {f"input.{c}" for c in CONTROLS}
    return {v.name: float(v.start or 0.0) for v in read_model_description(str(fmu)).modelVariables
            if v.causality == "input" and v.name not in scheduled}


def fly(fmu: Path, schedule: Path, trim: dict[str, float], stop_s: float, dt_s: float,
        rrd: Path | None = None) -> np.ndarray:
    """The scheduled flight through the FMU (fmpy simulate_fmu)."""
    from fmpy import simulate_fmu

    start = {"recording.path": str(rrd)} if rrd else {}
    return simulate_fmu(str(fmu), stop_time=stop_s, output_interval=dt_s, start_values=start,
                        input=schedule_signal(schedule, trim, stop_s, held_inputs(fmu)),
                        output=[f"state.{s}" for s in STATES] + [f"input.{c}" for c in CONTROLS]
                        + [f"output.{o}" for o in OUTPUTS])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", type=Path, required=True)
    ap.add_argument("--native", type=Path, required=True, help="CSV of `acsim simulate --out`")
    ap.add_argument("--schedule", type=Path, required=True)
    ap.add_argument("--csv", type=Path, required=True)
    ap.add_argument("--rrd", type=Path)
    ap.add_argument("--png", type=Path)
    a = ap.parse_args()

    native = read_csv(a.native)
    t = native["t_s"]
    dt = float(t[1] - t[0])
    trim = {c: float(native[c][0]) for c in CONTROLS}
    r = fly(a.fmu, a.schedule, trim, float(t[-1]), round(dt, 12), a.rrd)

    cols = [("t_s", "time")] + [(s, f"state.{s}") for s in STATES] + [(c, f"input.{c}") for c in CONTROLS] \
        + [(o, f"output.{o}") for o in OUTPUTS]
    with a.csv.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow([c for c, _ in cols])
        for row in r:
            w.writerow([repr(float(row[k])) for _, k in cols])

    worst = max(float(np.max(np.abs(r[f"state.{s}"] - native[s]))) / max(1.0, float(np.max(np.abs(native[s]))))
                for s in STATES)
    print(f"FMU under fmpy vs native: {len(r)} samples, largest scaled state difference {worst:.3e}")
    print(f"wrote {a.csv}" + (f", {a.rrd}" if a.rrd else ""))

    if a.png:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        panels = [("vt_fps", 1.0, "VT [ft/s]"), ("alpha_rad", 57.29577951308232, "alpha [deg]"),
                  ("theta_rad", 57.29577951308232, "theta [deg]"), ("phi_rad", 57.29577951308232, "phi [deg]"),
                  ("alt_ft", 1.0, "altitude [ft]"), ("q_rps", 57.29577951308232, "q [deg/s]")]
        fig, axes = plt.subplots(len(panels), 1, figsize=(10, 12), sharex=True)
        for ax, (s, k, label) in zip(axes, panels):
            ax.plot(t, native[s] * k, lw=2.5, alpha=0.5, label="native acsim simulate")
            ax.plot(r["time"], r[f"state.{s}"] * k, "--", lw=1, label="FMU under fmpy")
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
        axes[0].legend(loc="best")
        axes[0].set_title(f"F16.fmu (fmpy) vs native: largest scaled difference {worst:.1e}")
        axes[-1].set_xlabel("t [s]")
        fig.tight_layout()
        fig.savefig(a.png, dpi=100)
        print(f"wrote {a.png}")


if __name__ == "__main__":
    main()
