"""The robot drawn in the plane: snapshots, frames over a gait, cycles, three links (Figs. 6 and 10).

Data in (simulation tables, a :class:`~paperrepro.model.robot.Robot`), a matplotlib
:class:`~matplotlib.figure.Figure` out, drawn under :data:`paperrepro.present.plots.STYLE`.  The
poses come from :func:`paperrepro.model.kinematics.pose` (Eqs. 1-2).
"""

from __future__ import annotations

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from paperrepro.model.kinematics import pose
from paperrepro.model.robot import Robot
from paperrepro.present.plots import styled

__all__ = ["plot_snapshots", "plot_frames", "plot_cycles", "plot_frames_and_trace", "plot_three_link"]


def _draw_robot(ax, p, color="C0", alpha=1.0, label=None):
    for k, (a, b) in enumerate(p.ends):
        ax.plot(
            [a[0], b[0]],
            [a[1], b[1]],
            "-",
            color=color,
            lw=3,
            alpha=alpha,
            solid_capstyle="round",
            label=label if k == 0 else None,
        )
    ax.plot(p.pads[:, 0], p.pads[:, 1], "s", color="C3", ms=5, alpha=alpha)
    ax.plot(
        p.joints[:, 0], p.joints[:, 1], "o", color="k", mec="w", mew=0.6, ms=4.5, alpha=alpha
    )  # over a pad at the joint
    ax.plot(*p.com, "+", color="k", ms=7, alpha=alpha)


def _shape(row, robot: Robot) -> list:
    """``phi_1 .. phi_m`` of one simulation row (columns ``phi``, ``phi2``, ...)."""
    return [row.phi] + [row[f"phi{j}"] for j in range(2, robot.n_links)]


@styled
def plot_snapshots(df: pd.DataFrame, times, robot: Robot, title: str) -> Figure:
    """Figs. 6 and 10: the robot (links, joint, pads, centre of mass) at given times and the CoM path."""
    fig = Figure(figsize=(7, 6))
    ax = fig.subplots()
    cmap = matplotlib.colormaps["viridis"]
    ax.plot(df.x, df.y, "-", color="0.5", lw=1, label="centre of mass")
    for k, t in enumerate(times):
        row = df.iloc[int(np.argmin(np.abs(df.t - t)))]
        c = cmap(k / max(1, len(times) - 1))
        _draw_robot(
            ax, pose(row.x, row.y, row.theta, _shape(row, robot), robot), color=c, alpha=0.85, label=f"t = {t:g} s"
        )
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title + "\n(squares: pads, dots: joint, +: centre of mass)")
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    fig.tight_layout()
    return fig


def _poses(df: pd.DataFrame, robot: Robot, times) -> list:
    rows = [df.iloc[int(np.argmin(np.abs(df.t.to_numpy() - t)))] for t in times]
    return [pose(r.x, r.y, r.theta, _shape(r, robot), robot) for r in rows]


def _frame_limits(poses: list, margin: float = 0.3) -> tuple[np.ndarray, np.ndarray]:
    pts = np.concatenate([np.concatenate([p.ends.reshape(-1, 2), p.pads]) for p in poses])
    return pts.min(0) - margin, pts.max(0) + margin


def _frame_grid(fig, gs, df: pd.DataFrame, robot: Robot, frame_times, ncol: int, nrow: int) -> list:
    """One panel per time on common axes: the robot and the centre-of-mass path so far; axes labelled at the edges."""
    poses = _poses(df, robot, frame_times)
    lo, hi = _frame_limits(poses)
    axes = []
    for k, (t, p) in enumerate(zip(frame_times, poses)):
        ax = fig.add_subplot(gs[k // ncol, k % ncol])
        upto = df[df.t <= t + 1e-9]
        ax.plot(upto.x, upto.y, "-", color="0.45", lw=1)
        _draw_robot(ax, p)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:g} s", fontsize=8, pad=2)
        ax.tick_params(labelsize=7)
        if k % ncol == 0:
            ax.set_ylabel("y (m)", fontsize=8)
        if k // ncol == nrow - 1 or k + ncol >= len(frame_times):
            ax.set_xlabel("x (m)", fontsize=8)
        axes.append(ax)
    return axes


def _net_shift_panel(ax, df: pd.DataFrame) -> None:
    """The centre of mass over the whole gait at its own scale, an arrow from start to end, the net motion."""
    x0, y0, x1, y1 = df.x.iloc[0], df.y.iloc[0], df.x.iloc[-1], df.y.iloc[-1]
    dth = df.theta.iloc[-1] - df.theta.iloc[0]
    ax.plot(df.x, df.y, "-", color="0.45", lw=1)
    ax.annotate("", (x1, y1), (x0, y0), arrowprops=dict(arrowstyle="-|>", color="C3", lw=2, shrinkA=0, shrinkB=0))
    ax.plot([x0], [y0], "ks", ms=5)
    ax.plot([x1], [y1], "o", color="C3", ms=5)
    ax.set_aspect("equal", adjustable="datalim")
    net = f"net x\u0394 = {x1 - x0:+.3f} m\ny\u0394 = {y1 - y0:+.4f} m\n\u03b8\u0394 = {dth:+.4f} rad"
    ax.set_title(net, fontsize=7, color="C3", pad=2)
    ax.set_xlabel("x (m)", fontsize=8)
    ax.tick_params(labelsize=7)


@styled
def plot_frames(df: pd.DataFrame, robot: Robot, frame_times, title: str, ncol: int = 6) -> Figure:
    """Fig. 10: the robot at given times on common axes with the CoM path so far, then the net shift.

    The last panel shows the centre of mass over the whole gait at its own scale with an arrow from
    its start (square) to its end (dot): the net motion, small beside the robot's length.
    """
    n = len(frame_times) + 1
    nrow = int(np.ceil(n / ncol))
    fig = Figure(figsize=(11, 2.3 * nrow + 0.7))
    gs = fig.add_gridspec(nrow, ncol, hspace=0.6, wspace=0.3)
    _frame_grid(fig, gs, df, robot, frame_times, ncol, nrow)
    _net_shift_panel(fig.add_subplot(gs[(n - 1) // ncol, (n - 1) % ncol]), df[df.t <= frame_times[-1] + 1e-9])
    fig.suptitle(
        title + "\n(links blue, pads red squares, joint black dot, + centre of mass; grey: its path so far)",
        fontsize=10,
    )
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.07, top=1 - 0.8 / (2.3 * nrow + 0.7))
    return fig


def plot_cycles(ax_path, ax_time, cycles: pd.DataFrame, period: float) -> None:
    """Several consecutive cycles: the CoM path coloured per cycle (ends numbered) and x, y, theta over time."""
    n = max(1, int(round(cycles.t.iloc[-1] / period)))
    cmap = matplotlib.colormaps["viridis"]
    for k in range(n):
        c = cycles[(cycles.t >= k * period - 1e-9) & (cycles.t <= (k + 1) * period + 1e-9)]
        col = cmap(k / max(1, n - 1))
        ax_path.plot(c.x, c.y, "-", color=col, lw=1.4, label=f"cycle {k + 1}")
        ax_path.plot(c.x.iloc[-1], c.y.iloc[-1], "o", color=col, ms=6, mec="k", mew=0.5)
        ax_path.annotate(
            str(k + 1), (c.x.iloc[-1], c.y.iloc[-1]), textcoords="offset points", xytext=(5, 4), fontsize=8
        )
    ax_path.plot(cycles.x.iloc[0], cycles.y.iloc[0], "s", color="k", ms=5, label="start")
    ax_path.set_xlabel("x (m)")
    ax_path.set_ylabel("y (m)")
    ax_path.set_aspect("equal", adjustable="datalim")
    ax_path.set_title(f"centre of mass over {n} cycles (dots: end of each cycle)", fontsize=9)
    ax_path.legend(fontsize=7, loc="best")
    for col, style, lab in (("x", "-", "x (m)"), ("y", "--", "y (m)"), ("theta", ":", r"$\theta$ (rad)")):
        ax_time.plot(cycles.t, cycles[col], style, lw=1.5, label=lab)
    for k in range(1, n):
        ax_time.axvline(k * period, color="0.6", lw=0.8)
    ax_time.set_xlabel("t (s)")
    ax_time.set_title("x, y, θ over the cycles (grey lines: cycle ends)", fontsize=9)
    ax_time.legend(fontsize=7, loc="best")


@styled
def plot_frames_and_trace(
    df: pd.DataFrame, cycles: pd.DataFrame | None, robot: Robot, frame_times, title: str, ncol: int = 4
) -> Figure:
    """Figs. 7 and 11: frames over one cycle (common axes), then several cycles: path per cycle and x, y, theta vs t.

    Figs. 7 and 11 replace the paper's Webots renderings.  With ``cycles=None`` this is :func:`plot_frames`.
    """
    if cycles is None:
        return plot_frames(df, robot, frame_times, title, ncol=ncol)
    n = len(frame_times)
    nrow = int(np.ceil(n / ncol))
    fig = Figure(figsize=(10, 2.2 * nrow + 3.4))
    gs = fig.add_gridspec(nrow + 1, 2 * ncol, height_ratios=[1] * nrow + [1.5], hspace=0.5, wspace=0.5)
    sub = gs[:nrow, :].subgridspec(nrow, ncol, hspace=0.45, wspace=0.25)
    _frame_grid(fig, sub, df, robot, frame_times, ncol, nrow)
    plot_cycles(fig.add_subplot(gs[nrow, :ncol]), fig.add_subplot(gs[nrow, ncol:]), cycles, float(df.t.iloc[-1]))
    fig.suptitle(title, fontsize=10)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.06, top=0.94)
    return fig


@styled
def plot_three_link(df: pd.DataFrame, robot: Robot, times, summary: pd.DataFrame | None = None) -> Figure:
    """Three-link y-gait: the two inputs, the motion, and the robot at ``times`` along its path."""
    fig = Figure(figsize=(11, 4.6))
    gs = fig.add_gridspec(2, 2, width_ratios=[1.1, 1])
    ax = fig.add_subplot(gs[0, 0])
    ax.plot(df.t, df.phi, "-", lw=1.8, label=r"$\phi_1$")
    ax.plot(df.t, df.phi2, "--", lw=1.4, label=r"$\phi_2$")
    ax.set_ylabel("input (rad)")
    ax.legend(loc="best", fontsize=8)
    ax.set_title(r"Three links, two inputs: $\phi_1 = \phi_2$ (y-gait timing of Eq. 27)", fontsize=10)
    ax = fig.add_subplot(gs[1, 0], sharex=ax)
    ax.plot(df.t, df.x, "-", lw=1.6, label="x (m)")
    ax.plot(df.t, df.y, "--", lw=1.6, label="y (m)")
    ax.plot(df.t, df.theta, ":", lw=1.8, label=r"$\theta$ (rad)")
    ax.set_xlabel("t (s)")
    ax.legend(loc="best", fontsize=8)
    ax = fig.add_subplot(gs[:, 1])
    cmap = matplotlib.colormaps["viridis"]
    ax.plot(df.x, df.y, "-", color="0.5", lw=1)
    for k, t in enumerate(times):
        row = df.iloc[int(np.argmin(np.abs(df.t - t)))]
        _draw_robot(
            ax,
            pose(row.x, row.y, row.theta, _shape(row, robot), robot),
            color=cmap(k / max(1, len(times) - 1)),
            alpha=0.85,
            label=f"t = {t:g} s",
        )
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    pads = ", ".join(f"{v:g}" for v in robot.d)
    ax.set_title(f"pads d = ({pads}) m; squares: pads, dots: joints", fontsize=10)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    fig.tight_layout()
    return fig
