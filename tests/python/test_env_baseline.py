"""The core autopilot as a baseline policy (issue 8): it holds altitude in the Gym task."""

from __future__ import annotations

import numpy as np
import pytest

import gymnasium as gym  # noqa: E402  (make test installs it)
import acsim  # noqa: E402  (make test builds and installs the wheel)

ALT = "acsim/F16AltitudeHold-v0"

# Measured (env/README.md, `python env/examples/baselines.py --episodes 20`): mean return
# 577.7 over seeds 0-19 (min 544.7, of 600), 580.3 over seeds 0-4 used here; final altitude
# error < 0.2 ft. The bounds leave margin for platform rounding, not for a worse controller.
MIN_MEAN_RETURN = 560.0
MAX_FINAL_ALT_ERROR_FT = 5.0
MAX_LATE_ALT_ERROR_FT = 25.0  # over the last 20 s of each episode


def episode(env, policy, seed):
    obs, info = env.reset(seed=seed)
    ret, errs, done = 0.0, [], False
    while not done:
        obs, r, term, trunc, info = env.step(policy(obs, info))
        ret += r
        errs.append(info["state"][11] - info["target"][0])
        done = term or trunc
    return ret, np.array(errs), term


def test_autopilot_holds_altitude():
    env = gym.make(ALT)
    policy = acsim.AutopilotPolicy(env)
    rets = []
    for seed in range(5):
        ret, errs, terminated = episode(env, policy, seed)
        assert not terminated and len(errs) == 600
        assert abs(errs[-1]) < MAX_FINAL_ALT_ERROR_FT, (seed, errs[-1])
        assert np.abs(errs[-200:]).max() < MAX_LATE_ALT_ERROR_FT, (seed, np.abs(errs[-200:]).max())
        rets.append(ret)
    assert np.mean(rets) > MIN_MEAN_RETURN, rets
    # Far better than holding the trim (no feedback) on the same episodes.
    trim = [episode(env, lambda o, i: env.unwrapped.trim_action, s)[0] for s in range(5)]
    assert np.mean(rets) > np.mean(trim) + 50.0, (rets, trim)


def test_autopilot_in_the_vector_env_equals_the_single_env():
    n = 3
    vec = gym.make_vec(ALT, num_envs=n, max_episode_steps=40)
    vpol = acsim.AutopilotPolicy(vec)
    obs, info = vec.reset(seed=7)
    singles = [gym.make(ALT, max_episode_steps=40) for _ in range(n)]
    spols = [acsim.AutopilotPolicy(e) for e in singles]
    sinfo = [e.reset(seed=7 + i)[1] for i, e in enumerate(singles)]
    done = np.zeros(n, bool)
    for _ in range(60):  # through an autoreset (the controllers reset with their episodes)
        a = vpol(obs, info)
        assert a.shape == (n, 4) and a.dtype == np.float32
        for i in range(n):
            assert a[i].tobytes() == spols[i](None, sinfo[i]).tobytes()
        obs, _, term, trunc, info = vec.step(a)
        for i, e in enumerate(singles):
            sinfo[i] = e.reset()[1] if done[i] else e.step(a[i])[4]
        done = term | trunc


def test_autopilot_flies_every_task():
    for env_id in acsim.ENV_IDS:
        env = gym.make(env_id, max_episode_steps=100)
        policy = acsim.AutopilotPolicy(env)
        obs, info = env.reset(seed=0)
        for _ in range(100):
            action = policy(obs, info)
            assert env.action_space.contains(action)
            obs, r, term, trunc, info = env.step(action)
            if term or trunc:
                break
        assert not term, (env_id, acsim.TERMINATION_REASONS[info["termination_reason"]])


def test_autopilot_binding():
    f16 = acsim.F16(xcg=0.3)
    t = f16.trim(500.0, 10_000.0)
    ap = acsim.Autopilot(t.state, t.controls, 0.1)
    assert ap.dt_s == 0.1 and ap.state_names[0] == "alt_integral_fps"
    # At the trim with the trim as commands: the trim controls, state still zero.
    u = ap.step(t.state, t.outputs[0], 10_000.0, 0.0, 500.0)
    np.testing.assert_allclose(u, t.controls, atol=1e-9)
    np.testing.assert_allclose(ap.state, np.zeros(4), atol=1e-9)
    # A 500 ft altitude error: pitch up (negative elevator), climb-rate command saturated.
    u = ap.step(t.state, t.outputs[0], 10_500.0, 0.0, 500.0)
    assert u[1] < t.controls[1] - 0.1
    x = t.state.copy()
    x[1] = np.nan
    before = ap.state.copy()
    with pytest.raises(ValueError, match="alpha_rad"):
        ap.step(x, 1.0, 10_000.0, 0.0, 500.0)
    np.testing.assert_array_equal(ap.state, before)
    with pytest.raises(ValueError, match="dt"):
        acsim.Autopilot(t.state, t.controls, 0.0)
    with pytest.raises(TypeError, match="acsim env"):
        acsim.AutopilotPolicy(gym.make("CartPole-v1"))
