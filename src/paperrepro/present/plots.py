"""The figures' drawings of time series, coefficients and maps: data in, a matplotlib Figure out.

Nothing here reads a file or computes physics; :mod:`paperrepro.present.figures` gathers each
figure's data from the rule's inputs and calls one of these (the robot drawn in the plane is
:mod:`paperrepro.present.robot_plots`).  Figures are :class:`~matplotlib.figure.Figure` objects
made without :mod:`matplotlib.pyplot` (no backend, no figure registry), each drawn under
:data:`STYLE` by :func:`styled`, so importing this module changes no global matplotlib setting.
"""

from __future__ import annotations

import functools

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

__all__ = [
    "STYLE",
    "styled",
    "plot_input",
    "plot_forward_reverse",
    "plot_push_regions",
    "plot_y_gait_terms",
    "plot_optimised",
    "plot_drift_terms",
    "plot_states",
    "plot_roller_comparison",
    "plot_convergence",
    "plot_sensitivity",
    "cell_edges",
    "plot_sweep",
    "plot_engine_difference",
]

STYLE = {"figure.dpi": 110, "axes.grid": True, "grid.alpha": 0.3, "font.size": 9}
"""matplotlib settings every figure of the report is drawn with (:func:`styled`)."""


def styled(plot):
    """``plot`` run under :data:`STYLE` (``matplotlib.rc_context``): the settings apply to its figure only."""

    @functools.wraps(plot)
    def drawn(*args, **kwargs):
        with matplotlib.rc_context(STYLE):
            return plot(*args, **kwargs)

    return drawn


UNITS = {"x": "x (m)", "y": "y (m)", "theta": r"$\theta$ (rad)", "phi": r"$\phi_1$ (rad)"}


@styled
def plot_input(t: np.ndarray, phi: np.ndarray, dphi: np.ndarray, ddphi: np.ndarray, title: str) -> Figure:
    """Fig. 2: an allowable input with its first and second derivatives."""
    fig = Figure(figsize=(6.5, 5.5))
    axes = fig.subplots(3, 1, sharex=True)
    for ax, v, lab in zip(
        axes, (phi, dphi, ddphi), (r"$\phi_1$ (rad)", r"$\dot\phi_1$ (rad/s)", r"$\ddot\phi_1$ (rad/s$^2$)")
    ):
        ax.plot(t, v, lw=1.4)
        ax.set_ylabel(lab)
    axes[-1].set_xlabel("t (s)")
    axes[0].set_title(title)
    fig.tight_layout()
    return fig


@styled
def plot_forward_reverse(fwd: pd.DataFrame, rev: pd.DataFrame) -> Figure:
    """Fig. 3: phi, x, y, theta for an input (solid) and its reverse (dashed)."""
    fig = Figure(figsize=(8, 5.5))
    axes = fig.subplots(2, 2, sharex=True)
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


@styled
def plot_push_regions(dL, ratio, derived, printed, example: dict) -> Figure:
    """Fig. 4: phi_allowable over (d/L, nu/mu) for the derived and the printed Gamma_p."""
    fig = Figure(figsize=(10, 4.2))
    axes = fig.subplots(1, 2, sharey=True)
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


@styled
def plot_y_gait_terms(df: pd.DataFrame, push: np.ndarray, drift: np.ndarray) -> Figure:
    """Fig. 5: y, phi, the push term Gamma_p and the drift term Gamma_d along the y-gait."""
    fig = Figure(figsize=(8, 4.5))
    ax = fig.subplots()
    ax.plot(df.t, df.y, "-", lw=1.8, label="y (m)")
    ax.plot(df.t, df.phi, "-.", lw=1.4, label=r"$\phi_1$ (rad)")
    ax.plot(df.t, push, "--", lw=1.2, label=r"push $\Gamma_p(\phi_1)$ (m/rad/s)")
    ax.plot(df.t, drift, ":", lw=1.6, label=r"drift $\Gamma_d(\phi_1)$ (1/s)")
    ax.set_xlabel("t (s)")
    ax.set_title("y-gait (Eq. 27): motion, input, push and drift terms")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return fig


@styled
def plot_optimised(paper: pd.DataFrame, optima: dict) -> Figure:
    """The paper's x-gait beside the optimised ones: input phi(t) and centre-of-mass path."""
    fig = Figure(figsize=(11, 4.2))
    axes = fig.subplots(1, 2)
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


@styled
def plot_drift_terms(phis: np.ndarray, diag: np.ndarray, averages: dict) -> Figure:
    """Fig. 8: the diagonal drift terms over |phi| <= pi with their averages."""
    fig = Figure(figsize=(7.5, 4.2))
    ax = fig.subplots()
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


@styled
def plot_states(df: pd.DataFrame, title: str) -> Figure:
    """Fig. 9: phi, x, y, theta along a gait."""
    fig = Figure(figsize=(8, 4.5))
    ax = fig.subplots()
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


@styled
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
    fig = Figure(figsize=(12, 4.6))
    axes = fig.subplots(1, len(ratios), gridspec_kw={"width_ratios": ratios})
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


@styled
def plot_convergence(curves: pd.DataFrame, summary: pd.DataFrame) -> Figure:
    """Distance between penalty and exact roller trajectories over time, one line per nu and gait."""
    gaits_ = list(dict.fromkeys(summary.gait))
    fig = Figure(figsize=(11, 4))
    axes = fig.subplots(1, len(gaits_), squeeze=False)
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


@styled
def plot_sensitivity(sens: pd.DataFrame) -> Figure:
    """Claims vs the logistic slope s, vs the locked duration, and per reading of Eq. 17."""
    fig = Figure(figsize=(13, 4))
    axes = fig.subplots(1, 3)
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


@styled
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
    fig = Figure(figsize=(6.4 if len(qs) == 1 else 12, 4.4))
    axes = fig.subplots(1, len(qs), squeeze=False)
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


@styled
def plot_engine_difference(pairs: dict) -> Figure:
    """MuJoCo minus our integration of Eq. (16) over each gait: ``|x|, |y|, |theta|`` differences, log scale.

    Parameters
    ----------
    pairs : dict
        Gait label -> ``(ours, mujoco)`` simulation tables (columns ``t, x, y, theta``).
    """
    fig = Figure(figsize=(11, 3.6))
    axes = fig.subplots(1, len(pairs), sharey=True, squeeze=False)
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
