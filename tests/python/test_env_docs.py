"""Each env's docstring is its spec: the sections of Gymnasium's template, and observation and
reward tables that match the Rust task layout row by row."""

from __future__ import annotations

import re

import pytest

import gymnasium as gym  # noqa: E402  (make test installs it)
import acsim  # noqa: E402  (make test builds and installs the wheel)
from acsim import _core  # noqa: E402

SECTIONS = [
    "## Description",
    "## Action Space",
    "## Observation Space",
    "## Rewards",
    "## Starting State",
    "## Info",
    "## Episode End",
    "## Arguments",
    "## Vectorized environment",
    "## Version History",
]


@pytest.mark.parametrize("env_id", list(acsim.ENV_IDS))
def test_docstring_is_the_spec(env_id):
    env = gym.make(env_id).unwrapped
    doc = type(env).__doc__
    for s in SECTIONS:
        assert s in doc, (env_id, s)
    obs_names, terms, targets = _core.task_layout(env._task_name)
    rows = re.findall(r"^\s*\|\s*(\d+)\s*\|\s*(\w+)\s*\|", doc.split("## Observation Space")[1].split("## Rewards")[0], re.M)
    assert [(int(i), n) for i, n in rows] == list(enumerate(obs_names))
    assert f"({len(obs_names)},)" in doc and env.observation_space.shape == (len(obs_names),)
    reward_rows = re.findall(r"^\s*\|\s*(\w+)\s*\|", doc.split("## Rewards")[1].split("## Starting State")[0], re.M)
    assert [r for r in reward_rows if r != "Term"] == list(terms)
    for t in targets:
        assert f"``{t}``" in doc
    assert env_id in doc
    vec_doc = type(gym.make_vec(env_id, num_envs=1)).__doc__
    assert "SyncVectorEnv" in vec_doc


def test_package_readme_example_runs(tmp_path, monkeypatch):
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "env" / "README.md").read_text()
    code = text.split("```python")[1].split("```")[0]
    if not acsim.HAS_RERUN:
        code = code.replace('traj.save_rrd("flight.rrd")', "pass")
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "env/README.md", "exec"), {})


_PENALTY = re.compile(r"^−([\d.]+) · min\(.+ / ([\d.]+) ?(°|ft/s|ft|rad|)?, 1\)$")


@pytest.mark.parametrize("env_id", list(acsim.ENV_IDS))
def test_reward_rows_carry_the_rust_values(env_id):
    """Each reward row's weight and scale, read back from the docstring, are the Rust table's."""
    import math

    env = gym.make(env_id).unwrapped
    section = type(env).__doc__.split("## Rewards")[1].split("## Starting State")[0]
    cells = dict(re.findall(r"^\s*\|\s*(\w+)\s*\|\s*(.+?)\s*\|\s*$", section, re.M))
    terms = _core.task_rewards(env._task_name)
    assert [t["name"] for t in terms] == _core.task_layout(env._task_name)[1]
    for t in terms:
        cell = cells[t["name"]]
        if t["kind"] == "penalty":
            m = _PENALTY.match(cell)
            assert m, (t["name"], cell)
            scale = math.radians(float(m[2])) if m[3] == "°" else float(m[2])
            assert math.isclose(float(m[1]), t["weight"]), (t["name"], cell)
            assert math.isclose(scale, t["scale"], rel_tol=1e-12), (t["name"], cell)
        else:
            assert cell.startswith(f"+{t['weight']:g}"), (t["name"], cell)


def test_env_defaults_are_the_rust_ones():
    import inspect

    from acsim.envs import F16AltitudeHoldEnv, F16AltitudeHoldVectorEnv

    d = _core.ENV_DEFAULTS
    for cls in (F16AltitudeHoldEnv, F16AltitudeHoldVectorEnv):
        params = inspect.signature(cls.__init__).parameters
        assert {k: params[k].default for k in d} == d
    doc = F16AltitudeHoldEnv.__doc__
    for k, v in d.items():
        assert f"{k}={v!r}" in doc
