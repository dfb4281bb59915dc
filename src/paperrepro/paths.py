"""Where a run's files live: the one place that spells the project's folders (standard library only).

Every reader and writer of the project's files (the workflow's rules, the CLI, the report,
:func:`paperrepro.open_run`, the config checks) builds its paths here, so the layout is stated once::

    results/symbolic/<file>               the shared, parameter-free symbolic cache
    results/<run>/<stage>/<file>          a run's outputs, stage in :data:`STAGES`
    report/<run>/index.html               a run's HTML report
    logs/<run>/<job>.log                  a run's job logs
    logs/<run>/bench/<job>.tsv            Snakemake's benchmark file of each job
    logs/symbolic/...                     the same for the symbolic cache's jobs

Paths are relative to ``root`` (default ``.``, the project folder Snakemake runs in), so the
workflow's strings stay relative as Snakemake expects.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "RESULTS",
    "REPORT",
    "LOGS",
    "SYMBOLIC",
    "STAGES",
    "RESERVED_RUNS",
    "RunPaths",
    "run_paths",
    "symbolic_file",
    "symbolic_bench",
    "symbolic_log",
    "run_names",
]

RESULTS, REPORT, LOGS = "results", "report", "logs"
"""The three top-level output folders."""

SYMBOLIC = "symbolic"
"""Name of the shared, parameter-free cache ``results/symbolic/`` (also a pseudo-stage)."""

STAGES = ("derive", "simulate", "analyse", "sweep", "figures", "benchmarks")
"""A run's output folders, ``results/<run>/<stage>/``."""

RESERVED_RUNS = (SYMBOLIC, LOGS)
"""Names that are not runs: ``results/symbolic`` is the shared cache."""


def _root(root: str | Path) -> Path:
    return Path(root)


@dataclass(frozen=True)
class RunPaths:
    """The files of one run under a project folder.

    Parameters
    ----------
    run : str
        Run name (config key ``run``).
    root : str or pathlib.Path
        Project folder (default ``.``).
    """

    run: str
    root: str | Path = "."

    @property
    def results(self) -> Path:
        """``results/<run>``."""
        return _root(self.root) / RESULTS / self.run

    def file(self, stage: str, name: str) -> Path:
        """``results/<run>/<stage>/<name>``, or ``results/symbolic/<name>`` for stage :data:`SYMBOLIC`."""
        if stage == SYMBOLIC:
            return symbolic_file(name, self.root)
        if stage not in STAGES:
            raise ValueError(f"unknown stage {stage!r}; stages: {', '.join(STAGES)}")
        return self.results / stage / name

    @property
    def run_config(self) -> Path:
        """The run's recorded configuration, ``results/<run>/analyse/run_config.yaml``."""
        return self.file("analyse", "run_config.yaml")

    @property
    def report_folder(self) -> Path:
        """``report/<run>``."""
        return _root(self.root) / REPORT / self.run

    @property
    def report(self) -> Path:
        """``report/<run>/index.html``."""
        return self.report_folder / "index.html"

    @property
    def logs(self) -> Path:
        """``logs/<run>``."""
        return _root(self.root) / LOGS / self.run

    def log(self, job: str) -> Path:
        """``logs/<run>/<job>.log``."""
        return self.logs / f"{job}.log"

    def bench(self, job: str) -> Path:
        """Snakemake's benchmark file of a job, ``logs/<run>/bench/<job>.tsv``."""
        return self.logs / "bench" / f"{job}.tsv"

    def top_folders(self) -> dict[str, Path]:
        """``{"results": ..., "report": ..., "logs": ...}`` of this run."""
        return {RESULTS: self.results, REPORT: self.report_folder, LOGS: self.logs}


def run_paths(run: str, root: str | Path = ".") -> RunPaths:
    """The :class:`RunPaths` of ``run`` under ``root``."""
    return RunPaths(run, root)


def symbolic_file(name: str, root: str | Path = ".") -> Path:
    """``results/symbolic/<name>``: the shared symbolic cache."""
    return _root(root) / RESULTS / SYMBOLIC / name


def symbolic_log(job: str, root: str | Path = ".") -> Path:
    """``logs/symbolic/<job>.log``."""
    return _root(root) / LOGS / SYMBOLIC / f"{job}.log"


def symbolic_bench(job: str, root: str | Path = ".") -> Path:
    """``logs/symbolic/bench/<job>.tsv``."""
    return _root(root) / LOGS / SYMBOLIC / "bench" / f"{job}.tsv"


def run_names(root: str | Path = ".") -> list[str]:
    """The runs under ``results/`` (folders other than :data:`RESERVED_RUNS` and hidden ones), sorted."""
    top = _root(root) / RESULTS
    if not top.is_dir():
        return []
    return sorted(
        d.name for d in top.iterdir() if d.is_dir() and d.name not in RESERVED_RUNS and not d.name.startswith(".")
    )
