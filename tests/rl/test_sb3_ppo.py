"""A short seeded SB3 PPO run on AltitudeHold through acsim.sb3 learns: the trained policy
beats the untrained (initial) one by a stated margin on a fixed evaluation seed set.

Measured with exactly these settings (100 000 env steps, 64 envs, ~20-30 s of learning on the
loaded 2-core VM), deterministic policy, 16 evaluation episodes (seeds 10 000-10 015):

    seed      0      1      2      3      4      5      6      7
    untrained 127.6  118.9  125.8  150.8  102.6  107.3  116.4   83.2
    trained   469.2  436.7  458.3  442.6  430.3  461.8  459.1  425.4
    gain      341.6  317.7  332.5  291.7  327.7  354.4  342.7  342.3

The test runs seed 0 and asks for a gain of at least MARGIN = 150 (half the smallest gain seen).
"""

from __future__ import annotations

import importlib.util
import time

import numpy as np
import pytest

HAVE_SB3 = all(importlib.util.find_spec(m) for m in ("torch", "stable_baselines3"))

pytestmark = pytest.mark.sb3

if HAVE_SB3:
    import torch
    from stable_baselines3 import PPO

    from acsim.sb3 import AcsimVecEnv, make_vec_env

ALT = "acsim/F16AltitudeHold-v0"
SEED = 0
TIMESTEPS = 100_000
MARGIN = 150.0
EVAL_SEED, EVAL_EPISODES = 10_000, 16
PPO_KWARGS = dict(
    n_steps=64, batch_size=256, n_epochs=5, learning_rate=5e-4, policy_kwargs={"log_std_init": -1.0}
)


def evaluate(model: "PPO") -> float:
    """Mean return of the deterministic policy over the fixed evaluation episodes."""
    env = AcsimVecEnv(ALT, EVAL_EPISODES, seed=EVAL_SEED)
    obs = env.reset()
    ret, alive = np.zeros(EVAL_EPISODES), np.ones(EVAL_EPISODES, dtype=bool)
    while alive.any():
        action, _ = model.predict(obs, deterministic=True)
        obs, reward, done, _ = env.step(action)
        ret += reward * alive
        alive &= ~done
    env.close()
    return float(ret.mean())


def test_ppo_beats_the_untrained_policy():
    torch.set_num_threads(1)  # the native batch has the other core
    env = make_vec_env(ALT, 64, seed=SEED)
    model = PPO("MlpPolicy", env, seed=SEED, device="cpu", verbose=0, **PPO_KWARGS)
    untrained = evaluate(model)
    t0 = time.perf_counter()
    model.learn(TIMESTEPS)
    seconds = time.perf_counter() - t0
    trained = evaluate(model)
    print(f"untrained {untrained:.1f} -> trained {trained:.1f} in {seconds:.1f} s")
    # The monitor fed SB3's episode statistics.
    assert len(model.ep_info_buffer) > 0
    assert all({"r", "l", "t"} <= set(e) for e in model.ep_info_buffer)
    assert trained >= untrained + MARGIN, (untrained, trained)
