"""A lean PPO that trains straight on the native batch (one readable module, in the spirit of
CleanRL's single-file ``ppo_continuous_action.py``).

    from acsim.ppo import PPOConfig, train

    result = train(PPOConfig(env_id="acsim/F16AltitudeHold-v0", total_env_steps=2_000_000, seed=0))
    print(result.history[-1])            # env steps, wall s, mean return of recent episodes

Why it is fast: one native vector env (``gymnasium.make_vec(..., vectorization_mode=
"vector_entry_point")``: all aircraft stepped in Rust, GIL released) writes into numpy arrays
that a preallocated rollout buffer copies once per step; the policy runs once per step on the
whole batch; there is no Python loop over envs anywhere. Needs ``torch`` (``pip install
acsim[sb3]`` brings it); ``import acsim`` does not import this module.

The standard PPO details (Huang et al., "The 37 Implementation Details of PPO", ICLR blog
track 2022), all here:

* Gaussian policy with a state-independent log-std, separate actor and critic MLPs (tanh,
  orthogonal init: gain √2 hidden, 0.01 actor head, 1 critic head); actions sampled
  unbounded and clipped to the action box only when sent to the env (the log-probability is
  of the unclipped sample);
* observation normalization by running mean and variance (Welford over every observed
  batch), clipped to ±10; reward scaling by the running std of the discounted return, clipped
  to ±10 (as SB3's ``VecNormalize``); both frozen in the saved checkpoint;
* GAE(λ) advantages, normalized per minibatch; truncated episodes (time limit) bootstrap
  from the value of their final observation (``infos["final_obs"]``, same-step autoreset);
  terminated ones do not;
* clipped surrogate objective and clipped value loss, global gradient-norm clipping, Adam
  with the learning rate annealed linearly to 0, a few epochs of shuffled minibatches per
  rollout.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field
from typing import Any, Callable, Optional

import gymnasium as gym
import numpy as np
import torch
from torch import nn

import acsim  # registers the envs

__all__ = ["PPOConfig", "Policy", "RunningMeanStd", "TrainResult", "train", "evaluate", "load_policy"]


@dataclass
class PPOConfig:
    """Settings of a run (defaults: the tuned AltitudeHold settings of the README)."""

    env_id: str = "acsim/F16AltitudeHold-v0"
    #: Extra keyword arguments of the env (e.g. ``{"action_mode": "autopilot"}``).
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    num_envs: int = 256
    #: Agent steps per env per rollout (the batch is ``num_envs * num_steps``).
    num_steps: int = 32
    total_env_steps: int = 3_000_000
    learning_rate: float = 1e-3
    anneal_lr: bool = True
    gamma: float = 0.99
    gae_lambda: float = 0.95
    num_minibatches: int = 16
    update_epochs: int = 5
    clip_coef: float = 0.2
    clip_vloss: bool = True
    ent_coef: float = 0.0
    vf_coef: float = 0.5
    max_grad_norm: float = 0.5
    hidden: int = 64
    #: Initial log-std of the actions (std 0.2 of the ±1 range: larger noise on the elevator
    #: crashes most exploratory episodes).
    init_log_std: float = -1.6
    #: Start the actor's mean at the env's ``trim_action`` (the action that holds the trimmed
    #: start: the trimmed surfaces, or zero commands in autopilot mode), so the untrained
    #: policy flies the trim and learns a correction around it.
    init_from_trim: bool = True
    norm_obs: bool = True
    norm_reward: bool = True
    seed: int = 0
    #: torch intra-op threads (1 is fastest for these small networks on 2 cores).
    torch_threads: int = 1
    #: Env worker threads (None: the CPU count).
    env_threads: Optional[int] = None
    #: Stop after this much wall time, s (None: run ``total_env_steps``); the learning rate
    #: then anneals over whichever budget runs out first.
    max_seconds: Optional[float] = None
    #: Stop early once the mean return of recent episodes reaches this (None: never).
    target_return: Optional[float] = None


class RunningMeanStd:
    """Running mean and variance over batches (Chan et al.'s parallel Welford update)."""

    def __init__(self, shape: tuple[int, ...] = ()) -> None:
        self.mean = np.zeros(shape, np.float64)
        self.var = np.ones(shape, np.float64)
        self.count = 1e-4

    def update(self, x: np.ndarray) -> None:
        b_mean, b_var, b_count = x.mean(axis=0), x.var(axis=0), x.shape[0]
        delta = b_mean - self.mean
        total = self.count + b_count
        self.mean = self.mean + delta * b_count / total
        m2 = self.var * self.count + b_var * b_count + delta**2 * self.count * b_count / total
        self.var = m2 / total
        self.count = total

    def state_dict(self) -> dict[str, Any]:
        return {"mean": self.mean.copy(), "var": self.var.copy(), "count": self.count}

    def load_state_dict(self, d: dict[str, Any]) -> None:
        self.mean, self.var, self.count = np.asarray(d["mean"]), np.asarray(d["var"]), float(d["count"])


def _layer(n_in: int, n_out: int, gain: float) -> nn.Linear:
    layer = nn.Linear(n_in, n_out)
    nn.init.orthogonal_(layer.weight, gain)
    nn.init.constant_(layer.bias, 0.0)
    return layer


class Policy(nn.Module):
    """Actor (Gaussian mean, state-independent log-std) and critic, two tanh MLPs."""

    def __init__(self, n_obs: int, n_act: int, hidden: int = 64, init_log_std: float = -1.6) -> None:
        super().__init__()
        g = math.sqrt(2.0)
        self.critic = nn.Sequential(
            _layer(n_obs, hidden, g), nn.Tanh(), _layer(hidden, hidden, g), nn.Tanh(), _layer(hidden, 1, 1.0)
        )
        self.actor = nn.Sequential(
            _layer(n_obs, hidden, g), nn.Tanh(), _layer(hidden, hidden, g), nn.Tanh(), _layer(hidden, n_act, 0.01)
        )
        self.log_std = nn.Parameter(torch.full((n_act,), float(init_log_std)))

    def value(self, obs: torch.Tensor) -> torch.Tensor:
        return self.critic(obs).squeeze(-1)

    def dist(self, obs: torch.Tensor) -> torch.distributions.Normal:
        return torch.distributions.Normal(self.actor(obs), self.log_std.exp())


@dataclass
class TrainResult:
    """What a run produced."""

    config: PPOConfig
    policy: Policy
    obs_rms: RunningMeanStd
    #: One row per rollout: (env steps, wall s, mean return of the episodes finished in the
    #: last rollouts, or NaN before any finished).
    history: list[tuple[int, float, float]]
    #: Env steps per second of the whole loop (sampling + inference + updates).
    steps_per_s: float
    #: Wall seconds spent stepping the env alone.
    env_s: float

    def act(self, obs: np.ndarray) -> np.ndarray:
        """Deterministic actions (the Gaussian mean, clipped) for a batch of raw observations."""
        return _deterministic(self.policy, self.obs_rms, self.config.norm_obs)(obs)

    def save(self, path: str) -> None:
        """The checkpoint: network weights, observation statistics and the config."""
        torch.save(
            {"policy": self.policy.state_dict(), "obs_rms": self.obs_rms.state_dict(), "config": asdict(self.config)},
            path,
        )


def _normalize(obs: np.ndarray, rms: RunningMeanStd, on: bool) -> np.ndarray:
    if not on:
        return obs.astype(np.float32)
    return np.clip((obs - rms.mean) / np.sqrt(rms.var + 1e-8), -10.0, 10.0).astype(np.float32)


def _deterministic(policy: Policy, rms: RunningMeanStd, norm: bool) -> Callable[[np.ndarray], np.ndarray]:
    def act(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            mean = policy.actor(torch.from_numpy(_normalize(np.atleast_2d(obs), rms, norm)))
        a = mean.clamp(-1.0, 1.0).numpy()
        return a if np.ndim(obs) > 1 else a[0]

    return act


def load_policy(path: str) -> Callable[[np.ndarray], np.ndarray]:
    """A saved checkpoint as ``act(obs) -> action`` (deterministic; single or batched obs)."""
    ck = torch.load(path, weights_only=False)
    cfg = PPOConfig(**ck["config"])
    sd = ck["policy"]
    n_obs, n_act = sd["actor.0.weight"].shape[1], sd["log_std"].shape[0]
    policy = Policy(n_obs, n_act, cfg.hidden)
    policy.load_state_dict(sd)
    rms = RunningMeanStd((n_obs,))
    rms.load_state_dict(ck["obs_rms"])
    return _deterministic(policy, rms, cfg.norm_obs)


def evaluate(
    act: Optional[Callable[[np.ndarray, dict[str, Any]], np.ndarray]],
    env_id: str,
    seeds: list[int],
    *,
    policy_for: Optional[Callable[[Any], Callable[[np.ndarray, dict[str, Any]], np.ndarray]]] = None,
    **env_kwargs: Any,
) -> np.ndarray:
    """Return of one episode per seed, all flown at once in a native vector env (sub-env ``i``
    seeded ``seeds[0] + i``; ``act(obs, info)`` gets the batch). A policy that needs the env
    itself (``acsim.AutopilotPolicy``) is given as ``policy_for(env) -> act`` instead."""
    env = gym.make_vec(env_id, num_envs=len(seeds), vectorization_mode="vector_entry_point", **env_kwargs)
    if policy_for is not None:
        act = policy_for(env)
    if act is None:
        raise TypeError("evaluate needs act or policy_for")
    obs, info = env.reset(seed=int(seeds[0]))
    total = np.zeros(len(seeds))
    live = np.ones(len(seeds), dtype=bool)
    while live.any():
        obs, r, te, tr, info = env.step(act(obs, info))
        total += np.where(live, r, 0.0)
        live &= ~(te | tr)
    env.close()
    return total


Progress = Callable[[int, float, float, float, Callable[[np.ndarray], np.ndarray]], None]


def train(cfg: PPOConfig, progress: Optional[Progress] = None) -> TrainResult:
    """Train a policy; ``progress(env_steps, wall_s, mean_return, steps_per_s, act)`` is called
    after every update (``mean_return``: the training episodes finished in the last two
    rollouts' worth; ``act``: the current deterministic policy, for an evaluation).
    Reproducible for a given config (seeded env, torch and sampling)."""
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(cfg.torch_threads)
    rng = torch.Generator().manual_seed(cfg.seed)
    env = gym.make_vec(
        cfg.env_id,
        num_envs=cfg.num_envs,
        vectorization_mode="vector_entry_point",
        autoreset_mode="same_step",
        num_threads=cfg.env_threads,
        **cfg.env_kwargs,
    )
    n, t_len = cfg.num_envs, cfg.num_steps
    n_obs = env.single_observation_space.shape[0]
    n_act = env.single_action_space.shape[0]
    policy = Policy(n_obs, n_act, cfg.hidden, cfg.init_log_std)
    if cfg.init_from_trim:
        with torch.no_grad():
            policy.actor[-1].bias.copy_(torch.as_tensor(env.unwrapped.trim_action))
    opt = torch.optim.Adam(policy.parameters(), lr=cfg.learning_rate, eps=1e-5)
    obs_rms, ret_rms = RunningMeanStd((n_obs,)), RunningMeanStd(())
    disc_return = np.zeros(n)

    # The rollout buffer, preallocated once.
    b_obs = torch.zeros((t_len, n, n_obs))
    b_act = torch.zeros((t_len, n, n_act))
    b_logp = torch.zeros((t_len, n))
    b_rew = torch.zeros((t_len, n))
    b_term = torch.zeros((t_len, n))
    b_val = torch.zeros((t_len, n))
    b_boot = torch.zeros((t_len, n))  # value of the final obs of truncated episodes

    raw, _ = env.reset(seed=cfg.seed)
    if cfg.norm_obs:
        obs_rms.update(raw)
    obs = torch.from_numpy(_normalize(raw, obs_rms, cfg.norm_obs))
    ep_return = np.zeros(n)
    finished: list[float] = []
    history: list[tuple[int, float, float]] = []
    iterations = max(1, cfg.total_env_steps // (n * t_len))
    t0 = time.perf_counter()
    env_s = 0.0
    steps = 0
    for it in range(iterations):
        if cfg.anneal_lr:
            done_frac = it / iterations
            if cfg.max_seconds:
                done_frac = max(done_frac, (time.perf_counter() - t0) / cfg.max_seconds)
            opt.param_groups[0]["lr"] = cfg.learning_rate * max(1.0 - done_frac, 0.0)
        for t in range(t_len):
            with torch.no_grad():
                d = policy.dist(obs)
                a = d.mean + d.stddev * torch.randn(d.mean.shape, generator=rng)
                b_logp[t] = d.log_prob(a).sum(-1)
                b_val[t] = policy.value(obs)
            b_obs[t] = obs
            b_act[t] = a
            te0 = time.perf_counter()
            raw, r, term, trunc, info = env.step(a.clamp(-1.0, 1.0).numpy())
            env_s += time.perf_counter() - te0
            done = term | trunc
            ep_return += r
            if done.any():
                finished.extend(ep_return[done].tolist())
                ep_return[done] = 0.0
            if cfg.norm_reward:
                disc_return = disc_return * cfg.gamma + r
                ret_rms.update(disc_return)
                r = np.clip(r / math.sqrt(ret_rms.var + 1e-8), -10.0, 10.0)
                disc_return[done] = 0.0
            b_rew[t] = torch.from_numpy(r.astype(np.float32))
            b_term[t] = torch.from_numpy(done.astype(np.float32))
            b_boot[t] = 0.0
            cut = trunc & ~term
            if cut.any():
                final = np.stack([info["final_obs"][i] for i in np.flatnonzero(cut)])
                with torch.no_grad():
                    v = policy.value(torch.from_numpy(_normalize(final, obs_rms, cfg.norm_obs)))
                b_boot[t, torch.from_numpy(np.flatnonzero(cut))] = v
            if cfg.norm_obs:
                obs_rms.update(raw)
            obs = torch.from_numpy(_normalize(raw, obs_rms, cfg.norm_obs))
        steps += n * t_len

        # GAE(λ): a done step does not bootstrap from the next (reset) observation; a truncated
        # one adds γ·V(final obs) to its reward instead.
        with torch.no_grad():
            next_val = policy.value(obs)
            adv = torch.zeros((t_len, n))
            last = torch.zeros(n)
            for t in reversed(range(t_len)):
                nv = next_val if t == t_len - 1 else b_val[t + 1]
                nonterminal = 1.0 - b_term[t]
                delta = b_rew[t] + cfg.gamma * (nv * nonterminal + b_boot[t]) - b_val[t]
                last = delta + cfg.gamma * cfg.gae_lambda * nonterminal * last
                adv[t] = last
            ret = adv + b_val

        f_obs, f_act, f_logp = b_obs.reshape(-1, n_obs), b_act.reshape(-1, n_act), b_logp.reshape(-1)
        f_adv, f_ret, f_val = adv.reshape(-1), ret.reshape(-1), b_val.reshape(-1)
        batch = n * t_len
        mb = batch // cfg.num_minibatches
        for _ in range(cfg.update_epochs):
            perm = torch.randperm(batch, generator=rng)
            for k in range(cfg.num_minibatches):
                idx = perm[k * mb : (k + 1) * mb]
                d = policy.dist(f_obs[idx])
                logp = d.log_prob(f_act[idx]).sum(-1)
                ratio = (logp - f_logp[idx]).exp()
                a_mb = f_adv[idx]
                a_mb = (a_mb - a_mb.mean()) / (a_mb.std() + 1e-8)
                pg = torch.max(-a_mb * ratio, -a_mb * ratio.clamp(1 - cfg.clip_coef, 1 + cfg.clip_coef)).mean()
                v = policy.value(f_obs[idx])
                if cfg.clip_vloss:
                    v_clip = f_val[idx] + (v - f_val[idx]).clamp(-cfg.clip_coef, cfg.clip_coef)
                    v_loss = 0.5 * torch.max((v - f_ret[idx]) ** 2, (v_clip - f_ret[idx]) ** 2).mean()
                else:
                    v_loss = 0.5 * ((v - f_ret[idx]) ** 2).mean()
                loss = pg + cfg.vf_coef * v_loss - cfg.ent_coef * d.entropy().sum(-1).mean()
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(policy.parameters(), cfg.max_grad_norm)
                opt.step()

        wall = time.perf_counter() - t0
        recent = finished[-2 * n :]
        mean_ret = float(np.mean(recent)) if recent else float("nan")
        history.append((steps, wall, mean_ret))
        if progress is not None:
            progress(steps, wall, mean_ret, steps / wall, _deterministic(policy, obs_rms, cfg.norm_obs))
        if cfg.target_return is not None and recent and mean_ret >= cfg.target_return:
            break
        if cfg.max_seconds is not None and wall >= cfg.max_seconds:
            break
    env.close()
    wall = time.perf_counter() - t0
    return TrainResult(cfg, policy, obs_rms, history, steps / wall, env_s)
