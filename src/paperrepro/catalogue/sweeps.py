"""Config keys of the (d/L, nu/mu) sweeps (``snakemake --cores 2 sweeps``); standard library only."""

from __future__ import annotations

__all__ = ["SWEEP_KEYS", "SWEEP_GAITS"]

SWEEP_KEYS = (
    "sweep_dL_min",
    "sweep_dL_max",
    "sweep_n_dL",
    "sweep_ratio_min",
    "sweep_ratio_max",
    "sweep_n_ratio",
    "sweep_chunks",
    "sweep_rtol",
    "sweep_n_slope",
    "sweep_slope_min",
    "sweep_slope_max",
)
"""Grid (pad position d/L, friction ratio nu/mu, and with ``sweep_n_slope`` > 1 the logistic slope s),
its number of chunk jobs and the batch tolerance."""

SWEEP_GAITS = ("y_gait", "x_gait")
"""Gaits swept: each reads the keys of its experiment plus :data:`SWEEP_KEYS`."""
