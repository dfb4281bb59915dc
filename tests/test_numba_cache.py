"""numba's cache: a damaged entry is removed and the kernel compiled again, with one warning line."""

import subprocess
import sys
import textwrap

import pytest

pytest.importorskip("numba")

MODULE = textwrap.dedent(
    """
    from numba import njit

    from paperrepro.dynamics.numba_cache import check_cache


    def twice(x):
        return 2.0 * x


    if __name__ == "__main__":
        import sys

        if sys.argv[1:] == ["check"]:
            check_cache(twice)
        print(njit(cache=True)(twice)(21.0))
    """
)


def _run(folder, *args):
    return subprocess.run(
        [sys.executable, str(folder / "kern.py"), *args], capture_output=True, text=True, cwd=folder, timeout=120
    )


@pytest.mark.slow  # four processes that import numba, and two compiles from an empty cache
@pytest.mark.parametrize("suffix", ["nbc", "nbi"])
def test_truncated_cache_file_is_replaced_with_one_warning(tmp_path, suffix, monkeypatch):
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    (tmp_path / "kern.py").write_text(MODULE)
    first = _run(tmp_path)
    assert first.returncode == 0 and first.stdout.strip() == "42.0", first.stderr
    (entry,) = (tmp_path / "__pycache__").glob(f"kern.twice-*.{suffix}")
    entry.write_bytes(entry.read_bytes()[:20])  # a full disk or a killed compile
    unchecked = _run(tmp_path)  # numba alone: every later call fails
    assert unchecked.returncode != 0 and "Traceback" in unchecked.stderr
    checked = _run(tmp_path, "check")
    assert checked.returncode == 0 and checked.stdout.strip() == "42.0", checked.stderr
    lines = checked.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("paperrepro: warning: numba cache entry "), checked.stderr
    assert "was damaged" in lines[0] and "twice is compiled again" in lines[0]
    again = _run(tmp_path, "check")  # rewritten: loads without a warning
    assert again.returncode == 0 and again.stderr == "" and again.stdout.strip() == "42.0"


def test_a_numba_without_the_cache_methods_checks_nothing_and_removes_nothing():
    """numba's cache-file methods are not documented: a release without them must not cost a cache entry."""
    from paperrepro.dynamics.numba_cache import _damage

    class Renamed:  # a cache file of a numba whose private methods were renamed
        _index_path = "/nonexistent/kernel.nbi"

    assert _damage(Renamed()) is None
