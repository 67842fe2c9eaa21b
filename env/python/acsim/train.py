"""Reference training runs: ``python -m acsim.train --learner ppo|sb3|rllib --task TASK``.

    python -m acsim.train --learner ppo --task altitude_hold --seeds 0 1 2 --out train_out
    python -m acsim.train --learner ppo --task heading_hold --action-mode autopilot
    python -m acsim.train --learner sb3 --task altitude_hold --seconds 300
    python -m acsim.train --learner rllib --task altitude_hold --seconds 300

Each seed's run prints its progress, and writes into ``--out`` (default ``train_out/``):

* ``<task>-<mode>-<learner>-s<seed>.csv``: ``env_steps, wall_s, mean_return, autopilot_return,
  train_return`` — ``mean_return`` is the deterministic policy's mean return on the 20
  evaluation seeds, measured every ``--eval-every`` seconds of the run (the evaluation time is
  part of ``wall_s``); ``autopilot_return`` the classical autopilot's on the same seeds (the
  same on every row); ``train_return`` the mean return of recently finished training episodes
  (stochastic actions; ``nan`` before any finished);
* ``<task>-<mode>-<learner>.png``: every seed's learning curve against the autopilot baseline
  and its 90 % line;
* ``<task>-<mode>-<learner>-s<seed>.pt`` (ppo) / ``.zip`` (sb3) / a checkpoint directory
  (rllib): the trained policy;
* ``<task>-<mode>-<learner>-s<seed>.rrd``: a rerun recording of one evaluation episode of the
  trained policy (when the wheel has the recorder);
* ``summary.json``, one record per run: env steps and wall seconds to 90 % of the autopilot's
  mean return (``null`` if never), final evaluation return (mean over 20 seeded episodes, and
  every episode's), whole-loop env-steps/s, and the raw env's env-steps/s measured in the same
  process.

The ``ppo`` learner is :mod:`acsim.ppo` (torch); ``sb3`` is stable-baselines3's PPO over
:func:`acsim.sb3.make_vec_env`; ``rllib`` is RLlib's PPO (new API stack) over
:func:`acsim.rllib.register_envs`. Each needs its own packages (``requirements-rl.txt``).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import time
from typing import Any, Callable, Optional

import gymnasium as gym
import numpy as np

import acsim
from acsim import AutopilotPolicy

TASKS = {
    "altitude_hold": "acsim/F16AltitudeHold-v0",
    "heading_hold": "acsim/F16HeadingHold-v0",
    "attitude_tracking": "acsim/F16AttitudeTracking-v0",
    "waypoints": "acsim/F16Waypoints-v0",
}
#: The evaluation episodes: one per seed (the same seeds for the baseline and the policies).
EVAL_SEEDS = list(range(1000, 1020))
#: Fraction of the autopilot's mean return that counts as "reached".
REACHED = 0.9


def autopilot_return(env_id: str, **env_kwargs: Any) -> float:
    """Mean return of the classical autopilot on the evaluation seeds."""
    from acsim.ppo import evaluate  # noqa: PLC0415  (torch only when training)

    return float(evaluate(None, env_id, EVAL_SEEDS, policy_for=AutopilotPolicy, **env_kwargs).mean())


def raw_env_rate(env_id: str, num_envs: int, steps: int = 50, **env_kwargs: Any) -> float:
    """Env-steps/s of the native vector env alone (random actions, pre-sampled)."""
    env = gym.make_vec(env_id, num_envs=num_envs, vectorization_mode="vector_entry_point", **env_kwargs)
    env.reset(seed=0)
    acts = [env.action_space.sample() for _ in range(steps)]
    t0 = time.perf_counter()
    for a in acts:
        env.step(a)
    dt = time.perf_counter() - t0
    env.close()
    return num_envs * steps / dt


def record_episode(act: Callable[[np.ndarray], np.ndarray], env_id: str, path: str, **env_kwargs: Any) -> Optional[str]:
    """Fly one evaluation episode with ``render_mode="rerun"`` into ``path``."""
    if not acsim.HAS_RERUN:
        return None
    env = gym.make(env_id, render_mode="rerun", rrd_path=path, **env_kwargs)
    obs, _ = env.reset(seed=EVAL_SEEDS[0])
    done = False
    while not done:
        obs, _, te, tr, _ = env.step(act(obs))
        done = te or tr
    env.close()
    return path


class Run:
    """Bookkeeping of one seed's run: the periodic evaluations, progress lines, the CSV rows,
    the time to 90 % of the autopilot's return."""

    def __init__(self, name: str, env_id: str, env_kwargs: dict[str, Any], baseline: float, seconds: float, eval_every: float) -> None:
        self.name, self.baseline, self.seconds, self.eval_every = name, baseline, seconds, eval_every
        self.env_id, self.env_kwargs = env_id, env_kwargs
        self.rows: list[tuple[int, float, float, float]] = []
        self.reached: Optional[tuple[int, float]] = None
        self._last_eval = -1e9

    def __call__(self, steps: int, wall: float, train_ret: float, sps: float, act: Callable[[np.ndarray], np.ndarray]) -> None:
        if wall - self._last_eval < self.eval_every and wall < self.seconds:
            return
        self._last_eval = wall
        ret = float(_eval(act, self.env_id, self.env_kwargs).mean())
        self.rows.append((steps, wall, ret, train_ret))
        if self.reached is None and ret >= REACHED * self.baseline:
            self.reached = (steps, wall)
        print(
            f"  {self.name}: {steps:>10,} steps {wall:6.1f}/{self.seconds:.0f} s  eval return {ret:7.1f} "
            f"(autopilot {self.baseline:.1f}; training episodes {train_ret:7.1f})  {sps / 1e3:6.1f} k steps/s",
            flush=True,
        )

    def write_csv(self, path: str) -> None:
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["env_steps", "wall_s", "mean_return", "autopilot_return", "train_return"])
            for s, t, r, tr in self.rows:
                w.writerow([s, f"{t:.3f}", f"{r:.3f}", f"{self.baseline:.3f}", f"{tr:.3f}"])


def train_ppo(env_id: str, env_kwargs: dict[str, Any], seed: int, seconds: float, run: Run, stem: str) -> tuple[Callable[[np.ndarray], np.ndarray], float]:
    from acsim.ppo import PPOConfig, train  # noqa: PLC0415

    cfg = PPOConfig(env_id=env_id, env_kwargs=env_kwargs, seed=seed, total_env_steps=10**9, max_seconds=seconds)
    res = train(cfg, run)
    res.save(stem + ".pt")
    return res.act, res.steps_per_s


def train_sb3(env_id: str, env_kwargs: dict[str, Any], seed: int, seconds: float, run: Run, stem: str) -> tuple[Callable[[np.ndarray], np.ndarray], float]:
    from stable_baselines3 import PPO  # noqa: PLC0415
    from stable_baselines3.common.callbacks import BaseCallback  # noqa: PLC0415

    from acsim.sb3 import make_vec_env  # noqa: PLC0415

    env = make_vec_env(env_id, 64, seed=seed, **env_kwargs)
    t0 = time.perf_counter()

    class Progress(BaseCallback):
        def _on_rollout_end(self) -> None:
            buf = self.model.ep_info_buffer
            r = float(np.mean([e["r"] for e in buf])) if buf else float("nan")
            wall = time.perf_counter() - t0
            run(self.num_timesteps, wall, r, self.num_timesteps / max(wall, 1e-9), act)

        def _on_step(self) -> bool:
            return time.perf_counter() - t0 < seconds

    model = PPO("MlpPolicy", env, seed=seed, device="cpu", n_steps=256, batch_size=2048, verbose=0)

    def act(obs: np.ndarray) -> np.ndarray:
        return model.predict(obs, deterministic=True)[0]

    model.learn(total_timesteps=10**9, callback=Progress())
    model.save(stem + ".zip")
    wall = time.perf_counter() - t0
    env.close()
    return act, model.num_timesteps / wall


def train_rllib(env_id: str, env_kwargs: dict[str, Any], seed: int, seconds: float, run: Run, stem: str) -> tuple[Callable[[np.ndarray], np.ndarray], float]:
    import ray  # noqa: PLC0415
    import torch  # noqa: PLC0415
    from ray.rllib.algorithms.ppo import PPOConfig as RLlibPPO  # noqa: PLC0415
    from ray.rllib.core.columns import Columns  # noqa: PLC0415

    from acsim.rllib import register_envs  # noqa: PLC0415

    ray.init(num_cpus=2, include_dashboard=False, ignore_reinit_error=True, log_to_driver=False)
    register_envs()
    config = (
        RLlibPPO()
        .environment(env_id, env_config=dict(env_kwargs))
        .env_runners(num_env_runners=1, num_envs_per_env_runner=64, gym_env_vectorize_mode="vector_entry_point")
        .training(train_batch_size_per_learner=8192, minibatch_size=1024, num_epochs=4, lr=3e-4)
        .debugging(seed=seed)
    )
    algo = config.build_algo()
    module = algo.get_module()
    t0 = time.perf_counter()
    steps = 0

    def act(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            out = module.forward_inference({Columns.OBS: torch.from_numpy(np.atleast_2d(obs))})
        mean = out[Columns.ACTION_DIST_INPUTS][:, : out[Columns.ACTION_DIST_INPUTS].shape[1] // 2]
        a = mean.clamp(-1, 1).numpy()
        return a if np.ndim(obs) > 1 else a[0]

    while time.perf_counter() - t0 < seconds:
        result = algo.train()
        steps = int(result["env_runners"]["num_env_steps_sampled_lifetime"])
        r = float(result["env_runners"].get("episode_return_mean", float("nan")))
        wall = time.perf_counter() - t0
        module = algo.get_module()
        run(steps, wall, r, steps / wall, act)
    algo.save_to_path(os.path.abspath(stem + "-rllib"))
    wall = time.perf_counter() - t0
    algo.stop()
    ray.shutdown()
    return act, steps / wall


LEARNERS = {"ppo": train_ppo, "sb3": train_sb3, "rllib": train_rllib}


def plot(path: str, title: str, runs: list[Run], baseline: float) -> None:
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for run in runs:
        t = [r[1] for r in run.rows]
        ax.plot(t, [r[2] for r in run.rows], label=run.name)
    ax.axhline(baseline, color="k", ls="--", label=f"autopilot {baseline:.1f}")
    ax.axhline(REACHED * baseline, color="0.5", ls=":", label=f"90 % of the autopilot {REACHED * baseline:.1f}")
    ax.set_xlabel("wall time, s")
    ax.set_ylabel("mean episode return")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: Optional[list[str]] = None) -> list[dict[str, Any]]:
    p = argparse.ArgumentParser(prog="python -m acsim.train", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--learner", choices=sorted(LEARNERS), default="ppo")
    p.add_argument("--task", choices=sorted(TASKS), default="altitude_hold")
    p.add_argument("--action-mode", choices=["surfaces", "autopilot"], default="surfaces")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--seconds", type=float, default=60.0, help="wall-time budget per seed")
    p.add_argument("--eval-every", type=float, default=5.0, help="seconds between evaluations")
    p.add_argument("--out", default="train_out")
    a = p.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    env_id = TASKS[a.task]
    env_kwargs = {"action_mode": a.action_mode}
    name = f"{a.task}-{a.action_mode}-{a.learner}"
    baseline = autopilot_return(env_id, **env_kwargs)
    raw = raw_env_rate(env_id, 1024, **env_kwargs)
    print(f"{name}: autopilot baseline {baseline:.1f}; raw native env {raw / 1e3:.1f} k env-steps/s (N = 1024)", flush=True)
    runs, records = [], []
    for seed in a.seeds:
        run = Run(f"{name}-s{seed}", env_id, env_kwargs, baseline, a.seconds, a.eval_every)
        stem = os.path.join(a.out, run.name)
        act, sps = LEARNERS[a.learner](env_id, env_kwargs, seed, a.seconds, run, stem)
        run.write_csv(stem + ".csv")
        rets = _eval(act, env_id, env_kwargs)
        rrd = record_episode(act, env_id, stem + ".rrd", **env_kwargs)
        rec = {
            "task": a.task,
            "action_mode": a.action_mode,
            "learner": a.learner,
            "seed": seed,
            "seconds_budget": a.seconds,
            "autopilot_return": baseline,
            "reached_90pct_env_steps": run.reached[0] if run.reached else None,
            "reached_90pct_wall_s": round(run.reached[1], 2) if run.reached else None,
            "final_train_return": run.rows[-1][3] if run.rows else None,
            "eval_return_mean": float(np.mean(rets)),
            "eval_returns": [round(float(r), 2) for r in rets],
            "env_steps": run.rows[-1][0] if run.rows else 0,
            "env_steps_per_s": round(sps, 1),
            "raw_env_steps_per_s": round(raw, 1),
            "rrd": rrd,
        }
        print(
            f"  {run.name}: eval {rec['eval_return_mean']:.1f} (autopilot {baseline:.1f}); 90 % at "
            f"{rec['reached_90pct_wall_s']} s / {rec['reached_90pct_env_steps']} steps; {sps / 1e3:.1f} k steps/s",
            flush=True,
        )
        runs.append(run)
        records.append(rec)
    plot(os.path.join(a.out, name + ".png"), f"{a.learner} on {env_id} ({a.action_mode})", runs, baseline)
    summary = os.path.join(a.out, "summary.json")
    old = json.load(open(summary)) if os.path.exists(summary) else []
    old = [r for r in old if (r["task"], r["action_mode"], r["learner"]) != (a.task, a.action_mode, a.learner)]
    with open(summary, "w") as f:
        json.dump(old + records, f, indent=1)
    return records


def _eval(act: Callable[[np.ndarray], np.ndarray], env_id: str, env_kwargs: dict[str, Any]) -> np.ndarray:
    from acsim.ppo import evaluate  # noqa: PLC0415

    return evaluate(lambda o, i: act(o), env_id, EVAL_SEEDS, **env_kwargs)


if __name__ == "__main__":
    main()
