"""The HTML report: one self-contained offline file per run.

Every number shown is read from a results file (claims.csv, symmetry.csv,
erratum.csv, simulations, benchmark files); figures are embedded as base64
PNG, so the file loads nothing from the network.
"""

from __future__ import annotations

import base64
import datetime as _dt
import html
import platform
import subprocess
from importlib import metadata
from pathlib import Path

import pandas as pd

__all__ = ["build_report", "FIGURE_CAPTIONS", "provenance"]

FIGURE_CAPTIONS = {
    "02": (
        "Fig. 2",
        "An allowable input (Eqs. 17-18) with its first and second derivatives.",
        "Compare the shape: locked, active, locked, active, locked; derivatives vanish at the interfaces "
        "(exactly for the quintic reading, to ~1e-5 for the logistic).",
    ),
    "03": (
        "Fig. 3",
        "Simulation for the input and its reverse (Sec. 4.3).",
        "x(r) = x(r̄) while y and θ change sign (Prop. 1).",
    ),
    "04": (
        "Fig. 4",
        "Same-signed regions of the push term Γ_p (Sec. 4.4.2), derived vs printed.",
        "The boundaries differ because the printed Γ_p (Eq. 26) differs from the derived one (see erratum).",
    ),
    "05": (
        "Fig. 5",
        "y, ϕ₁, the push term and the drift term along the y-gait (Eq. 27).",
        "The paper's net yΔ = 0.372; push term one-signed, drift term positive.",
    ),
    "06": (
        "Fig. 6",
        "Net motion along y: the robot at t = 0, 5, 15, 20, 30 s.",
        "The robot folds, drifts, unfolds; it ends straight, displaced along y only.",
    ),
    "07": (
        "Fig. 7",
        "In place of the Webots rendering: frames over one y-gait cycle and the centre of mass over "
        "several consecutive cycles, from our own simulation.",
        "Motion along y only, no x or θ (paper: 'without any motion along the other fiber variables').",
    ),
    "08": (
        "Fig. 8",
        "The diagonal drift terms for pads d₁ = d₂ with their averages over |ϕ| ≤ π (Sec. 4.5.2).",
        "The paper's averages 3.91, 0.75, 0.75.",
    ),
    "09": ("Fig. 9", "ϕ₁, x, y, θ along the x-gait (Eq. 30).", "The paper: xΔ = −0.452, yΔ = θΔ = 0 at 120 s."),
    "10": (
        "Fig. 10",
        "Net motion along x: the robot at the end of each section of the x-gait.",
        "Intermediate motion in y and θ, mostly undone at the end.",
    ),
    "11": (
        "Fig. 11",
        "In place of the Webots rendering: frames over one x-gait cycle and the centre of mass over "
        "several consecutive cycles.",
        "Overall motion along x with intermediate y and θ excursions; residual y per cycle accumulates.",
    ),
    "12": (
        "Fig. 12",
        "The viscous robot (dashed) vs the roller racer (solid) for (a) the y-gait and (b) the x-gait.",
        "Roller racer: no net motion for the y-gait, larger motion for the x-gait (Sec. 4.6).",
    ),
}

_CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Roboto,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;
color:#222;line-height:1.45}
h1{font-size:1.6em}h2{border-bottom:2px solid #ddd;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;font-size:.85em;margin:1em 0;width:100%}
th,td{border:1px solid #ccc;padding:.3em .5em;vertical-align:top;text-align:left}
th{background:#f2f2f2}
tr.reproduced td.status{background:#c8f0c8}tr.not_reproduced td.status{background:#f6c6c6}
tr.qualitative td.status{background:#fde9b6}
td.agrees-True{background:#c8f0c8}td.agrees-False{background:#f6c6c6}
td.valid-True{background:#c8f0c8;font-weight:bold}
figure{margin:1.5em 0}figure img{max-width:100%;border:1px solid #eee}
figcaption{font-size:.9em;color:#444}
code,pre{background:#f7f7f7;padding:0 .2em}pre{padding:.6em;overflow-x:auto;font-size:.8em}
.summary{font-size:1.15em;font-weight:bold;padding:.6em;background:#f4f4ff;border-left:4px solid #66f}
.small{font-size:.85em;color:#555}
"""


def _esc(v) -> str:
    if isinstance(v, float):
        return html.escape(f"{v:.6g}")
    return html.escape("" if v is None or (isinstance(v, float) and pd.isna(v)) else str(v))


def _table(df: pd.DataFrame, row_class=None, cell_class=None) -> str:
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in df.columns)
    body = []
    for _, row in df.iterrows():
        cls = f' class="{html.escape(str(row_class(row)))}"' if row_class else ""
        cells = []
        for c in df.columns:
            v = row[c]
            cc = cell_class(c, v) if cell_class else ""
            text = "" if (isinstance(v, float) and pd.isna(v)) else _esc(v)
            cells.append(f'<td class="{cc}">{text}</td>' if cc else f"<td>{text}</td>")
        body.append(f"<tr{cls}>{''.join(cells)}</tr>")
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def _img(path: Path) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return f"data:image/png;base64,{data}"


def _img_bytes(data: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(data).decode("ascii")


def _speedup_png(bench: pd.DataFrame) -> bytes:
    """Bar chart of the measured speedups (PNG bytes)."""
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    b = bench.dropna(subset=["speedup"])
    fig, ax = plt.subplots(figsize=(8, 0.45 * len(b) + 1))
    labels = [f"{c} ({'naive' if 'naive' in n else 'fair'})" for c, n in zip(b.case, b.notes)]
    ax.barh(labels, b.speedup, color=["C3" if "naive" in n else "C0" for n in b.notes])
    ax.set_xscale("log")
    ax.set_xlabel("speedup (baseline time / our time)")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def provenance(bench_files: list, root: Path | None = None) -> dict:
    """Package versions, git commit, date and per-rule wall times (from Snakemake ``benchmark:`` files)."""
    root = Path(root or Path.cwd())
    versions = {}
    for pkg in ("paperrepro", "numpy", "scipy", "sympy", "matplotlib", "pandas", "snakemake"):
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            versions[pkg] = "not installed"
    try:
        commit = (
            subprocess.run(
                ["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=10
            ).stdout.strip()
            or "unknown (not a git checkout)"
        )
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=root,
            capture_output=True,
            text=True,
            timeout=10,
        ).stdout.strip()
        if dirty and commit and not commit.startswith("unknown"):
            commit += " (with uncommitted changes)"
    except (OSError, subprocess.SubprocessError):
        commit = "unknown (git not available)"
    times = []
    for f in bench_files:
        f = Path(f)
        try:
            b = pd.read_csv(f, sep="\t")
            times.append(
                {
                    "rule / job": f.stem,
                    "wall time (s)": float(b["s"].iloc[0]),
                    "max RSS (MB)": float(b["max_rss"].iloc[0]) if "max_rss" in b else float("nan"),
                }
            )
        except (OSError, ValueError, KeyError, pd.errors.EmptyDataError):
            continue
    return {
        "versions": versions,
        "python": platform.python_version(),
        "platform": platform.platform(),
        "commit": commit,
        "date": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "times": pd.DataFrame(times, columns=["rule / job", "wall time (s)", "max RSS (MB)"]),
    }


def _table1_layout(sym: pd.DataFrame, pads: str = "general") -> str:
    """Table 1 as in the paper: for the valid choice, each equation's terms with their ratios."""
    s = sym[(sym.kind == "symbolic") & (sym.pads == pads)]
    parts = []
    valid = s[s.choice_valid.astype(str) == "True"].choice.unique()
    for choice in valid:
        block = s[s.choice == choice]
        for eq, g in block.groupby("equation", sort=False):
            row = {"equation": f"ξ̂_{eq} = {int(g.lhs_sign.iloc[0]):+d}"}
            for _, r in g.iterrows():
                row[f"{r.term}: γ̂ | var | γ̂·var"] = f"{r.coefficient_parity} | {r.variable_sign} | {r['product']}"
            parts.append(row)
    if not parts:
        return "<p>No valid sign choice.</p>"
    return _table(pd.DataFrame(parts).fillna(""))


def _choices_summary(sym: pd.DataFrame) -> pd.DataFrame:
    s = sym[sym.kind == "symbolic"]
    rows = []
    for (pads, choice), g in s.groupby(["pads", "choice"], sort=False):
        bad = g[g.consistent.astype(str) != "True"]
        rows.append(
            {
                "pads": pads,
                "choice (ξ̂_x, ξ̂_y, ξ̂_θ)": choice,
                "valid": str(g.choice_valid.iloc[0]) == "True",
                "inconsistent terms": ", ".join(f"{r.equation}:{r.term}" for _, r in bad.iterrows()) or "—",
            }
        )
    return pd.DataFrame(rows)


def build_report(paths: dict, cfg: dict, defaults: dict, bench_files: list, root: Path | None = None) -> str:
    """Compose the report HTML.

    Parameters
    ----------
    paths : dict
        ``claims``, ``symmetry``, ``erratum``, ``terms`` (CSV paths) and
        ``figNN`` (PNG paths), optionally ``sensitivity`` and ``convergence``.
    cfg : dict
        The run's validated configuration.
    defaults : dict
        The paper's values (schema defaults).
    bench_files : list
        Snakemake benchmark files of the run's rules.

    Returns
    -------
    str
        The complete HTML document.
    """
    claims = pd.read_csv(paths["claims"])
    sym = pd.read_csv(paths["symmetry"])
    err = pd.read_csv(paths["erratum"])
    terms = pd.read_csv(paths["terms"])
    run = cfg["run"]
    n_rep = int((claims.status == "reproduced").sum())
    n_not = int((claims.status == "not_reproduced").sum())
    n_q = int((claims.status == "qualitative").sum())
    out = [
        f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>paperrepro report: {html.escape(run)}"
        f"</title><style>{_CSS}</style></head><body>"
    ]
    out.append(
        "<h1>Reproduction report: <i>Motion Planning for an Underactuated Planar Robot in a Viscous "
        f"Environment</i> (ASME JMR 2015)</h1><p class='small'>run <code>{html.escape(run)}</code></p>"
    )
    out.append(
        f"<p class='summary' id='summary'>{n_rep} of {len(claims)} claims reproduced, {n_not} not reproduced, "
        f"{n_q} qualitative.</p>"
    )

    # --- claims ---------------------------------------------------------------------------
    out.append("<h2 id='claims'>Claims</h2>")
    out.append(_table(claims, row_class=lambda r: r.status, cell_class=lambda c, v: "status" if c == "status" else ""))

    # --- config ---------------------------------------------------------------------------
    diffs = {k: (cfg.get(k), v) for k, v in defaults.items() if cfg.get(k) != v}
    out.append("<h2 id='config'>Configuration</h2>")
    if diffs:
        out.append(
            "<p>This run <b>differs from the paper's parameters</b> in: "
            + ", ".join(f"<code>{html.escape(k)}</code> = {_esc(a)} (paper {_esc(b)})" for k, (a, b) in diffs.items())
            + ". Claims whose paper value assumes the paper's parameters are marked <i>qualitative</i>.</p>"
        )
    else:
        out.append("<p>The paper's parameters (Eq. 21, Eqs. 27 and 30, Sec. 4.6).</p>")
    cfg_rows = pd.DataFrame(
        [
            {"key": k, "value": cfg.get(k), "paper": defaults.get(k, ""), "differs": "yes" if k in diffs else ""}
            for k in cfg
        ]
    )
    out.append(_table(cfg_rows))
    out.append(
        "<p class='small'>Interpretations: Eq. 17 is read as <code>"
        + html.escape(str(cfg["sigmoid"]))
        + "</code> (see config/README.md); the Fig. 3 input is f<sub>0.5,5.5,0,0.2,5</sub> with pads d₁ = d₂ = d; "
        "Eq. 16's left-hand side is the body-frame component of the inertial acceleration, as in Sec. 4.2.</p>"
    )

    # --- derivation and erratum -------------------------------------------------------------
    out.append("<h2 id='derivation'>Sec. 2 and 4.2: derived equations of motion</h2>")
    out.append(
        "<p>Derived by sympy from the kinetic energy and the Rayleigh function (never typed in). Coefficients of "
        "Eq. 16 in the body frame; two identical links (M, J, L, μ, ν), pads as listed.</p>"
    )
    out.append(_table(terms[terms.n_links == 2]))
    n_ok = int(err.agrees.astype(str).eq("True").sum())
    out.append(f"<h2 id='erratum'>Erratum: printed vs derived ({n_ok} of {len(err)} printed expressions agree)</h2>")
    out.append(_table(err, cell_class=lambda c, v: f"agrees-{v}" if c == "agrees" else ""))

    # --- figures in paper order ---------------------------------------------------------------
    def fig(num):
        key = f"fig{num}"
        if key not in paths:
            return
        label, what, compare = FIGURE_CAPTIONS[num]
        out.append(
            f"<figure id='{key}'><img src='{_img(paths[key])}' alt='{label}: {html.escape(what)}'>"
            f"<figcaption><b>{label}</b> (reproduced). {html.escape(what)} <i>Compare:</i> "
            f"{html.escape(compare)}</figcaption></figure>"
        )

    out.append("<h2 id='inputs'>Sec. 3.1: allowable inputs</h2>")
    fig("02")
    out.append("<h2 id='prop1'>Sec. 4.3: Proposition 1 and Table 1</h2>")
    fig("03")
    num = sym[sym.kind == "numeric"][["quantity", "residual"]]
    out.append("<p>Numeric residuals of Prop. 1 from the Fig. 3 pair:</p>" + _table(num))
    out.append(
        "<p>Table 1 (valid choice, general pads): for each equation and term, the coefficient ratio γ̂ "
        "(its parity under ϕ → −ϕ; 0 = vanishes), the variable's ratio, and their product, which must equal "
        "the left-hand side's ratio.</p>"
    )
    out.append(_table1_layout(sym))
    out.append(
        "<p>All 2³ sign choices of Lemma 2, per pad case:</p>"
        + _table(_choices_summary(sym), cell_class=lambda c, v: f"valid-{v}" if c == "valid" else "")
    )
    out.append("<h2 id='y'>Sec. 4.4: locomotion along y</h2>")
    for n in ("04", "05", "06", "07"):
        fig(n)
    out.append("<h2 id='x'>Sec. 4.5: locomotion along x</h2>")
    for n in ("08", "09", "10", "11"):
        fig(n)
    out.append("<h2 id='roller'>Sec. 4.6: the roller racer</h2>")
    fig("12")
    for key, title in (
        ("roller_summary", "Roller racer: end positions and rest"),
        ("convergence", "Penalty model vs exact model: convergence in ν"),
    ):
        if key in paths:
            out.append(f"<h3>{title}</h3>" + _table(pd.read_csv(paths[key])))
    if "fig_convergence" in paths:
        out.append(
            f"<figure><img src='{_img(paths['fig_convergence'])}' alt='convergence'><figcaption>Distance "
            "between penalty and exact roller-racer trajectories vs time, for growing ν.</figcaption></figure>"
        )
    if "fig_sweep_y_gait" in paths:
        out.append("<h2 id='sweeps'>Design-space sweeps: pad position and friction ratio</h2>")
        out.append(
            "<p>Net motion over a grid of d/L and ν/μ (other parameters as this run), computed by the batched "
            "integrator (src/paperrepro/batch.py). The black line (y-gait) is the derived Γ_p sign boundary "
            "of Fig. 4 at the gait's amplitude.</p>"
        )
        for key in ("fig_sweep_y_gait", "fig_sweep_x_gait"):
            if key in paths:
                out.append(f"<figure><img src='{_img(paths[key])}' alt='{key}'></figure>")
    if "sensitivity" in paths:
        out.append("<h2 id='sensitivity'>Sensitivity of the claims</h2>")
        out.append(_table(pd.read_csv(paths["sensitivity"])))
        if "fig_sensitivity" in paths:
            out.append(f"<figure><img src='{_img(paths['fig_sensitivity'])}' alt='sensitivity'></figure>")

    if "three_link_summary" in paths:
        out.append("<h2 id='three-link'>Beyond the paper: three links, two inputs</h2>")
        out.append(
            "<p>The same general derivation with n<sub>L</sub> = 3 (identical links, general pads d₁, d₂, d₃; "
            "coefficients in reduced_terms.csv with n_links = 3). Pads for a y-gait found by the reasoning of "
            "Sec. 4.4 (x and θ rows of Eq. 16 vanish on the symmetric shape ϕ₁ = ϕ₂); Proposition 1 checked "
            "for each set of reversed inputs, symbolically and on simulated input/reverse pairs.</p>"
        )
        out.append(
            _table(
                pd.read_csv(paths["three_link_summary"]), cell_class=lambda c, v: f"agrees-{v}" if c == "holds" else ""
            )
        )
        if "fig_three_link" in paths:
            out.append(
                f"<figure><img src='{_img(paths['fig_three_link'])}' alt='three-link y-gait'><figcaption>"
                "Experiment three_link_y_gait: inputs, motion and the robot along its path.</figcaption></figure>"
            )
        if "three_link_pads" in paths:
            out.append("<h3>Pad conditions (sympy)</h3>" + _table(pd.read_csv(paths["three_link_pads"])))
        if "three_link_symmetry" in paths:
            tl = pd.read_csv(paths["three_link_symmetry"])
            out.append(
                "<h3>Proposition 1 for three links: every sign choice</h3>"
                + _table(tl, cell_class=lambda c, v: f"valid-{v}" if c in ("symbolic_valid", "numeric_valid") else "")
            )

    if "optimisation" in paths:
        opt = pd.read_csv(paths["optimisation"])
        out.append("<h2 id='optimisation'>Beyond the paper: gait optimisation</h2>")
        out.append(
            "<p>The x-gait family of Eq. 30 (amplitude B, slope s, active and locked durations, pads d₁, d₂) "
            "optimised with scipy's SLSQP from the paper's gait, per unit time and per unit dissipated energy, "
            "subject to |yΔ|, |θΔ| ≤ 1e-3, rest at the end of the cycle and s·T<sub>a</sub>/2 ≥ 10; the energy "
            "optimum must also go at least as far as the paper's gait. Bounds and method: "
            "src/paperrepro/optimise.py. Every row is an independent re-simulation with the reference "
            "integrator; <code>meets_constraints</code> is judged on it. A local optimum.</p>"
        )
        out.append(_table(opt, cell_class=lambda c, v: f"agrees-{v}" if c == "meets_constraints" else ""))
        if "fig_optimised" in paths:
            out.append(
                f"<figure><img src='{_img(paths['fig_optimised'])}' alt='optimised x-gait'><figcaption>"
                "Experiment optimised_x_gait (per unit time) and the per-energy optimum beside the paper's "
                "x-gait.</figcaption></figure>"
            )

    if "benchmarks" in paths:
        bench = pd.read_csv(paths["benchmarks"])
        out.append(
            "<h2 id='benchmarks'>Benchmarks</h2><p>Measured in one run by <code>snakemake --cores 2 "
            "benchmarks</code> (src/paperrepro/benchmarking.py); loops timed on subsets and scaled as noted.</p>"
        )
        out.append(_table(bench))
        out.append(
            f"<figure><img src='{_img_bytes(_speedup_png(bench))}' alt='benchmark speedups'><figcaption>Speedup of "
            "our engine over each baseline (log scale).</figcaption></figure>"
        )

    # --- provenance -----------------------------------------------------------------------------
    prov = provenance(bench_files, root)
    out.append("<h2 id='provenance'>Provenance</h2>")
    out.append(
        f"<p>git commit <code>{html.escape(prov['commit'])}</code>; built {prov['date']}; Python "
        f"{prov['python']} on {html.escape(prov['platform'])}.</p>"
    )
    out.append(_table(pd.DataFrame([{"package": k, "version": v} for k, v in prov["versions"].items()])))
    if len(prov["times"]):
        total = prov["times"]["wall time (s)"].sum()
        out.append(
            f"<p>Wall time per rule (Snakemake <code>benchmark:</code> files; sum {total:.1f} s of job time):</p>"
        )
        out.append(_table(prov["times"]))
    out.append("</body></html>")
    return "\n".join(out)


def write_report(paths: dict, cfg: dict, defaults: dict, bench_files: list, out: str | Path) -> None:
    """Build the report and write it atomically to ``out``."""
    from paperrepro.io import atomic_path

    text = build_report(paths, cfg, defaults, bench_files)
    with atomic_path(out) as tmp:
        Path(tmp).write_text(text, encoding="utf-8")
