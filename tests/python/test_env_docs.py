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
