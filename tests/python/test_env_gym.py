"""The acsim Gymnasium envs: API conformance, determinism, time limits, bad actions.

Needs the acsim wheel (``pip install ./env``); skipped as a whole without it.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import gymnasium as gym  # noqa: E402  (make test installs it)
import acsim  # noqa: E402  (make test builds and installs the wheel)
from gymnasium.utils.env_checker import check_env  # noqa: E402

IDS = list(acsim.ENV_IDS)


def test_ids_registered_on_import():
    assert IDS == [
        "acsim/F16AltitudeHold-v0",
        "acsim/F16HeadingHold-v0",
        "acsim/F16AttitudeTracking-v0",
        "acsim/F16Waypoints-v0",
    ]
    for env_id in IDS:
        spec = gym.spec(env_id)
        assert spec.vector_entry_point is not None and spec.max_episode_steps


@pytest.mark.parametrize("env_id", IDS)
@pytest.mark.parametrize("render_mode", [None, "rgb_array", "rerun"])
def test_check_env(env_id, render_mode, tmp_path, monkeypatch):
    assert acsim.HAS_RERUN, "the wheel must include the rerun recorder (env feature `rerun`)"
    monkeypatch.chdir(tmp_path)
    env = gym.make(env_id, render_mode=render_mode)
    with warnings.catch_warnings():
        # Every Gymnasium warning (bounds, dtypes, render returns, determinism) is a failure.
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    env.close()


def rollout(env_id, seed, n=60, action_seed=0, **kw):
    env = gym.make(env_id, **kw)
    obs, info = env.reset(seed=seed)
    rng = np.random.default_rng(action_seed)
    out = [obs, info["state"]]
    for _ in range(n):
        a = (env.unwrapped.trim_action + rng.normal(0, 0.05, 4)).astype(np.float32)
        obs, r, term, trunc, info = env.step(a)
        out += [obs, np.array([r, term, trunc]), info["state"]]
        if term or trunc:
            obs, info = env.reset()
            out += [obs, info["state"]]
    return out


@pytest.mark.parametrize("env_id", IDS)
def test_same_seed_bit_identical_different_seeds_differ(env_id):
    a, b, c = rollout(env_id, 5), rollout(env_id, 5), rollout(env_id, 6)
    assert all(x.tobytes() == y.tobytes() for x, y in zip(a, b, strict=True))
    assert any(x.tobytes() != y.tobytes() for x, y in zip(a, c))


def test_spaces_and_step_contract():
    env = gym.make("acsim/F16AltitudeHold-v0")
    assert env.action_space == gym.spaces.Box(-1, 1, (4,), np.float32)
    assert env.observation_space.dtype == np.float32 and env.observation_space.shape == (16,)
    obs, info = env.reset(seed=0)
    assert obs.dtype == np.float32
    obs, reward, term, trunc, info = env.step(env.unwrapped.trim_action)
    assert isinstance(reward, float) and type(term) is bool and trunc is False
    terms = [v for k, v in info.items() if k.startswith("reward_")]
    assert reward == pytest.approx(sum(terms), abs=1e-12)
    assert info["state"].shape == (13,) and info["controls"].shape == (4,)
    assert info["outputs"].shape == (6,) and info["termination_reason"] == 0
    assert info["surfaces"].shape == (4,)


def test_action_scaling_and_sign_conventions():
    env = gym.make("acsim/F16AltitudeHold-v0").unwrapped
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([1, -1, 1, -1], np.float32))
    thr, el, ail, rud = info["controls"]
    assert (thr, el, ail, rud) == (0.0, 25.0, -21.5, 30.0)
    # Positive elevator pitches the nose down.
    env.reset(seed=0, options={"state": {"q_rps": 0.0}})
    a = env.trim_action.copy()
    a[0] = 0.5
    for _ in range(5):
        _, _, _, _, info = env.step(a)
    assert info["state"][7] < -0.05  # q_rps
    # Positive aileron rolls left.
    env.reset(seed=0, options={"state": {"p_rps": 0.0, "phi_rad": 0.0}})
    a = env.trim_action.copy()
    a[1] = 0.5
    _, _, _, _, info = env.step(a)
    assert info["state"][6] < -0.1  # p_rps


def test_time_limit_truncates_not_terminates():
    env = gym.make("acsim/F16AltitudeHold-v0", max_episode_steps=5, reset_noise_scale=0.0)
    env.reset(seed=0)
    flags = [env.step(env.unwrapped.trim_action)[2:4] for _ in range(5)]
    assert flags[:4] == [(False, False)] * 4 and flags[4] == (False, True)


def test_crash_terminates_not_truncates():
    env = gym.make("acsim/F16AltitudeHold-v0", reset_noise_scale=0.0)
    env.reset(seed=0, options={"state": {"alt_ft": 300.0, "theta_rad": -0.3}})
    for _ in range(200):
        _, _, term, trunc, info = env.step(np.array([0.3, 0, 0, -1], np.float32))
        if term:
            break
    assert term and not trunc
    assert acsim.TERMINATION_REASONS[info["termination_reason"]] in ("crash", "envelope")


@pytest.mark.parametrize(
    "action, match",
    [
        (np.array([0, np.nan, 0, 0], np.float32), r"action\[1\] \(aileron\) is NaN"),
        (np.array([0, 0, np.inf, 0], np.float32), r"action\[2\] \(rudder\) is inf"),
        (np.zeros(3, np.float32), r"shape \(4,\)"),
        (np.zeros((1, 4), np.float32), r"shape \(4,\)"),
        ("up", r"array of numbers"),
    ],
)
def test_bad_actions_raise_value_error(action, match):
    env = gym.make("acsim/F16AltitudeHold-v0").unwrapped
    env.reset(seed=0)
    before = env.step(env.trim_action)[4]["state"]
    with pytest.raises(ValueError, match=match):
        env.step(action)
    # The state is intact: a good step continues from where it was.
    after = env.step(env.trim_action)[4]
    assert after["t_s"] == pytest.approx(0.2)
    assert not np.array_equal(before, after["state"])


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"agent_hz": 0.0}, "agent_hz"),
        ({"sim_hz": 5.0}, "sim_hz"),
        ({"xcg": 1.5}, "xcg"),
        ({"reset_noise_scale": 100.0}, "reset_noise_scale"),
        ({"trim_vt_fps": 120.0}, "trim_vt_fps"),
    ],
)
def test_bad_settings_raise_value_error(kwargs, match):
    with pytest.raises(ValueError, match=match):
        gym.make("acsim/F16AltitudeHold-v0", **kwargs)
    with pytest.raises(ValueError, match=match):
        gym.make_vec("acsim/F16AltitudeHold-v0", num_envs=2, **kwargs)


def test_out_of_range_actions_are_clipped():
    env = gym.make("acsim/F16AltitudeHold-v0").unwrapped
    env.reset(seed=0)
    info = env.step(np.array([5, -5, 0, 3], np.float32))[4]
    assert tuple(info["controls"][[1, 2, 0]]) == (25.0, -21.5, 1.0)


def test_reset_options_override_and_bad_options():
    env = gym.make("acsim/F16HeadingHold-v0").unwrapped
    obs, info = env.reset(
        seed=1, options={"state": {"alt_ft": 12_000.0}, "target": {"psi_rad": 1.0, "alt_ft": 12_500.0}}
    )
    assert info["state"][11] == 12_000.0 and tuple(info["target"][:2]) == (1.0, 12_500.0)
    assert obs[15] == pytest.approx(-0.5)
    with pytest.raises(ValueError, match="unknown state name `altitude`"):
        env.reset(options={"state": {"altitude": 1.0}})
    with pytest.raises(ValueError, match="unknown key `bogus`"):
        env.reset(options={"bogus": 1})
    with pytest.raises(ValueError, match="not finite"):
        env.reset(options={"target": {"alt_ft": float("nan")}})
    w = gym.make("acsim/F16Waypoints-v0").unwrapped
    _, info = w.reset(seed=0, options={"waypoints": [(5000.0, 0.0, 10_000.0)]})
    assert tuple(info["target"]) == (5000.0, 0.0, 10_000.0, 0.0)


def test_waypoint_success_terminates():
    env = gym.make("acsim/F16Waypoints-v0", reset_noise_scale=0.0).unwrapped
    _, info = env.reset(seed=0, options={"waypoints": [(3000.0, 0.0, 10_000.0)]})
    for _ in range(100):
        _, r, term, trunc, info = env.step(env.trim_action)
        if term:
            break
    assert term and not trunc and acsim.TERMINATION_REASONS[info["termination_reason"]] == "success"
    assert info["reward_waypoint"] == 10.0


def test_rgb_array_frame():
    env = gym.make("acsim/F16Waypoints-v0", render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(10):
        env.step(env.unwrapped.trim_action)
    frame = env.render()
    assert frame.shape == (200, 400, 3) and frame.dtype == np.uint8
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 3


def read_back(rrd, csv_text, tmp_path):
    """Check a recording value by value against the same flight as CSV with the recorder's own
    reader test (tests/python/test_rrd.py, rerun's RrdReader)."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    csv = tmp_path / (Path(rrd).stem + ".csv")
    csv.write_text(csv_text)
    test = Path(__file__).with_name("test_rrd.py")
    env = {**os.environ, "ACSIM_RRD": str(rrd), "ACSIM_CSV": str(csv), "RERUN_ANALYTICS": "0"}
    out = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(test)],
        env=env, capture_output=True, text=True, timeout=300,
    )
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-2000:]


def info_csv(infos):
    names = ["t_s", *acsim.STATE_NAMES, *acsim.CONTROL_NAMES, *acsim.OUTPUT_NAMES]
    rows = [",".join(names)]
    for i in infos:
        vals = [i["t_s"], *i["state"], *i["controls"], *i["outputs"]]
        rows.append(",".join(repr(float(v)) for v in vals))
    return "\n".join(rows) + "\n"


def test_rerun_mode_records_each_episode(tmp_path):
    assert acsim.HAS_RERUN, "the wheel must include the rerun recorder (env feature `rerun`)"
    path = tmp_path / "ep-{episode}.rrd"
    env = gym.make("acsim/F16AltitudeHold-v0", render_mode="rerun", rrd_path=str(path))
    _, info = env.reset(seed=0)
    infos = [info]
    rng = np.random.default_rng(0)
    for _ in range(30):
        a = (env.unwrapped.trim_action + rng.normal(0, 0.05, 4)).astype(np.float32)
        infos.append(env.step(a)[4])
    assert env.render() is None
    env.reset()
    env.close()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ep-0.rrd", "ep-1.rrd"]
    read_back(tmp_path / "ep-0.rrd", info_csv(infos), tmp_path)
