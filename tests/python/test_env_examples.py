"""The examples: the CEM training loop learns (a real check the task is learnable); the SB3
adapter works when stable-baselines3 is installed."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

import acsim  # noqa: E402,F401  (make test builds and installs the wheel)
EXAMPLES = Path(__file__).resolve().parents[2] / "env" / "examples"


def load(name: str):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


def test_cem_improves_the_return():
    cem = load("train_cem")
    history = cem.train(iterations=10, population=32, episodes=8, steps=300, seed=0, verbose=False)
    assert len(history) == 11
    # From the trim-hold policy (no feedback) to one that flies to the target altitude.
    assert max(history[-3:]) > history[0] + 15.0, history


def test_sb3_adapter():
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.env_checker import check_env  # noqa: F401
    from stable_baselines3.common.vec_env import VecEnv

    mod = load("sb3_adapter")
    env = mod.AcsimVecEnv("acsim/F16AltitudeHold-v0", 3, seed=0, max_episode_steps=4)
    assert isinstance(env, VecEnv)
    obs = env.reset()
    assert obs.shape == (3, 16)
    for _ in range(4):
        env.step_async(np.zeros((3, 4), np.float32))
        obs, rew, done, infos = env.step_wait()
    assert done.all() and all("terminal_observation" in i for i in infos)
    assert all(i["TimeLimit.truncated"] for i in infos)
