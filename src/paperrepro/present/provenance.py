"""Where a report comes from: command line, wall time, cores, commit, versions, time per job."""

from __future__ import annotations

import datetime as _dt
import os
import platform
import subprocess
from importlib import metadata
from pathlib import Path

import pandas as pd

from paperrepro.codehash import CodeIndex
from paperrepro.io import DamagedFile, job_times, read_meta
from paperrepro.lockcheck import summary
from paperrepro.present.critical_path import mark_critical, read_job_graph

__all__ = ["PACKAGES", "code_status", "environment_status", "git_state", "provenance"]

PACKAGES = ("paperrepro", "numpy", "scipy", "sympy", "matplotlib", "pandas", "mujoco", "jinja2", "snakemake")
"""Packages whose versions the report lists."""


def git_state(root: Path) -> tuple[str, bool | None]:
    """``(commit, dirty)`` of the checkout at ``root``; ``("unknown", None)`` outside git."""
    try:
        run = dict(cwd=root, capture_output=True, text=True, timeout=10)
        commit = subprocess.run(["git", "rev-parse", "HEAD"], **run).stdout.strip()
        if not commit:
            return "unknown (not a git checkout)", None
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], **run).stdout.strip()
        return commit, bool(dirty)
    except (OSError, subprocess.SubprocessError):
        return "unknown (git not available)", None


def code_status(files, root: Path | None = None) -> dict:
    """Whether each result file was made by the code now in the project.

    Each file's sidecar records the digest of the code its job ran and where that code starts
    (``roots``: the workflow script and modules, see :mod:`paperrepro.codehash`); the digest of
    the same roots is computed again from the current source and compared.

    Parameters
    ----------
    files : iterable of str or Path
        The files the report shows (those under ``results/`` are judged).
    root : Path, optional
        Project root (default the working directory).

    Returns
    -------
    dict
        ``current`` (True when every file was made by the current code), ``summary`` (one
        sentence), ``others`` (``[{"file", "commit"}]`` of the files made by other code).
    """
    root = Path(root or Path.cwd())
    index = CodeIndex(root / ".snakemake" / "paperrepro-code.json")
    digests: dict[tuple, str | None] = {}
    others = []
    judged = 0
    for f in sorted({str(f) for f in files}):
        if "results" not in Path(f).parts:
            continue
        judged += 1
        try:
            meta = read_meta(f)
        except DamagedFile:
            meta = {}
        roots = tuple(meta.get("roots") or ())
        if roots not in digests:
            try:
                digests[roots] = index.digest([root / roots[0], *roots[1:]]) if roots else None
            except (OSError, ValueError, SyntaxError):
                digests[roots] = None
        if meta.get("code") is None or meta.get("code") != digests[roots]:
            others.append({"file": f, "commit": (meta.get("commit") or "unknown")[:12]})
    if not others:
        summary = f"all {judged} result files were made by this commit's code"
    else:
        listed = "; ".join(f"{o['file']} (commit {o['commit']})" for o in others)
        summary = f"{len(others)} of {judged} result files were made by other code than this commit's: {listed}"
    return {"current": not others, "summary": summary, "others": others}


def provenance(
    bench_files: list,
    root: Path | None = None,
    command: str | None = None,
    cores: int | None = None,
    files=(),
) -> dict:
    """Everything the report's provenance section shows.

    Parameters
    ----------
    bench_files : list
        Benchmark files (``logs/<run>/bench/*.tsv``) of the run's jobs.
    root : Path, optional
        Project root (for the git commit); default the working directory.
    command : str, optional
        The Snakemake command line of the run (passed by the report rule).
    cores : int, optional
        Cores the run was given.
    files : iterable of str or Path
        The result files the report shows (judged by :func:`code_status`).

    Returns
    -------
    dict
        ``versions, python, platform, commit, dirty, date, command, cores, times`` (DataFrame),
        ``code`` (:func:`code_status`),
        ``job_seconds`` (sum over jobs) and ``wall_seconds`` (first job's start to the last job's
        end, from the benchmark files; None without them), ``critical_path`` (the jobs of the longest
        chain, :mod:`paperrepro.present.critical_path`) and ``critical_seconds`` (its length; None
        without a job graph).
    """
    root = Path(root or Path.cwd())
    versions = {}
    for pkg in PACKAGES:
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            versions[pkg] = "not installed"
    commit, dirty = git_state(root)
    times = job_times(bench_files)
    # the job graph written when the run started (logs/<run>/jobs.json, beside the run's bench/ folder)
    graph = next((g for g in map(read_job_graph, {Path(f).parent.parent for f in bench_files}) if g), None)
    times, path, critical = mark_critical(times, graph)
    wall = None
    if len(times):
        wall = float(times["end"].max() - (times["end"] - times["wall time (s)"]).min())
    return {
        "versions": versions,
        "python": platform.python_version(),
        "platform": platform.platform(),
        "commit": commit,
        "commit_short": commit[:12] if dirty is not None else commit,
        "dirty": dirty,
        "date": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "command": command or "not recorded (pass params.command to the report rule)",
        "cores": cores if cores is not None else os.cpu_count(),
        "cores_known": cores is not None,
        "times": times.drop(columns="end"),
        "job_seconds": float(times["wall time (s)"].sum()) if len(times) else 0.0,
        "wall_seconds": wall,
        "code": code_status(files, root),
        "critical_path": path,
        "critical_seconds": critical,
    }


def environment_status(table: pd.DataFrame | None) -> dict:
    """The report's line on ``requirements.lock``, from the run's ``analyse/environment.csv``.

    Parameters
    ----------
    table : DataFrame or None
        The record of rule ``record_environment`` (columns :data:`paperrepro.lockcheck.COLUMNS`);
        None for a run that has none.

    Returns
    -------
    dict
        ``summary`` ("environment matches requirements.lock (N packages)" or the packages that
        differ, installed vs locked), ``matches`` (bool, None when not compared) and ``differs``
        (rows of the locked packages whose installed version is another or missing).
    """
    if table is None:
        return {"summary": "environment not recorded for this run", "matches": None, "differs": []}
    rows = table.fillna("").astype(str).to_dict("records")
    differs = [r for r in rows if r["status"] in ("differs", "missing")]
    return {"summary": summary(rows), "matches": bool(rows) and not differs, "differs": differs}
