"""Cold reproduces of two commits, interleaved in pairs: the wall time and the CPU each one costs.

A cold reproduce is ``snakemake --cores 2`` on a fresh copy of a commit's tree (``git archive``: no
``results/``, no ``.snakemake/``, no bytecode) with an empty numba cache of its own and the copy's
package first on ``PYTHONPATH``.  Each run is measured three ways:

``wall_s``
    The whole command, from start to exit (s).
``cpu_s``
    User + system CPU of the command and every process it waited for, i.e. Snakemake's own process
    and all its jobs (``getrusage(RUSAGE_CHILDREN)`` before and after, s).  Exact, not sampled.
``job_cpu_s``
    The sum of ``cpu_time`` over the run's ``benchmark:`` files (s): the measure a job table shows.
    Snakemake samples it every 0.5 s for a job's first 15 s (every 30 s after), so it misses up to
    half a second of each short job, and a job shorter than the first sample reads 0.
``noop_s``
    The same command run again in the finished copy: a rerun with nothing to do (s, wall).

The machine's speed drifts within minutes, so the two commits are run in pairs, and the order
alternates (base first, then head first: ``ABBA``), which cancels a steady drift in the median of the
per-pair ratios over an even number of pairs.  Before the first pair each tree gets a dry run
(``snakemake -n``), so neither commit's first run pays alone for a cold page cache of Python and
its packages.  Compare ratios within one call only.
"""

from __future__ import annotations

import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from statistics import median

from paperrepro.io import job_times

__all__ = [
    "PAIR_COLUMNS",
    "RATIO_COLUMNS",
    "export_commit",
    "pair_order",
    "job_cpu",
    "cold_run",
    "warm_up",
    "run_pairs",
    "pair_ratios",
]

PAIR_COLUMNS = ["pair", "position", "role", "commit", "wall_s", "cpu_s", "job_cpu_s", "jobs", "noop_s"]
RATIO_COLUMNS = ["pair", "wall_ratio", "cpu_ratio", "job_cpu_ratio", "noop_ratio"]
MEASURES = ("wall", "cpu", "job_cpu", "noop")
TIMEOUT_S = 3600  # one cold reproduce; a hung run is an error, not a wait forever


def export_commit(root: str | Path, ref: str, dest: str | Path) -> None:
    """The tree of commit ``ref`` of the repository at ``root`` written into ``dest`` (``git archive``).

    Raises
    ------
    subprocess.CalledProcessError
        ``ref`` is not a commit of ``root`` (or ``root`` is not a repository).
    """
    dest = Path(dest)
    dest.mkdir(parents=True)
    archive = subprocess.run(["git", "-C", str(root), "archive", ref], check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive, check=True)


def pair_order(pairs: int) -> list[tuple[int, int, str]]:
    """``(pair, position, role)`` of every run: pair 1 runs ``base`` then ``head``, pair 2 the reverse, ...

    Raises
    ------
    ValueError
        ``pairs`` < 1.
    """
    if pairs < 1:
        raise ValueError(f"pairs must be >= 1, got {pairs}")
    order = []
    for pair in range(1, pairs + 1):
        roles = ("base", "head") if pair % 2 else ("head", "base")
        order += [(pair, position, role) for position, role in enumerate(roles, start=1)]
    return order


def job_cpu(folder: str | Path) -> tuple[float, int]:
    """Summed ``cpu_time`` (s) of the ``benchmark:`` files under ``folder/logs``, and how many files.

    They are read as the report's job table reads them (:func:`paperrepro.io.job_times`); a file whose
    ``cpu_time`` is ``NA`` (no sample was taken) counts as 0 s.
    """
    times = job_times(list(Path(folder, "logs").glob("**/*.tsv")))
    return float(times["CPU (s)"].sum()), len(times)


def _snakemake(work: Path, args: list, what: str) -> float:
    """Run ``python -m snakemake ARGS`` in ``work`` with the copy's package and numba cache; its wall time (s).

    Raises
    ------
    RuntimeError
        It failed or ran longer than :data:`TIMEOUT_S` (the folder, the exit status, the end of its errors).
    """
    env = os.environ | {
        "NUMBA_CACHE_DIR": str(work / ".numba-cache"),
        # the copy's own package: its bytecode is compiled afresh, as on a fresh clone
        "PYTHONPATH": os.pathsep.join(p for p in (str(work / "src"), os.environ.get("PYTHONPATH", "")) if p),
    }
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "snakemake", *args],
            cwd=work,
            capture_output=True,
            text=True,
            env=env,
            timeout=TIMEOUT_S,
        )
    except subprocess.TimeoutExpired:
        raise RuntimeError(f"{what} in {work} did not end within {TIMEOUT_S} s") from None
    if proc.returncode != 0:
        raise RuntimeError(f"{what} in {work} failed (exit {proc.returncode}): {proc.stderr[-800:]}")
    return time.perf_counter() - t0


def cold_run(tree: str | Path, work: str | Path, cores: int = 2) -> dict:
    """One cold reproduce of the exported ``tree`` in a fresh copy ``work``, then a no-op rerun there.

    Returns
    -------
    dict
        ``wall_s, cpu_s, job_cpu_s, jobs, noop_s`` (see the module's docstring).

    Raises
    ------
    RuntimeError
        The reproduce or the rerun failed; ``work`` is kept for its logs.
    """
    tree, work = Path(tree), Path(work)
    shutil.copytree(tree, work)
    args = ["--cores", str(cores), "--quiet", "progress"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = _snakemake(work, args, "cold reproduce")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    jobs_cpu, jobs = job_cpu(work)
    noop = _snakemake(work, args, "no-op rerun")
    return {"wall_s": wall, "cpu_s": cpu, "job_cpu_s": jobs_cpu, "jobs": jobs, "noop_s": noop}


def warm_up(tree: str | Path, work: str | Path) -> None:
    """A dry run (``snakemake -n``) of ``tree`` in a copy ``work``: Python, the packages and the tree read once."""
    shutil.copytree(tree, work)
    _snakemake(Path(work), ["-n", "--quiet", "progress"], "dry run")
    shutil.rmtree(work, ignore_errors=True)


def run_pairs(
    root: str | Path, base: str, head: str = "HEAD", pairs: int = 4, run=cold_run, progress=None, warm=warm_up
):
    """Cold reproduces of commits ``base`` and ``head`` of the repository at ``root``, in :func:`pair_order`.

    Parameters
    ----------
    root : str or Path
        The git repository.
    base, head : str
        Commits (any name ``git archive`` takes).
    pairs : int
        Pairs of runs (>= 1).
    run : callable
        ``run(tree, work) -> dict`` of one run (default :func:`cold_run`).
    warm : callable or None
        ``warm(tree, work)`` once per tree before the first pair (default :func:`warm_up`).
    progress : callable, optional
        Called with each finished row (a dict of :data:`PAIR_COLUMNS`).

    Returns
    -------
    pandas.DataFrame
        One row per run, columns :data:`PAIR_COLUMNS`.

    Raises
    ------
    RuntimeError
        A run failed: its folder is kept (the message names it); the rows before it went to ``progress``.
    """
    import pandas as pd  # the table of a benchmark run, built once at its end

    order = pair_order(pairs)
    tmp = Path(tempfile.mkdtemp(prefix="paperrepro-pairs-"))
    done = False
    try:
        commits = {}
        for role, ref in (("base", base), ("head", head)):
            commits[role] = subprocess.run(
                ["git", "-C", str(root), "rev-parse", "--short", f"{ref}^{{commit}}"],
                check=True,
                capture_output=True,
                text=True,
            ).stdout.strip()
            export_commit(root, ref, tmp / f"tree-{role}")
        if warm is not None:
            for role in ("base", "head"):
                warm(tmp / f"tree-{role}", tmp / f"warm-{role}")
        rows = []
        for pair, position, role in order:
            row = {"pair": pair, "position": position, "role": role, "commit": commits[role]}
            row |= run(tmp / f"tree-{role}", tmp / f"run-{pair}-{position}")
            shutil.rmtree(tmp / f"run-{pair}-{position}", ignore_errors=True)
            rows.append(row)
            if progress is not None:
                progress(row)
        done = True
        return pd.DataFrame(rows, columns=PAIR_COLUMNS)
    finally:
        if done:  # a failed run's folder stays for its logs
            shutil.rmtree(tmp, ignore_errors=True)


def pair_ratios(table) -> tuple[list[dict], dict]:
    """Head / base per pair for ``wall``, ``cpu``, ``job_cpu`` and ``noop``, and the median of each over the pairs.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`run_pairs`' table (columns ``pair, role`` and ``<measure>_s``).

    Returns
    -------
    rows : list of dict
        One per pair with both runs, keys :data:`RATIO_COLUMNS`.
    medians : dict
        ``<measure>_ratio`` -> median over ``rows`` (NaN without a complete pair).

    Raises
    ------
    ValueError
        A base run measured 0 s (no ratio can be formed).
    """
    runs: dict = {}
    for rec in table.to_dict("records"):
        runs.setdefault(int(rec["pair"]), {})[rec["role"]] = rec
    rows = []
    for pair, roles in sorted(runs.items()):
        if set(roles) != {"base", "head"}:
            continue
        row = {"pair": pair}
        for m in MEASURES:
            base = float(roles["base"][f"{m}_s"])
            if base <= 0:
                raise ValueError(f"pair {pair}: the base run's {m}_s is {base}; no ratio")
            row[f"{m}_ratio"] = float(roles["head"][f"{m}_s"]) / base
        rows.append(row)
    medians = {f"{m}_ratio": median(r[f"{m}_ratio"] for r in rows) if rows else float("nan") for m in MEASURES}
    return rows, medians
