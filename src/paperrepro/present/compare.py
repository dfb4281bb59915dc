"""Two runs side by side: which parameters differ, their claims, their trajectories overlaid.

Used by the report of an override run (compared with ``results/paper``) and by
``paperrepro compare A B`` through :func:`write_comparison`, which writes the
same comparison as a small self-contained HTML page.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from markupsafe import Markup

from paperrepro.catalogue.claim_rules import verdicts
from paperrepro.io import read_csv

from .claims_view import VERDICT_LABEL
from .inline_math import symbols_html
from .page import figure_image, render, write_text
from .style import CSS
from .tables import fmt, normalise_claims

__all__ = [
    "OVERLAID",
    "run_config",
    "parameter_diffs",
    "claims_side_by_side",
    "plot_run_overlay",
    "comparison_context",
    "write_comparison",
]

OVERLAID = ("y_gait", "x_gait")
"""Experiments whose trajectories are overlaid."""

PAGE_CSS = (
    "table.cmp{table-layout:fixed}table.cmp th:nth-child(1){width:30%}table.cmp th:nth-child(2){width:16%}"
    "table.cmp td.num{white-space:normal;overflow-wrap:anywhere}"
)
"""The comparison page's table within the page's width (1,180 px of text at most): the four columns
share it, long values wrap instead of running off to the right."""

_POSE = ("t", "x", "y", "theta")  # the columns a comparison overlays; read through the verified reader


def run_config(run_dir: Path) -> dict:
    """A run's configuration as it recorded it (``analyse/run_config.yaml``); empty if missing."""
    path = Path(run_dir) / "analyse" / "run_config.yaml"
    return yaml.safe_load(path.read_text(encoding="utf-8")) or {} if path.exists() else {}


def parameter_diffs(a: dict, b: dict) -> list[dict]:
    """Keys of both configurations whose values differ (``run`` excluded), in ``a``'s order.

    A key that only one of them has (a renamed or added option) is not a difference in the
    parameters of the runs; :func:`unmatched_keys` lists those.
    """
    keys = [k for k in a if k in b and k != "run"]
    return [{"key": k, "a": a[k], "b": b[k]} for k in keys if a[k] != b[k]]


def unmatched_keys(a: dict, b: dict) -> list[str]:
    """Keys that only one of two configurations has."""
    return sorted(set(a) ^ set(b))


def _typeset(text: str) -> Markup:
    """A description or value with its plain symbol names typeset, as in the report (:func:`symbols_html`)."""
    return Markup(symbols_html(text))


def claims_side_by_side(a: pd.DataFrame, b: pd.DataFrame) -> list[dict]:
    """Per claim id (``a``'s order, then ``b``'s extra ones): paper value, each run's value and verdict.

    ``description``, ``paper``, ``a`` and ``b`` are HTML (the symbols typeset as in the report);
    ``changed``: the two runs differ in verdict or in value to 4 significant digits (as shown).
    """
    ia, ib = (c.assign(verdict=verdicts(c)).set_index("claim_id") for c in (a, b))
    rows = []
    for cid in dict.fromkeys([*a.claim_id, *b.claim_id]):
        ra = ia.loc[cid] if cid in ia.index else None
        rb = ib.loc[cid] if cid in ib.index else None
        ref = ra if ra is not None else rb
        va = fmt(ra.reproduced_value) if ra is not None else "—"
        vb = fmt(rb.reproduced_value) if rb is not None else "—"
        sa = ra.verdict if ra is not None else "none"
        sb = rb.verdict if rb is not None else "none"
        rows.append(
            {
                "id": cid,
                "description": _typeset(ref.description),
                "paper": _typeset(fmt(ref.paper_value)),
                "a": _typeset(va),
                "b": _typeset(vb),
                "sa": sa,
                "sb": sb,
                "la": VERDICT_LABEL.get(sa, "—"),
                "lb": VERDICT_LABEL.get(sb, "—"),
                "changed": va != vb or sa != sb,
            }
        )
    return rows


def plot_run_overlay(runs: dict):
    """Trajectories of two runs overlaid: CoM path and x, y, theta vs t, one row per gait.

    Parameters
    ----------
    runs : dict
        Label -> {experiment name -> simulation DataFrame (``t, x, y, theta``)}; the first
        label is drawn solid, the second dashed.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    gaits = [g for g in OVERLAID if all(g in r for r in runs.values())]
    fig, axes = plt.subplots(max(1, len(gaits)), 2, figsize=(10, 3.4 * max(1, len(gaits))), squeeze=False)
    styles = ["-", "--"]
    for row, g in zip(axes, gaits):
        for k, (label, sims) in enumerate(runs.items()):
            df = sims[g]
            row[0].plot(df.x, df.y, styles[k % 2], color=f"C{k}", lw=1.6, label=label)
            row[0].plot(df.x.iloc[-1], df.y.iloc[-1], "o", color=f"C{k}", ms=5)
            for j, (col, lab) in enumerate((("x", "x"), ("y", "y"), ("theta", "θ"))):
                row[1].plot(
                    df.t, df[col], styles[k % 2], color=f"C{j + 2}", lw=1.3, label=f"{lab} ({label})" if k < 2 else None
                )
        row[0].set_title(f"{g.replace('_', '-')}: centre of mass (dot: end)", fontsize=10)
        row[0].set_xlabel("x (m)")
        row[0].set_ylabel("y (m)")
        row[0].set_aspect("equal", adjustable="datalim")
        row[0].legend(fontsize=8, loc="best")
        row[1].set_title(f"{g.replace('_', '-')}: x (m), y (m), θ (rad) vs t", fontsize=10)
        row[1].set_xlabel("t (s)")
        row[1].legend(fontsize=7, ncol=2, loc="best")
        for ax in row:
            ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def _simulations(run_dir: Path) -> dict:
    sims = {}
    for g in OVERLAID:
        p = Path(run_dir) / "simulate" / f"{g}.csv"
        if p.exists():
            sims[g] = read_csv(p, columns=_POSE)[list(_POSE)]
    return sims


def _context(label_a: str, cfg_a: dict, claims_a: pd.DataFrame, sims_a: dict, label_b: str, run_b: Path) -> dict:
    claims_b = normalise_claims(read_csv(Path(run_b) / "analyse" / "claims.csv"))
    sims_b = _simulations(run_b)
    rows = claims_side_by_side(claims_b, claims_a)
    overlay = None
    if any(g in sims_a and g in sims_b for g in OVERLAID):
        overlay = figure_image(plot_run_overlay({label_b: sims_b, label_a: sims_a}))
    cfg_b = run_config(run_b)
    return {
        "available": True,
        "a": label_b,
        "b": label_a,
        "diffs": parameter_diffs(cfg_b, cfg_a),
        "unmatched": unmatched_keys(cfg_b, cfg_a),
        "rows": rows,
        "n_changed": sum(r["changed"] for r in rows),
        "overlay": overlay,
        "same_claims": int(np.sum([r["sa"] == r["sb"] for r in rows])),
    }


def comparison_context(cfg: dict, claims: pd.DataFrame, paths: dict, paper_run: Path) -> dict:
    """The report's comparison of this (override) run with the paper run at ``paper_run``."""
    paper_run = Path(paper_run)
    if not (paper_run / "analyse" / "claims.csv").exists():
        return {"available": False, "where": str(paper_run)}
    sims = {g: read_csv(paths[g], columns=_POSE)[list(_POSE)] for g in OVERLAID if g in paths}
    cfg_clean = {k: v for k, v in cfg.items() if not isinstance(v, dict | list)}
    return _context(f"this run ({cfg['run']})", cfg_clean, claims, sims, "paper run", paper_run)


def write_comparison(run_a: str | Path, run_b: str | Path, out: str | Path) -> Path:
    """Write the comparison of two runs' results folders as one self-contained HTML page.

    Parameters
    ----------
    run_a, run_b : path
        ``results/<run>`` folders (each with ``analyse/claims.csv``; ``analyse/run_config.yaml`` and
        ``simulate/{y,x}_gait.csv`` used where present). ``run_a`` is the reference (solid lines).
    out : path
        The HTML file to write (mode 0644).

    Returns
    -------
    Path
        ``out``.

    Raises
    ------
    FileNotFoundError
        If either folder has no ``analyse/claims.csv``.
    """
    run_a, run_b = Path(run_a), Path(run_b)
    for r in (run_a, run_b):
        if not (r / "analyse" / "claims.csv").exists():
            raise FileNotFoundError(
                f"{r / 'analyse' / 'claims.csv'} not found: is {r} a finished run's results folder?"
            )
    claims_b = normalise_claims(read_csv(run_b / "analyse" / "claims.csv"))
    ctx = _context(f"run {run_b.name}", run_config(run_b), claims_b, _simulations(run_b), f"run {run_a.name}", run_a)
    ctx["title"] = f"{run_a.name} vs {run_b.name}"  # in the command's order: compare A B
    write_text(render("compare.html.j2", comparison=ctx, css=Markup(CSS + PAGE_CSS)), out)
    return Path(out)
