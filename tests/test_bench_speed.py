"""Tests of paperrepro.bench.speed's workflow helpers (the timings themselves are benchmarks)."""

import shutil
import subprocess

import pytest

from paperrepro.bench.speed import _copy_workflow, _export_commit

pytestmark = pytest.mark.skipif(shutil.which("git") is None, reason="needs git")


def _git(repo, *args):
    subprocess.run(["git", "-C", str(repo), *args], check=True, capture_output=True)


def test_export_commit_writes_the_committed_tree_not_the_work_tree(tmp_path):
    repo = tmp_path / "repo"
    (repo / "workflow").mkdir(parents=True)
    (repo / "Snakefile").write_text("committed\n")
    (repo / "workflow" / "a.smk").write_text("rule a\n")
    _git(repo, "init", "-q")
    _git(repo, "add", ".")
    _git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "one")
    (repo / "Snakefile").write_text("edited after the commit\n")
    dest = tmp_path / "out"
    _export_commit(repo, "HEAD", dest)
    assert (dest / "Snakefile").read_text() == "committed\n"
    assert (dest / "workflow" / "a.smk").read_text() == "rule a\n"


def test_export_commit_names_an_unknown_commit(tmp_path):
    repo = tmp_path / "repo"
    repo.mkdir()
    _git(repo, "init", "-q")
    with pytest.raises(subprocess.CalledProcessError):
        _export_commit(repo, "no-such-commit", tmp_path / "out")


def test_copy_workflow_copies_what_a_clone_has_and_skips_what_is_missing(tmp_path):
    src = tmp_path / "src"
    (src / "workflow" / "rules").mkdir(parents=True)
    (src / "config").mkdir()
    (src / "Snakefile").write_text("include: x\n")
    (src / "workflow" / "rules" / "r.smk").write_text("rule r\n")
    (src / "config" / "config.yaml").write_text("mu: 1\n")
    (src / "requirements.lock").write_text("numpy==2.0 --hash=sha256:00\n")
    (src / "results").mkdir()
    _copy_workflow(src, tmp_path / "work")
    copied = sorted(p.relative_to(tmp_path / "work").as_posix() for p in (tmp_path / "work").rglob("*"))
    assert copied == [
        "Snakefile",
        "config",
        "config/config.yaml",
        "requirements.lock",
        "workflow",
        "workflow/rules",
        "workflow/rules/r.smk",
    ]
