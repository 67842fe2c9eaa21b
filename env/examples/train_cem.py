"""Learn altitude hold with the cross-entropy method on the native vector env (CPU, numpy only).

A linear policy ``a = tanh(W · obs + b)`` (68 parameters) is improved by CEM: each iteration
samples a population of parameter vectors, flies each on a few aircraft of one vector env
(all candidates × episodes stepped together in Rust), and refits the sampling distribution to
the best. A few minutes on one core take the return from the trim-hold baseline to a policy
that climbs or descends to the target and holds it.

    python env/examples/train_cem.py --iterations 30
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import gymnasium as gym
import numpy as np

import acsim  # noqa: F401  (registers the envs)

ENV_ID = "acsim/F16AltitudeHold-v0"


def evaluate(env: gym.vector.VectorEnv, params: np.ndarray, episodes: int, steps: int, seed: int) -> np.ndarray:
    """Mean return of each parameter vector (rows of ``params``) over ``episodes`` aircraft."""
    pop = params.shape[0]
    n_obs = env.single_observation_space.shape[0]
    w = params[:, : n_obs * 4].reshape(pop, 4, n_obs)
    b = params[:, n_obs * 4 :]
    w = np.repeat(w, episodes, axis=0)
    b = np.repeat(b, episodes, axis=0)
    # Every candidate flies the same `episodes` starting conditions: a fair comparison.
    obs, _ = env.reset(seed=[seed + j for _ in range(pop) for j in range(episodes)])
    ret = np.zeros(env.num_envs)
    alive = np.ones(env.num_envs, dtype=bool)
    for _ in range(steps):
        a = np.tanh(np.einsum("nij,nj->ni", w, obs) + b).astype(np.float32)
        obs, r, term, trunc, _ = env.step(a)
        ret += np.where(alive, r, 0.0)
        alive &= ~(term | trunc)
        if not alive.any():
            break
    return ret.reshape(pop, episodes).mean(axis=1)


def train(
    iterations: int = 30,
    population: int = 32,
    episodes: int = 8,
    steps: int = 300,
    elite_frac: float = 0.25,
    seed: int = 0,
    num_threads: int | None = None,
    verbose: bool = True,
    return_policy: bool = False,
) -> Any:
    """Run CEM; returns the return of the distribution's mean after each iteration (index 0:
    the initial policy, which holds the trim) and, with ``return_policy``, also the final mean
    parameters (see :func:`policy`)."""
    env = gym.make_vec(ENV_ID, num_envs=population * episodes, max_episode_steps=steps, num_threads=num_threads)
    probe = gym.make_vec(ENV_ID, num_envs=episodes, max_episode_steps=steps, num_threads=num_threads)
    n_obs = env.single_observation_space.shape[0]
    trim = gym.make(ENV_ID).unwrapped.trim_action.astype(np.float64)
    mean = np.zeros(n_obs * 4 + 4)
    mean[n_obs * 4 :] = np.arctanh(np.clip(trim, -0.999, 0.999))
    std = np.full_like(mean, 0.03)
    std[n_obs * 4 :] = 0.1
    rng = np.random.default_rng(seed)
    n_elite = max(2, int(population * elite_frac))
    # Same evaluation seeds for the history: the curve compares policies, not luck.
    history = [float(evaluate(probe, mean[None], episodes, steps, seed=10_000)[0])]
    for it in range(iterations):
        t0 = time.perf_counter()
        cand = mean + std * rng.standard_normal((population, mean.size))
        cand[0] = mean
        scores = evaluate(env, cand, episodes, steps, seed=seed * 1000 + it)
        elite = cand[np.argsort(scores)[-n_elite:]]
        mean = elite.mean(axis=0)
        std = elite.std(axis=0) + 0.01 * 0.9**it
        history.append(float(evaluate(probe, mean[None], episodes, steps, seed=10_000)[0]))
        if verbose:
            print(
                f"iter {it + 1:3d}: best {scores.max():7.2f}  mean policy {history[-1]:7.2f}"
                f"  ({time.perf_counter() - t0:.2f} s)"
            )
    env.close()
    probe.close()
    return (history, mean) if return_policy else history


def policy(params: np.ndarray, obs: np.ndarray) -> np.ndarray:
    """The linear policy ``tanh(W · obs + b)`` of a parameter vector (one obs or a batch)."""
    n_obs = obs.shape[-1]
    w = params[: n_obs * 4].reshape(4, n_obs)
    b = params[n_obs * 4 :]
    return np.tanh(obs @ w.T + b).astype(np.float32)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--iterations", type=int, default=30)
    p.add_argument("--population", type=int, default=32)
    p.add_argument("--episodes", type=int, default=8)
    p.add_argument("--steps", type=int, default=300, help="agent steps per episode (10 Hz)")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    h = train(a.iterations, a.population, a.episodes, a.steps, seed=a.seed)
    print(f"return of the mean policy: {h[0]:.2f} -> {h[-1]:.2f} (max {a.steps})")


if __name__ == "__main__":
    main()
