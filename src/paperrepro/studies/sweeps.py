"""Parameter sweeps over pad position d/L and friction ratio nu/mu (the design space around the paper's robot).

The grid: ``d/L`` linear in ``[sweep_dL_min, sweep_dL_max]`` (``sweep_n_dL`` values),
``nu/mu`` logarithmic in ``[sweep_ratio_min, sweep_ratio_max]`` (``sweep_n_ratio``),
with ``mu``, ``M``, ``J``, ``L`` and the gaits at the run's values; optionally a third
axis, the logistic slope ``s`` of Eq. 17 linear in ``[sweep_slope_min, sweep_slope_max]``
(``sweep_n_slope`` values, :data:`SLOPE_KEYS`; absent or 1: the run's ``slope``). Points are
split into ``sweep_chunks`` chunks sorted by a stiffness proxy ``nu (1 + (d/L)^2)``,
so each chunk's members need similar step counts; each chunk is a Snakemake job (cores
or cluster nodes).  A chunk is integrated by :func:`paperrepro.dynamics.batch.batch_net_motion`
(numba kernels when available, about 0.9 ms per x-gait point and 40 us per y-gait point
on one core here); :func:`estimate_sweep_seconds` predicts a sweep's time from the
measured per-point cost.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from paperrepro.catalogue.sweeps import SWEEP_KEYS
from paperrepro.model.numeric import compiled
from paperrepro.setup import x_gait_from, y_gait_from, y_gait_robot

if TYPE_CHECKING:  # the batch model (sympy) is imported where a sweep is integrated
    from paperrepro.dynamics.batch import BatchModel

__all__ = [
    "sweep_grid",
    "sweep_chunk",
    "merge_chunks",
    "estimate_sweep_seconds",
    "sweep_estimate_message",
    "SWEEP_KEYS",
    "SLOPE_KEYS",
]

SLOPE_KEYS = ("sweep_slope_min", "sweep_slope_max", "sweep_n_slope")  # optional third axis (3-D grid)


def sweep_grid(cfg: dict) -> pd.DataFrame:
    """All grid points with their chunk index: ``point, dL, ratio, [slope,] mu, nu, d, chunk``.

    The ``slope`` column (1/s) appears only for a 3-D grid (``sweep_n_slope`` > 1).
    """
    dL = np.linspace(cfg["sweep_dL_min"], cfg["sweep_dL_max"], cfg["sweep_n_dL"])
    ratio = np.logspace(np.log10(cfg["sweep_ratio_min"]), np.log10(cfg["sweep_ratio_max"]), cfg["sweep_n_ratio"])
    if int(cfg.get("sweep_n_slope", 1)) > 1:
        slope = np.linspace(cfg["sweep_slope_min"], cfg["sweep_slope_max"], int(cfg["sweep_n_slope"]))
        D, R, S = np.meshgrid(dL, ratio, slope, indexing="ij")
        df = pd.DataFrame({"dL": D.ravel(), "ratio": R.ravel(), "slope": S.ravel()})
    else:
        D, R = np.meshgrid(dL, ratio, indexing="ij")
        df = pd.DataFrame({"dL": D.ravel(), "ratio": R.ravel()})
    df.insert(0, "point", np.arange(len(df)))
    df["mu"] = cfg["mu"]
    df["nu"] = df.ratio * cfg["mu"]
    df["d"] = df.dL * cfg["half_length"]
    order = np.argsort((df.nu * (1 + df.dL**2)).to_numpy(), kind="stable")
    chunk = np.empty(len(df), dtype=int)
    for k, idx in enumerate(np.array_split(order, cfg["sweep_chunks"])):
        chunk[idx] = k
    df["chunk"] = chunk
    return df


def batch_model(der, cfg: dict) -> BatchModel:
    """The run's :class:`BatchModel` (its links ``M, J, L``), compiled once per process (chunks and benchmarks)."""
    from paperrepro.dynamics.batch import BatchModel  # sympy (~0.4 s CPU): merge_sweep and the run's estimate skip it

    return compiled(BatchModel, der, links=y_gait_robot(cfg))


def sweep_chunk(der, cfg: dict, gait_name: str, chunk: int, method: str = "auto") -> pd.DataFrame:
    """Net motion of one gait for the points of one chunk (batched integrator).

    ``method`` is passed to :func:`paperrepro.dynamics.batch.batch_net_motion`
    (``auto``: the numba kernels when installed, else the adaptive numpy integrator).

    Returns
    -------
    pandas.DataFrame
        ``point, dL, ratio, [slope,] mu, nu, d, x, y, theta`` (net motion, m, m, rad).
    """
    from paperrepro.dynamics.batch import batch_net_motion  # sympy (~0.4 s CPU): only where a chunk is integrated

    if gait_name not in ("y_gait", "x_gait"):
        raise ValueError(f"unknown sweep gait {gait_name!r}; use y_gait or x_gait")
    grid = sweep_grid(cfg)
    pts = grid[grid.chunk == chunk].drop(columns="chunk").reset_index(drop=True)
    if pts.empty:
        return pts.assign(x=[], y=[], theta=[])
    bm = batch_model(der, cfg)
    out = np.empty((3, len(pts)))
    slopes = pts.slope.to_numpy() if "slope" in pts else np.full(len(pts), float(cfg["slope"]))
    for s in np.unique(slopes):  # one shared input per slope
        sel = np.flatnonzero(slopes == s)
        d = pts.d.to_numpy()[sel]
        link = lambda v: (v, v)  # noqa: E731  identical links
        robots = {
            "M": link(cfg["mass"]),
            "J": link(cfg["inertia"]),
            "L": link(cfg["half_length"]),
            "mu": link(pts.mu.to_numpy()[sel]),
            "nu": link(pts.nu.to_numpy()[sel]),
            "d": (-d, d) if gait_name == "y_gait" else (d, d),
        }
        gait = (y_gait_from if gait_name == "y_gait" else x_gait_from)(cfg | {"slope": float(s)})
        tol = dict(rtol=cfg["sweep_rtol"], atol=cfg["sweep_rtol"] * 1e-2, method=method)
        out[:, sel] = batch_net_motion(bm, gait, robots, symmetric_pads=gait_name == "y_gait", **tol)
    return pts.assign(x=out[0], y=out[1], theta=out[2])


# Seconds per point on one core of a quiet 2-core machine, numba kernels, paper gaits: the benchmark's
# 1024-point sweeps took 3.4e-4 (x) and 1.1e-5 (y) s a point, rounded up here to leave room for a busier
# machine; `python benchmarks/run_benchmarks.py` measures them again (scaling.csv), and that table is preferred.
PER_POINT_SECONDS = {"x_gait": 4e-4, "y_gait": 1.5e-5}
# one chunk job: process, snakemake job start, imports, derivation load, batch model, numba's start-up
# (5-10 s on a quiet 2-core machine, up to ~30 s when 8 processes share it)
JOB_STARTUP_SECONDS = 10.0


def estimate_sweep_seconds(
    n_points: int, gait: str, chunks: int = 1, cores: int = 1, scaling: pd.DataFrame | None = None
) -> float:
    """Predicted wall time (s) of a sweep of ``n_points`` points of ``gait`` in ``chunks`` jobs on ``cores``.

    Parameters
    ----------
    n_points : int
        Grid points.
    gait : {"x_gait", "y_gait"}
    chunks, cores : int
        Chunk jobs and how many run at once.
    scaling : pandas.DataFrame, optional
        The benchmark's ``scaling.csv`` (columns ``gait, chunks, n_points, per_point_s``): the
        per-point cost of its largest one-chunk run of ``gait`` is used; otherwise
        :data:`PER_POINT_SECONDS`.

    Returns
    -------
    float
        ``waves * JOB_STARTUP_SECONDS + n_points * per_point / min(chunks, cores)``, ``waves`` the
        number of rounds of jobs.  Linear in ``n_points`` (the benchmark shows the cost is).
    """
    if gait not in PER_POINT_SECONDS:
        raise ValueError(f"unknown sweep gait {gait!r}; use {' or '.join(PER_POINT_SECONDS)}")
    per_point = PER_POINT_SECONDS[gait]
    if scaling is not None:
        rows = scaling[(scaling.gait == gait) & (scaling.chunks == 1)]
        if len(rows):
            per_point = float(rows.sort_values("n_points").per_point_s.iloc[-1])
    parallel = max(1, min(int(chunks), int(cores)))
    waves = -(-int(chunks) // parallel)
    return waves * JOB_STARTUP_SECONDS + n_points * per_point / parallel


def sweep_estimate_message(
    cfg: dict, cores: int = 1, scaling: pd.DataFrame | None = None, factor: float = 10.0, default_points: int = 1024
) -> str | None:
    """A one-line time estimate for a configured sweep more than ``factor`` times the default size, else None."""
    n = int(cfg["sweep_n_dL"]) * int(cfg["sweep_n_ratio"]) * int(cfg.get("sweep_n_slope", 1))
    if n <= factor * default_points:
        return None
    secs = {g: estimate_sweep_seconds(n, g, cfg["sweep_chunks"], cores, scaling) for g in ("x_gait", "y_gait")}
    return (
        f"paperrepro: sweep of {n:,} points in {cfg['sweep_chunks']} chunks on {cores} core(s): about "
        f"{secs['x_gait']:.0f} s (x-gait) + {secs['y_gait']:.0f} s (y-gait); "
        "for a cluster see README (profiles/slurm)"
    )


def merge_chunks(frames: list) -> pd.DataFrame:
    """Chunks back into grid order."""
    return pd.concat(frames, ignore_index=True).sort_values("point").reset_index(drop=True)
