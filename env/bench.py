"""Benchmarks of the acsim envs, with ratios against baselines measured in the same run.

    python env/bench.py            # full run (≈ 1 min)
    python env/bench.py --quick    # smaller N and fewer steps

Prints: single-env agent steps/s at 10 Hz agent / 100 Hz RK4 (10 sub-steps) and at one
sub-step, next to a no-op Gymnasium env (the Python floor); the native vector env's env-steps/s
at N = 64 … 4096 on 1 and 2 threads (one RK4 sub-step per env-step), next to Gymnasium's
SyncVectorEnv of the single env; reset time; the cost of the actuators (on by default; each
figure also with ``actuators=False``) and of moderate turbulence; and, when the ``jsbsim``
package is installed,
JSBSim's f16 stepped at the same rates. Actions are pre-sampled (``Box.sample()`` alone costs
≈ 26 µs).
"""

from __future__ import annotations

import argparse
import time
from typing import Any, Callable

import gymnasium as gym
import numpy as np

import acsim  # noqa: F401  (registers the envs)
from acsim.envs import F16AltitudeHoldEnv

ENV_ID = "acsim/F16AltitudeHold-v0"


class NoOpEnv(gym.Env[np.ndarray, np.ndarray]):
    """The Python floor: an env whose step does nothing."""

    def __init__(self) -> None:
        self.observation_space = gym.spaces.Box(-1, 1, (16,), np.float32)
        self.action_space = gym.spaces.Box(-1, 1, (4,), np.float32)
        self._obs = np.zeros(16, np.float32)

    def reset(self, *, seed: Any = None, options: Any = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        return self._obs, {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        return self._obs, 0.0, False, False, {}


def rate(fn: Callable[[int], None], n: int, repeat: int = 3) -> float:
    """Best calls per second of ``fn(k)`` for k in range(n)."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for k in range(n):
            fn(k)
        best = min(best, time.perf_counter() - t0)
    return n / best


def single(env: gym.Env[Any, Any], steps: int) -> float:
    env.reset(seed=0)
    acts = [
        (env.unwrapped.trim_action + np.random.default_rng(k).normal(0, 0.01, 4)).astype(np.float32)  # type: ignore[attr-defined]
        if hasattr(env.unwrapped, "trim_action")
        else np.zeros(4, np.float32)
        for k in range(64)
    ]

    def one(k: int) -> None:
        _, _, term, trunc, _ = env.step(acts[k & 63])
        if term or trunc:
            env.reset()

    return rate(one, steps)


def vector(env: gym.vector.VectorEnv, steps: int) -> float:
    env.reset(seed=0)
    n = env.num_envs
    base = np.array([-0.03, 0, 0, -0.7], np.float32)
    acts = [(base + np.random.default_rng(k).normal(0, 0.01, (n, 4))).astype(np.float32) for k in range(8)]
    return rate(lambda k: env.step(acts[k & 7]), steps) * n


def jsbsim_rate(steps: int, sub: int) -> float | None:
    try:
        import jsbsim  # type: ignore[import-not-found]
    except ImportError:
        return None
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    if not fdm.load_model("f16"):
        return None
    fdm.set_dt(0.01 if sub == 10 else 0.1)
    fdm["ic/h-sl-ft"] = 10_000
    fdm["ic/vt-fps"] = 500
    fdm.run_ic()

    def one(_: int) -> None:
        fdm["fcs/elevator-cmd-norm"] = 0.0
        for _ in range(sub):
            fdm.run()

    return rate(one, steps)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    a = p.parse_args()
    steps = 5_000 if a.quick else 20_000
    sizes = [64, 512] if a.quick else [64, 256, 1024, 4096]

    noop = rate(lambda _k, e=NoOpEnv(), z=np.zeros(4, np.float32): e.step(z), steps * 5)
    noop_made = single(gym.wrappers.TimeLimit(NoOpEnv(), 10**9), steps)
    print(f"no-op Gymnasium env:                 {noop:12,.0f} steps/s  ({1e6 / noop:.2f} µs/step)")
    print(f"no-op env + TimeLimit wrapper:        {noop_made:12,.0f} steps/s")
    print()
    print("single env (F16AltitudeHoldEnv, raw class / gym.make)")
    for label, kw, sub in [("10 Hz agent, 100 Hz RK4", {}, 10), ("10 Hz agent, 10 Hz RK4 ", {"sim_hz": 10.0}, 1)]:
        raw = single(F16AltitudeHoldEnv(**kw), steps)
        made = single(gym.make(ENV_ID, **kw), steps)
        off = single(F16AltitudeHoldEnv(actuators=False, **kw), steps)
        js = jsbsim_rate(steps // 4, sub)
        jtxt = f"; JSBSim f16 {js:,.0f}/s (acsim ×{raw / js:.1f})" if js else "; JSBSim not installed"
        print(
            f"  {label}: {raw:10,.0f} steps/s ({1e6 / raw:.2f} µs), gym.make {made:10,.0f}/s"
            f"  = no-op ×{noop / raw:.1f} slower{jtxt}"
        )
        print(f"    actuators off: {off:10,.0f} steps/s ({1e6 / off:.2f} µs; actuators cost ×{off / raw:.3f})")
    turb = F16AltitudeHoldEnv()
    turb.reset(seed=0, options={"turbulence": "moderate"})
    tr = rate(lambda k: turb.step(turb.trim_action), steps)
    print(f"  moderate turbulence (10 sub-steps): {tr:10,.0f} steps/s ({1e6 / tr:.2f} µs)")
    for act in (True, False):
        env = F16AltitudeHoldEnv(actuators=act)
        env.reset(seed=0)
        r = rate(lambda _k: env.reset(), steps // 4)
        print(f"  reset (actuators={act}): {1e6 / r:.2f} µs  (target ≤ 20 µs)")
    print()
    print("vector env, one RK4 sub-step per env-step (agent_hz = sim_hz = 100)")
    print(
        f"  {'N':>5} {'1 thread':>14} {'2 threads':>14} {'2 vs 1':>7} {'SyncVectorEnv':>14} {'native/sync':>11}"
        f" {'2 thr, act. off':>15}"
    )
    for n in sizes:
        kw = dict(agent_hz=100.0, sim_hz=100.0)
        vsteps = max(20, (200_000 if not a.quick else 40_000) // n)
        r1 = vector(gym.make_vec(ENV_ID, num_envs=n, num_threads=1, **kw), vsteps)
        r2 = vector(gym.make_vec(ENV_ID, num_envs=n, num_threads=2, **kw), vsteps)
        r2_off = vector(gym.make_vec(ENV_ID, num_envs=n, num_threads=2, actuators=False, **kw), vsteps)
        if n <= 256:
            sync = vector(gym.make_vec(ENV_ID, num_envs=n, vectorization_mode="sync", **kw), max(5, vsteps // 20))
            stxt = f"{sync:14,.0f} {r2 / sync:10.1f}×"
        else:
            stxt = f"{'—':>14} {'—':>11}"
        print(f"  {n:5d} {r1:14,.0f} {r2:14,.0f} {r2 / r1:6.2f}× {stxt} {r2_off:15,.0f}")
    print("(targets: ≥ 100 k agent steps/s single env at 10 sub-steps; ≥ 2 M env-steps/s vector on 2 cores)")


if __name__ == "__main__":
    main()
