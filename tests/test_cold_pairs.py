"""Tests of paperrepro.bench.cold_pairs: the order of the runs, what is summed, the ratios, the trees.

The timings themselves are the benchmark's (benchmarks/cold_pairs.py); these check how they are taken.
"""

import importlib.util
import math
import resource
import shutil
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

import pandas as pd
import pytest
from numpy.testing import assert_allclose

from paperrepro.bench.cold_pairs import (
    PAIR_COLUMNS,
    RATIO_COLUMNS,
    cold_run,
    export_commit,
    job_cpu,
    pair_order,
    pair_ratios,
    run_pairs,
)

needs_git = pytest.mark.skipif(shutil.which("git") is None, reason="needs git")


def _git(repo, *args):
    return subprocess.run(["git", "-C", str(repo), *args], check=True, capture_output=True, text=True).stdout


def _repo_with_two_commits(tmp_path):
    repo = tmp_path / "repo"
    (repo / "workflow").mkdir(parents=True)
    (repo / "Snakefile").write_text("one\n")
    _git(repo, "init", "-q")
    _git(repo, "add", ".")
    _git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "one")
    first = _git(repo, "rev-parse", "--short", "HEAD").strip()
    (repo / "Snakefile").write_text("two\n")
    _git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qam", "two")
    return repo, first, _git(repo, "rev-parse", "--short", "HEAD").strip()


@needs_git
def test_export_commit_writes_the_committed_tree_not_the_work_tree(tmp_path):
    repo, first, _ = _repo_with_two_commits(tmp_path)
    (repo / "Snakefile").write_text("edited after the commit\n")
    export_commit(repo, first, tmp_path / "out")
    assert (tmp_path / "out" / "Snakefile").read_text() == "one\n"


@needs_git
def test_export_commit_names_an_unknown_commit(tmp_path):
    repo, _, _ = _repo_with_two_commits(tmp_path)
    with pytest.raises(subprocess.CalledProcessError):
        export_commit(repo, "no-such-commit", tmp_path / "out")


@pytest.mark.parametrize("pairs", [1, 2, 3, 4])
def test_pair_order_alternates_which_commit_runs_first(pairs):
    order = pair_order(pairs)
    assert len(order) == 2 * pairs
    for pair in range(1, pairs + 1):
        runs = [(position, role) for p, position, role in order if p == pair]
        assert sorted(role for _, role in runs) == ["base", "head"]
        first = next(role for position, role in runs if position == 1)
        assert first == ("base" if pair % 2 else "head")
    # over two pairs each commit is first once: a steady drift favours neither
    if pairs % 2 == 0:
        firsts = [role for _, position, role in order if position == 1]
        assert firsts.count("base") == firsts.count("head")


def test_pair_order_refuses_no_pairs():
    with pytest.raises(ValueError, match="pairs must be >= 1, got 0"):
        pair_order(0)


def test_job_cpu_sums_the_benchmark_files_and_counts_an_unsampled_job_as_zero(tmp_path):
    head = "s\th:m:s\tmax_rss\tcpu_time\n"
    files = {"a/bench/one.tsv": "1.5", "a/bench/two.tsv": "NA", "b/bench/three.tsv": "0.25"}
    for rel, cpu in files.items():
        path = tmp_path / "logs" / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(head + f"2.0\t0:00:02\t50\t{cpu}\n")
    (tmp_path / "logs" / "a" / "table.tsv").write_text("x\ty\n1\t2\n")  # not a benchmark file
    total, n = job_cpu(tmp_path)
    assert n == 3
    assert_allclose(total, 1.5 + 0.25, rtol=0, atol=1e-12)


def _table(values):
    """A run_pairs-like table from {(pair, role): (wall, cpu, job_cpu, noop)}."""
    rows = [
        {"pair": p, "position": 1, "role": r, "commit": r, "wall_s": w, "cpu_s": c, "job_cpu_s": j, "jobs": 3}
        | {"noop_s": n}
        for (p, r), (w, c, j, n) in values.items()
    ]
    return pd.DataFrame(rows, columns=PAIR_COLUMNS)


def test_pair_ratios_divide_head_by_base_within_each_pair_and_skip_an_incomplete_pair():
    values = {
        (1, "base"): (50.0, 100.0, 80.0, 2.0),
        (1, "head"): (40.0, 90.0, 60.0, 1.5),
        (2, "head"): (30.0, 60.0, 45.0, 1.8),
        (2, "base"): (45.0, 75.0, 50.0, 2.4),
        (3, "base"): (10.0, 10.0, 10.0, 1.0),  # its head run is missing
    }
    rows, medians = pair_ratios(_table(values))
    assert [r["pair"] for r in rows] == [1, 2]
    assert all(set(r) == set(RATIO_COLUMNS) for r in rows)
    for r in rows:
        for i, m in enumerate(("wall", "cpu", "job_cpu", "noop")):
            expected = values[(r["pair"], "head")][i] / values[(r["pair"], "base")][i]
            assert_allclose(r[f"{m}_ratio"], expected, rtol=1e-15)
    for m in ("wall", "cpu", "job_cpu", "noop"):
        assert_allclose(medians[f"{m}_ratio"], (rows[0][f"{m}_ratio"] + rows[1][f"{m}_ratio"]) / 2, rtol=1e-15)


def test_pair_ratios_without_a_complete_pair_are_nan_and_a_zero_base_is_refused():
    _, medians = pair_ratios(_table({(1, "base"): (1.0, 1.0, 1.0, 1.0)}))
    assert all(math.isnan(v) for v in medians.values())
    with pytest.raises(ValueError, match="pair 1: the base run's job_cpu_s is 0.0"):
        pair_ratios(_table({(1, "base"): (1.0, 1.0, 0.0, 1.0), (1, "head"): (1.0, 1.0, 1.0, 1.0)}))


@needs_git
def test_run_pairs_runs_each_commit_in_a_fresh_copy_of_its_own_tree_in_pair_order(tmp_path):
    repo, first, second = _repo_with_two_commits(tmp_path)
    seen = []

    def fake_run(tree, work):
        assert not work.exists()  # a fresh folder for every run
        seen.append(((tree / "Snakefile").read_text(), work.name))
        work.mkdir()
        return {"wall_s": 1.0, "cpu_s": 2.0, "job_cpu_s": 1.5, "jobs": 1, "noop_s": 0.5}

    warmed = []
    progress = []
    table = run_pairs(
        repo, first, "HEAD", pairs=2, run=fake_run, progress=progress.append, warm=lambda t, w: warmed.append(t.name)
    )
    assert warmed == ["tree-base", "tree-head"]  # each tree once, before the first pair
    assert list(table.columns) == PAIR_COLUMNS
    assert [(r.pair, r.position, r.role) for r in table.itertuples()] == pair_order(2)
    assert table.loc[table.role == "base", "commit"].unique().tolist() == [first]
    assert table.loc[table.role == "head", "commit"].unique().tolist() == [second]
    assert [text for text, _ in seen] == ["one\n", "two\n", "two\n", "one\n"]
    assert len({work for _, work in seen}) == 4
    assert len(progress) == 4


@needs_git
def test_run_pairs_keeps_a_failed_runs_folder_and_names_it(tmp_path, monkeypatch):
    repo, first, _ = _repo_with_two_commits(tmp_path)
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()

    def failing_run(tree, work):
        work.mkdir()
        (work / "its.log").write_text("why it failed\n")
        raise RuntimeError(f"cold reproduce in {work} failed (exit 1)")

    with pytest.raises(RuntimeError, match="cold reproduce in .*run-1-1 failed") as err:
        run_pairs(repo, first, "HEAD", pairs=2, run=failing_run, warm=None)
    kept = Path(str(err.value).split(" in ", 1)[1].split(" failed")[0])
    assert (kept / "its.log").read_text() == "why it failed\n"


@pytest.mark.e2e  # a real Snakemake run, tiny: the unit tests alone (-m "not e2e and not slow") skip it
@pytest.mark.skipif(importlib.util.find_spec("snakemake") is None, reason="needs snakemake")
def test_cold_run_counts_the_cpu_of_the_jobs_and_names_a_failed_run(tmp_path):
    tree = tmp_path / "tree"
    tree.mkdir()
    # the job spins until it has used 0.7 s of CPU itself: the exact count includes at least that
    burn = (
        "import collections, time; t = time.process_time(); "
        "collections.deque(iter(lambda: time.process_time() - t < 0.7, False), maxlen=0)"
    )
    (tree / "Snakefile").write_text(
        textwrap.dedent(
            f'''
            rule all:
                output: "out.txt"
                benchmark: "logs/bench/all.tsv"
                shell: "{sys.executable} -c '{burn}' && echo done > {{output}}"
            '''
        )
    )
    # CPU some earlier child of this process used: cold_run must count only its own command's
    subprocess.run([sys.executable, "-c", burn.replace("0.7", "0.5")], check=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    got = cold_run(tree, tmp_path / "work")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    around = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    assert got["jobs"] == 1
    assert got["cpu_s"] >= 0.7
    assert got["cpu_s"] <= around + 1e-6  # the cold run's share of the CPU around the call, no more
    assert got["cpu_s"] >= got["job_cpu_s"]  # the exact sum holds the sampled one and Snakemake's own CPU
    assert got["noop_s"] > 0
    assert (tmp_path / "work" / "out.txt").read_text() == "done\n"
    assert not (tree / "out.txt").exists()  # the tree itself is never run in

    (tree / "Snakefile").write_text("rule all:\n    shell: 'exit 3'\n")
    with pytest.raises(RuntimeError, match="cold reproduce in .*work2 failed"):
        cold_run(tree, tmp_path / "work2")
