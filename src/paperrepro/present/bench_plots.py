"""The developer benchmarks' figures: speedups over the baselines and the sweep's scaling.

Data in (``benchmarks.csv``, ``scaling.csv`` of :mod:`paperrepro.bench`), a matplotlib
:class:`~matplotlib.figure.Figure` out, drawn under :data:`paperrepro.present.plots.STYLE`; the
report shows them when a run has its benchmarks.
"""

from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from paperrepro.present.plots import styled

__all__ = ["plot_speedups", "plot_scaling"]


@styled
def plot_speedups(bench: pd.DataFrame) -> Figure:
    """Benchmarks: speedup of our engine over each baseline (log scale), fair and naive baselines coloured apart.

    ``bench`` has columns ``case``, ``speedup`` and ``notes`` (``benchmarks/benchmarks.csv``).
    """
    b = bench.dropna(subset=["speedup"])
    naive = ["naive" in str(n) for n in b.notes]
    fig = Figure(figsize=(8, 0.4 * len(b) + 1.2))
    ax = fig.subplots()
    labels = [f"{c} ({'naive' if k else 'fair'})" for c, k in zip(b.case, naive)]
    ax.barh(labels, b.speedup, color=["C3" if k else "C0" for k in naive])
    ax.set_xscale("log")
    ax.set_xlabel("speedup (baseline time / our time)")
    ax.invert_yaxis()
    fig.tight_layout()
    return fig


@styled
def plot_scaling(table: pd.DataFrame) -> Figure:
    """Figure of the scaling benchmark: cost per point and peak memory against the sweep size.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`paperrepro.bench.scaling.run_scaling`'s table (``scaling.csv``).

    Returns
    -------
    matplotlib.figure.Figure
        Left: seconds per point (log-log; flat = linear cost); right: peak memory (MiB) against
        points per chunk.  One line per gait and chunking; the 3-D grid as separate markers.
    """
    fig = Figure(figsize=(9.0, 3.6), layout="constrained")
    ax_t, ax_m = fig.subplots(1, 2)
    two = table[table.grid == "2-D"]
    for (gait, many), part in two.groupby(["gait", two.chunks > 1]):
        part = part.sort_values("n_points")
        label = f"{gait}, {'chunk jobs (cluster-local)' if many else 'one chunk'}"
        style = "--" if many else "-"
        ax_t.plot(part.n_points, part.per_point_s, style, marker="o", label=label)
        ax_m.plot(part.points_per_chunk, part.peak_mib, style, marker="o", label=label)
    for gait, part in table[table.grid == "3-D"].groupby("gait"):
        ax_t.plot(part.n_points, part.per_point_s, "s", label=f"{gait}, 3-D grid (d/L x nu/mu x s)")
        ax_m.plot(part.points_per_chunk, part.peak_mib, "s", label=f"{gait}, 3-D grid")
    ax_t.set(
        xscale="log",
        yscale="log",
        xlabel="grid points N",
        ylabel="seconds per point",
        title="cost per point (flat = linear in N)",
    )
    ax_m.set(
        xscale="log",
        yscale="log",
        xlabel="points per chunk",
        ylabel="peak MiB: traced (one chunk), job RSS (jobs)",
        title="memory per chunk",
    )
    ax_t.legend(fontsize=7)
    return fig
