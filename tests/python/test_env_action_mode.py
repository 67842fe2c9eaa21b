"""The autopilot action mode (``action_mode="autopilot"``): the action commands altitude,
heading and airspeed offsets and the core's classical autopilot flies the surfaces.

References from outside the mode's code: the surfaces-mode baseline (``AutopilotPolicy``
flying the same autopilot through the surfaces action), Gymnasium's ``check_env`` and
``SyncVectorEnv``, and flight physics (a zero command holds altitude, a climb command climbs).
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.vector import AutoresetMode

import acsim
from acsim import AutopilotPolicy, _core

IDS = list(acsim.ENV_IDS)


def episode_return(env, policy, seed):
    obs, info = env.reset(seed=seed)
    total, done = 0.0, False
    while not done:
        obs, r, te, tr, info = env.step(policy(obs, info))
        total += r
        done = te or tr
    return total


@pytest.mark.parametrize("env_id", IDS)
def test_spaces_check_env_and_names(env_id):
    env = gym.make(env_id, action_mode="autopilot")
    assert env.action_space == gym.spaces.Box(-1, 1, (3,), np.float32)
    base = env.unwrapped
    assert base.action_mode == "autopilot"
    assert base.action_names == ["alt_cmd", "heading_cmd", "vt_cmd"] == _core.AUTOPILOT_ACTION_NAMES
    # The observation layout is the same in both modes.
    assert env.observation_space == gym.make(env_id).observation_space
    np.testing.assert_array_equal(base.trim_action, np.zeros(3, np.float32))
    check_env(base, skip_render_check=True)


@pytest.mark.parametrize("env_id", IDS)
def test_baseline_commands_fly_as_well_as_the_surfaces_baseline(env_id):
    """The baseline's commands given as autopilot-mode actions fly the same autopilot the
    surfaces-mode baseline flies in Python: the returns agree to 1 %."""
    seeds = range(3)
    modes = {}
    for mode in ("surfaces", "autopilot"):
        env = gym.make(env_id, action_mode=mode)
        modes[mode] = [episode_return(env, AutopilotPolicy(env), s) for s in seeds]
    for s, r_surf, r_ap in zip(seeds, modes["surfaces"], modes["autopilot"]):
        assert abs(r_ap - r_surf) <= 0.01 * abs(r_surf), (s, r_surf, r_ap)


def test_commands_hold_climb_turn_and_speed_up():
    kw = dict(action_mode="autopilot", reset_noise_scale=0.0)

    def fly(action, seconds=10.0):
        env = gym.make("acsim/F16HeadingHold-v0", **kw)
        obs, info = env.reset(seed=0)
        x0 = info["state"].copy()
        for _ in range(int(seconds * env.unwrapped.metadata["render_fps"])):
            obs, r, te, tr, info = env.step(np.asarray(action, np.float32))
            assert not te, info["termination_reason"]
        return x0, info

    x0, info = fly([0, 0, 0])
    assert abs(info["state"][11] - x0[11]) < 20.0  # altitude held, ft
    assert abs(info["state"][0] - x0[0]) < 5.0  # airspeed held, ft/s
    assert abs(math.degrees(info["state"][3])) < 2.0  # wings level
    x0, info = fly([0.5, 0, 0])
    assert info["state"][11] > x0[11] + 200.0  # climbs
    x0, info = fly([0, 0.5, 0])
    dpsi = (math.degrees(info["state"][5] - x0[5]) + 180) % 360 - 180
    assert dpsi > 20.0  # turns right (heading increases)
    x0, info = fly([0, 0, 0.5])
    assert info["state"][0] > x0[0] + 20.0  # speeds up
    # The info's controls are the autopilot's commands, inside the surface limits.
    assert 0.0 <= info["controls"][0] <= 1.0 and abs(info["controls"][1]) <= 25.0


@pytest.mark.parametrize("env_id", IDS)
def test_native_vector_env_equals_sync_in_autopilot_mode(env_id):
    n = 4
    native = gym.make_vec(
        env_id, num_envs=n, max_episode_steps=12, action_mode="autopilot",
        autoreset_mode="same_step",
    )
    sync = gym.make_vec(
        env_id, num_envs=n, vectorization_mode="sync", max_episode_steps=12,
        action_mode="autopilot", vector_kwargs={"autoreset_mode": AutoresetMode.SAME_STEP},
    )
    assert native.single_action_space == sync.single_action_space
    assert native.action_space == sync.action_space
    o1, _ = native.reset(seed=5)
    o2, _ = sync.reset(seed=5)
    np.testing.assert_array_equal(o1, o2)
    rng = np.random.default_rng(0)
    for t in range(30):
        a = rng.uniform(-1, 1, (n, 3)).astype(np.float32)
        r1, r2 = native.step(a), sync.step(a)
        for k in range(4):
            assert np.asarray(r1[k]).tobytes() == np.asarray(r2[k]).tobytes(), (t, k)
        for key in ("state", "controls", "surfaces", "outputs"):
            assert r1[4][key].tobytes() == r2[4][key].tobytes(), (t, key)


def test_bad_input_is_a_clear_error_and_changes_nothing():
    env = gym.make("acsim/F16AltitudeHold-v0", action_mode="autopilot").unwrapped
    env.reset(seed=1)
    t0 = env._task.steps
    with pytest.raises(ValueError, match=r"shape \(3,\) \(alt_cmd, heading_cmd, vt_cmd\)"):
        env.step(np.zeros(4, np.float32))
    with pytest.raises(ValueError, match="heading_cmd"):
        env.step(np.array([0.0, np.nan, 0.0], np.float32))
    assert env._task.steps == t0
    with pytest.raises(ValueError, match="autopilot"):
        env.action_for([0.1, -2.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="action_mode.*surfaces or autopilot"):
        gym.make("acsim/F16AltitudeHold-v0", action_mode="guidance")
    vec = gym.make_vec("acsim/F16AltitudeHold-v0", num_envs=2, action_mode="autopilot")
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(2, 3\)"):
        vec.step(np.zeros((2, 4), np.float32))
