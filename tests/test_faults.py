"""Every fault of benchmarks/faults.py ends as documented: one line, its exit status, no traceback (marker e2e)."""

import importlib.util

import pytest

from .conftest import ROOT

pytestmark = [pytest.mark.e2e, pytest.mark.slow]  # about 45 dry runs one after another: in CI (pytest -m slow)


def test_every_fault_ends_as_documented():
    spec = importlib.util.spec_from_file_location("faults", ROOT / "benchmarks" / "faults.py")
    faults = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(faults)
    rows = faults.run_cases()
    assert len(rows) > 40
    assert faults.failures(rows) == []
