"""The sweep's scaling: cost per point and peak memory from 256 to 65,536 points, in one process and in chunk jobs.

:func:`run_scaling` runs the sweep at :data:`SCALING_SIZES` points (square d/L x nu/mu grids, and a
3-D grid d/L x nu/mu x slope) in one chunk in this process and in ``sweep_chunks`` chunks through
the cluster-generic profile (``profiles/cluster-local``): wall time, cost per point and peak
memory; :func:`paperrepro.present.bench_plots.plot_scaling` draws it.
"""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import pandas as pd

from paperrepro.dynamics import kernels
from paperrepro.studies.sweeps import sweep_chunk

__all__ = ["run_scaling", "SCALING_COLUMNS", "SCALING_SIZES"]

SCALING_COLUMNS = [
    "gait",
    "grid",
    "chunks",
    "n_points",
    "points_per_chunk",
    "wall_s",
    "per_point_s",
    "peak_mib",
    "notes",
]
SCALING_SIZES = (256, 1024, 4096, 16384, 65536)


def _in_process_rows(der, cfg: dict, sizes, slope_grid: dict) -> list[dict]:
    """One chunk in this process: wall time and peak traced memory (numpy and Python allocations) per sweep.

    The x-gait is timed with tracing on (its kernel allocates a few arrays per call, so tracing costs
    nothing measurable); the y-gait (numpy, many small arrays) is timed untraced and traced separately.
    """
    configs = [("2-D", cfg | {"sweep_n_dL": math.isqrt(n), "sweep_n_ratio": math.isqrt(n)}) for n in sizes]
    configs.append(("3-D", cfg | slope_grid))
    for gait in ("y_gait", "x_gait"):  # warm: batch model, vectorised coefficients, kernel
        sweep_chunk(der, cfg | {"sweep_n_dL": 2, "sweep_n_ratio": 2, "sweep_chunks": 1}, gait, 0, method="kernel")
    rows = []
    for grid, c in configs:
        c = c | {"sweep_chunks": 1}
        n = int(c["sweep_n_dL"]) * int(c["sweep_n_ratio"]) * int(c.get("sweep_n_slope", 1))
        for gait in ("y_gait", "x_gait"):
            if gait == "y_gait":
                t0 = time.perf_counter()
                sweep_chunk(der, c, gait, 0, method="kernel")
                wall = time.perf_counter() - t0
            tracemalloc.start()
            t0 = time.perf_counter()
            sweep_chunk(der, c, gait, 0, method="kernel")
            if gait == "x_gait":
                wall = time.perf_counter() - t0
            peak = tracemalloc.get_traced_memory()[1] / 2**20
            tracemalloc.stop()
            rows.append(
                {
                    "gait": gait,
                    "grid": grid,
                    "chunks": 1,
                    "n_points": n,
                    "points_per_chunk": n,
                    "wall_s": wall,
                    "per_point_s": wall / n,
                    "peak_mib": peak,
                    "notes": "in process, warm kernel; peak = traced allocations",
                }
            )
    return rows


def _snakemake(cwd: Path, args: list) -> None:
    """Run snakemake in ``cwd`` (targets and options in ``args``); raise with its stderr's tail on failure."""
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake"] + args + ["--quiet", "progress"], cwd=cwd, capture_output=True, text=True
    )
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake {' '.join(args)} failed:\n{proc.stderr[-3000:]}")


def _chunked_rows(root: Path, cfg: dict, sizes) -> list[dict]:
    """``sweep_chunks`` chunk jobs through the cluster-generic profile (each job a new process), per size.

    Wall time of the whole invocation (both gaits, including job start-up); per-chunk time and peak RSS from
    Snakemake's ``benchmark:`` files of the chunk jobs.
    """
    tmp = Path(tempfile.mkdtemp(prefix="paperrepro-scaling-"))
    rows = []
    try:
        for name in ("Snakefile", "workflow", "config", "profiles"):
            (shutil.copytree if (root / name).is_dir() else shutil.copy)(root / name, tmp / name)
        _snakemake(tmp, ["results/symbolic/upm_n2.pkl", "--cores", "2"])
        runs = {n: (f"scaling{n}", math.isqrt(n), max(int(cfg["sweep_chunks"]), n // 16384)) for n in sizes}
        for run, side, chunks in runs.values():  # one invocation per size; its jobs overlap within it
            over = {"run": run, "sweep_n_dL": side, "sweep_n_ratio": side, "sweep_chunks": chunks}
            targets = [f"results/{run}/sweep/{g}.csv" for g in ("y_gait", "x_gait")]
            t1 = time.perf_counter()
            _snakemake(
                tmp,
                targets + ["--profile", "profiles/cluster-local", "--config"] + [f"{k}={v}" for k, v in over.items()],
            )
            wall = time.perf_counter() - t1
            for gait in ("y_gait", "x_gait"):
                bench = [
                    pd.read_csv(tmp / f"logs/{run}/bench/sweep_chunk_{gait}_{k}.tsv", sep="\t") for k in range(chunks)
                ]
                n = side * side
                rows.append(
                    {
                        "gait": gait,
                        "grid": "2-D",
                        "chunks": chunks,
                        "n_points": n,
                        "points_per_chunk": -(-n // chunks),
                        "wall_s": wall,
                        "per_point_s": sum(float(b.s.iloc[0]) for b in bench) / n,
                        "peak_mib": max(float(b.max_rss.iloc[0]) for b in bench),
                        "notes": "cluster-local profile, every job a new process; wall_s = the invocation "
                        "(both gaits, job start-up and scheduler latency included); per_point_s = "
                        "summed chunk-job time / n; peak = max RSS of a chunk job",
                    }
                )
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return rows


def run_scaling(der, cfg: dict, root: str | Path, sizes=SCALING_SIZES, chunked: bool = True) -> pd.DataFrame:
    """The scaling benchmark: the sweep at each size of ``sizes`` (square d/L x nu/mu grids) and a 3-D grid.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`SCALING_COLUMNS`: one chunk in process (and the 3-D grid d/L x nu/mu x slope,
        32 x 32 x 4 with ``s`` in [3, 7] 1/s), and, with ``chunked``, ``sweep_chunks`` chunk jobs
        (at least one per 16,384 points) through ``profiles/cluster-local``.
    """
    kernels.warm_up()
    slope_grid = {
        "sweep_n_dL": 32,
        "sweep_n_ratio": 32,
        "sweep_n_slope": 4,
        "sweep_slope_min": 3.0,
        "sweep_slope_max": 7.0,
    }
    rows = _in_process_rows(der, cfg, sizes, slope_grid)
    if chunked:
        rows += _chunked_rows(Path(root), cfg, sizes)
    return pd.DataFrame(rows, columns=SCALING_COLUMNS)
