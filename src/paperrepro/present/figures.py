"""Figures 2-12 of the paper, re-made from pipeline outputs.

Plot functions (``plot_*``) take data (DataFrames, arrays) and return a
matplotlib :class:`~matplotlib.figure.Figure`; they compute nothing physical.
``figure_NN`` functions gather the data for paper figure NN from rule inputs
(via :mod:`paperrepro.studies.quantities`) and call the plot function: each figure rule
calls exactly one of them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from paperrepro.model.kinematics import pose
from paperrepro.model.robot import Robot
from paperrepro.studies.quantities import drift_along, drift_averages, gamma_p_functions, push_along, push_sign_boundary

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
    "FIGURES",
]

STYLE = {"figure.dpi": 110, "axes.grid": True, "grid.alpha": 0.3, "font.size": 9}


class _Pyplot:
    """``matplotlib.pyplot`` (Agg backend, :data:`STYLE`), imported on first use.

    The workflow imports this module at parse time for :data:`FIGURES` and
    :func:`figure_params` only; loading matplotlib there would cost every
    run (and every no-op rerun) half a second.
    """

    def __getattr__(self, name):
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot

        if not getattr(pyplot, "_paperrepro_styled", False):
            pyplot.rcParams.update(STYLE)
            pyplot._paperrepro_styled = True
        return getattr(pyplot, name)


plt = _Pyplot()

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
    ax.plot(p.joints[:, 0], p.joints[:, 1], "o", color="k", ms=4, alpha=alpha)
    ax.plot(p.pads[:, 0], p.pads[:, 1], "s", color="C3", ms=5, alpha=alpha)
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


def plot_frames_and_trace(
    df: pd.DataFrame, cycles: pd.DataFrame | None, robot: Robot, frame_times, title: str, ncol: int = 4
) -> Figure:
    """Figs. 7, 10 and 11: a grid of frames (robot and CoM path so far), then the CoM over many cycles.

    Figs. 7 and 11 replace the paper's Webots renderings; Fig. 10 passes ``cycles=None`` (no trace panel).
    """
    n = len(frame_times)
    nrow = int(np.ceil(n / ncol))
    extra = 0 if cycles is None else 1
    fig = plt.figure(figsize=(10, 2.3 * nrow + 3.2 * extra))
    gs = fig.add_gridspec(nrow + extra, ncol, height_ratios=[1] * nrow + [1.4] * extra)
    poses = [
        pose(r.x, r.y, r.theta, [r.phi], robot)
        for r in (df.iloc[int(np.argmin(np.abs(df.t - t)))] for t in frame_times)
    ]
    pts = np.concatenate([np.concatenate([p.ends.reshape(-1, 2), p.pads]) for p in poses])
    lo, hi = pts.min(0) - 0.2, pts.max(0) + 0.2
    for k, (t, p) in enumerate(zip(frame_times, poses)):
        ax = fig.add_subplot(gs[k // ncol, k % ncol])
        upto = df[df.t <= t + 1e-9]
        ax.plot(upto.x, upto.y, "-", color="0.5", lw=1)
        _draw_robot(ax, p)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:g} s", fontsize=8)
        ax.tick_params(labelsize=7)
    if cycles is None:
        fig.suptitle(title)
        fig.tight_layout()
        return fig
    ax = fig.add_subplot(gs[nrow, :])
    ax.plot(cycles.x, cycles.y, "-", lw=1.5)
    period = df.t.iloc[-1]
    ends = cycles[np.isclose(np.mod(cycles.t + 1e-9, period), 0, atol=1e-6)]
    ax.plot(ends.x, ends.y, "o", ms=5, label="end of each cycle")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"centre of mass over {int(round(cycles.t.iloc[-1] / period))} consecutive cycles")
    ax.legend(loc="best", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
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
    ax.legend(loc="best", fontsize=8, ncol=2)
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


def plot_roller_comparison(panels: dict, n_snap: int = 8) -> Figure:
    """Fig. 12: viscous robot (dashed) vs roller racer, exact (solid) and penalty (thin solid).

    ``panels`` maps ``"a"``/``"b"`` to dicts with DataFrames ``viscous``, ``exact``, ``penalty``
    and a ``title``.  Body-frame snapshots (first axis, arrows) are drawn along the exact path.
    """
    fig, axes = plt.subplots(1, 2, figsize=(11, 5))
    for ax, key in zip(axes, ("a", "b")):
        d = panels[key]
        ax.plot(d["viscous"].x, d["viscous"].y, "--", color="C0", lw=2, label="viscous robot")
        ax.plot(d["exact"].x, d["exact"].y, "-", color="C3", lw=2, label="roller racer, exact (no slip)")
        ax.plot(
            d["penalty"].x, d["penalty"].y, "-", color="C2", lw=1, label=d.get("penalty_label", "roller racer, penalty")
        )
        ex = d["exact"]
        idx = np.linspace(0, len(ex) - 1, n_snap).astype(int)
        span = max(np.ptp(ex.x), np.ptp(ex.y), np.ptp(d["penalty"].x), np.ptp(d["penalty"].y), 1.0)
        u = 0.06 * span
        ax.quiver(
            ex.x.iloc[idx],
            ex.y.iloc[idx],
            u * np.cos(ex.theta.iloc[idx]),
            u * np.sin(ex.theta.iloc[idx]),
            angles="xy",
            scale_units="xy",
            scale=1,
            color="C3",
            width=0.004,
            label="body frame (exact)",
        )
        ax.plot(0, 0, "ko", ms=4)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(d["title"])
        ax.legend(loc="upper left", fontsize=7)
        vis = d["viscous"]
        if max(np.ptp(vis.x), np.ptp(vis.y)) < 0.05 * span:  # viscous path too small to see: inset at its scale
            ins = ax.inset_axes([0.62, 0.06, 0.34, 0.3])
            ins.plot(vis.x, vis.y, "--", color="C0", lw=1.5)
            ins.plot(0, 0, "ko", ms=3)
            ins.set_title("viscous robot (zoom)", fontsize=7)
            ins.tick_params(labelsize=6)
    fig.suptitle("Viscous two-link robot vs roller racer (Sec. 4.6)")
    fig.tight_layout()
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


def plot_sweep(df: pd.DataFrame, gait: str, boundary=None) -> Figure:
    """Heatmaps of a sweep's net motion over (d/L, nu/mu); ``boundary`` = (dL, ratio, phi_allowable, B)."""
    qs = ["y"] if gait == "y_gait" else ["x", "y", "theta"]
    fig, axes = plt.subplots(1, len(qs), figsize=(5.2 * len(qs) + 1, 4.3), squeeze=False)
    dL = np.unique(df.dL)
    ratio = np.unique(df.ratio)
    for ax, q in zip(axes[0], qs):
        Z = df.pivot(index="ratio", columns="dL", values=q).loc[ratio, dL].to_numpy()
        lim = np.nanmax(np.abs(Z)) or 1.0
        pc = ax.pcolormesh(dL, ratio, Z, cmap="RdBu_r", vmin=-lim, vmax=lim, shading="nearest")
        cb = fig.colorbar(pc, ax=ax)
        cb.set_label({"x": r"net $x\Delta$ (m)", "y": r"net $y\Delta$ (m)", "theta": r"net $\theta\Delta$ (rad)"}[q])
        if boundary is not None:
            bdL, bratio, allow, B = boundary
            ax.contour(bdL, bratio, allow, levels=[abs(B)], colors="k", linewidths=1.2)
            ax.plot([], [], "k-", label=r"derived $\Gamma_p$: sign change at $\phi_1 = B$ (Fig. 4)")
            ax.legend(loc="lower left", fontsize=7)
        ax.set_yscale("log")
        ax.set_xlabel("d / L")
        ax.set_ylabel(r"$\nu / \mu$")
    title = {"y_gait": "y-gait (Eq. 27), pads d1 = -d2", "x_gait": "x-gait (Eq. 30), pads d1 = d2"}
    fig.suptitle(f"{title[gait]}: net motion over {len(df)} grid points")
    fig.tight_layout()
    return fig


# -------------------------------------------------------------------------------------
# figure_NN: gather the data from rule inputs, then plot
# -------------------------------------------------------------------------------------


def _read(path) -> pd.DataFrame:
    return pd.read_csv(path)


def _model(path):
    from paperrepro.model.derivation import load_derivation
    from paperrepro.model.numeric import compile_model

    return compile_model(load_derivation(str(path)))


def figure_02(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.setup import y_gait_from

    g = y_gait_from(cfg)
    t = np.linspace(0, g.duration, 3001)
    phi, dphi, ddphi = g(t)
    return plot_input(
        t, phi, dphi, ddphi, f"Allowable input (Eqs. 17-18, reading '{cfg['sigmoid']}', s = {cfg['slope']:g} 1/s)"
    )


def figure_03(inputs: dict, cfg: dict) -> Figure:
    return plot_forward_reverse(_read(inputs["fig3_forward"]), _read(inputs["fig3_reverse"]))


def figure_04(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.model.derivation import load_derivation

    der = load_derivation(str(inputs["derivation"]))
    derived_fn, printed_fn = gamma_p_functions(der)
    dL = np.linspace(-2, 2, 161)
    ratio = np.logspace(-1, 1, 121)
    grids = [push_sign_boundary(f, dL, ratio) for f in (derived_fn, printed_fn)]
    ex = {"dL": -1 / 3, "ratio": 0.5}
    for key, f in (("derived", derived_fn), ("printed", printed_fn)):
        ex[key] = float(push_sign_boundary(f, np.array([ex["dL"]]), np.array([ex["ratio"]]))[0, 0])
    return plot_push_regions(dL, ratio, grids[0], grids[1], ex)


def figure_05(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.setup import y_gait_robot

    df = _read(inputs["y_gait"])
    model = _model(inputs["derivation"])
    robot = y_gait_robot(cfg)
    push = push_along(model, robot, df.phi.to_numpy())[:, 1, 0]
    drift = -drift_along(model, robot, df.phi.to_numpy())[:, 1, 1]
    return plot_y_gait_terms(df, push, drift)


def figure_06(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.setup import y_gait_robot

    k, b = cfg["kappa"], cfg["active_end"]
    times = [0.0, b, k, k + b, 2 * k]
    return plot_snapshots(_read(inputs["y_gait"]), times, y_gait_robot(cfg), "Net motion along y (Fig. 6)")


def figure_07(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.setup import y_gait_robot

    k, b = cfg["kappa"], cfg["active_end"]
    times = [0.0, b / 2, b, (b + k) / 2, k, k + b / 2, k + b, 2 * k]
    return plot_frames_and_trace(
        _read(inputs["y_gait"]),
        _read(inputs["y_gait_cycles"]),
        y_gait_robot(cfg),
        times,
        "y-gait: shape changes over one cycle and the centre of mass over several (Fig. 7)",
    )


def figure_08(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.setup import x_gait_robot

    model = _model(inputs["derivation"])
    robot = x_gait_robot(cfg)
    phis = np.linspace(-np.pi, np.pi, 721)
    diag = np.array([np.diag(m) for m in drift_along(model, robot, phis)])
    return plot_drift_terms(phis, diag, drift_averages(model, robot))


def figure_09(inputs: dict, cfg: dict) -> Figure:
    return plot_states(_read(inputs["x_gait"]), "x-gait (Eq. 30): degrees of freedom (Fig. 9)")


def figure_10(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.setup import x_gait_from, x_gait_robot

    times = [float(t) for t in x_gait_from(cfg).breaks]
    return plot_frames_and_trace(
        _read(inputs["x_gait"]),
        None,
        x_gait_robot(cfg),
        times,
        "Net motion along x: the robot at the end of each section, CoM path so far (Fig. 10)",
        ncol=6,
    )


def figure_11(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.setup import x_gait_from, x_gait_robot

    br = [float(t) for t in x_gait_from(cfg).breaks]
    return plot_frames_and_trace(
        _read(inputs["x_gait"]),
        _read(inputs["x_gait_cycles"]),
        x_gait_robot(cfg),
        br[::2],
        "x-gait: shape changes over one cycle and the centre of mass over several (Fig. 11)",
    )


def figure_12(inputs: dict, cfg: dict) -> Figure:
    lab = f"roller racer, penalty (mu = {cfg['roller_mu']:g}, nu = {cfg['roller_nu']:g})"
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


def _sweep_figure(gait: str):
    def make(inputs: dict, cfg: dict) -> Figure:
        from paperrepro.model.derivation import load_derivation

        df = _read(inputs["sweep"])
        boundary = None
        if gait == "y_gait":
            derived_fn, _ = gamma_p_functions(load_derivation(str(inputs["derivation"])))
            bdL = np.linspace(df.dL.min(), df.dL.max(), 161)
            bratio = np.logspace(np.log10(df.ratio.min()), np.log10(df.ratio.max()), 121)
            boundary = (bdL, bratio, push_sign_boundary(derived_fn, bdL, bratio), cfg["phi_to"] - cfg["phi_from"])
        return plot_sweep(df, gait, boundary)

    return make


def figure_sensitivity(inputs: dict, cfg: dict) -> Figure:
    return plot_sensitivity(_read(inputs["sensitivity"]))


def figure_roller_convergence(inputs: dict, cfg: dict) -> Figure:
    return plot_convergence(_read(inputs["curves"]), _read(inputs["convergence"]))


def figure_three_link(inputs: dict, cfg: dict) -> Figure:
    from paperrepro.studies.three_link import three_link_robot

    df = _read(inputs["three_link_y_gait"])
    k = cfg["kappa"]
    return plot_three_link(df, three_link_robot(cfg), [0.0, cfg["active_end"], k, k + cfg["active_end"], 2 * k])


def figure_optimised(inputs: dict, cfg: dict) -> Figure:
    return plot_optimised(
        _read(inputs["x_gait"]),
        {"optimum per unit time": _read(inputs["time"]), "optimum per unit energy": _read(inputs["energy"])},
    )


FIGURES = {
    "02": (figure_02, ()),
    "03": (figure_03, ("fig3_forward", "fig3_reverse")),
    "04": (figure_04, ("derivation",)),
    "05": (figure_05, ("y_gait", "derivation")),
    "06": (figure_06, ("y_gait",)),
    "07": (figure_07, ("y_gait", "y_gait_cycles")),
    "08": (figure_08, ("derivation",)),
    "09": (figure_09, ("x_gait",)),
    "10": (figure_10, ("x_gait",)),
    "11": (figure_11, ("x_gait", "x_gait_cycles")),
    "12": (
        figure_12,
        ("y_gait", "x_gait", "roller_y_gait", "roller_x_gait", "roller_exact_y_gait", "roller_exact_x_gait"),
    ),
    "roller_convergence": (figure_roller_convergence, ("convergence", "curves")),
    "sensitivity": (figure_sensitivity, ("sensitivity",)),
    "sweep_y_gait": (_sweep_figure("y_gait"), ("sweep", "derivation")),
    "sweep_x_gait": (_sweep_figure("x_gait"), ("sweep", "derivation")),
    "three_link": (figure_three_link, ("three_link_y_gait",)),
    "optimised_x_gait": (figure_optimised, ("x_gait", "time", "energy")),
}
"""Figure number -> (function, named inputs it reads)."""


def make_figure(number: str, inputs: dict, cfg: dict) -> Figure:
    """Build paper figure ``number`` ("02" ... "12") from named rule inputs."""
    if number not in FIGURES:
        raise KeyError(f"unknown figure {number!r}; known: {', '.join(FIGURES)}")
    return FIGURES[number][0](inputs, cfg)


ROBOT_KEYS = ("mass", "inertia", "half_length", "mu", "nu", "pad")
STEP_KEYS = ("sigmoid", "slope", "active_start", "active_end", "phi_from", "phi_to", "kappa")
_FIG_PARAMS = {
    "02": STEP_KEYS,
    "05": ROBOT_KEYS,
    "06": ROBOT_KEYS + ("active_end", "kappa"),
    "07": ROBOT_KEYS + ("active_end", "kappa"),
    "08": ROBOT_KEYS,
    "10": ROBOT_KEYS + STEP_KEYS + ("x_period",),
    "11": ROBOT_KEYS + STEP_KEYS + ("x_period",),
    "12": ("roller_mu", "roller_nu"),
    "three_link": ROBOT_KEYS + ("active_end", "kappa"),
}
"""Config keys each figure uses beyond its input files (so a change reruns exactly those figures)."""


def figure_params(number: str, cfg: dict) -> dict:
    """The configuration values figure ``number`` depends on (for the rule's ``params:``)."""
    return {k: cfg[k] for k in _FIG_PARAMS.get(number, ())}
