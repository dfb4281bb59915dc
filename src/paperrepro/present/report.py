"""The HTML report of a run: one self-contained offline file, written for a reader of the paper.

Every number shown is read from a results file (``claims.csv``, ``causes.csv``,
``erratum.csv``, ``symmetry.csv``, the simulations, the benchmark files);
the page (``templates/report.html.j2``) opens with a verdict per group of
claims and the divergences with their causes, then the claims by paper
section, the erratum typeset as MathML, every figure beside the paper's
caption, animations of both gaits, the comparison with the paper run (for an
override run) and the provenance.  Figures are embedded as base64 PNG and
the only script is the animations' own, inline: nothing is loaded from the
network.
"""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd
from markupsafe import Markup

from paperrepro.catalogue.figures import FIGURES as CATALOGUE
from paperrepro.paths import run_paths

from . import tables
from .animation import ANIMATION_CSS, ANIMATION_SCRIPT
from .captions import FIGURES, SECTIONS, FigureInfo
from .claims_view import claim_groups, claims_by_id, divergences, figure_verdict, top_summary, verdict_groups
from .compare import comparison_context
from .erratum_view import erratum_context
from .gait_animations import animations
from .page import figure_image, image, render, write_text
from .provenance import environment_status, provenance
from .robustness_view import robustness_context
from .style import CSS
from .terms_view import terms_html
from .turning_tables import turning_tables

__all__ = ["CSS", "build_report", "engine_sentence", "write_report"]


def _image(path) -> dict:
    return image(Path(path).read_bytes())


def _figures(paths: dict, claims: pd.DataFrame) -> dict:
    """Section id -> figures present in ``paths``, each with its caption and the verdict of its claims."""
    by_id = claims_by_id(claims)
    out: dict = {}
    for info in FIGURES + _catalogued_only(paths):
        if info.key not in paths:
            continue
        supported = _supported_claims(info, claims)
        out.setdefault(info.section, []).append(
            {
                "info": info,
                "image": _image(paths[info.key]) | ({"wide": True} if info.wide else {}),
                "verdict": figure_verdict(supported, by_id),
                "claims": [by_id[c] for c in supported],
            }
        )
    return out


def _catalogued_only(paths: dict, root: Path | None = None) -> list[FigureInfo]:
    """Figures of the catalogue with no entry in :mod:`~paperrepro.present.captions`: shown with their caption file.

    So adding a figure takes a plot function, a catalogue entry and a caption; an entry in
    ``captions`` (the paper's caption, what to look for, its claims) is optional.
    """
    known = {info.key for info in FIGURES}
    out = []
    for name, fig in CATALOGUE.items():
        if fig.report_key in known or fig.report_key not in paths:
            continue
        caption = Path(root or Path.cwd()) / "workflow" / "report" / fig.caption
        text = caption.read_text(encoding="utf-8").replace("\\", "") if caption.exists() else ""
        out.append(FigureInfo(fig.report_key, name.replace("_", " "), "", " ".join(text.split()), "", (), fig.section))
    return out


def _supported_claims(info, claims: pd.DataFrame) -> list[str]:
    ids = [c for c in info.claims if c in set(claims.claim_id)]
    if info.label.startswith("Fig. "):
        pattern = re.compile(rf"\bFigs?\. {int(info.label.split()[1])}(?![0-9])")
        ids += [c for c, s in zip(claims.claim_id, claims.section.astype(str)) if pattern.search(s) and c not in ids]
    return ids


def _read(paths: dict, key: str) -> pd.DataFrame | None:
    return pd.read_csv(paths[key]) if key in paths and Path(paths[key]).exists() else None


def _beyond_tables(paths: dict, claims: pd.DataFrame) -> dict:
    """Tables of the roller, sensitivity, three-link, optimisation and benchmark sections (HTML)."""
    t = {}
    specs = {
        "roller_summary": ("Roller racer: end positions and rest", 14),
        "convergence": ("Penalty model vs exact model: convergence in ν", 14),
        "sensitivity": ("Sensitivity of the claims (every factor and value)", 0),
        "three_link_summary": ("Three links: summary", 14),
        "three_link_pads": ("Three links: pad conditions (sympy)", 14),
        "three_link_symmetry": ("Three links: Proposition 1, every sign choice", 0),
        "optimisation": ("Optimised x-gaits beside the paper's", 14),
        "benchmarks": ("Benchmarks (snakemake benchmarks)", 14),
    }
    for key, (title, collapse) in specs.items():
        df = _read(paths, key)
        if df is not None:
            t[key] = Markup(tables.table_html(df, title=title, collapse_after=collapse, flag_columns=tables.FLAGS))

    return t | turning_tables(paths, claims)


def engine_sentence(check: pd.DataFrame) -> str:
    """One sentence from ``analyse/engine_check.csv``: how far MuJoCo ends from our integration, and the order.

    The agreement is the largest ``|diff_fine|`` of the final ``x, y, theta`` per gait; the order is the range of
    the observed orders of those rows (RK4's is 4).
    """
    pose = check[check.quantity.isin(("x", "y", "theta"))]
    if pose.empty:
        return ""
    h_c, h_f = float(pose.h_coarse.iloc[0]), float(pose.h_fine.iloc[0])
    each = [
        f"the {g.replace('_', '-')} (t = {rows.t.iloc[0]:g} s) within {rows.diff_fine.abs().max():.1e}"
        for g, rows in pose.groupby("gait", sort=False)
    ]
    ends = ", ".join(each[:-1]) + (" and " if len(each) > 1 else "") + each[-1]
    orders = pose.order.dropna()
    how = f"observed order {orders.min():.2f} to {orders.max():.2f} (RK4: 4)" if len(orders) else "no measurable order"
    shrink = "shrink" if (pose.diff_fine.abs() <= pose.diff_coarse.abs()).all() else "do not all shrink"
    return (
        f"MuJoCo (RK4, h = {h_f:g} s) ends {ends} m or rad of our integration of the derived Eq. 16; from "
        f"h = {h_c:g} s to {h_f:g} s the differences {shrink}, at {how}."
    )


def _engine_context(paths: dict) -> dict | None:
    check = _read(paths, "engine_check")
    if check is None:
        return None
    return {
        "sentence": engine_sentence(check),
        "table": Markup(tables.table_html(check, title="Engine check: our solution vs MuJoCo", collapse_after=0)),
    }


def _differing(cfg: dict, defaults: dict) -> dict:
    """Config key -> ``(value, paper value)`` for the keys the run changes."""
    return {k: (cfg.get(k), v) for k, v in defaults.items() if k in cfg and cfg.get(k) != v}


def _config_context(cfg: dict, defaults: dict) -> dict:
    diffs = _differing(cfg, defaults)
    rows = pd.DataFrame(
        [
            {"key": k, "value": cfg.get(k), "paper": defaults.get(k, ""), "differs": "yes" if k in diffs else ""}
            for k in cfg
        ]
    )
    return {
        "diffs": diffs,
        "table": Markup(tables.table_html(rows, title="Every configuration value", collapse_after=0)),
    }


def _typeset_quantities(sym: pd.DataFrame) -> pd.DataFrame:
    """Prop. 1's residual names with the reversed input written as the paper does (r_bar -> r̄, theta -> θ)."""
    if "quantity" not in sym:
        return sym
    q = sym.quantity.fillna("").astype(str)
    return sym.assign(quantity=q.str.replace("r_bar", "r\u0304", regex=False).str.replace("theta", "θ", regex=False))


def build_report(paths: dict, cfg: dict, defaults: dict, bench_files: list, root: Path | None = None, **extra) -> str:
    """Compose the report HTML.

    Parameters
    ----------
    paths : dict
        Named input files: ``claims``, ``symmetry``, ``erratum``, ``terms`` (CSV), optional ``causes``
        (``analyse/causes.csv``), figure PNGs keyed as in :data:`~paperrepro.present.captions.FIGURES`
        (``fig02`` ... ``fig12``, ``fig_convergence``, ``fig_sweep_y_gait``, ...), optional tables
        (``roller_summary``, ``convergence``, ``sensitivity``, ``three_link_*``, ``optimisation``,
        ``engine_check``, ``benchmarks``) and the simulations ``y_gait``, ``x_gait`` (and ``*_cycles``) for the animations.
    cfg, defaults : dict
        The run's validated configuration and the paper's values.
    bench_files : list
        Benchmark files of the run's jobs (``logs/<run>/bench/*.tsv``).
    root : Path, optional
        Project root: git commit, and ``results/paper`` for the comparison of an override run.
    **extra
        ``command`` (the run's command line), ``cores``, ``paper_run`` (results folder of the
        paper run to compare with; default ``<root>/results/paper``).

    Returns
    -------
    str
        The complete HTML document.
    """
    root = Path(root or Path.cwd())
    claims = tables.normalise_claims(pd.read_csv(paths["claims"]))
    causes = _read(paths, "causes")
    err = pd.read_csv(paths["erratum"])
    erratum = erratum_context(err, _read(paths, "erratum_typeset"))
    paper_run = Path(extra.get("paper_run") or run_paths("paper", root).results)
    context = {
        "run": cfg["run"],
        "verdicts": verdict_groups(claims, err),
        "top": top_summary(claims, causes, err, _differing(cfg, defaults)),
        "divergences": divergences(claims, causes, err),
        "groups": claim_groups(claims),
        "erratum": erratum,
        "figures": _figures(paths, claims),
        "sections": SECTIONS,
        "animations": animations(paths, cfg),
        "table1": Markup(tables.table1_html(pd.read_csv(paths["symmetry"]))),
        "prop1_residuals": Markup(tables.prop1_residuals_html(_typeset_quantities(pd.read_csv(paths["symmetry"])))),
        "choices": Markup(tables.choices_html(pd.read_csv(paths["symmetry"]))),
        "terms": Markup(terms_html(pd.read_csv(paths["terms"]), _read(paths, "terms_typeset"))),
        "beyond": _beyond_tables(paths, claims),
        "engine": _engine_context(paths),
        "robustness": robustness_context(paths),
        "config": _config_context(cfg, defaults),
        "sigmoid": cfg.get("sigmoid", ""),
        "comparison": comparison_context(cfg, claims, paths, paper_run) if cfg["run"] != "paper" else None,
        "prov": provenance(bench_files, root, extra.get("command"), extra.get("cores"), files=paths.values()),
        "environment": environment_status(_read(paths, "environment")),
        "prov_table": None,
        "speedups": None,
        "scaling": None,
        "css": Markup(CSS + ANIMATION_CSS),
        "script": Markup(ANIMATION_SCRIPT),
    }
    bench, scaling = _read(paths, "benchmarks"), _read(paths, "scaling")
    if bench is not None or scaling is not None:
        # matplotlib (~0.4 s CPU) only for a run with benchmark tables: a reproduce has none
        from .bench_plots import plot_scaling, plot_speedups
    if bench is not None and {"case", "speedup", "notes"} <= set(bench.columns) and bench.speedup.notna().any():
        context["speedups"] = figure_image(plot_speedups(bench))
    if scaling is not None:
        context["scaling"] = figure_image(plot_scaling(scaling))
    context["prov_table"] = Markup(
        tables.table_html(context["prov"]["times"], title="Time per job", collapse_after=0, numbers="{:.2f}")
    )
    return render("report.html.j2", **context)


def write_report(paths: dict, cfg: dict, defaults: dict, bench_files: list, out: str | Path, **extra) -> None:
    """Build the report and write it atomically to ``out`` (mode 0644)."""
    write_text(build_report(paths, cfg, defaults, bench_files, **extra), out)
