#!/usr/bin/env python3
"""Plot an acsim trajectory CSV (from `acsim simulate --out`) as a multi-panel PNG.

Usage: plot_flight.py FLIGHT.csv OUT.png [--title TEXT]

The CSV header is `t_s,<state names>,<control names>,<output names>` with unit suffixes
(`vt_fps`, `alpha_rad`, ...); angles are shown in degrees. The figure is 1200 x 1500 px.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

WIDTH_PX, HEIGHT_PX, DPI = 1200, 1500, 100

# (panel title, y label, [(column, label, scale)])
PANELS = [
    ("Airspeed", "ft/s", [("vt_fps", "VT", 1.0)]),
    ("Altitude", "ft", [("alt_ft", "h", 1.0)]),
    ("Incidence", "deg", [("alpha_rad", "alpha", np.degrees(1.0)), ("beta_rad", "beta", np.degrees(1.0))]),
    ("Load factors", "g", [("an_g", "AN", 1.0), ("alat_g", "ALAT", 1.0)]),
    ("Euler angles", "deg", [("phi_rad", "phi", np.degrees(1.0)), ("theta_rad", "theta", np.degrees(1.0)),
                              ("psi_rad", "psi", np.degrees(1.0))]),
    ("Body rates", "deg/s", [("p_rps", "p", np.degrees(1.0)), ("q_rps", "q", np.degrees(1.0)),
                             ("r_rps", "r", np.degrees(1.0))]),
    ("Control surfaces", "deg", [("elevator_deg", "elevator", 1.0), ("aileron_deg", "aileron", 1.0),
                                 ("rudder_deg", "rudder", 1.0)]),
    ("Throttle and power", "%", [("throttle", "throttle", 100.0), ("power_pct", "power", 1.0)]),
]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="acsim flight")
    a = ap.parse_args(argv)
    try:
        data = np.genfromtxt(a.csv, delimiter=",", names=True)
    except OSError as e:
        sys.exit(f"plot_flight: cannot read {a.csv}: {e}")
    if data.size == 0 or "t_s" not in data.dtype.names:
        sys.exit(f"plot_flight: {a.csv} has no `t_s` column or no rows")
    t = data["t_s"]
    fig, axes = plt.subplots(4, 2, figsize=(WIDTH_PX / DPI, HEIGHT_PX / DPI), dpi=DPI, sharex=True)
    for ax, (title, unit, series) in zip(axes.flat, PANELS):
        for col, label, scale in series:
            if col in data.dtype.names:
                ax.plot(t, data[col] * scale, label=label)
        ax.set_title(title)
        ax.set_ylabel(unit)
        ax.grid(True, alpha=0.3)
        if len(series) > 1:
            ax.legend(loc="best", fontsize="small")
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.png, dpi=DPI)
    print(f"wrote {a.png}")


if __name__ == "__main__":
    main()
