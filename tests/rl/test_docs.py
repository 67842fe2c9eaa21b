"""The fenced Python examples of docs/rl.md run as written (each in a fresh namespace, in a
temporary working directory); the shell recipe is what test_rllib.py's two-node test runs."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

DOC = Path(__file__).resolve().parents[2] / "docs" / "rl.md"
BLOCKS = re.findall(r"```python\n(.*?)```", DOC.read_text(), flags=re.S)


def _marks(code: str) -> list[pytest.MarkDecorator]:
    marks = []
    if "acsim.sb3" in code or "stable_baselines3" in code:
        marks.append(pytest.mark.sb3)
    if "ray" in code:
        marks.append(pytest.mark.ray)
    return marks


def test_the_guide_has_examples():
    assert len(BLOCKS) >= 3


@pytest.mark.parametrize(
    "code", [pytest.param(c, marks=_marks(c), id=f"block{i}") for i, c in enumerate(BLOCKS)]
)
def test_example_runs(code, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    exec(compile(code, f"{DOC.name} example", "exec"), {"__name__": "__docs__"})
    assert list(tmp_path.iterdir()) == []
