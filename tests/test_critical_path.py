"""The critical path of a run: the longest chain of jobs that wait for one another, weighed by wall time."""

import json
from dataclasses import dataclass
from types import SimpleNamespace

import pandas as pd
import pytest
from numpy.testing import assert_allclose

from paperrepro.present.critical_path import (
    COLUMN,
    GRAPH_NAME,
    critical_path,
    job_graph,
    mark_critical,
    read_job_graph,
    write_job_graph,
)

# a -> b -> d and a -> c -> d: the chain through the slower of b and c bounds the run
GRAPH = {"a": [], "b": ["a"], "c": ["a"], "d": ["b", "c"]}


def test_the_path_follows_the_slower_branch():
    path, total = critical_path(GRAPH, {"a": 1.0, "b": 5.0, "c": 2.0, "d": 0.5})
    assert path == ["a", "b", "d"]
    assert_allclose(total, 6.5, rtol=1e-15)
    path, total = critical_path(GRAPH, {"a": 1.0, "b": 1.0, "c": 2.0, "d": 0.5})
    assert path == ["a", "c", "d"]
    assert_allclose(total, 3.5, rtol=1e-15)


def test_a_job_without_a_time_counts_zero_and_independent_jobs_compete():
    graph = {"report": ["claims"], "claims": [], "sweep": []}
    path, total = critical_path(graph, {"claims": 2.0, "sweep": 3.0})
    assert path == ["sweep"] and total == 3.0


def test_a_cycle_is_refused():
    with pytest.raises(ValueError, match="cycle"):
        critical_path({"a": ["b"], "b": ["a"]}, {})


@dataclass(eq=False)  # hashed by identity, as Snakemake jobs in a DAG
class _Job:
    """What :func:`job_graph` reads of a Snakemake job: its rule and its benchmark file."""

    rule: SimpleNamespace
    benchmark: str | None = None


def _dag():
    def job(rule, bench=None):
        return _Job(SimpleNamespace(name=rule), bench)

    sim, claims, report = (
        job("simulate", "logs/paper/bench/simulate_y.tsv"),
        job("claims", "b/claims.tsv"),
        job("report"),
    )
    deps = {sim: {}, claims: {sim: {"f"}}, report: {claims: {"g"}, sim: {"f"}}}
    return SimpleNamespace(jobs=list(deps), dependencies=deps)


def test_the_graph_names_jobs_by_their_benchmark_file_or_rule(tmp_path):
    assert job_graph(_dag()) == {"claims": ["simulate_y"], "report": ["claims", "simulate_y"], "simulate_y": []}
    write_job_graph(_dag(), tmp_path)
    assert read_job_graph(tmp_path) == json.loads((tmp_path / GRAPH_NAME).read_text()) == job_graph(_dag())
    assert read_job_graph(tmp_path / "absent") is None
    write_job_graph(object(), tmp_path / "other")  # not a Snakemake DAG: nothing written
    assert read_job_graph(tmp_path / "other") is None


def test_the_job_table_marks_the_path_with_its_running_length():
    times = pd.DataFrame({"job": ["a", "b", "c", "d"], "wall time (s)": [1.0, 5.0, 2.0, 0.5]})
    table, path, total = mark_critical(times, GRAPH)
    assert path == ["a", "b", "d"] and total == 6.5
    assert_allclose(table[COLUMN].to_numpy(), [1.0, 6.0, float("nan"), 6.5], rtol=1e-15)
    same, path, total = mark_critical(times, None)
    assert same is times and path == [] and total is None
