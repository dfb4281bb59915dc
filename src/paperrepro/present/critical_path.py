"""What bounds a run's wall time: the longest chain of dependent jobs (the critical path) and the total job time.

With unlimited cores a run still takes as long as its longest chain of jobs that wait for one
another; with one core it takes the sum of all jobs.  :func:`job_graph` records the chain structure
from Snakemake's DAG when a run starts (rule ``onstart``, ``logs/<run>/jobs.json``);
:func:`critical_path` weighs it with each job's wall time from its ``benchmark:`` file
(:func:`paperrepro.io.job_times`) and :func:`mark_critical` adds the path to the
report's job table.

Jobs are named as in the job table: by the stem of their benchmark file
(``logs/<run>/bench/<job>.tsv``), or by their rule's name when they have none (their time counts as
zero).
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

__all__ = ["GRAPH_NAME", "job_graph", "write_job_graph", "read_job_graph", "critical_path", "mark_critical"]

GRAPH_NAME = "jobs.json"
"""File name of the job graph, beside ``invocation.json`` in ``logs/<run>/``."""

COLUMN = "critical path (s)"
"""Column of the job table: for a job on the critical path, the path's length up to that job's end."""


def _name(job) -> str:
    bench = getattr(job, "benchmark", None)
    return Path(str(bench)).stem if bench else str(job.rule.name)


def job_graph(dag) -> dict[str, list[str]]:
    """``{job: [jobs it waits for]}`` of a Snakemake DAG (``workflow.dag``: its ``jobs`` and ``dependencies``).

    Every job of the DAG is listed, those with nothing left to do included, so the graph of a rerun
    that rebuilds only the report is still the whole run's.
    """
    graph: dict[str, set] = {}
    for job in dag.jobs:
        deps = graph.setdefault(_name(job), set())
        deps.update(_name(d) for d in dag.dependencies[job])
    return {job: sorted(deps - {job}) for job, deps in sorted(graph.items())}


def write_job_graph(dag, folder) -> None:
    """Write :func:`job_graph` of ``dag`` to ``folder/jobs.json``; a DAG without the expected attributes writes nothing."""
    try:
        graph = job_graph(dag)
    except (AttributeError, KeyError, TypeError):  # another Snakemake's DAG: the table shows no path
        return
    path = Path(folder) / GRAPH_NAME
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(graph, indent=1, sort_keys=True))


def read_job_graph(folder) -> dict[str, list[str]] | None:
    """The job graph in ``folder/jobs.json``, or None when there is none or it cannot be read."""
    try:
        graph = json.loads((Path(folder) / GRAPH_NAME).read_text())
    except (OSError, ValueError):
        return None
    return graph if isinstance(graph, dict) else None


def critical_path(graph: dict, seconds: dict) -> tuple[list[str], float]:
    """The chain of dependent jobs with the largest total time, first job first, and that total (s).

    Parameters
    ----------
    graph : dict
        ``{job: [jobs it waits for]}`` (:func:`job_graph`); jobs named only as dependencies count too.
    seconds : dict
        ``{job: wall time (s)}``; a job missing here counts as 0 s.

    Raises
    ------
    ValueError
        If the graph has a cycle (a DAG has none).
    """
    jobs = set(graph) | {d for deps in graph.values() for d in deps}
    finish: dict[str, float] = {}
    before: dict[str, str | None] = {}
    state: dict[str, int] = {}

    def visit(job: str) -> float:
        if state.get(job) == 2:
            return finish[job]
        if state.get(job) == 1:
            raise ValueError(f"the job graph has a cycle through {job!r}")
        state[job] = 1
        best, prev = 0.0, None
        for dep in graph.get(job, ()):
            t = visit(dep)
            if t > best or prev is None:
                best, prev = t, dep
        finish[job] = best + float(seconds.get(job, 0.0))
        before[job] = prev
        state[job] = 2
        return finish[job]

    for job in sorted(jobs):
        visit(job)
    if not finish:
        return [], 0.0
    end = max(sorted(finish), key=lambda j: finish[j])
    path = []
    while end is not None:
        path.append(end)
        end = before[end]
    return path[::-1], finish[path[0]]


def mark_critical(times: pd.DataFrame, graph: dict | None) -> tuple[pd.DataFrame, list[str], float | None]:
    """The job table with :data:`COLUMN` (the critical path's length up to each of its jobs' end), the path, its length.

    ``times`` has columns ``job`` and ``wall time (s)`` (:func:`paperrepro.io.job_times`);
    without a graph the table is returned as it is, with an empty path and None.
    """
    if not graph or not len(times):
        return times, [], None
    seconds = dict(zip(times["job"], times["wall time (s)"]))
    path, total = critical_path(graph, seconds)
    running, at = 0.0, {}
    for job in path:
        running += float(seconds.get(job, 0.0))
        at[job] = running
    out = times.copy()
    out[COLUMN] = out["job"].map(at)
    return out, [j for j in path if j in seconds], total
