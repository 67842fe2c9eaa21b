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

Then "vector env by SIMD level": the native vector env's env-steps/s at N = 64, 256, 1024, 4096
(quick: 64, 1024), on 1 and 2 threads, at 1 and 10 RK4 sub-steps per env-step (agent_hz = 100
and 10, sim_hz = 100), for each SIMD level the CPU has (``acsim.cpu_features()["detected"]``;
baseline < avx2 < avx512; the others are reported as skipped), with the ratios level vs
baseline and 2 threads vs 1, all measured in this run, and the figures at N = 4096 on 2 threads
marked against the targets (1 sub-step ≥ 5 M env-steps/s with AVX-512; 10 sub-steps ≥ 0.8 M).

Last, "2 threads vs 1" at the active level: the two envs measured alternately, the median of
the pairs' ratios against the requirement (≥ 1.0× at every N, ≥ 1.6× at N ≥ 1024). The full run
takes a few minutes on a 2-core machine.
"""

from __future__ import annotations

import argparse
import time
from typing import Any, Callable

import gymnasium as gym
import numpy as np

import acsim  # (also registers the envs)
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


SIMD_LEVELS = ("baseline", "avx2", "avx512")
# The targets of the issue, env-steps/s of the native vector env at N = 4096 on 2 threads.
TARGETS = {1: 5e6, 10: 0.8e6}
TARGETS_TEXT = "1 sub-step, N=4096, 2 threads: >= 5 M env-steps/s (AVX-512); 10 sub-steps: >= 0.8 M"


def simd_section(quick: bool) -> None:
    """The native vector env's env-steps/s by SIMD level, threads and sub-steps (this run)."""
    feats = acsim.cpu_features()
    detected = feats["detected"]
    levels = [lv for lv in SIMD_LEVELS if SIMD_LEVELS.index(lv) <= SIMD_LEVELS.index(detected)]
    sizes = [64, 1024] if quick else [64, 256, 1024, 4096]
    threads = (1, 2)
    # Env-steps per measurement (best of 3): ~100 k at 1 sub-step, ~20 k at 10 (quick: a quarter).
    budget = {1: 25_000, 10: 5_000} if quick else {1: 100_000, 10: 20_000}
    print("vector env by SIMD level (native vector env, env-steps/s, best of 3, sim_hz = 100)")
    print(f"  detected: {detected} (active: {feats['active']}, {feats['lanes']} lanes); measuring: {', '.join(levels)}")
    for lv in SIMD_LEVELS:
        if lv not in levels:
            print(f"  skipped: CPU lacks {lv}")
    rates: dict[tuple[int, int, int, str], float] = {}
    for sub in (1, 10):
        for n in sizes:
            steps = max(5, budget[sub] // n)
            for th in threads:
                for lv in levels:  # levels innermost: compared figures are measured close in time
                    env = gym.make_vec(
                        ENV_ID, num_envs=n, num_threads=th, simd=lv, agent_hz=100.0 / sub, sim_hz=100.0
                    )
                    ran = getattr(env, "simd", getattr(env.unwrapped, "simd", "?"))
                    if ran != lv:
                        print(f"  warning: simd={lv!r} ran {ran!r} (N={n}, {th} thread(s), {sub} sub-step(s))")
                    rates[(sub, n, th, lv)] = vector(env, steps)
                    env.close()
    head = f"  {'sub':>3} {'N':>5} {'level':>8} {'1 thread':>12} {'2 threads':>12} {'2 vs 1':>7}"
    head += f" {'vs base, 1 thr':>14} {'vs base, 2 thr':>14}"
    for sub in (1, 10):
        print(head)
        for n in sizes:
            for lv in levels:
                r1, r2 = rates[(sub, n, 1, lv)], rates[(sub, n, 2, lv)]
                b1, b2 = rates[(sub, n, 1, "baseline")], rates[(sub, n, 2, "baseline")]
                print(
                    f"  {sub:3d} {n:5d} {lv:>8} {r1:12,.0f} {r2:12,.0f} {r2 / r1:6.2f}×"
                    f" {r1 / b1:13.2f}× {r2 / b2:13.2f}×"
                )
    print("  (below 128 envs the batch runs on one thread whatever num_threads says)")
    print(f"  targets: {TARGETS_TEXT}")
    n_t = 4096
    if n_t not in sizes:
        n_t = max(sizes)
        print(f"  (quick run: N = {n_t} stands in for N = 4096 below)")
    for sub in (1, 10):
        for lv in levels:
            r = rates[(sub, n_t, 2, lv)]
            ok = "meets" if r >= TARGETS[sub] else "BELOW"
            note = "  (the target is stated for AVX-512)" if sub == 1 and lv != "avx512" else ""
            print(
                f"    {sub:2d} sub-step(s), N={n_t}, 2 threads, {lv:>8}: {r / 1e6:6.3f} M/s"
                f" vs target {TARGETS[sub] / 1e6:.1f} M: {ok} ({r / TARGETS[sub]:.0%}){note}"
            )
    if "avx512" not in levels:
        print("    AVX-512 target not measurable: CPU lacks avx512")


def threads_section(quick: bool) -> None:
    """2 threads against 1 at the active SIMD level, robust to a noisy machine: the two envs
    are made once and measured alternately, and each pair's ratio is taken; the median of
    the pairs' ratios is the figure (min–max beside it)."""
    sizes = [64, 1024] if quick else [64, 256, 1024, 4096]
    pairs = 3 if quick else 7
    budget = {1: 25_000, 10: 5_000} if quick else {1: 100_000, 10: 20_000}
    active = acsim.cpu_features()["active"]
    print(f"2 threads vs 1 ({active}, each pair measured back to back, median of {pairs} pairs;"
          " requirement: >= 1.0x at every N, >= 1.6x at N >= 1024)")
    print(f"  {'sub':>3} {'N':>5} {'1 thread':>12} {'2 threads':>12} {'2 vs 1':>7} {'min–max':>13}  verdict")
    for sub in (1, 10):
        for n in sizes:
            steps = max(5, budget[sub] // n)
            envs = {th: gym.make_vec(ENV_ID, num_envs=n, num_threads=th, agent_hz=100.0 / sub,
                                     sim_hz=100.0) for th in (1, 2)}
            r1s, r2s = [], []
            for _ in range(pairs):
                r1s.append(vector(envs[1], steps))
                r2s.append(vector(envs[2], steps))
            for e in envs.values():
                e.close()
            ratios = sorted(b / a for a, b in zip(r1s, r2s))
            med = float(np.median(ratios))
            need = 1.6 if n >= 1024 else 1.0
            # Below 128 envs both run on one thread: equal up to noise.
            if n < 128:
                verdict = "one thread by design" if med >= 0.95 else "SLOWER"
            else:
                verdict = "ok" if med >= need else f"BELOW {need:.1f}x"
            print(f"  {sub:3d} {n:5d} {np.median(r1s):12,.0f} {np.median(r2s):12,.0f} {med:6.2f}×"
                  f" {ratios[0]:5.2f}–{ratios[-1]:.2f}×  {verdict}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    a = p.parse_args()
    steps = 5_000 if a.quick else 20_000
    sizes = [64, 512] if a.quick else [64, 256, 1024, 4096]
    print(f"cpu_features: {acsim.cpu_features()}")
    print()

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
    print()
    simd_section(a.quick)
    print()
    threads_section(a.quick)


if __name__ == "__main__":
    main()
