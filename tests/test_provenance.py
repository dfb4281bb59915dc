"""The report's provenance: which result files were made by the code now in the project."""

import pandas as pd

from paperrepro.codehash import code_digest
from paperrepro.io import set_provenance, write_csv
from paperrepro.present.provenance import code_status

from .conftest import ROOT

ROOTS = ["workflow/scripts/study_sensitivity.py"]


def _write(path, digest):
    set_provenance({"digest": digest, "roots": ROOTS}, "0123456789abcdef0123")
    try:
        write_csv(pd.DataFrame({"a": [1.0, 2.0]}), path)
    finally:
        set_provenance()


def test_results_of_the_current_code_and_of_other_code(tmp_path):
    current = code_digest([ROOT / ROOTS[0]])
    good = tmp_path / "results" / "k1" / "analyse" / "sensitivity.csv"
    old = tmp_path / "results" / "k1" / "analyse" / "old.csv"
    _write(good, current)
    status = code_status([good, tmp_path / "logs" / "bench.tsv"], root=ROOT)  # only results/ are judged
    assert status["current"] and status["summary"] == "all 1 result files were made by this commit's code"
    _write(old, "ffffffffffffffff")  # made by code that is no longer there
    unrecorded = tmp_path / "results" / "k1" / "analyse" / "bare.csv"
    unrecorded.write_text("a\n1\n")
    status = code_status([good, old, unrecorded], root=ROOT)
    assert not status["current"]
    assert [o["file"] for o in status["others"]] == sorted([str(old), str(unrecorded)])
    assert status["summary"].startswith("2 of 3 result files were made by other code than this commit's: ")
    assert f"{old} (commit 0123456789ab)" in status["summary"] and f"{unrecorded} (commit unknown)" in status["summary"]
