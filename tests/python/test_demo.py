"""The demo's outputs (written by `make demo`): the CSV has the documented columns and the
flown scenario, and the PNG is a real image of the documented size."""
import csv
import os
import struct
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "demo" / "out"
CSV = Path(os.environ.get("ACSIM_CSV", OUT / "flight.csv"))
PNG = Path(os.environ.get("ACSIM_PNG", OUT / "flight.png"))

STATES = ["vt_fps", "alpha_rad", "beta_rad", "phi_rad", "theta_rad", "psi_rad", "p_rps", "q_rps",
          "r_rps", "north_ft", "east_ft", "alt_ft", "power_pct"]
CONTROLS = ["throttle", "elevator_deg", "aileron_deg", "rudder_deg"]
OUTPUTS = ["an_g", "alat_g", "mach", "qbar_psf", "thrust_lbf", "an_pilot_g"]


@pytest.fixture(scope="module")
def flight():
    if not CSV.exists():
        pytest.fail(f"{CSV} missing: run `make demo` first")
    with CSV.open() as f:
        header = next(csv.reader(f))
    return header, np.genfromtxt(CSV, delimiter=",", names=True)


def test_csv_has_the_documented_columns(flight):
    header, _ = flight
    assert header == ["t_s"] + STATES + CONTROLS + OUTPUTS


def test_csv_is_the_60_s_demo_scenario(flight):
    _, d = flight
    assert len(d) == 6001
    assert d["t_s"][0] == 0.0 and d["t_s"][-1] == 60.0
    # Trimmed start at 600 ft/s and 10 000 ft: nothing moves before the doublet at 5 s.
    before = d["t_s"] < 5.0
    assert np.allclose(d["vt_fps"][before], 600.0, atol=1e-6)
    assert np.allclose(d["alt_ft"][before], 10000.0, atol=1e-6)
    # The doublet pitches the aircraft, the turn changes heading, the roll goes round once.
    assert np.ptp(d["q_rps"]) > 0.1
    assert np.degrees(d["psi_rad"][-1]) > 45.0
    assert np.degrees(np.ptp(d["phi_rad"][d["t_s"] > 40.0])) > 300.0
    # Level flight pulls about 1 g (AN is the body-z specific force: cos(alpha) less the thrust
    # component, 0.9993 g here); the turn at 60 degrees of bank about 2 g.
    assert abs(d["an_g"][0] - 1.0) < 0.01
    assert 1.7 < d["an_g"][(d["t_s"] > 20) & (d["t_s"] < 28)].mean() < 2.3


def png_size(path):
    with path.open("rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG file"
    assert head[12:16] == b"IHDR"
    return struct.unpack(">II", head[16:24])


def test_png_is_a_real_image_of_the_documented_size():
    if not PNG.exists():
        pytest.fail(f"{PNG} missing: run `make demo` first")
    assert png_size(PNG) == (1200, 1500)
    # A plot, not a blank canvas: a multi-panel figure compresses to well over 50 kB.
    assert PNG.stat().st_size > 50_000
