"""Parameter sweeps over pad position d/L and friction ratio nu/mu (issue: design space).

The grid: ``d/L`` linear in ``[sweep_dL_min, sweep_dL_max]`` (``sweep_n_dL`` values),
``nu/mu`` logarithmic in ``[sweep_ratio_min, sweep_ratio_max]`` (``sweep_n_ratio``),
with ``mu``, ``M``, ``J``, ``L`` and the gaits at the run's values. Points are
split into ``sweep_chunks`` chunks sorted by a stiffness proxy ``nu (1 + (d/L)^2)``,
so each chunk's shared adaptive step suits all of its members; each chunk is a
Snakemake job (cores or cluster nodes).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from paperrepro.model.numeric import compiled
from paperrepro.setup import y_gait_robot

if TYPE_CHECKING:  # the batch model (sympy) is imported where a sweep is integrated
    from paperrepro.dynamics.batch import BatchModel

__all__ = ["sweep_grid", "sweep_chunk", "merge_chunks", "SWEEP_KEYS"]

SWEEP_KEYS = (
    "sweep_dL_min",
    "sweep_dL_max",
    "sweep_n_dL",
    "sweep_ratio_min",
    "sweep_ratio_max",
    "sweep_n_ratio",
    "sweep_chunks",
    "sweep_rtol",
)


def sweep_grid(cfg: dict) -> pd.DataFrame:
    """All grid points with their chunk index: ``point, dL, ratio, mu, nu, d, chunk``."""
    dL = np.linspace(cfg["sweep_dL_min"], cfg["sweep_dL_max"], cfg["sweep_n_dL"])
    ratio = np.logspace(np.log10(cfg["sweep_ratio_min"]), np.log10(cfg["sweep_ratio_max"]), cfg["sweep_n_ratio"])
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
    from paperrepro.dynamics.batch import BatchModel

    return compiled(BatchModel, der, links=y_gait_robot(cfg))


def sweep_chunk(der, cfg: dict, gait_name: str, chunk: int) -> pd.DataFrame:
    """Net motion of one gait for the points of one chunk (batched integrator).

    Returns
    -------
    pandas.DataFrame
        ``point, dL, ratio, mu, nu, d, x, y, theta`` (net motion, m, m, rad).
    """
    from paperrepro.dynamics.batch import batch_net_motion
    from paperrepro.setup import x_gait_from, y_gait_from

    grid = sweep_grid(cfg)
    pts = grid[grid.chunk == chunk].drop(columns="chunk").reset_index(drop=True)
    if pts.empty:
        return pts.assign(x=[], y=[], theta=[])
    bm = batch_model(der, cfg)
    d = pts.d.to_numpy()
    link = lambda v: (v, v)  # noqa: E731  identical links
    robots = {
        "M": link(cfg["mass"]),
        "J": link(cfg["inertia"]),
        "L": link(cfg["half_length"]),
        "mu": link(pts.mu.to_numpy()),
        "nu": link(pts.nu.to_numpy()),
    }
    if gait_name == "y_gait":
        robots["d"] = (-d, d)
        out = batch_net_motion(
            bm, y_gait_from(cfg), robots, rtol=cfg["sweep_rtol"], atol=cfg["sweep_rtol"] * 1e-2, symmetric_pads=True
        )
    elif gait_name == "x_gait":
        robots["d"] = (d, d)
        out = batch_net_motion(bm, x_gait_from(cfg), robots, rtol=cfg["sweep_rtol"], atol=cfg["sweep_rtol"] * 1e-2)
    else:
        raise ValueError(f"unknown sweep gait {gait_name!r}; use y_gait or x_gait")
    return pts.assign(x=out[0], y=out[1], theta=out[2])


def merge_chunks(frames: list) -> pd.DataFrame:
    """Chunks back into grid order."""
    return pd.concat(frames, ignore_index=True).sort_values("point").reset_index(drop=True)
