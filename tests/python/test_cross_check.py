"""The FMI Cross-Check layout (issue 16, item 5): `fmu/cross_check.py` (what
`make cross-check` runs) writes at least three models per interface type in the layout
fmpy's `validate_repo` checks (it finds no problem), each reference CSV is at most 1 MB,
covers start to stop and names modelDescription.xml's variables, and every FMU simulated from
its own folder as a cross-check importer does matches its reference (fmpy's
`validate_result`).
"""

from __future__ import annotations

import sys
from pathlib import Path

from fmpy import read_model_description
from fmpy.util import read_csv, read_ref_opt_file

from test_fmu import FMU_DIR, REPO

sys.path.insert(0, str(REPO / "fmu"))
_bytecode, sys.dont_write_bytecode = sys.dont_write_bytecode, True  # no __pycache__ in fmu/
import cross_check  # noqa: E402

sys.dont_write_bytecode = _bytecode


def test_cross_check_tree_is_valid_and_every_fmu_matches_its_reference(tmp_path: Path) -> None:
    out = tmp_path / "cross-check"
    made = cross_check.write(FMU_DIR, out)
    kinds = [d.parts[-5] for d in made]
    assert kinds.count("cs") >= 3 and kinds.count("me") >= 3
    for d in made:
        model = d.name
        assert d.relative_to(out).parts[:6] == ("fmus", "2.0", d.parts[-5], "linux64", "acsim",
                                                cross_check.version())
        ref_csv = d / f"{model}_ref.csv"
        assert ref_csv.stat().st_size <= 1_000_000
        opts = read_ref_opt_file(str(d / f"{model}_ref.opt"))
        ref = read_csv(str(ref_csv))
        assert ref["time"][0] == opts["StartTime"] and ref["time"][-1] == opts["StopTime"]
        names = {v.name for v in read_model_description(str(d / f"{model}.fmu")).modelVariables}
        assert set(ref.dtype.names[1:]) <= names
        assert set(read_csv(str(d / f"{model}_in.csv")).dtype.names[1:]) <= names
        assert (d / "README.md").is_file()
    assert cross_check.check(out) == []
