"""Overhead of the RL adapters over the raw native vector env, measured in the same run.

    .venv-rl/bin/python env/bench_adapters.py            # N=64, AltitudeHold, random actions

Every variant steps the same task with the same pre-drawn random actions (uniform in
[-1, 1]), so episodes end (crash/envelope) and autoresets are part of the cost:

* native   ``gymnasium.make_vec(id, N)`` (NEXT_STEP) — the floor;
* native/same_step  the same in SAME_STEP mode (what the SB3 adapter wraps);
* sb3      ``acsim.sb3.AcsimVecEnv`` (the bare adapter) and ``acsim.sb3.make_vec_env``
  (with ``AcsimVecMonitor``, what SB3 trains on); also the bare adapter with every info dict
  read in full each step (what eager per-env dicts would cost) and under SB3's own
  ``VecMonitor``;
* rllib    ``acsim.rllib.EnvCreator(id)({"num_envs": N})`` under RLlib's ``DictInfoToList``
  (what an RLlib EnvRunner steps; skipped without Ray);
* dummy    SB3's ``DummyVecEnv`` of N single envs (the Python per-env loop; for reference).

Prints env-steps/s per variant and its ratio to the native NEXT_STEP env.
"""

from __future__ import annotations

import argparse
import time
from typing import Any, Callable

import gymnasium as gym
import numpy as np

import acsim


def rate(step: Callable[[np.ndarray], Any], actions: np.ndarray, seconds: float) -> float:
    """Env-steps/s of ``step`` over ``actions`` (cycled) for about ``seconds``."""
    n = actions.shape[1]
    steps, t0 = 0, time.perf_counter()
    while True:
        for a in actions:
            step(a)
        steps += len(actions)
        dt = time.perf_counter() - t0
        if dt >= seconds:
            return steps * n / dt


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--env-id", default="acsim/F16AltitudeHold-v0")
    p.add_argument("--num-envs", type=int, default=64)
    p.add_argument("--seconds", type=float, default=2.0, help="per variant and round")
    p.add_argument("--rounds", type=int, default=3, help="interleaved rounds; the best is reported")
    p.add_argument("--no-dummy", action="store_true", help="skip the DummyVecEnv reference")
    a = p.parse_args()
    n, env_id = a.num_envs, a.env_id
    actions = np.random.default_rng(0).uniform(-1, 1, size=(100, n, 4)).astype(np.float32)
    variants: list[tuple[str, Callable[[np.ndarray], Any]]] = []

    native = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point")
    native.reset(seed=0)
    variants.append(("native (NEXT_STEP)", native.step))
    same = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", autoreset_mode="same_step")
    same.reset(seed=0)
    variants.append(("native (SAME_STEP)", same.step))
    try:
        import acsim.sb3 as sb3
    except ImportError as e:
        print(f"sb3: skipped ({e})")
    else:
        bare = sb3.AcsimVecEnv(env_id, n, seed=0)
        bare.reset()
        variants.append(("acsim.sb3.AcsimVecEnv", bare.step))
        mon = sb3.make_vec_env(env_id, n, seed=0)
        mon.reset()
        variants.append(("acsim.sb3.make_vec_env (+ AcsimVecMonitor)", mon.step))
        full = sb3.AcsimVecEnv(env_id, n, seed=0)
        full.reset()

        def read_all(act: np.ndarray) -> None:
            for info in full.step(act)[3]:
                info.copy()

        variants.append(("AcsimVecEnv, every info dict read in full", read_all))
        from stable_baselines3.common.vec_env import VecMonitor

        sbmon = VecMonitor(sb3.AcsimVecEnv(env_id, n, seed=0))
        sbmon.reset()
        variants.append(("AcsimVecEnv + SB3's own VecMonitor", sbmon.step))
        if not a.no_dummy:
            from stable_baselines3.common.vec_env import DummyVecEnv

            dummy = DummyVecEnv([lambda: gym.make(env_id) for _ in range(n)])
            dummy.seed(0)
            dummy.reset()
            variants.append(("SB3 DummyVecEnv of single envs", dummy.step))
    try:
        import acsim.rllib as rl
        from gymnasium.wrappers.vector import DictInfoToList
    except ImportError as e:
        print(f"rllib: skipped ({e})")
    else:
        renv = DictInfoToList(rl.EnvCreator(env_id)({"num_envs": n}))
        renv.reset(seed=0)
        variants.append(("acsim.rllib creator + RLlib's DictInfoToList", renv.step))

    for _, step in variants:  # warm-up
        for act in actions[:10]:
            step(act)
    best = {name: 0.0 for name, _ in variants}
    for _ in range(a.rounds):
        for name, step in variants:
            best[name] = max(best[name], rate(step, actions, a.seconds))
    base = best[variants[0][0]]
    print(f"{env_id}, N={n}, random actions; best of {a.rounds} interleaved rounds of {a.seconds:g} s")
    print(f"| variant | env-steps/s | × native NEXT_STEP |\n|---|---:|---:|")
    for name, _ in variants:
        print(f"| {name} | {best[name]:,.0f} | {best[name] / base:.2f} |")


if __name__ == "__main__":
    main()
