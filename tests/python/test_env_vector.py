"""The native vector envs: equal to n single envs and to Gymnasium's SyncVectorEnv, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

import gymnasium as gym  # noqa: E402  (make test installs it)
import acsim  # noqa: E402  (make test builds and installs the wheel)
from gymnasium.vector import AutoresetMode  # noqa: E402

IDS = list(acsim.ENV_IDS)


def assert_same(a, b, where=""):
    if isinstance(a, tuple):
        assert isinstance(b, tuple) and len(a) == len(b), where
        for k, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{where}[{k}]")
    elif isinstance(a, dict):
        assert a.keys() == b.keys(), where
        for k in a:
            assert_same(a[k], b[k], f"{where}/{k}")
    elif isinstance(a, np.ndarray) and a.dtype == object:
        assert a.shape == b.shape
        for x, y in zip(a, b):
            assert (x is None and y is None) or np.array_equal(x, y), where
    else:
        a, b = np.asarray(a), np.asarray(b)
        assert a.dtype == b.dtype and a.shape == b.shape, where
        assert a.tobytes() == b.tobytes(), where


def actions(n, steps, seed=0):
    rng = np.random.default_rng(seed)
    base = np.array([-0.03, 0.0, 0.0, -0.7], np.float32)
    return [(base + rng.normal(0, 0.3, (n, 4))).astype(np.float32) for _ in range(steps)]


@pytest.mark.parametrize("env_id", IDS)
@pytest.mark.parametrize("mode", ["next_step", "same_step"])
def test_native_equals_sync_vector_env(env_id, mode):
    n, steps = 4, 25
    kw = dict(num_envs=n, max_episode_steps=9, autoreset_mode=mode)
    native = gym.make_vec(env_id, **kw)
    sync = gym.make_vec(
        env_id, num_envs=n, vectorization_mode="sync", max_episode_steps=9,
        vector_kwargs={"autoreset_mode": AutoresetMode[mode.upper()]},
    )
    assert native.metadata["autoreset_mode"] == AutoresetMode[mode.upper()]
    assert native.single_observation_space == sync.single_observation_space
    assert native.action_space == sync.action_space
    assert_same(native.reset(seed=11), sync.reset(seed=11), "reset")
    for t, a in enumerate(actions(n, steps)):
        assert_same(native.step(a), sync.step(a), f"step {t}")
    # A masked reset with options, as SyncVectorEnv does it.
    mask = np.array([True, False, True, False])
    opts = {"reset_mask": mask, "state": {"alt_ft": 11_000.0}}
    assert_same(native.reset(options=dict(opts)), sync.reset(options=dict(opts)), "masked")
    for t, a in enumerate(actions(n, 5, seed=1)):
        assert_same(native.step(a), sync.step(a), f"after mask {t}")


RANDOMIZE = {
    "wind_ned_fps": [(-30.0, 30.0), (-30.0, 30.0), 0.0],
    "turbulence": ["light", "moderate", "severe"],
    "state": {"vt_fps": (450.0, 550.0)},
}


@pytest.mark.parametrize("env_id", IDS)
@pytest.mark.parametrize("mode", ["next_step", "same_step"])
def test_native_equals_sync_with_actuators_turbulence_and_randomization(env_id, mode):
    """Actuators (the default), turbulence seeded from each sub-env's generator and a
    domain randomization drawn at every reset, autoresets included."""
    n, steps = 4, 25
    kw = dict(num_envs=n, max_episode_steps=7, randomize=RANDOMIZE)
    native = gym.make_vec(env_id, autoreset_mode=mode, **kw)
    sync = gym.make_vec(
        env_id, vectorization_mode="sync",
        vector_kwargs={"autoreset_mode": AutoresetMode[mode.upper()]}, **kw,
    )
    assert_same(native.reset(seed=3), sync.reset(seed=3), "reset")
    for t, a in enumerate(actions(n, steps)):
        assert_same(native.step(a), sync.step(a), f"step {t}")
    # Explicit options (turbulence, wind) over the drawn ones, on a masked reset.
    mask = np.array([False, True, True, False])
    opts = {"reset_mask": mask, "turbulence": "severe", "wind_ned_fps": [5.0, -5.0, 1.0]}
    assert_same(native.reset(options=dict(opts)), sync.reset(options=dict(opts)), "masked")
    for t, a in enumerate(actions(n, 9, seed=2)):
        assert_same(native.step(a), sync.step(a), f"after mask {t}")


def test_vector_actuators_off_equals_sync():
    env_id, n = "acsim/F16HeadingHold-v0", 3
    native = gym.make_vec(env_id, num_envs=n, actuators=False, max_episode_steps=6)
    sync = gym.make_vec(env_id, num_envs=n, vectorization_mode="sync", actuators=False, max_episode_steps=6)
    assert_same(native.reset(seed=0), sync.reset(seed=0), "reset")
    for t, a in enumerate(actions(n, 10)):
        out = native.step(a)
        assert_same(out, sync.step(a), f"step {t}")
        np.testing.assert_array_equal(out[4]["surfaces"], out[4]["controls"])


def test_vector_rows_equal_single_envs_with_autoreset():
    env_id, n, steps = "acsim/F16AttitudeTracking-v0", 6, 40
    vec = gym.make_vec(env_id, num_envs=n, max_episode_steps=13, num_threads=2)
    singles = [gym.make(env_id, max_episode_steps=13) for _ in range(n)]
    obs, _ = vec.reset(seed=100)
    for i, e in enumerate(singles):
        o, _ = e.reset(seed=100 + i)
        assert o.tobytes() == obs[i].tobytes()
    done = np.zeros(n, bool)
    resets = 0
    for a in actions(n, steps):
        obs, rew, term, trunc, info = vec.step(a)
        for i, e in enumerate(singles):
            if done[i]:
                o, inf = e.reset()
                r, te, tr = 0.0, False, False
                resets += 1
            else:
                o, r, te, tr, inf = e.step(a[i])
            assert o.tobytes() == obs[i].tobytes()
            assert (r, te, tr) == (rew[i], term[i], trunc[i])
            assert inf["state"].tobytes() == info["state"][i].tobytes()
        done = term | trunc
    assert resets >= n


def test_threads_do_not_change_results():
    env_id = "acsim/F16Waypoints-v0"
    outs = []
    for threads in (1, 2):
        vec = gym.make_vec(env_id, num_envs=64, num_threads=threads, max_episode_steps=20)
        res = [vec.reset(seed=0)[0]]
        for a in actions(64, 30):
            res.append(vec.step(a)[0])
        outs.append(np.stack(res))
    assert outs[0].tobytes() == outs[1].tobytes()


def test_vector_bad_actions():
    vec = gym.make_vec("acsim/F16AltitudeHold-v0", num_envs=3)
    vec.reset(seed=0)
    bad = np.zeros((3, 4), np.float32)
    bad[2, 3] = np.nan
    with pytest.raises(ValueError, match=r"actions\[2, 3\] \(throttle\) is NaN"):
        vec.step(bad)
    with pytest.raises(ValueError, match=r"shape \(3, 4\)"):
        vec.step(np.zeros((2, 4), np.float32))
    # Nothing changed: the next good step is the first.
    _, _, _, _, info = vec.step(np.zeros((3, 4), np.float32))
    assert np.allclose(info["t_s"], 0.1)


def test_vector_check_env_style_contract():
    vec = gym.make_vec("acsim/F16HeadingHold-v0", num_envs=2, render_mode="rgb_array")
    obs, info = vec.reset(seed=0)
    assert vec.observation_space.contains(obs)
    obs2, *_ = vec.step(vec.action_space.sample())
    assert obs2 is not obs and not np.shares_memory(obs, obs2)
    frames = vec.render()
    assert len(frames) == 2 and frames[0].shape == (200, 400, 3)
    vec.close()


LEVELS = ["baseline", "avx2", "avx512"]


def test_cpu_features_report_the_detected_and_active_levels():
    f = acsim.cpu_features()
    assert f["detected"] in LEVELS and f["active"] in LEVELS
    assert LEVELS.index(f["active"]) <= LEVELS.index(f["detected"])
    assert f["lanes"] == {"baseline": 2, "avx2": 4, "avx512": 8}[f["active"]]
    assert f["flags"]["sse2"] is True
    # The levels follow the CPU's flags.
    assert (LEVELS.index(f["detected"]) >= 1) == f["flags"]["avx2"]
    assert (f["detected"] == "avx512") == all(f["flags"][k] for k in ("avx512f", "avx512dq", "avx512vl"))
    with pytest.raises(ValueError, match="unknown SIMD level"):
        gym.make_vec("acsim/F16AltitudeHold-v0", num_envs=2, simd="sse9")


@pytest.mark.parametrize("level", LEVELS)
def test_every_simd_level_equals_sync_vector_env(level):
    """The lanes at each vector level (issue 17) give SyncVectorEnv's numbers bit for bit, over
    episodes long enough to end and autoreset, with the servos on and a mix of winds."""
    detected = acsim.cpu_features()["detected"]
    if LEVELS.index(level) > LEVELS.index(detected):
        pytest.skip(f"this CPU lacks {level} (detected: {detected})")
    env_id, n, steps = "acsim/F16HeadingHold-v0", 19, 120
    rand = {"wind_ned_fps": [(-30.0, 30.0), (-30.0, 30.0), 0.0]}
    native = gym.make_vec(env_id, num_envs=n, max_episode_steps=50, simd=level, num_threads=2,
                          randomize=rand)
    assert native.simd == level
    sync = gym.make_vec(env_id, num_envs=n, vectorization_mode="sync", max_episode_steps=50,
                        randomize=rand)
    assert_same(native.reset(seed=5), sync.reset(seed=5), "reset")
    for t, a in enumerate(actions(n, steps, seed=3)):
        assert_same(native.step(a), sync.step(a), f"{level} step {t}")
