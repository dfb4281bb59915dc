"""Figures 2-12 of the paper, re-made from pipeline outputs.

Plot functions (``plot_*``) take data (DataFrames, arrays) and return a
matplotlib :class:`~matplotlib.figure.Figure`; they compute nothing physical.
``figure_NN`` functions gather the data for paper figure NN from rule inputs
(via :mod:`paperrepro.studies.quantities`) and call the plot function: each figure rule
calls exactly one of them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from paperrepro.io import read_csv
from paperrepro.model.kinematics import pose
from paperrepro.model.robot import Robot

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "plot_input",
    "plot_forward_reverse",
    "plot_push_regions",
    "plot_y_gait_terms",
    "plot_snapshots",
    "plot_frames_and_trace",
    "plot_drift_terms",
    "plot_states",
    "plot_engine_difference",
]

STYLE = {"figure.dpi": 110, "axes.grid": True, "grid.alpha": 0.3, "font.size": 9}
matplotlib.use("Agg")
plt.rcParams.update(STYLE)


UNITS = {"x": "x (m)", "y": "y (m)", "theta": r"$\theta$ (rad)", "phi": r"$\phi_1$ (rad)"}


def plot_input(t: np.ndarray, phi: np.ndarray, dphi: np.ndarray, ddphi: np.ndarray, title: str) -> Figure:
    """Fig. 2: an allowable input with its first and second derivatives."""
    fig, axes = plt.subplots(3, 1, figsize=(6.5, 5.5), sharex=True)
    for ax, v, lab in zip(
        axes, (phi, dphi, ddphi), (r"$\phi_1$ (rad)", r"$\dot\phi_1$ (rad/s)", r"$\ddot\phi_1$ (rad/s$^2$)")
    ):
        ax.plot(t, v, lw=1.4)
        ax.set_ylabel(lab)
    axes[-1].set_xlabel("t (s)")
    axes[0].set_title(title)
    fig.tight_layout()
    return fig


def plot_forward_reverse(fwd: pd.DataFrame, rev: pd.DataFrame) -> Figure:
    """Fig. 3: phi, x, y, theta for an input (solid) and its reverse (dashed)."""
    fig, axes = plt.subplots(2, 2, figsize=(8, 5.5), sharex=True)
    for ax, col in zip(axes.flat, ("phi", "x", "y", "theta")):
        ax.plot(fwd.t, fwd[col], "-", lw=1.6, label=r"input $r$")
        ax.plot(rev.t, rev[col], "--", lw=1.6, label=r"reverse $\bar r$")
        ax.set_ylabel(UNITS[col])
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    axes[0, 0].legend(loc="best")
    fig.suptitle(r"Input $r$ and its reverse $\bar r = -r$: x even, y and $\theta$ odd (Prop. 1)")
    fig.tight_layout()
    return fig


def plot_push_regions(dL, ratio, derived, printed, example: dict) -> Figure:
    """Fig. 4: phi_allowable over (d/L, nu/mu) for the derived and the printed Gamma_p."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    levels = np.linspace(0, np.pi / 2, 19)
    for ax, grid, title in zip(axes, (derived, printed), ("derived $\\Gamma_p$", "printed $\\Gamma_p$ (Eq. 26)")):
        cs = ax.contourf(dL, ratio, grid, levels=levels, cmap="viridis")
        ax.set_yscale("log")
        ax.set_xlabel("d / L")
        ax.set_title(title)
        ax.plot(example["dL"], example["ratio"], "r*", ms=12)
        key = "derived" if grid is derived else "printed"
        ax.annotate(
            rf"$\phi_{{allow}}$ = {example[key]:.3f} rad",
            (example["dL"], example["ratio"]),
            textcoords="offset points",
            xytext=(8, 8),
            color="w",
            fontsize=9,
        )
    axes[0].set_ylabel(r"$\nu / \mu$")
    cb = fig.colorbar(cs, ax=axes, shrink=0.9)
    cb.set_label(r"$\phi_{allowable}$: largest $\phi_1 \leq \pi/2$ before $\Gamma_p$ changes sign (rad)")
    fig.suptitle(r"Same-signed regions of the push term $\Gamma_p$ (pads $d_1 = -d_2$); red star: the paper's example")
    return fig


def plot_y_gait_terms(df: pd.DataFrame, push: np.ndarray, drift: np.ndarray) -> Figure:
    """Fig. 5: y, phi, the push term Gamma_p and the drift term Gamma_d along the y-gait."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(df.t, df.y, "-", lw=1.8, label="y (m)")
    ax.plot(df.t, df.phi, "-.", lw=1.4, label=r"$\phi_1$ (rad)")
    ax.plot(df.t, push, "--", lw=1.2, label=r"push $\Gamma_p(\phi_1)$ (m/rad/s)")
    ax.plot(df.t, drift, ":", lw=1.6, label=r"drift $\Gamma_d(\phi_1)$ (1/s)")
    ax.set_xlabel("t (s)")
    ax.set_title("y-gait (Eq. 27): motion, input, push and drift terms")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return fig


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


def plot_snapshots(df: pd.DataFrame, times, robot: Robot, title: str) -> Figure:
    """Figs. 6 and 10: the robot (links, joint, pads, centre of mass) at given times and the CoM path."""
    fig, ax = plt.subplots(figsize=(7, 6))
    cmap = plt.get_cmap("viridis")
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


def plot_frames(df: pd.DataFrame, robot: Robot, frame_times, title: str, ncol: int = 6) -> Figure:
    """Fig. 10: the robot at given times on common axes with the CoM path so far, then the net shift.

    The last panel shows the centre of mass over the whole gait at its own scale with an arrow from
    its start (square) to its end (dot): the net motion, small beside the robot's length.
    """
    n = len(frame_times) + 1
    nrow = int(np.ceil(n / ncol))
    fig = plt.figure(figsize=(11, 2.3 * nrow + 0.7))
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
    cmap = plt.get_cmap("viridis")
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
    fig = plt.figure(figsize=(10, 2.2 * nrow + 3.4))
    gs = fig.add_gridspec(nrow + 1, 2 * ncol, height_ratios=[1] * nrow + [1.5], hspace=0.5, wspace=0.5)
    sub = gs[:nrow, :].subgridspec(nrow, ncol, hspace=0.45, wspace=0.25)
    _frame_grid(fig, sub, df, robot, frame_times, ncol, nrow)
    plot_cycles(fig.add_subplot(gs[nrow, :ncol]), fig.add_subplot(gs[nrow, ncol:]), cycles, float(df.t.iloc[-1]))
    fig.suptitle(title, fontsize=10)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.06, top=0.94)
    return fig


def plot_three_link(df: pd.DataFrame, robot: Robot, times, summary: pd.DataFrame | None = None) -> Figure:
    """Three-link y-gait: the two inputs, the motion, and the robot at ``times`` along its path."""
    fig = plt.figure(figsize=(11, 4.6))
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
    cmap = plt.get_cmap("viridis")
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


def plot_optimised(paper: pd.DataFrame, optima: dict) -> Figure:
    """The paper's x-gait beside the optimised ones: input phi(t) and centre-of-mass path."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    runs = {"paper x-gait (Eq. 30)": paper, **optima}
    for k, (label, df) in enumerate(runs.items()):
        last = df.iloc[-1]
        lab = f"{label}: x = {last.x:+.3f} m in {last.t:.0f} s"
        axes[0].plot(df.t, df.phi, "-", lw=1.3, color=f"C{k}", label=label)
        axes[1].plot(df.x, df.y, "-", lw=1.5, color=f"C{k}", label=lab)
        axes[1].plot([last.x], [last.y], "o", color=f"C{k}", ms=4)
    axes[0].set_xlabel("t (s)")
    axes[0].set_ylabel(r"$\phi_1$ (rad)")
    axes[0].set_title("input over one rest-to-rest cycle", fontsize=10)
    axes[0].legend(loc="best", fontsize=8)
    axes[1].set_xlabel("x (m)")
    axes[1].set_ylabel("y (m)")
    axes[1].set_aspect("equal", adjustable="datalim")
    axes[1].set_title("centre of mass (dot: end of the cycle)", fontsize=10)
    axes[1].legend(loc="best", fontsize=7)
    fig.tight_layout()
    return fig


def plot_drift_terms(phis: np.ndarray, diag: np.ndarray, averages: dict) -> Figure:
    """Fig. 8: the diagonal drift terms over |phi| <= pi with their averages."""
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    labels = {"x": r"${}_x\gamma_x$", "y": r"${}_y\gamma_y$", "theta": r"${}_\theta\gamma_\theta$"}
    for k, key in enumerate(("x", "y", "theta")):
        ax.plot(phis, diag[:, k], lw=1.6, color=f"C{k}", label=labels[key])
        ax.axhline(averages[key], color=f"C{k}", ls="--", lw=1, label=f"average {averages[key]:.3f} 1/s")
    ax.set_xlabel(r"$\phi_1$ (rad)")
    ax.set_ylabel("drift term (1/s)")
    ax.set_title(r"Drift terms of the two-link system, pads $d_1 = d_2 = d$ (Sec. 4.5.2)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), fontsize=8, ncol=3, frameon=False)
    fig.tight_layout()
    return fig


def plot_states(df: pd.DataFrame, title: str) -> Figure:
    """Fig. 9: phi, x, y, theta along a gait."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(df.t, df.phi, "-.", lw=1.2, label=r"$\phi_1$ (rad)")
    ax.plot(df.t, df.x, "-", lw=1.8, label="x (m)")
    ax.plot(df.t, df.y, "--", lw=1.5, label="y (m)")
    ax.plot(df.t, df.theta, ":", lw=1.8, label=r"$\theta$ (rad)")
    ax.set_xlabel("t (s)")
    ax.set_title(title)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return fig


_ROLLER_STYLE = {
    "exact": dict(ls="-", color="C3", lw=2.0, zorder=2),
    "penalty": dict(ls="-", color="C2", lw=1.0, zorder=3),
    "viscous": dict(ls="--", color="C0", lw=2.2, zorder=4),
}


def _roller_paths(ax, d: dict, keys=("exact", "penalty", "viscous"), along: str | None = None) -> None:
    """Paths in the plane (``along=None``) or one coordinate against time (``along="y"``), ends dotted."""
    labels = {
        "exact": "roller racer, exact (no slip)",
        "viscous": "viscous robot",
        "penalty": d.get("penalty_label", "roller racer, penalty"),
    }
    for key in keys:
        df = d[key]
        u, v = (df.t, df[along]) if along else (df.x, df.y)
        ax.plot(u, v, label=labels[key], **_ROLLER_STYLE[key])
        ax.plot(u.iloc[-1], v.iloc[-1], "o", color=_ROLLER_STYLE[key]["color"], ms=7, mec="k", mew=0.6, zorder=5)
    if along:
        ax.set_xlabel("t (s)")
        ax.set_ylabel(f"{along} (m)")
        return
    ax.plot(0, 0, "ks", ms=6, zorder=6, label="start")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")


def plot_roller_comparison(panels: dict) -> Figure:
    """Fig. 12: viscous robot (dashed) vs roller racer, exact (solid) and penalty (thin solid), ends dotted.

    ``panels`` maps ``"a"``/``"b"`` to dicts with DataFrames ``viscous``, ``exact``, ``penalty`` and a
    ``title``.  (a) The y-gait moves every model along y only, so y is drawn against t (the three paths
    would lie on one line in the plane); (b) the x-gait's paths in the plane, and where the viscous
    robot's path is too small to see beside the roller racer's, a third panel at its own scale (no inset
    over the other paths).  The viscous robot is drawn on top.
    """
    b = panels["b"]
    span = max(np.ptp(b[k][c]) for k in ("exact", "penalty") for c in ("x", "y"))
    zoom = max(np.ptp(b["viscous"].x), np.ptp(b["viscous"].y)) < 0.05 * max(span, 1.0)
    ratios = [1, 1.2, 1][: 3 if zoom else 2]
    fig, axes = plt.subplots(1, len(ratios), figsize=(12, 4.6), gridspec_kw={"width_ratios": ratios})
    _roller_paths(axes[0], panels["a"], along="y")
    axes[0].set_title(panels["a"]["title"] + ": y against time", fontsize=10)
    _roller_paths(axes[1], b)
    axes[1].set_title(b["title"] + ": paths in the plane", fontsize=10)
    if zoom:
        _roller_paths(axes[2], b, keys=("viscous",))
        axes[2].set_title("(b) the viscous robot at its own scale", fontsize=10)
    handles, labels = axes[1].get_legend_handles_labels()
    handles.append(axes[1].plot([], [], "o", color="w", mec="k", ms=7)[0])
    labels.append("end of a path")
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=8, frameon=False)
    fig.suptitle("Viscous two-link robot vs roller racer (Sec. 4.6)", fontsize=11)
    fig.tight_layout(rect=(0, 0.07, 1, 0.97))
    return fig


def plot_convergence(curves: pd.DataFrame, summary: pd.DataFrame) -> Figure:
    """Distance between penalty and exact roller trajectories over time, one line per nu and gait."""
    gaits_ = list(dict.fromkeys(summary.gait))
    fig, axes = plt.subplots(1, len(gaits_), figsize=(11, 4), squeeze=False)
    for ax, g in zip(axes[0], gaits_):
        for k, nu in enumerate(summary[summary.gait == g].nu):
            col = f"{g}_nu{nu:g}"
            ax.semilogy(curves.t, np.maximum(curves[col], 1e-16), color=f"C{k}", lw=1.4, label=rf"$\nu$ = {nu:g}")
        ax.axhline(1e-2, color="k", ls=":", lw=1, label="1e-2")
        ax.set_xlabel("t (s)")
        ax.set_ylabel(r"$|c_{pen} - c_{exact}| + L|\theta_{pen} - \theta_{exact}|$ (m)")
        ax.set_title(g.replace("_", "-"))
        ax.legend(loc="best", fontsize=7)
    fig.suptitle("Penalty roller racer (mu = 0, nu) against the exact no-slip model")
    fig.tight_layout()
    return fig


def plot_sensitivity(sens: pd.DataFrame) -> Figure:
    """Claims vs the logistic slope s, vs the locked duration, and per reading of Eq. 17."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    s = sens[sens.factor == "s"]
    ax = axes[0]
    for k, (q, label) in enumerate([("y_gait_net_y", r"y-gait $|y\Delta|$"), ("x_gait_net_x", r"x-gait $x\Delta$")]):
        d = s[s.quantity == q]
        if d.empty:
            continue
        ax.plot(d.value.astype(float), d.result, "o-", color=f"C{k}", label=label)
        if d.paper_value.notna().any():
            ax.axhline(d.paper_value.iloc[0], color=f"C{k}", ls="--", lw=1, label=f"paper {d.paper_value.iloc[0]:g}")
    ax.set_xlabel("logistic slope s (1/s)")
    ax.set_ylabel("net motion (m)")
    ax.set_title("(a) dependence on s (Eq. 17, logistic)")
    ax.legend(fontsize=7)
    lk = sens[sens.factor == "locked_duration"]
    ax = axes[1]
    for k, q in enumerate(("x_gait_net_y", "x_gait_net_theta")):
        d = lk[lk.quantity == q]
        ax.semilogy(
            d.value.astype(float),
            np.abs(d.result),
            "o-",
            color=f"C{k + 2}",
            label={"x_gait_net_y": r"x-gait $|y\Delta|$ (m)", "x_gait_net_theta": r"x-gait $|\theta\Delta|$ (rad)"}[q],
        )
    ax.axhline(5e-4, color="k", ls=":", lw=1, label="5e-4 (printed 0)")
    ax.axvline(10, color="0.5", ls="--", lw=1, label="paper: 10 s")
    ax.set_xlabel("locked duration (s)")
    ax.set_title("(b) x-gait residuals vs locked duration")
    ax.legend(fontsize=7)
    rd = sens[sens.factor == "sigmoid"]
    ax = axes[2]
    qs = ["y_gait_net_y", "x_gait_net_x", "x_gait_net_y", "x_gait_net_theta"]
    kinds = list(dict.fromkeys(rd.value))
    w = 0.8 / max(1, len(kinds))
    for k, kind in enumerate(kinds):
        vals = [rd[(rd.value == kind) & (rd.quantity == q)].result.iloc[0] for q in qs]
        ax.bar(np.arange(len(qs)) + k * w, vals, w, label=kind)
    ax.set_xticks(np.arange(len(qs)) + w * (len(kinds) - 1) / 2)
    ax.set_xticklabels([r"$|y\Delta|_y$", r"$x\Delta_x$", r"$y\Delta_x$", r"$\theta\Delta_x$"])
    ax.axhline(0, color="k", lw=0.5)
    ax.set_title("(c) reading of Eq. 17")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def cell_edges(centres, log: bool = False) -> np.ndarray:
    """Edges of the cells around sorted grid ``centres``: midpoints, extended by half a cell at each end.

    With ``log`` the midpoints are geometric, so a log-spaced axis (nu/mu) keeps every cell positive
    and equally tall on a log scale; ``shading="nearest"`` takes linear midpoints, which for a
    2-point grid such as (0.1, 10) puts the lower edge at -4.85 and cuts the lower row off.
    """
    v = np.log(np.asarray(centres, dtype=float)) if log else np.asarray(centres, dtype=float)
    if v.size == 1:
        e = np.array([v[0] - 0.5, v[0] + 0.5])
    else:
        mid = (v[:-1] + v[1:]) / 2
        e = np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])
    return np.exp(e) if log else e


def plot_sweep(
    df: pd.DataFrame, gait: str, boundary=None, paper_point: tuple | None = None, slope: float | None = None
) -> Figure:
    """Heatmaps of a sweep's net motion over (d/L, nu/mu); ``boundary`` = (dL, ratio, phi_allowable, B).

    ``paper_point`` = (d/L, nu/mu) of the paper's robot, starred.  Sized to be read at the report's width.
    A 3-D sweep (a ``slope`` column, config ``sweep_n_slope`` > 1) is drawn at the swept slope
    closest to ``slope`` (1/s; the run's own), named in the title.
    """
    at = ""
    if "slope" in df and df.slope.nunique() > 1:
        levels = np.unique(df.slope)
        pick = levels[np.argmin(np.abs(levels - slope))] if slope is not None else levels[len(levels) // 2]
        df = df[np.isclose(df.slope, pick)]
        at = f", at s = {pick:g} 1/s (of {len(levels)} swept)"
    qs = ["y"] if gait == "y_gait" else ["x", "y", "theta"]
    fig, axes = plt.subplots(1, len(qs), figsize=(6.4 if len(qs) == 1 else 12, 4.4), squeeze=False)
    dL, ratio = np.unique(df.dL), np.unique(df.ratio)
    names = {"x": r"net $x\Delta$ (m)", "y": r"net $y\Delta$ (m)", "theta": r"net $\theta\Delta$ (rad)"}
    for ax, q in zip(axes[0], qs):
        Z = df.pivot(index="ratio", columns="dL", values=q).loc[ratio, dL].to_numpy()
        lim = np.nanmax(np.abs(Z)) or 1.0
        edges = cell_edges(dL), cell_edges(ratio, log=True)
        pc = ax.pcolormesh(*edges, Z, cmap="RdBu_r", vmin=-lim, vmax=lim, shading="flat")
        fig.colorbar(pc, ax=ax, fraction=0.06, pad=0.02).set_label(names[q])
        if boundary is not None:
            bdL, bratio, allow, B = boundary
            ax.contour(bdL, bratio, allow, levels=[abs(B)], colors="k", linewidths=1.2)
            ax.plot([], [], "k-", label=r"derived $\Gamma_p$ changes sign at $\phi_1 = B$")
        if paper_point is not None:
            ax.plot(*paper_point, "*", color="gold", mec="k", ms=14, label="the paper's robot")
        if boundary is not None or paper_point is not None:
            ax.legend(loc="lower left", fontsize=7, framealpha=0.9)
        ax.set_yscale("log")
        ax.set_xlabel("pad position d / L")
        ax.set_ylabel(r"friction ratio $\nu / \mu$")
        ax.set_title(names[q].replace("net ", "") + at, fontsize=10)
    title = {"y_gait": "y-gait (Eq. 27), pads d1 = -d2", "x_gait": "x-gait (Eq. 30), pads d1 = d2"}
    fig.suptitle(f"{title[gait]}: net motion over {len(df)} grid points", fontsize=11)
    fig.tight_layout()
    return fig


# -------------------------------------------------------------------------------------
# figure_NN: gather the data from rule inputs, then plot
# -------------------------------------------------------------------------------------


def _read(path) -> pd.DataFrame:
    return read_csv(path)  # verified against its sidecar: a damaged file never reaches a figure


def figure_02(inputs: dict, values: dict) -> Figure:
    from paperrepro.setup import y_gait_from

    g = y_gait_from(values)
    t = np.linspace(0, g.duration, 3001)
    phi, dphi, ddphi = g(t)
    return plot_input(
        t, phi, dphi, ddphi, f"Allowable input (Eqs. 17-18, reading '{values['sigmoid']}', s = {values['slope']:g} 1/s)"
    )


def figure_03(inputs: dict, values: dict) -> Figure:
    return plot_forward_reverse(_read(inputs["fig3_forward"]), _read(inputs["fig3_reverse"]))


def figure_04(inputs: dict, values: dict) -> Figure:
    """Fig. 4 from :func:`paperrepro.studies.figure_data.fig04_data` (input ``derivation``)."""
    from paperrepro.studies.figure_data import fig04_data

    return plot_push_regions(**fig04_data(inputs, values))


def figure_05(inputs: dict, values: dict) -> Figure:
    """Fig. 5 from :func:`paperrepro.studies.figure_data.fig05_data` (inputs ``y_gait``, ``derivation``)."""
    from paperrepro.studies.figure_data import fig05_data

    return plot_y_gait_terms(**fig05_data(inputs, values))


def figure_06(inputs: dict, values: dict) -> Figure:
    from paperrepro.setup import y_gait_robot

    k, b = values["kappa"], values["active_end"]
    times = [0.0, b, k, k + b, 2 * k]
    return plot_snapshots(_read(inputs["y_gait"]), times, y_gait_robot(values), "Net motion along y (Fig. 6)")


def figure_07(inputs: dict, values: dict) -> Figure:
    """Fig. 7 from the MuJoCo y-gait run: frames over one cycle and the CoM over ``cycles`` (issue 17)."""
    from paperrepro.present.engine_frames import frame_times_y, plot_engine_frames
    from paperrepro.setup import y_gait_robot

    return plot_engine_frames(
        _read(inputs["mujoco_y_gait"]),
        _read(inputs["mujoco_y_gait_cycles"]),
        y_gait_robot(values),
        frame_times_y(values["active_end"], values["kappa"]),
        "y-gait (Eq. 27) in MuJoCo: shape changes over one cycle and the centre of mass over several (Fig. 7)",
    )


def figure_08(inputs: dict, values: dict) -> Figure:
    """Fig. 8 from :func:`paperrepro.studies.figure_data.fig08_data` (input ``derivation``)."""
    from paperrepro.studies.figure_data import fig08_data

    return plot_drift_terms(**fig08_data(inputs, values))


def figure_09(inputs: dict, values: dict) -> Figure:
    return plot_states(_read(inputs["x_gait"]), "x-gait (Eq. 30): degrees of freedom (Fig. 9)")


def figure_10(inputs: dict, values: dict) -> Figure:
    from paperrepro.setup import x_gait_from, x_gait_robot

    times = [float(t) for t in x_gait_from(values).breaks]
    return plot_frames_and_trace(
        _read(inputs["x_gait"]),
        None,
        x_gait_robot(values),
        times,
        "Net motion along x: the robot at the end of each section, CoM path so far (Fig. 10)",
        ncol=6,
    )


def figure_11(inputs: dict, values: dict) -> Figure:
    """Fig. 11 from the MuJoCo x-gait run: frames over one cycle and the CoM over ``cycles`` (issue 17)."""
    from paperrepro.present.engine_frames import frame_times_x, plot_engine_frames
    from paperrepro.setup import x_gait_from, x_gait_robot

    return plot_engine_frames(
        _read(inputs["mujoco_x_gait"]),
        _read(inputs["mujoco_x_gait_cycles"]),
        x_gait_robot(values),
        frame_times_x(x_gait_from(values).breaks),
        "x-gait (Eq. 30) in MuJoCo: shape changes over one cycle and the centre of mass over several (Fig. 11)",
    )


def figure_12(inputs: dict, values: dict) -> Figure:
    lab = f"roller racer, penalty (mu = {values['roller_mu']:g}, nu = {values['roller_nu']:g})"
    panels = {
        "a": {
            "viscous": _read(inputs["y_gait"]),
            "exact": _read(inputs["roller_exact_y_gait"]),
            "penalty": _read(inputs["roller_y_gait"]),
            "title": "(a) y-gait (Eq. 27)",
            "penalty_label": lab,
        },
        "b": {
            "viscous": _read(inputs["x_gait"]),
            "exact": _read(inputs["roller_exact_x_gait"]),
            "penalty": _read(inputs["roller_x_gait"]),
            "title": "(b) x-gait (Eq. 30)",
            "penalty_label": lab,
        },
    }
    return plot_roller_comparison(panels)


def _paper_point(values: dict) -> tuple | None:
    try:
        return (values["pad"] / values["half_length"], values["nu"] / values["mu"])
    except (KeyError, ZeroDivisionError, TypeError):
        return None


def figure_sweep_y_gait(inputs: dict, values: dict) -> Figure:
    """y-gait sweep with the Gamma_p boundary (:func:`paperrepro.studies.figure_data.sweep_boundary_data`)."""
    from paperrepro.studies.figure_data import sweep_boundary_data

    return plot_sweep(
        gait="y_gait",
        paper_point=_paper_point(values),
        slope=values.get("slope"),
        **sweep_boundary_data(inputs, values),
    )


def figure_sweep_x_gait(inputs: dict, values: dict) -> Figure:
    """x-gait sweep (input ``sweep``)."""
    return plot_sweep(_read(inputs["sweep"]), "x_gait", paper_point=_paper_point(values), slope=values.get("slope"))


def figure_sensitivity(inputs: dict, values: dict) -> Figure:
    return plot_sensitivity(_read(inputs["sensitivity"]))


def figure_roller_convergence(inputs: dict, values: dict) -> Figure:
    return plot_convergence(_read(inputs["curves"]), _read(inputs["convergence"]))


def figure_three_link(inputs: dict, values: dict) -> Figure:
    from paperrepro.setup import three_link_robot

    df = _read(inputs["three_link_y_gait"])
    k = values["kappa"]
    return plot_three_link(
        df, three_link_robot(values), [0.0, values["active_end"], k, k + values["active_end"], 2 * k]
    )


def figure_optimised(inputs: dict, values: dict) -> Figure:
    return plot_optimised(
        _read(inputs["x_gait"]),
        {"optimum per unit time": _read(inputs["time"]), "optimum per unit energy": _read(inputs["energy"])},
    )


def plot_engine_difference(pairs: dict) -> Figure:
    """MuJoCo minus our integration of Eq. (16) over each gait: ``|x|, |y|, |theta|`` differences, log scale.

    Parameters
    ----------
    pairs : dict
        Gait label -> ``(ours, mujoco)`` simulation tables (columns ``t, x, y, theta``).
    """
    fig, axes = plt.subplots(1, len(pairs), figsize=(11, 3.6), sharey=True, squeeze=False)
    for ax, (label, (ours, engine)) in zip(axes[0], pairs.items()):
        t = engine.t.to_numpy()
        for q, unit in (("x", "m"), ("y", "m"), ("theta", "rad")):
            diff = np.abs(engine[q].to_numpy() - np.interp(t, ours.t, ours[q]))
            ax.semilogy(t, np.maximum(diff, 1e-16), label=f"|{q} (MuJoCo) - {q} (ours)| ({unit})")
        ax.set(title=label, xlabel="t (s)")
    axes[0, 0].set_ylabel("difference")
    axes[0, 0].legend(fontsize=7, loc="lower right")
    fig.suptitle("Independent engine: MuJoCo (RK4) against our integration of the derived equations")
    fig.tight_layout()
    return fig


def figure_engine_difference(inputs: dict, values: dict) -> Figure:
    """The MuJoCo runs against ours over time (the engine check of ``analyse/engine_check.csv`` at every sample)."""
    return plot_engine_difference(
        {
            "y-gait (Eq. 27)": (_read(inputs["y_gait"]), _read(inputs["mujoco_y_gait"])),
            "x-gait (Eq. 30)": (_read(inputs["x_gait"]), _read(inputs["mujoco_x_gait"])),
        }
    )


def plot_speedups(bench: pd.DataFrame) -> Figure:
    """Benchmarks: speedup of our engine over each baseline (log scale), fair and naive baselines coloured apart.

    ``bench`` has columns ``case``, ``speedup`` and ``notes`` (``benchmarks/benchmarks.csv``).
    """
    b = bench.dropna(subset=["speedup"])
    naive = ["naive" in str(n) for n in b.notes]
    fig, ax = plt.subplots(figsize=(8, 0.4 * len(b) + 1.2))
    labels = [f"{c} ({'naive' if k else 'fair'})" for c, k in zip(b.case, naive)]
    ax.barh(labels, b.speedup, color=["C3" if k else "C0" for k in naive])
    ax.set_xscale("log")
    ax.set_xlabel("speedup (baseline time / our time)")
    ax.invert_yaxis()
    fig.tight_layout()
    return fig
