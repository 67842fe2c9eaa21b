"""acsim.sb3: SB3's checkers, and the VecEnv semantics against SB3's own DummyVecEnv of the
single envs (the reference: same-step autoreset, terminal_observation, TimeLimit.truncated,
seeding, options, reset_infos), bit for bit."""

from __future__ import annotations

import importlib.util
import copy
import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest

import acsim

HAVE_SB3 = all(importlib.util.find_spec(m) for m in ("torch", "stable_baselines3"))

pytestmark = pytest.mark.sb3

if HAVE_SB3:  # else the tests are skipped by conftest (a failure with ACSIM_RL_REQUIRED=1)
    from stable_baselines3.common.env_checker import check_env
    from stable_baselines3.common.env_util import is_wrapped
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv, VecCheckNan, VecEnv, VecMonitor

    from acsim.sb3 import AcsimVecEnv, AcsimVecMonitor, EnvInfo, SubEnv, make_vec_env

ALT = "acsim/F16AltitudeHold-v0"


def reference(env_id: str, n: int, seed: int, **kw) -> "DummyVecEnv":
    ref = DummyVecEnv([lambda: gym.make(env_id, **kw) for _ in range(n)])
    ref.seed(seed)
    return ref


def actions(n: int, steps: int, seed: int = 0, dim: int = 4) -> np.ndarray:
    # Wide random actions: aircraft leave the envelope/crash (terminations) within the run.
    return np.random.default_rng(seed).uniform(-1, 1, size=(steps, n, dim)).astype(np.float32)


def same_info(a: dict, b: dict) -> None:
    assert set(a) == set(b), (sorted(a), sorted(b))
    for k in b:
        if k == "episode":
            continue
        va, vb = a[k], b[k]
        if isinstance(vb, np.ndarray):
            assert isinstance(va, np.ndarray) and va.dtype == vb.dtype, k
            np.testing.assert_array_equal(va, vb, err_msg=k)
        else:
            assert type(va) is type(vb) and va == vb, (k, va, vb)


# ---------------------------------------------------------------------------------------------
# SB3's checkers
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "env_id, action_mode", [(i, "surfaces") for i in acsim.ENV_IDS] + [(ALT, "autopilot")]
)
def test_sb3_check_env_passes_without_warnings(env_id, action_mode, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    env = gym.make(env_id, action_mode=action_mode)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env, warn=True, skip_render_check=False)
    env.close()
    assert [str(w.message) for w in caught] == []
    assert list(tmp_path.iterdir()) == []  # nothing written into the working directory


@pytest.mark.parametrize("env_id", acsim.ENV_IDS)
def test_vec_check_nan_over_the_adapter(env_id):
    env = VecCheckNan(make_vec_env(env_id, 8, seed=0, max_episode_steps=40), raise_exception=True)
    env.reset()
    dones = 0
    for a in actions(8, 100):
        _, rew, done, infos = env.step(a)
        assert np.isfinite(rew).all()
        dones += int(done.sum())
    assert dones >= 8  # autoresets (time limits and crashes) happened under the check
    env.close()


def test_nan_action_is_a_clear_error():
    env = AcsimVecEnv(ALT, 2, seed=0)
    env.reset()
    a = np.zeros((2, 4), np.float32)
    a[1, 2] = np.nan
    with pytest.raises(ValueError):
        env.step(a)


# ---------------------------------------------------------------------------------------------
# Semantics against DummyVecEnv of the single envs
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "env_id, action_mode",
    [(ALT, "surfaces"), ("acsim/F16Waypoints-v0", "surfaces"), (ALT, "autopilot")],
)
def test_matches_dummy_vec_env_bit_for_bit(env_id, action_mode):
    n, k = 6, 25  # short time limit: truncations as well as terminations
    env = AcsimVecEnv(env_id, n, seed=3, max_episode_steps=k, action_mode=action_mode)
    ref = reference(env_id, n, 3, max_episode_steps=k, action_mode=action_mode)
    assert isinstance(env, VecEnv)
    assert env.observation_space == ref.observation_space and env.action_space == ref.action_space
    obs, robs = env.reset(), ref.reset()
    np.testing.assert_array_equal(obs, robs)
    for i in range(n):
        same_info(env.reset_infos[i], ref.reset_infos[i])
    seen_term = seen_trunc = 0
    for a in actions(n, 80, seed=1, dim=env.action_space.shape[0]):
        obs, rew, done, infos = env.step(a)
        robs, rrew, rdone, rinfos = ref.step(a)
        assert obs.dtype == robs.dtype and rew.dtype == rrew.dtype == np.float32
        np.testing.assert_array_equal(obs, robs)
        np.testing.assert_array_equal(rew, rrew)
        np.testing.assert_array_equal(done, rdone)
        assert len(infos) == n
        for i in range(n):
            assert isinstance(infos[i], dict)
            same_info(infos[i], rinfos[i])  # incl. TimeLimit.truncated and terminal_observation
            if done[i]:
                assert "terminal_observation" in infos[i]
                assert infos[i]["terminal_observation"].dtype == np.float32
                same_info(env.reset_infos[i], ref.reset_infos[i])
                if infos[i]["TimeLimit.truncated"]:
                    seen_trunc += 1
                else:
                    seen_term += 1
            else:
                assert "terminal_observation" not in infos[i]
                assert infos[i]["TimeLimit.truncated"] is False
    assert seen_trunc > 0 and (seen_term > 0 or action_mode == "autopilot"), (seen_term, seen_trunc)


def test_terminal_observation_is_the_single_envs_last_observation():
    # Sub-env 1 of a seed-5 batch is the single env reset with seed 6.
    n = 3
    env = AcsimVecEnv(ALT, n, seed=5)
    env.reset()
    single = gym.make(ALT)
    single.reset(seed=6)
    for a in actions(n, 600, seed=2):
        _, _, done, infos = env.step(a)
        sobs, _, term, trunc, sinfo = single.step(a[1])
        if done[1]:
            assert term or trunc
            np.testing.assert_array_equal(infos[1]["terminal_observation"], sobs)
            assert infos[1]["TimeLimit.truncated"] == (trunc and not term)
            np.testing.assert_array_equal(infos[1]["state"], sinfo["state"])
            return
        assert not (term or trunc)
    pytest.fail("sub-env 1 never finished an episode")


def test_seeding_and_options_apply_at_the_next_reset_once():
    n = 4
    opts = [{"state": {"alt_ft": 12000.0}}, None, {"state": {"alt_ft": 8000.0}, "turbulence": "light"}, {}]
    env = AcsimVecEnv(ALT, n)
    ref = reference(ALT, n, 0)
    for e in (env, ref):
        assert e.seed(11) == [11, 12, 13, 14]
        e.set_options(opts)
    obs, robs = env.reset(), ref.reset()
    np.testing.assert_array_equal(obs, robs)
    assert env.reset_infos[0]["state"][11] == 12000.0 and env.reset_infos[2]["state"][11] == 8000.0
    for i in range(n):
        same_info(env.reset_infos[i], ref.reset_infos[i])
    # Seeds and options were used once: the next reset continues the generators, no options.
    obs2, robs2 = env.reset(), ref.reset()
    np.testing.assert_array_equal(obs2, robs2)
    assert env.reset_infos[0]["state"][11] != 12000.0
    # The same seed gives the same batch; one dict of options applies to every sub-env.
    again = AcsimVecEnv(ALT, n, seed=11)
    np.testing.assert_array_equal(again.reset()[1], obs[1])
    again.set_options({"state": {"alt_ft": 9000.0}})
    again.reset()
    assert [info["state"][11] for info in again.reset_infos] == [9000.0] * n
    with pytest.raises(ValueError):
        env.set_options([{}] * (n + 1))
    with pytest.raises(TypeError):
        env.set_options(["not a dict"] * n)
    with pytest.raises(TypeError):
        env.seed("7")


def test_options_holding_arrays():
    n = 3
    wind = [{"wind_ned_fps": np.array([20.0, 0.0, 0.0])}, {"wind_ned_fps": np.array([20.0, 0.0, 0.0])},
            {"wind_ned_fps": np.array([0.0, -15.0, 0.0]), "turbulence": "moderate"}]
    env, ref = AcsimVecEnv(ALT, n, seed=2), reference(ALT, n, 2)
    env.set_options(wind)
    ref.set_options(wind)
    np.testing.assert_array_equal(env.reset(), ref.reset())
    for a in actions(n, 20, seed=4):
        np.testing.assert_array_equal(env.step(a)[0], ref.step(a)[0])


def test_unseeded_batches_differ():
    a, b = AcsimVecEnv(ALT, 2), AcsimVecEnv(ALT, 2)
    assert not np.array_equal(a.reset(), b.reset())


# ---------------------------------------------------------------------------------------------
# Per-env access: get_attr / set_attr / env_method / env_is_wrapped
# ---------------------------------------------------------------------------------------------


def test_per_env_views_reach_the_batch():
    n = 4
    env = AcsimVecEnv(ALT, n, seed=0)
    env.reset()
    for a in actions(n, 3):
        env.step(a)
    states = env.venv.states()
    got = env.get_attr("state", [1, 3])
    np.testing.assert_array_equal(np.stack(got), states[[1, 3]])
    np.testing.assert_array_equal(env.get_attr("state", -1)[0], states[3])
    assert env.get_attr("np_random", 2)[0] is env.venv._rngs[2]
    single = gym.make(ALT).unwrapped
    np.testing.assert_array_equal(env.get_attr("trim_action", 0)[0], single.trim_action)
    assert env.get_attr("dt_s") == [single.dt_s] * n
    assert env.get_attr("obs_names", [0]) == [single.obs_names]
    assert env.get_attr("observation_space", 0)[0] == single.observation_space
    controls = [0.3, -2.0, 1.0, 0.5]
    np.testing.assert_array_equal(
        env.env_method("action_for", controls, indices=[2])[0], single.action_for(controls)
    )
    info = env.get_attr("last_info", 1)[0]
    np.testing.assert_array_equal(info["state"], env.venv._last_info[1, 1:14])
    assert isinstance(env.envs[0], SubEnv) and env.get_attr("index", [3, 0]) == [3, 0]


def test_set_np_random_and_reset_one_sub_env():
    n = 3
    env = AcsimVecEnv(ALT, n, seed=0)
    obs0 = env.reset()
    env.set_attr("np_random", gym.utils.seeding.np_random(7)[0], indices=2)
    (o2, info2), = env.env_method("reset", indices=[2])
    single = gym.make(ALT)
    so, sinfo = single.reset(seed=7)
    np.testing.assert_array_equal(o2, so)
    same_info(info2, sinfo)
    same_info(env.reset_infos[2], sinfo)
    # The other sub-envs were not touched; a seed works too.
    np.testing.assert_array_equal(env.venv.states()[0], env.reset_infos[0]["state"])
    (o1, _), = env.env_method("reset", seed=7, indices=1)
    np.testing.assert_array_equal(o1, so)
    assert not np.array_equal(o1, obs0[1])
    # Other names are stored on the view, like setattr on a wrapper in DummyVecEnv.
    env.set_attr("note", "x", indices=[0, 1])
    assert env.get_attr("note", [0, 1]) == ["x", "x"]
    with pytest.raises(AttributeError):
        env.get_attr("note", 2)
    with pytest.raises(TypeError):
        env.set_attr("np_random", 7, indices=0)


@pytest.mark.parametrize("bad", [3, -4, [0, 3], range(2, 5)])
def test_wrong_indices_raise_index_error(bad):
    env = AcsimVecEnv(ALT, 3, seed=0)
    for call in (
        lambda: env.get_attr("state", bad),
        lambda: env.set_attr("note", 1, bad),
        lambda: env.env_method("render", indices=bad),
        lambda: env.env_is_wrapped(Monitor, bad),
    ):
        with pytest.raises(IndexError):
            call()


@pytest.mark.parametrize("bad", ["0", 1.0, [True], {"a": 1}, [0, "1"]])
def test_non_int_indices_raise_type_error(bad):
    env = AcsimVecEnv(ALT, 3, seed=0)
    with pytest.raises(TypeError):
        env.get_attr("state", bad)


def test_unknown_attribute_and_batch_only_names():
    env = AcsimVecEnv(ALT, 2, seed=0)
    with pytest.raises(AttributeError, match="no attribute"):
        env.get_attr("no_such_thing")
    with pytest.raises(AttributeError):
        env.get_attr("num_envs")  # the batch's, not a sub-env's
    assert env.has_attr("trim_action") and not env.has_attr("no_such_thing")


def test_env_is_wrapped_and_monitor():
    env = make_vec_env(ALT, 3, seed=0)
    assert isinstance(env, VecMonitor) and isinstance(env, AcsimVecMonitor)
    assert isinstance(env.unwrapped, AcsimVecEnv)
    assert env.env_is_wrapped(Monitor) == [False] * 3
    assert env.env_is_wrapped(Monitor, indices=1) == [False]
    assert not is_wrapped(gym.make(ALT), Monitor)


def test_monitor_episode_infos_match_sb3_vec_monitor():
    n = 5
    ours = make_vec_env(ALT, n, seed=4, max_episode_steps=30)
    theirs = VecMonitor(AcsimVecEnv(ALT, n, seed=4, max_episode_steps=30))
    ours.reset(), theirs.reset()
    episodes = 0
    for a in actions(n, 70, seed=3):
        o1, r1, d1, i1 = ours.step(a)
        o2, r2, d2, i2 = theirs.step(a)
        np.testing.assert_array_equal(o1, o2)
        for i in np.flatnonzero(d1):
            e1, e2 = i1[i]["episode"], i2[i]["episode"]
            assert e1["r"] == e2["r"] and e1["l"] == e2["l"] and type(e1["r"]) is type(e2["r"])
            same_info(i1[i], i2[i])
            episodes += 1
    assert episodes >= n and ours.episode_count == theirs.episode_count == episodes


def test_errors_for_bad_arguments():
    with pytest.raises(gym.error.NameNotFound):
        make_vec_env("acsim/F16NoSuchTask-v0", 2)
    with pytest.raises(gym.error.NameNotFound):
        make_vec_env("CartPole-v1", 2)  # not an acsim env
    with pytest.raises(TypeError):
        make_vec_env(ALT, "2")
    with pytest.raises(ValueError):
        make_vec_env(ALT, 0)
    with pytest.raises(TypeError, match="autoreset_mode"):
        make_vec_env(ALT, 2, autoreset_mode="next_step")
    with pytest.raises(TypeError):
        make_vec_env(ALT, 2, seed=1.5)
    with pytest.raises(TypeError):
        make_vec_env(ALT, 2, no_such_kwarg=1)  # env kwargs go to the env constructor


def test_env_kwargs_pass_through():
    env = make_vec_env(ALT, 2, seed=0, max_episode_steps=7, num_threads=1, actuators=False,
                       randomize={"turbulence": ["light"]})
    venv = env.unwrapped.venv
    assert venv.max_episode_steps == 7 and venv.num_threads == 1
    env.reset()
    for t in range(7):
        _, _, done, infos = env.step(np.zeros((2, 4), np.float32))
    assert done.all() and all(i["TimeLimit.truncated"] for i in infos)
    assert all("episode" in i and i["episode"]["l"] == 7 for i in infos)


def test_render_rgb_array():
    env = make_vec_env(ALT, 2, seed=0, render_mode="rgb_array")
    assert env.render_mode == "rgb_array"
    env.reset()
    frame = env.env_method("render", indices=1)[0]
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8
    tiled = env.render()
    assert tiled.shape[2] == 3 and tiled.shape[0] * tiled.shape[1] >= 2 * frame.shape[0] * frame.shape[1]
    plain = make_vec_env(ALT, 2, seed=0)
    plain.reset()
    with pytest.warns(UserWarning):
        assert plain.render() is None


# ---------------------------------------------------------------------------------------------
# The lazily read info dicts behave as dicts
# ---------------------------------------------------------------------------------------------


def test_env_info_is_a_dict():
    n = 2
    env = AcsimVecEnv(ALT, n, seed=0)
    ref = reference(ALT, n, 0)
    env.reset(), ref.reset()
    a = np.zeros((n, 4), np.float32)
    infos, rinfos = env.step(a)[3], ref.step(a)[3]
    info, rinfo = infos[0], rinfos[0]
    assert isinstance(info, EnvInfo) and isinstance(info, dict)
    assert "state" in info and "nope" not in info and info.get("nope", 5) == 5
    assert info.get("t_s") == rinfo["t_s"]
    assert len(info) == len(rinfo) and sorted(info) == sorted(rinfo)
    scalars = env.step(a)[3][1]
    for k in [k for k, v in scalars.items() if isinstance(v, np.ndarray)]:
        del scalars[k]
    plain = dict(scalars)
    assert scalars == plain and not (scalars != plain) and plain == scalars
    for c in (info.copy(), dict(info), {**info}, copy.copy(info), copy.deepcopy(info),
              pickle.loads(pickle.dumps(info))):
        assert type(c) is dict
        same_info(c, rinfo)
    fresh = env.step(a)[3][1]
    fresh["state"] = "mine"  # explicit entries win over the batch's
    assert fresh["state"] == "mine" and fresh.copy()["state"] == "mine"
    del fresh["target"]
    assert "target" not in fresh and "outputs" in fresh
    assert fresh.pop("outputs").shape == (6,) and "outputs" not in fresh
    assert fresh.setdefault("t_s", -1.0) != -1.0
    assert repr(env.step(a)[3][0]).startswith("{")
