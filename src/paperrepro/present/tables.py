"""Tables of the report as HTML: every table scrolls in its own box, long ones are collapsed.

One rule for every table: it never widens the page (a wide table scrolls
horizontally inside ``<div class="scroll">``) and one with more rows than
``collapse_after`` sits in a closed ``<details>`` whose summary line says what
it holds and how many rows.
"""

from __future__ import annotations

import html
import re

import pandas as pd
from markupsafe import Markup

from .inline_math import symbols_html

__all__ = [
    "FLAGS",
    "fmt",
    "table_html",
    "normalise_claims",
    "table1_html",
    "prop1_residuals_html",
    "choices_html",
    "terms_html",
]

FLAGS = (
    "agrees",
    "holds",
    "meets_constraints",
    "at_rest",
    "valid",
    "symbolic_valid",
    "numeric_valid",
    "agree",
    "consistent",
    "baseline",
)
"""Boolean columns shown green (True) / red (False)."""


def fmt(v, digits: int = 4) -> str:
    """A cell's text: floats to ``digits`` significant digits, numeric strings likewise, NaN empty."""
    if v is None or (isinstance(v, float) and pd.isna(v)):
        return ""
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, int | float):
        return "0" if v == 0 else f"{v:.{digits}g}"
    text = str(v)
    if re.fullmatch(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", text.strip()):
        return fmt(float(text), digits)
    return text


def _escape(value, text: str | None = None) -> str:
    """HTML of a cell or header: ``Markup`` (typeset symbols) as it is, anything else escaped."""
    return str(value) if isinstance(value, Markup) else html.escape(str(value) if text is None else text)


def table_html(
    df: pd.DataFrame,
    title: str = "",
    collapse_after: int = 14,
    flag_columns=FLAGS,
    numbers: str | None = None,
    css_class: str = "",
) -> str:
    """``df`` as an HTML table in a scroll box; collapsed when longer than ``collapse_after`` rows (0: always).

    Parameters
    ----------
    df : pandas.DataFrame
        The table.
    title : str
        Summary line of the collapsed table (with the row count).
    collapse_after : int
        Longest table shown open; ``0`` collapses it whatever its length, ``-1`` never.
    flag_columns : sequence
        Boolean columns coloured by value.
    numbers : str, optional
        Format for float cells (default :func:`fmt`).
    """
    head = "".join(f"<th>{_escape(c)}</th>" for c in df.columns)
    body = []
    for row in df.itertuples(index=False):
        cells = []
        for c, v in zip(df.columns, row):
            text = numbers.format(v) if numbers and isinstance(v, float) and not pd.isna(v) else fmt(v)
            cls = f"flag-{text}" if c in flag_columns and text in ("True", "False") else ""
            cls += " num" if isinstance(v, int | float) and not isinstance(v, bool) else ""
            cells.append(
                f'<td class="{cls.strip()}">{_escape(v, text)}</td>' if cls else f"<td>{_escape(v, text)}</td>"
            )
        body.append(f"<tr>{''.join(cells)}</tr>")
    table = (
        f'<div class="scroll"><table class="{css_class}"><thead><tr>{head}</tr></thead>'
        f"<tbody>{''.join(body)}</tbody></table></div>"
    )
    if collapse_after >= 0 and len(df) > collapse_after:
        summary = f"{html.escape(title or 'Table')}: {len(df)} rows, {len(df.columns)} columns (click to open)"
        return f'<details class="collapsed"><summary>{summary}</summary>{table}</details>'
    return table


def normalise_claims(claims: pd.DataFrame) -> pd.DataFrame:
    """``claims.csv`` with the columns of :data:`~paperrepro.studies.claims.CLAIM_COLUMNS`, filling ``kind``, ``measure``, ``cause`` if absent.

    Older files have no ``kind`` (all treated as ``paper``), ``measure`` (``numeric`` where the paper's
    value is a number) or ``cause``; the report needs all three.
    """
    c = claims.copy()
    if "kind" not in c:
        c["kind"] = "paper"
    if "measure" not in c:
        numeric = pd.to_numeric(c.paper_value, errors="coerce").notna()
        c["measure"] = numeric.map({True: "numeric", False: "qualitative"})
    if "cause" not in c:
        c["cause"] = ""
    for col in ("kind", "measure", "cause", "tolerance", "interpretation", "section", "description"):
        c[col] = c[col].astype(object).fillna("").astype(str)  # an all-empty column is read as float
    for col in ("quote", "where"):  # older files have neither
        if col not in c:
            c[col] = ""
        c[col] = c[col].astype(object).fillna("")
    return c


_VAR = {"theta": "θ"}


def _sign(v) -> str:
    """A ratio of Table 1 as the paper prints it: +1, -1 or 0."""
    v = int(round(float(v)))
    return "0" if v == 0 else f"{v:+d}"


def table1_html(sym: pd.DataFrame, pads: str = "general") -> str:
    """Table 1 as in the paper: for the valid choice, each equation's terms with their ratios."""
    s = sym[(sym.kind == "symbolic") & (sym.pads == pads)]
    if "n_links" in s:
        s = s[s.n_links == 2]
    parts = []
    for choice in s[s.choice_valid.astype(str) == "True"].choice.unique():
        for eq, g in s[s.choice == choice].groupby("equation", sort=False):
            row = {"equation (ratio of its left-hand side)": f"{_VAR.get(eq, eq)}:  ξ̂ = {_sign(g.lhs_sign.iloc[0])}"}
            for r in g.itertuples(index=False):
                row[Markup(symbols_html(r.term))] = (
                    f"{_sign(r.coefficient_parity)} · {_sign(r.variable_sign)} = {_sign(r.product)}"
                )
            parts.append(row)
    if not parts:
        return "<p>No valid sign choice.</p>"
    return table_html(pd.DataFrame(parts).fillna(""), collapse_after=-1)


def prop1_residuals_html(sym: pd.DataFrame) -> str:
    num = sym[sym.kind == "numeric"]
    cols = [c for c in ("n_links", "pads", "quantity", "residual") if c in num and num[c].notna().any()]
    return table_html(num[cols], title="Numeric residuals of Prop. 1", collapse_after=-1)


def choices_html(sym: pd.DataFrame) -> str:
    """All 2^3 sign choices of Lemma 2 per pad case: valid or which terms break it."""
    s = sym[sym.kind == "symbolic"]
    if "n_links" in s:
        s = s[s.n_links == 2]
    rows = []
    for (pads, choice), g in s.groupby(["pads", "choice"], sort=False):
        bad = g[g.consistent.astype(str) != "True"]
        rows.append(
            {
                "pads": pads,
                "choice (ξ̂_x, ξ̂_y, ξ̂_θ)": choice,
                "valid": str(g.choice_valid.iloc[0]) == "True",
                "inconsistent terms": Markup(
                    symbols_html(", ".join(f"{r.equation}:{r.term}" for r in bad.itertuples()))
                )
                if len(bad)
                else "—",
            }
        )
    return table_html(
        pd.DataFrame(rows), title="All sign choices of Lemma 2, per pad case", collapse_after=0, flag_columns=("valid",)
    )


def terms_html(terms: pd.DataFrame) -> str:
    t = terms[terms.n_links == 2] if "n_links" in terms else terms
    return table_html(t, title="Derived coefficients of Eq. 16 (sympy strings, two links)", collapse_after=0)
