"""acsim.rllib: the env creators, RLlib's EnvRunners in both vectorize modes, PPO (new API
stack) on a local Ray, and PPO on a two-node Ray cluster started on this machine
(``ray start --head`` + ``ray start --address=...``) with EnvRunners on both nodes."""

from __future__ import annotations

import importlib.util
import socket
import subprocess
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import acsim

HAVE_RAY = all(importlib.util.find_spec(m) for m in ("torch", "ray"))

pytestmark = pytest.mark.ray

if HAVE_RAY:  # else skipped by conftest (a failure with ACSIM_RL_REQUIRED=1)
    import ray
    import ray.cloudpickle
    import torch
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig
    from ray.rllib.env.env_context import EnvContext
    from ray.rllib.env.single_agent_env_runner import SingleAgentEnvRunner
    from ray.tune.registry import ENV_CREATOR, _global_registry

    from acsim.rllib import SEED_STRIDE, EnvCreator, RunnerSeeding, register_envs, sub_env_seeds

    # The helpers below run inside EnvRunner actors, which cannot import this test module.
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])

ALT = "acsim/F16AltitudeHold-v0"
RAY = Path(sys.executable).with_name("ray")
SEED = 7
# The two-node PPO run: 6 iterations of 2048 env steps (2 EnvRunners x 16 aircraft). The
# policy (the Gaussian the EnvRunners sample, on 16 fixed episodes) must gain MARGIN over the
# untrained one; measured gains: see docs/rl.md (Measured figures).
ITERATIONS = 6
MARGIN = 10.0


# ---------------------------------------------------------------------------------------------
# Helpers
# ---------------------------------------------------------------------------------------------


def first_observations(runner) -> tuple[int, np.ndarray]:
    """(worker_index, the reset observations its sub-envs sampled first, rows sorted)."""
    episodes = runner.sample(num_timesteps=runner.num_envs, random_actions=True)
    first = np.stack([e.get_observations(0) for e in episodes])
    return runner.worker_index, first[np.lexsort(first.T[::-1])]


def expected_first_observations(seed: int, num_envs: int, **env_config) -> np.ndarray:
    env = EnvCreator(ALT)({"num_envs": num_envs, **env_config})
    obs, _ = env.reset(seed=seed)
    return obs[np.lexsort(obs.T[::-1])]


def evaluate(module, stochastic: bool, n: int = 16, seed: int = 10_000) -> float:
    """Mean return of the module's policy on fixed episodes (seeds ``seed + i``): the Gaussian
    the EnvRunners sample from (its noise from a generator seeded with ``seed``) or its mean."""
    env = gym.make_vec(ALT, num_envs=n, vectorization_mode="vector_entry_point")
    obs, _ = env.reset(seed=seed)
    noise = np.random.default_rng(seed)
    ret, alive = np.zeros(n), np.ones(n, dtype=bool)
    while alive.any():
        with torch.no_grad():
            out = module.forward_inference({"obs": torch.from_numpy(obs)})
        dist = out["action_dist_inputs"].numpy()  # loc, then log_std
        action = dist[:, :4]
        if stochastic:
            action = action + np.exp(dist[:, 4:]) * noise.standard_normal(action.shape)
        obs, reward, terminated, truncated, _ = env.step(np.clip(action, -1, 1).astype(np.float32))
        ret += reward * alive
        alive &= ~(terminated | truncated)
    return float(ret.mean())


def ppo_config(num_env_runners: int, num_envs: int, **env_config) -> "PPOConfig":
    return (
        PPOConfig()
        .environment(ALT, env_config=env_config)
        .env_runners(
            num_env_runners=num_env_runners,
            num_envs_per_env_runner=num_envs,
            num_cpus_per_env_runner=1,
            gym_env_vectorize_mode="vector_entry_point",
        )
        .training(lr=1e-3, train_batch_size_per_learner=2048, minibatch_size=256, num_epochs=10)
        .rl_module(model_config=DefaultModelConfig(fcnet_hiddens=[64, 64], vf_share_layers=False))
        .debugging(seed=SEED)
    )


# ---------------------------------------------------------------------------------------------
# The creators (no Ray runtime needed)
# ---------------------------------------------------------------------------------------------


def test_register_envs_registers_every_id():
    assert register_envs() == acsim.ENV_IDS
    for env_id in acsim.ENV_IDS:
        assert _global_registry.contains(ENV_CREATOR, env_id)
        creator = _global_registry.get(ENV_CREATOR, env_id)
        assert isinstance(creator, EnvCreator) and creator.env_id == env_id


def test_vector_creator_builds_one_native_batch_and_passes_kwargs():
    env = EnvCreator(ALT)({"num_envs": 5, "max_episode_steps": 9, "num_threads": 1, "actuators": False})
    assert isinstance(env, RunnerSeeding)
    base = env.unwrapped
    assert type(base).__name__ == "F16AltitudeHoldVectorEnv" and base.num_envs == 5
    assert base.max_episode_steps == 9 and base.num_threads == 1
    obs, _ = env.reset(seed=3)
    assert env.seeds == sub_env_seeds(3, 5) == [3 * SEED_STRIDE + i for i in range(5)]
    ref = gym.make_vec(ALT, num_envs=5, vectorization_mode="vector_entry_point", actuators=False)
    np.testing.assert_array_equal(obs, ref.reset(seed=env.seeds)[0])
    # Different EnvRunners (seeds seed + worker_index) never share a sub-env seed.
    all_seeds = [s for w in range(4) for s in sub_env_seeds(SEED + w, 64)]
    assert len(set(all_seeds)) == len(all_seeds)
    with pytest.raises(ValueError):
        sub_env_seeds(-1, 2)


def test_env_kwargs_reach_the_env_untouched():
    for config in ({"num_envs": 2, "action_mode": "autopilot"}, EnvContext({"action_mode": "autopilot"}, 1)):
        env = EnvCreator(ALT)(config)
        assert env.unwrapped.action_mode == "autopilot"
        space = env.single_action_space if "num_envs" in config else env.action_space
        assert space.shape == (len(env.unwrapped.action_names),)


def test_single_creator_and_errors():
    env = EnvCreator(ALT)(EnvContext({"max_episode_steps": 30}, worker_index=2))
    assert isinstance(env, gym.Env) and env.spec.max_episode_steps == 30
    env.reset(seed=0)
    with pytest.raises(gym.error.NameNotFound):
        EnvCreator("acsim/F16NoSuchTask-v0")
    with pytest.raises(ValueError, match="NEXT_STEP"):
        EnvCreator(ALT)({"num_envs": 2, "autoreset_mode": "same_step"})
    with pytest.raises(ValueError):
        EnvCreator(ALT)({"num_envs": 0})
    with pytest.raises(TypeError):
        EnvCreator(ALT)({"num_envs": 2, "no_such_kwarg": 1})


@pytest.mark.parametrize("mode", ["vector_entry_point", "sync"])
@pytest.mark.filterwarnings("ignore:.*Overriding environment rllib-single-agent-env-v0")
def test_env_runner_samples_in_both_vectorize_modes(mode):
    register_envs()
    config = (
        PPOConfig()
        .environment(ALT, env_config={"max_episode_steps": 5})
        .env_runners(num_envs_per_env_runner=3, gym_env_vectorize_mode=mode)
        .debugging(seed=SEED)
    )
    runner = SingleAgentEnvRunner(config=config, worker_index=2)
    try:
        base = runner.env.unwrapped
        if mode == "vector_entry_point":
            assert type(base).__name__ == "F16AltitudeHoldVectorEnv" and base.num_envs == 3
        else:
            assert isinstance(base, gym.vector.SyncVectorEnv)
        # The untrained policy's mean actions keep the aircraft in the air for > 5 steps.
        episodes = runner.sample(num_timesteps=30, explore=False)
        assert sum(len(e) for e in episodes) >= 30
        assert any(e.is_truncated for e in episodes)  # max_episode_steps=5 reached the env
        if mode == "vector_entry_point":
            # RLlib's reset seed is config.seed + worker_index; the sub-envs get the formula's.
            assert runner.env.env.seeds == sub_env_seeds(SEED + 2, 3)
    finally:
        runner.stop()


# ---------------------------------------------------------------------------------------------
# PPO on a local Ray (remote EnvRunner processes that never imported acsim)
# ---------------------------------------------------------------------------------------------


@pytest.fixture
def local_ray():
    ray.init(address="local", num_cpus=2, include_dashboard=False)
    try:
        yield
    finally:
        ray.shutdown()


def test_ppo_on_local_ray(local_ray):
    register_envs()
    algo = ppo_config(2, 4, max_episode_steps=200).build_algo()
    try:
        firsts = dict(algo.env_runner_group.foreach_env_runner(first_observations, local_env_runner=False))
        assert sorted(firsts) == [1, 2]
        for w, obs in firsts.items():
            np.testing.assert_array_equal(obs, expected_first_observations(SEED + w, 4, max_episode_steps=200))
        assert not np.array_equal(firsts[1], firsts[2])
        result = algo.train()
        assert result["env_runners"]["num_env_steps_sampled_lifetime"] >= 2048
        kinds = algo.env_runner_group.foreach_env_runner(
            lambda r: (type(r.env.unwrapped).__name__, r.env.unwrapped.num_envs), local_env_runner=False
        )
        assert kinds == [("F16AltitudeHoldVectorEnv", 4)] * 2
    finally:
        algo.stop()


# ---------------------------------------------------------------------------------------------
# Two nodes: ray start --head / ray start --address on the loopback address
# ---------------------------------------------------------------------------------------------


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _ray(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(RAY), *args], capture_output=True, text=True, timeout=180)


def _ray_running() -> bool:
    return any(
        subprocess.run(["pgrep", "-x", name], capture_output=True).returncode == 0
        for name in ("raylet", "gcs_server")
    )


@pytest.fixture
def two_node_cluster():
    """Head + one worker node, one CPU each (so each node holds one EnvRunner); stopped after
    with ``ray stop --force``, which stops every Ray process of the machine — so it refuses to
    start next to another Ray cluster."""
    deadline = time.monotonic() + 15  # a cluster just shut down (local_ray) may take a moment
    while _ray_running():
        if time.monotonic() > deadline:
            pytest.fail("a Ray cluster is already running on this machine; stop it first (ray stop)")
        time.sleep(0.5)
    port = _free_port()
    address = f"127.0.0.1:{port}"
    try:
        head = _ray("start", "--head", f"--port={port}", "--node-ip-address=127.0.0.1", "--num-cpus=1",
                    "--include-dashboard=False", "--disable-usage-stats")
        assert head.returncode == 0, head.stdout + head.stderr
        worker = _ray("start", f"--address={address}", "--node-ip-address=127.0.0.1", "--num-cpus=1")
        assert worker.returncode == 0, worker.stdout + worker.stderr
        ray.init(address=address)
        deadline = time.monotonic() + 60
        while len([n for n in ray.nodes() if n["Alive"]]) < 2:
            assert time.monotonic() < deadline, ray.nodes()
            time.sleep(0.5)
        yield address
    finally:
        ray.shutdown()
        _ray("stop", "--force")


def test_ppo_on_two_nodes(two_node_cluster):
    nodes = {n["NodeID"] for n in ray.nodes() if n["Alive"]}
    assert len(nodes) == 2
    register_envs()
    algo = ppo_config(2, 16).build_algo()
    try:
        firsts = dict(algo.env_runner_group.foreach_env_runner(first_observations, local_env_runner=False))
        for w, obs in firsts.items():  # the same seeds as anywhere else: reproducible across nodes
            np.testing.assert_array_equal(obs, expected_first_observations(SEED + w, 16))
        untrained = evaluate(algo.get_module(), stochastic=True)
        untrained_mean = evaluate(algo.get_module(), stochastic=False)
        returns = []
        for _ in range(ITERATIONS):
            returns.append(algo.train()["env_runners"]["episode_return_mean"])
        trained = evaluate(algo.get_module(), stochastic=True)
        trained_mean = evaluate(algo.get_module(), stochastic=False)
        where = algo.env_runner_group.foreach_env_runner(
            lambda r: (ray.get_runtime_context().get_node_id(), r.num_env_steps_sampled_lifetime),
            local_env_runner=False,
        )
        print(
            f"policy {untrained:.1f} -> {trained:.1f} (its mean {untrained_mean:.1f} -> "
            f"{trained_mean:.1f}); RLlib's sampled returns {[round(r, 1) for r in returns]}; {where}"
        )
        assert {node for node, steps in where if steps > 0} == nodes  # sampled on both nodes
        assert trained >= untrained + MARGIN, (untrained, trained)
        assert returns[-1] > returns[0], returns
    finally:
        algo.stop()

