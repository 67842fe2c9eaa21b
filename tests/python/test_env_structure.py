"""The env crate's structure a reader can check (issue 13): no import circle among the
modules of env/src, and no source file over 800 lines in env/."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "env"))

import import_graph  # noqa: E402


def test_no_import_circle_in_env_src():
    edges = import_graph.graph(ROOT / "env" / "src")
    assert ("tasks", "contract") in edges[("episode",)]  # the graph sees the crate
    assert import_graph.circles(edges) == []


def test_the_checker_finds_a_circle(tmp_path):
    (tmp_path / "lib.rs").write_text("mod a;\nmod b;\n")
    (tmp_path / "a.rs").write_text("use crate::b::B;\npub struct A;\n")
    (tmp_path / "b.rs").write_text("pub struct B(super::a::A);\n")
    out = subprocess.run(
        [sys.executable, str(ROOT / "env" / "import_graph.py"), str(tmp_path), "--quiet"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 1 and "circle: a <-> b" in out.stdout


def test_no_env_file_over_800_lines():
    files = [p for p in (ROOT / "env").rglob("*") if p.suffix in (".rs", ".py", ".pyi")]
    files = [p for p in files if "target" not in p.parts and ".venv" not in p.parts]
    long = {str(p.relative_to(ROOT)): n for p in files if (n := len(p.read_text().splitlines())) > 800}
    assert long == {}
