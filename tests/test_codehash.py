"""The code digest of a job: which files it covers, and that it follows content, not times."""

import os
import shutil
from pathlib import Path

import pytest

from paperrepro import codehash
from paperrepro.codehash import CodeIndex, code_digest, module_files

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ROOT / "workflow" / "scripts"


def _rel(files):
    return {str(f.relative_to(codehash.PACKAGE_DIR)) for f in files if codehash.PACKAGE_DIR in f.parents}


def test_a_study_covers_its_module_and_not_the_plots():
    files = _rel(module_files([SCRIPTS / "study_sensitivity.py"]))
    assert "studies/sensitivity.py" in files
    assert "io/script_job.py" in files and "__init__.py" in files  # what every job imports, and the package root
    assert not any(f.startswith("present/") for f in files)


def test_the_report_covers_its_templates():
    files = _rel(module_files([SCRIPTS / "build_report.py"]))
    assert "present/templates/report.html.j2" in files
    assert "present/report.py" in files


def test_a_function_root_is_its_module():
    files = _rel(module_files(["paperrepro.present.figures.figure_05"]))
    assert "present/figures.py" in files
    with pytest.raises(ValueError, match="neither a file nor a module"):
        module_files(["paperrepro.no_such_room.no_such_function"])


def test_relative_imports_resolve(tmp_path):
    path = codehash.PACKAGE_DIR / "studies" / "x.py"
    text = b"from . import sensitivity\nfrom ..io import read_csv\ndef f():\n    import paperrepro.paths\n"
    found = codehash._parse_imports(path, text)
    assert {"paperrepro.studies.sensitivity", "paperrepro.io.read_csv", "paperrepro.paths"} <= set(found)


def _clear():
    codehash._module_path.cache_clear()
    codehash._module_name.cache_clear()


def _package_copy(tmp_path, monkeypatch):
    """The package copied under tmp_path, with codehash pointed at it (the real source stays untouched)."""
    dest = tmp_path / "paperrepro"
    shutil.copytree(codehash.PACKAGE_DIR, dest, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(codehash, "PACKAGE_DIR", dest)
    _clear()
    return dest


@pytest.fixture(autouse=True)
def _fresh_lookups():
    """Module lookups are cached per process; a test that points codehash at a copy starts and ends clean."""
    yield
    _clear()


def test_digest_follows_content_not_mtime(tmp_path, monkeypatch):
    pkg = _package_copy(tmp_path, monkeypatch)
    roots = ["paperrepro.studies.sensitivity"]
    cache = tmp_path / "cache.json"
    before = code_digest(roots, cache)
    target = pkg / "studies" / "sensitivity.py"
    original = target.read_bytes()
    os.utime(target, (1, 1))  # only the time: same digest
    assert code_digest(roots, cache) == before
    target.write_bytes(original + b"# a comment\n")
    changed = code_digest(roots, cache)
    assert changed != before
    target.write_bytes(original)  # restored content: the digest of before
    assert code_digest(roots, cache) == before
    other = pkg / "present" / "figures.py"  # not imported by the study
    other.write_bytes(other.read_bytes() + b"# x\n")
    assert code_digest(roots, cache) == before


def test_a_workflow_copied_anywhere_keeps_its_digest(tmp_path, monkeypatch):
    # the package lives in "m/"; the workflow script is copied to a folder that sorts before it ("a/")
    # and to one that sorts after it ("z/"): the same files, so the same digest
    _package_copy(tmp_path / "m", monkeypatch)
    digests = set()
    for where in ("a", "z"):
        script = tmp_path / where / "workflow" / "scripts" / "study_sensitivity.py"
        script.parent.mkdir(parents=True)
        shutil.copy(SCRIPTS / "study_sensitivity.py", script)
        digests.add(code_digest([script]))
    assert len(digests) == 1, digests


def test_cache_is_used_by_mtime_and_size(tmp_path, monkeypatch):
    pkg = _package_copy(tmp_path, monkeypatch)
    cache = tmp_path / "cache.json"
    index = CodeIndex(cache)
    index.digest(["paperrepro.io"])
    index.save()
    assert cache.is_file()
    path = pkg / "io" / "__init__.py"
    key = str(path)
    assert key in CodeIndex(cache)._entries
    import json

    entries = json.loads(cache.read_text(encoding="utf-8"))
    entries[key][2] = "stale"
    cache.write_text(json.dumps(entries), encoding="utf-8")
    again = CodeIndex(cache)  # a cached digest is trusted while mtime and size match ...
    assert again.entry(path)[0] == "stale"
    os.utime(path, ns=(1, 1))  # ... and recomputed when they do not (by the next parse's index)
    assert CodeIndex(cache).entry(path)[0] != "stale"


def test_memo_computes_once_until_a_path_changes(tmp_path):
    from paperrepro.codehash import memo

    source, folder, cache = tmp_path / "lock.txt", tmp_path / "site", tmp_path / "cache" / "memo.json"
    source.write_text("a")
    folder.mkdir()
    calls = []

    def compute():
        calls.append(1)
        return f"value {len(calls)}"

    assert memo(cache, "v", [source, folder], compute) == "value 1"
    assert memo(cache, "v", [source, folder], compute) == "value 1" and len(calls) == 1  # kept
    (folder / "pkg-1.0.dist-info").mkdir()  # a package installed: the folder's modification time moves
    before = folder.stat().st_mtime_ns
    os.utime(folder, ns=(before, before + 10**9))  # (a second on: the file system's clock ticks coarsely)
    assert memo(cache, "v", [source, folder], compute) == "value 2"
    source.write_text("ab")  # the file's size and time change
    assert memo(cache, "v", [source, folder], compute) == "value 3"
    assert memo(cache, "w", [source, folder], compute) == "value 4"  # another name, its own entry
    assert memo(cache, "v", [source, folder], compute) == "value 3"
    cache.write_text("{not json")  # a damaged cache is computed again
    assert memo(cache, "v", [source, folder], compute) == "value 5"
