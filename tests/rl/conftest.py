"""The RL adapter tests (acsim.sb3, acsim.rllib): run in the RL venv.

    python3 -m venv .venv-rl && .venv-rl/bin/pip install -r requirements-rl.txt
    .venv-rl/bin/pip install --no-deps --force-reinstall target/wheels/acsim-*.whl
    .venv-rl/bin/python -m pytest -q tests/rl

Tests marked ``sb3`` need stable-baselines3 + torch, ``ray`` need ``ray[rllib]`` + torch; without
them they are skipped with the install command — unless ``ACSIM_RL_REQUIRED=1`` (what ``make
test`` sets for .venv-rl), which turns a missing package into a failure.

Ray: usage stats off, and a per-session random ``RAY_AUTH_TOKEN`` (Ray 2.61 runs every cluster
with token authentication; with the token in the environment no ``~/.ray/auth_token`` is
written). Clusters are always stopped by their fixtures.
"""

from __future__ import annotations

import importlib.util
import os
import secrets

import pytest

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
os.environ.setdefault("RAY_AUTH_TOKEN", secrets.token_hex(32))
os.environ.setdefault("RERUN_ANALYTICS", "0")

_NEEDS = {
    "sb3": ("torch", "stable_baselines3"),
    "ray": ("torch", "ray", "ray.rllib"),
}
_INSTALL = "pip install -r requirements-rl.txt (the RL venv .venv-rl)"


def _missing(modules: tuple[str, ...]) -> list[str]:
    out = []
    for m in modules:
        try:
            if importlib.util.find_spec(m) is None:
                out.append(m)
        except ModuleNotFoundError:
            out.append(m)
    return out


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "sb3: needs stable-baselines3 and torch")
    config.addinivalue_line("markers", "ray: needs ray[rllib] and torch")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    required = os.environ.get("ACSIM_RL_REQUIRED") == "1"
    for mark, modules in _NEEDS.items():
        missing = _missing(modules)
        if not missing:
            continue
        msg = f"need {', '.join(missing)}: {_INSTALL}"
        marked = [item for item in items if mark in item.keywords]
        if marked and required:
            raise pytest.UsageError(f"ACSIM_RL_REQUIRED=1, but the {mark} tests {msg}")
        for item in marked:
            item.add_marker(pytest.mark.skip(reason=msg))
