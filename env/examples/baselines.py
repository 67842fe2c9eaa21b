"""Returns of reference policies on ``acsim/F16AltitudeHold-v0`` (the table in env/README.md).

Every policy flies the same seeded episodes (seeds 0..N-1, full 600-step episodes at 10 Hz,
actuators on — the env's defaults): a zero action, uniformly random actions, the trim action
held, the CEM policy trained by ``train_cem.py`` (default settings), and the core autopilot
(``acsim.AutopilotPolicy``).

    python env/examples/baselines.py --episodes 20
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import time
from pathlib import Path
from typing import Any, Callable

import gymnasium as gym
import numpy as np

import acsim

ENV_ID = "acsim/F16AltitudeHold-v0"
Policy = Callable[[np.ndarray, dict[str, Any]], np.ndarray]


def evaluate(make_policy: Callable[[gym.Env], Policy], episodes: int, **env_kwargs: Any) -> np.ndarray:
    """Return of each seeded episode, and the final |altitude error| (ft), as rows."""
    env = gym.make(ENV_ID, **env_kwargs)
    pol = make_policy(env)
    out = []
    for seed in range(episodes):
        obs, info = env.reset(seed=seed)
        ret, done = 0.0, False
        while not done:
            obs, r, term, trunc, info = env.step(pol(obs, info))
            ret += float(r)
            done = term or trunc
        out.append((ret, abs(info["state"][11] - info["target"][0])))
    env.close()
    return np.array(out)


def load_cem() -> Any:
    path = Path(__file__).with_name("train_cem.py")
    spec = importlib.util.spec_from_file_location("train_cem", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["train_cem"] = mod
    spec.loader.exec_module(mod)
    return mod


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--cem-iterations", type=int, default=30)
    a = p.parse_args()
    cem = load_cem()
    t0 = time.perf_counter()
    _, params = cem.train(iterations=a.cem_iterations, verbose=False, return_policy=True)
    print(f"CEM trained in {time.perf_counter() - t0:.0f} s ({a.cem_iterations} iterations)")
    rng = np.random.default_rng(0)
    policies: dict[str, Callable[[gym.Env], Policy]] = {
        "zero action": lambda env: lambda o, i: np.zeros(4, np.float32),
        "random actions": lambda env: lambda o, i: rng.uniform(-1, 1, 4).astype(np.float32),
        "trim action held": lambda env: lambda o, i, a=env.unwrapped.trim_action: a,
        "CEM (train_cem.py)": lambda env: lambda o, i: cem.policy(params, o),
        "autopilot (acsim.AutopilotPolicy)": acsim.AutopilotPolicy,
    }
    print(f"{ENV_ID}, {a.episodes} seeded episodes of 600 steps (max return 600)")
    print(f"| policy | mean return | min | max | mean final altitude error (ft) |")
    print(f"|---|---:|---:|---:|---:|")
    for name, make in policies.items():
        r = evaluate(make, a.episodes)
        print(f"| {name} | {r[:, 0].mean():.1f} | {r[:, 0].min():.1f} | {r[:, 0].max():.1f} | {r[:, 1].mean():.1f} |")


if __name__ == "__main__":
    main()
