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
