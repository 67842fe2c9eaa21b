"""The fast reference learner (``acsim.ppo``) and the training CLI (``python -m acsim.train``).

Checked against things outside the learner: the untrained policy's return (the run must beat
it by a margin), the classical autopilot's return (the CLI's baseline column), torch's own
serialization (a saved checkpoint acts exactly as the trained policy), and the files a user
opens (CSV columns, PNG, summary, rerun recording).
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from acsim.ppo import PPOConfig, Policy, RunningMeanStd, evaluate, load_policy, train  # noqa: E402

ENV = "acsim/F16AltitudeHold-v0"
SEEDS = list(range(500, 508))


def small(**kw):
    base = dict(env_id=ENV, num_envs=64, num_steps=32, total_env_steps=64 * 32 * 3, seed=3)
    base.update(kw)
    return PPOConfig(**base)


def test_running_mean_std_matches_numpy():
    rng = np.random.default_rng(0)
    x = rng.normal(3.0, 2.0, (1000, 5))
    rms = RunningMeanStd((5,))
    for chunk in np.array_split(x, 7):
        rms.update(chunk)
    np.testing.assert_allclose(rms.mean, x.mean(0), rtol=1e-6)
    np.testing.assert_allclose(rms.var, x.var(0), rtol=1e-4)


def test_same_seed_same_run_and_checkpoint_acts_the_same(tmp_path):
    a, b = train(small()), train(small())
    assert [(s, r) for s, _, r in a.history] == [(s, r) for s, _, r in b.history]  # not the wall times
    for pa, pb in zip(a.policy.parameters(), b.policy.parameters()):
        assert torch.equal(pa, pb)
    c = train(small(seed=4))
    assert any(not torch.equal(pa, pc) for pa, pc in zip(a.policy.parameters(), c.policy.parameters()))
    path = str(tmp_path / "p.pt")
    a.save(path)
    act = load_policy(path)
    obs = np.random.default_rng(1).normal(0, 1, (10, a.policy.actor[0].in_features)).astype(np.float32)
    np.testing.assert_array_equal(act(obs), a.act(obs))
    np.testing.assert_array_equal(act(obs[0]), a.act(obs[0]))  # (BLAS: a batch of 1 may differ in the last bit)


def test_untrained_policy_flies_the_trim_action():
    """With ``init_from_trim`` the untrained deterministic policy is the trim action."""
    res = train(small(total_env_steps=1, anneal_lr=False, learning_rate=0.0))
    import gymnasium as gym

    env = gym.make(ENV)
    obs, _ = env.reset(seed=0)
    np.testing.assert_allclose(res.act(obs), env.unwrapped.trim_action, atol=0.05)


def test_short_run_beats_the_untrained_policy():
    """300 k env steps (seed 0) against the untrained policy (the trim action plus the small
    initial weights), on the same 8 evaluation seeds. Measured on training seeds 0 / 1 / 2:
    untrained 420.8 / 296.5 / 390.7, trained 533.4 / 423.2 / 525.0 (+112.6 / +126.7 / +134.3,
    ≈ 35 s each on the 2-core VM); the margin asserted is +50."""
    cfg = PPOConfig(env_id=ENV, total_env_steps=300_000, seed=0)
    untrained = train(PPOConfig(env_id=ENV, total_env_steps=1, learning_rate=0.0, seed=0))
    before = evaluate(lambda o, i: untrained.act(o), ENV, SEEDS).mean()
    res = train(cfg)
    after = evaluate(lambda o, i: res.act(o), ENV, SEEDS).mean()
    assert after > before + 50.0, (before, after)


def test_cli_writes_csv_png_checkpoint_summary_and_recording(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run(
        [sys.executable, "-m", "acsim.train", "--learner", "ppo", "--task", "altitude_hold",
         "--seconds", "4", "--seeds", "0", "--out", str(out)],
        capture_output=True, text=True, timeout=600,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert "autopilot baseline" in r.stdout and "k steps/s" in r.stdout
    stem = out / "altitude_hold-surfaces-ppo-s0"
    with open(f"{stem}.csv") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["env_steps", "wall_s", "mean_return", "autopilot_return", "train_return"]
    assert int(rows[-1]["env_steps"]) > 0
    # The baseline column is the autopilot's return (README: 577.7 over seeds 0-19; 20 other seeds here).
    assert 540.0 < float(rows[0]["autopilot_return"]) < 600.0
    assert (out / "altitude_hold-surfaces-ppo.png").stat().st_size > 10_000
    assert load_policy(f"{stem}.pt") is not None
    summary = json.loads((out / "summary.json").read_text())
    (rec,) = summary
    assert rec["learner"] == "ppo" and rec["seed"] == 0 and len(rec["eval_returns"]) == 20
    assert rec["env_steps_per_s"] > 0 and rec["raw_env_steps_per_s"] > rec["env_steps_per_s"]
    if rec["rrd"] is not None:
        assert (out / "altitude_hold-surfaces-ppo-s0.rrd").stat().st_size > 10_000
