"""The robustness study in figures and in the report: paths in one world, misses over all worlds, the section.

Every number in :func:`robustness_sentences` is read from ``analyse/robustness_modes.csv`` and
``analyse/robustness_findings.csv`` (:mod:`paperrepro.studies.robustness`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from . import tables
from .page import image

__all__ = ["MODE_STYLE", "plot_paths", "plot_misses", "robustness_sentences", "robustness_context"]

MODE_STYLE = {
    "open": ("tab:red", "open loop"),
    "replan": ("tab:orange", "replan"),
    "replan+estimate": ("tab:blue", "replan + estimate"),
}


def plot_paths(inputs: pd.DataFrame, summary: pd.DataFrame, seed: int | None = None, target: int = 0):
    """The three modes' true paths (pose after each segment) in one world (default the first seed) to target ``target``."""
    import matplotlib.pyplot as plt

    rows = inputs[inputs.target == target]
    seed = int(rows.seed.min()) if seed is None else int(seed)
    rows = rows[rows.seed == seed]
    tgt = summary[(summary.target == target)].iloc[0]
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    for mode, (color, label) in MODE_STYLE.items():
        r = rows[rows["mode"] == mode].sort_values("segment")
        if not len(r):
            continue
        x = np.concatenate([[0.0], r.x_true.to_numpy()])
        y = np.concatenate([[0.0], r.y_true.to_numpy()])
        ok = np.isfinite(x) & np.isfinite(y)
        ax.plot(x[ok], y[ok], "-o", ms=2.5, lw=1.0, color=color, label=f"{label} ({len(r)} segments)")
        ax.plot(x[ok][-1], y[ok][-1], "s", ms=6, color=color)
    ax.plot(tgt.target_x, tgt.target_y, "k*", ms=12, label="target")
    ax.plot(0, 0, "ko", ms=4)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"World {seed}: centre of mass at rest after each segment")
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    return fig


def plot_misses(summary: pd.DataFrame):
    """Final position and heading misses of every world, per target and mode (log scale), with the 1 cm / 0.02 rad bounds."""
    import matplotlib.pyplot as plt

    from paperrepro.studies.robustness import ACCEPT  # the study and scipy.optimize (~0.3 s): only for its figure

    fig, axes = plt.subplots(1, 2, figsize=(9.6, 4.0))
    targets = sorted(summary.target.unique())
    for ax, col, bound, unit in zip(axes, ("miss_position", "miss_angle"), ACCEPT, ("m", "rad")):
        for j, (mode, (color, label)) in enumerate(MODE_STYLE.items()):
            for i, k in enumerate(targets):
                v = summary[(summary.target == k) & (summary["mode"] == mode)][col].to_numpy()
                xs = i + (j - 1) * 0.25 + np.linspace(-0.06, 0.06, len(v)) if len(v) else []
                ax.plot(xs, np.maximum(v, 1e-6), "o", ms=3, color=color, alpha=0.8, label=label if i == 0 else None)
        ax.axhline(bound, color="k", lw=0.8, ls="--")
        ax.set_yscale("log")
        ax.set_xticks(range(len(targets)))
        labels = []
        for k in targets:
            t = summary[summary.target == k].iloc[0]
            labels.append(f"({t.target_x:g}, {t.target_y:g}, {t.target_theta:.2f})")
        ax.set_xticklabels(labels, fontsize=8)
        ax.set_ylabel(f"final {col.split('_')[1]} miss ({unit})")
    axes[0].legend(fontsize=8)
    fig.suptitle("Final misses over all worlds (dashed: 1 cm, 0.02 rad)")
    fig.tight_layout()
    return fig


def _pct(v: float) -> str:
    return f"{100 * v:.0f} %"


def robustness_sentences(modes: pd.DataFrame, findings: pd.DataFrame) -> list[str]:
    """The study in words, every number from its tables."""
    f = findings.set_index("finding")
    main = modes[modes.target == modes.target.min()]
    m = main.set_index("mode")
    t = main.iloc[0]
    where = f"({t.target_x:g} m, {t.target_y:g} m, {t.target_theta:.4g} rad)"
    out = [
        f"In {int(m.loc['open', 'worlds'])} worlds drawn around the planner's parameters, the plan to {where} played "
        f"open loop misses by a median {m.loc['open', 'miss_position_median']:.3g} m and "
        f"{m.loc['open', 'miss_angle_median']:.3g} rad (largest {m.loc['open', 'miss_position_max']:.3g} m); "
        f"{_pct(m.loc['open', 'within'])} of the worlds end within 1 cm and 0.02 rad.",
        f"Measuring the pose after every segment and replanning with the planner's model ends within 1 cm and "
        f"0.02 rad in {_pct(m.loc['replan', 'within'])} of them (median miss {m.loc['replan', 'miss_position_median']:.3g} m, "
        f"median {m.loc['replan', 'segments_median']:.0f} segments, {int(m.loc['replan', 'refused'])} refused).",
        f"Replanning on the parameters estimated from the observed segments ends within 1 cm and 0.02 rad in "
        f"{_pct(m.loc['replan+estimate', 'within'])} of them (median miss {m.loc['replan+estimate', 'miss_position_median']:.3g} m "
        f"and {m.loc['replan+estimate', 'miss_angle_median']:.3g} rad, median {m.loc['replan+estimate', 'segments_median']:.0f} "
        f"segments, {m.loc['replan+estimate', 'input_time_median']:.0f} s of input); the bound set was 95 %: "
        f"{'met' if bool(f.loc['estimate_within', 'holds']) else 'not met'}.",
        f"A replan takes a median {f.loc['replan_time_median', 'value']:.3g} s of CPU (estimation included; bound 2 s: "
        f"{'met' if bool(f.loc['replan_time_median', 'holds']) else 'not met'}).",
    ]
    for k in sorted(modes.target.unique())[1:]:
        r = modes[modes.target == k].set_index("mode")
        tk = r.iloc[0]
        out.append(
            f"To ({tk.target_x:g} m, {tk.target_y:g} m, {tk.target_theta:.4g} rad), over {int(r.loc['open', 'worlds'])} worlds: "
            f"within 1 cm and 0.02 rad in {_pct(r.loc['open', 'within'])} (open loop), {_pct(r.loc['replan', 'within'])} "
            f"(replan) and {_pct(r.loc['replan+estimate', 'within'])} (replan + estimate) of them."
        )
    return out


def robustness_context(paths: dict) -> dict | None:
    """The report's robustness section (sentences, tables, figures), or ``None`` when the study has not been run."""
    from markupsafe import Markup

    need = ("robustness_modes", "robustness_findings")
    if not all(k in paths and Path(paths[k]).is_file() for k in need):
        return None
    modes, findings = pd.read_csv(paths["robustness_modes"]), pd.read_csv(paths["robustness_findings"])
    figs = [
        image(Path(paths[k]).read_bytes())
        for k in ("robustness_paths", "robustness_misses")
        if k in paths and Path(paths[k]).is_file()
    ]
    return {
        "sentences": robustness_sentences(modes, findings),
        "modes": Markup(tables.table_html(modes, title="Robustness: per target and mode", collapse_after=0)),
        "findings": Markup(tables.table_html(findings, title="Robustness: findings", collapse_after=0)),
        "figures": figs,
    }
