"""The figures of the report's section "Turning, which the paper says cannot be done".

Figures (sheet ``turning`` of :mod:`paperrepro.catalogue.figures`): the theta-gait in MuJoCo
(:func:`figure_theta_gait`), one stroke's net motion over the pad positions
(:func:`figure_turning_pads`) and a planned motion (:func:`figure_plan_example`, drawn by
:func:`plot_plan`, which ``paperrepro plan`` uses too).  The section's tables are
:mod:`paperrepro.present.turning_tables` (no matplotlib: the report imports them).
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from paperrepro.model.kinematics import pose  # noqa: E402
from paperrepro.present.engine_frames import plot_engine_frames
from paperrepro.setup import x_gait_robot  # noqa: E402
from paperrepro.studies.planning import timing_from

__all__ = ["figure_theta_gait", "figure_turning_pads", "figure_plan_example", "plot_plan"]


def _segment_times(df: pd.DataFrame, period: float, settle: float) -> list[float]:
    n = int(round((float(df.t.iloc[-1]) - settle) / period))
    return [k * period for k in range(n)] + [n * period + settle]


def figure_theta_gait(inputs: dict, values: dict):
    """MuJoCo frames of the theta-gait at the start of every segment and at its end, then the CoM over its cycles."""
    cycle = pd.read_csv(inputs["mujoco_theta_gait"])
    cycles = pd.read_csv(inputs["mujoco_theta_gait_cycles"])
    ours = pd.read_csv(inputs["theta_gait"])
    timing = timing_from(values)
    last = ours.iloc[-1]
    title = (
        f"theta-gait (pads d1 = d2 = {last.d1:g} m): ours ends at ({last.x:.1e}, {last.y:.1e}) m turned by "
        f"{last.theta:.4f} rad in {last.t:g} s"
    )
    return plot_engine_frames(
        cycle, cycles, x_gait_robot(values), _segment_times(cycle, timing.period, timing.settle), title
    )


def figure_turning_pads(inputs: dict, values: dict):
    """Rotation and displacement of one y-gait stroke, at rest, over ``(d1, d2)``."""
    df = pd.read_csv(inputs["pads"])
    d1, d2 = np.sort(df.d1.unique()), np.sort(df.d2.unique())
    grid = df.pivot(index="d2", columns="d1", values="theta").loc[d2, d1].to_numpy()
    dist = df.assign(r=np.hypot(df.x, df.y)).pivot(index="d2", columns="d1", values="r").loc[d2, d1].to_numpy()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    ext = [d1[0], d1[-1], d2[0], d2[-1]]
    lim = float(np.abs(grid).max()) or 1.0
    im = axes[0].imshow(grid, origin="lower", extent=ext, cmap="RdBu_r", vmin=-lim, vmax=lim, aspect="auto")
    fig.colorbar(im, ax=axes[0], label="net theta (rad)")
    axes[0].contour(d1, d2, grid, levels=[0.0], colors="k", linewidths=1)
    axes[0].plot(d1, -d1, "--", color="0.3", lw=1, label="d1 = -d2 (y-gait pads)")
    axes[0].plot(d1, d1, ":", color="0.3", lw=1, label="d1 = d2 (x-gait pads)")
    axes[0].legend(fontsize=8, loc="upper left")
    im = axes[1].imshow(dist, origin="lower", extent=ext, cmap="viridis", aspect="auto")
    fig.colorbar(im, ax=axes[1], label="net displacement |(x, y)| (m)")
    for ax, what in zip(axes, ("rotation", "displacement")):
        ax.set_xlabel("d1 (m)")
        ax.set_ylabel("d2 (m)")
        ax.set_title(f"one stroke phi 0 -> 1 -> 0: {what}", fontsize=10)
    fig.tight_layout()
    return fig


KEY_POSES = 6  # intermediate poses drawn besides the start and the end


def plot_plan(path: pd.DataFrame, plan: pd.DataFrame, robot, target=None):
    """The centre-of-mass path of a planned motion with the robot drawn at its start, its end and at most
    :data:`KEY_POSES` segment ends between (evenly spaced).

    Parameters
    ----------
    path : DataFrame
        The verifying simulation (``t, x, y, theta, phi``).
    plan : DataFrame
        :func:`paperrepro.studies.planning.plan_table` (``t_end`` of each segment).
    robot : Robot
        Links and pads (for drawing).
    target : tuple, optional
        ``(X, Y, Theta)`` (m, m, rad), marked with an arrow.
    """
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.plot(path.x, path.y, "-", color="0.4", lw=1.2, label="centre of mass")
    ends = list(plan.t_end)[:-1]
    keep = np.unique(np.linspace(0, len(ends) - 1, min(len(ends), KEY_POSES)).round().astype(int)) if ends else []
    times = [0.0] + [ends[i] for i in keep] + [float(path.t.iloc[-1])]
    t = path.t.to_numpy()
    colours = plt.cm.viridis(np.linspace(0, 1, len(times)))
    for k, (tk, col) in enumerate(zip(times, colours)):
        row = path.iloc[int(np.argmin(np.abs(t - tk)))]
        p = pose(row.x, row.y, row.theta, [row.phi], robot)
        for end in p.ends:
            ax.plot(end[:, 0], end[:, 1], "-", color=col, lw=2.6 if k in (0, len(times) - 1) else 1.4, alpha=0.9)
        ax.plot(p.pads[:, 0], p.pads[:, 1], "s", color=col, ms=3)
    if target is not None:
        X, Y, TH = target
        ax.annotate(
            "", (X + 0.3 * np.cos(TH), Y + 0.3 * np.sin(TH)), (X, Y), arrowprops={"arrowstyle": "->", "color": "r"}
        )
        ax.plot([X], [Y], "x", color="r", ms=8, label="target")
    last = path.iloc[-1]
    ax.set_title(
        f"planned motion: {len(plan)} segments, {last.t:g} s; reached ({last.x:.4f} m, {last.y:.4f} m, {last.theta:.4f} rad)",
        fontsize=10,
    )
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return fig


def figure_plan_example(inputs: dict, values: dict):
    """The report's planned motion (``analyse/plan_example*.csv``)."""
    plan = pd.read_csv(inputs["plan"])
    path = pd.read_csv(inputs["path"])
    target = tuple(float(plan[k].iloc[0]) for k in ("target_x", "target_y", "target_theta"))
    if path.empty:  # the planner refused the target for this run's robot or timing
        fig, ax = plt.subplots(figsize=(7, 2))
        ax.axis("off")
        ax.text(
            0.5, 0.5, f"no plan to {target}:\n{plan.refused.iloc[0]}", ha="center", va="center", wrap=True, fontsize=9
        )
        return fig
    return plot_plan(path, plan, x_gait_robot(values), target)
