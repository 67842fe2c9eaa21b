"""``import acsim`` stays light: no torch, SB3 or Ray (in this venv and in the project venv);
each adapter imports only its own learner."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PROJECT_PY = ROOT / ".venv" / "bin" / "python"

HEAVY = ("torch", "stable_baselines3", "ray")
PROBE = """
import sys
{imports}
loaded = sorted(m for m in {heavy!r} if m in sys.modules)
print(",".join(loaded))
"""


def _loaded(python: str, imports: str) -> list[str]:
    code = PROBE.format(imports=imports, heavy=HEAVY)
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    out = subprocess.run([python, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    last = out.stdout.strip().splitlines()[-1] if out.stdout.strip() else ""
    return [m for m in last.split(",") if m]


def _interpreters() -> list[str]:
    pys = [sys.executable]
    if PROJECT_PY.exists() and PROJECT_PY.resolve() != Path(sys.executable).resolve():
        pys.append(str(PROJECT_PY))
    return pys


@pytest.mark.parametrize("python", _interpreters(), ids=lambda p: Path(p).parents[1].name)
def test_import_acsim_is_light(python):
    imports = "import acsim, gymnasium as gym\nenv = gym.make('acsim/F16AltitudeHold-v0')\nenv.reset(seed=0)"
    assert _loaded(python, imports) == []


@pytest.mark.sb3
def test_sb3_adapter_does_not_import_ray():
    assert "ray" not in _loaded(sys.executable, "import acsim.sb3")


@pytest.mark.ray
def test_rllib_adapter_does_not_import_sb3():
    assert "stable_baselines3" not in _loaded(sys.executable, "import acsim.rllib")
