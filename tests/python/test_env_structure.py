"""The crates' structure a reader can check (issue 13), through tools/check_layers.py (which
`make lint` also runs): no import circle in src/, fmu/src or env/src, no import up a layer, no
source file over 800 lines; and the checker really finds a circle."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CHECK = ROOT / "tools" / "check_layers.py"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(CHECK), *args], capture_output=True, text=True)


def test_no_import_circle_and_no_import_up_a_layer_in_the_three_crates():
    out = run()
    assert out.returncode == 0, out.stdout
    for crate in ("acsim:", "acsim-fmu:", "acsim-env:"):
        assert crate in out.stdout  # the checker saw each crate
    assert "layout: ok" in out.stdout


def test_the_checker_finds_a_circle(tmp_path):
    (tmp_path / "lib.rs").write_text("mod a;\nmod b;\n")
    (tmp_path / "a.rs").write_text("use crate::b::B;\npub struct A;\n")
    (tmp_path / "b.rs").write_text("pub struct B(super::a::A);\n")
    out = run(str(tmp_path))
    assert out.returncode == 1 and "import circle: a <-> b" in out.stdout


def test_the_checker_follows_reexports(tmp_path):
    # `use crate::A` names the module that defines A (a), not lib.rs that re-exports it.
    (tmp_path / "lib.rs").write_text("mod a;\nmod b;\npub use a::A;\n")
    (tmp_path / "a.rs").write_text("pub struct A;\n")
    (tmp_path / "b.rs").write_text("use crate::A;\npub struct B(A);\n")
    out = run(str(tmp_path))
    assert out.returncode == 0, out.stdout


def test_no_env_file_over_800_lines():
    files = [p for p in (ROOT / "env").rglob("*") if p.suffix in (".rs", ".py", ".pyi")]
    files = [p for p in files if "target" not in p.parts and ".venv" not in p.parts]
    long = {str(p.relative_to(ROOT)): n for p in files if (n := len(p.read_text().splitlines())) > 800}
    assert long == {}
