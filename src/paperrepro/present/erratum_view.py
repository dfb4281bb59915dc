"""The erratum section: printed vs derived expressions typeset side by side, by where the paper prints them."""

from __future__ import annotations

import re

import pandas as pd
from markupsafe import Markup

from .erratum_notes import correction_of

__all__ = ["term_label", "typeset_erratum", "erratum_context", "TYPESET_COLUMNS"]

TYPESET_COLUMNS = ["location", "term", "printed", "derived", "printed_mathml", "derived_mathml", "differs"]
"""Columns of ``erratum_typeset.csv``: the source expressions and their MathML."""

_VAR = {"x": "x", "y": "y", "theta": "θ", "dphi1": "φ₁", "phi1": "φ₁"}


def term_label(term: str) -> Markup:
    """The paper's name of an erratum term: ``y:drift_theta`` -> y-gamma-theta as in Eq. (22)."""
    m = re.fullmatch(r"(x|y|theta):(drift|push|cross)_(\w+)", term)
    if m:
        eq, kind, var = m.groups()
        sub = {"drift": _VAR.get(var, var), "push": "φ₁", "cross": "φ₁θ"}[kind]
        return Markup(f"<sub>{_VAR[eq]}</sub>γ<sub>{sub}</sub> <span class='small'>({kind})</span>")
    m = re.fullmatch(r"v(\d)_(par|perp)", term)
    if m:
        return Markup(f"v<sub>{m.group(1)}</sub><sup>{'∥' if m.group(2) == 'par' else '⊥'}</sup>")
    named = {
        "kinetic_energy": "kinetic energy 𝓛(q, q̇)",
        "Gamma_d": "Γ<sub>d</sub> (drift)",
        "Gamma_p": "Γ<sub>p</sub> (push)",
    }
    return Markup(named.get(term, term))


def _typeset(r) -> tuple[str, str, bool]:
    """MathML of one erratum row: printed as printed, derived in the form closest to it, differences marked."""
    # sympy (~0.4 s CPU of imports): only where rows are typeset (tabulate_two_link), not in the report
    from paperrepro.model.normal_forms import factor_terms  # sympy's factor_terms, memoised per node

    from .mathml import erratum_formula, paper_form, parse, to_mathml  # sympy too

    if str(r.agrees) == "True":
        p = factor_terms(parse(r.printed))
        return to_mathml(p), to_mathml(paper_form(parse(r.derived), like=p)), False
    f = erratum_formula(r.printed, r.derived)
    return f.printed, f.derived, f.differs


def typeset_erratum(err: pd.DataFrame) -> pd.DataFrame:
    """Every row of ``erratum.csv`` typeset (columns :data:`TYPESET_COLUMNS`).

    Seconds of sympy per row (equivalent forms are searched for the one closest to the printed
    expression), and a function of the two expressions only: the pipeline does it once, beside the
    derivation in ``results/symbolic/``, and every run's report reads it.
    """
    rows = []
    for r in err.itertuples(index=False):
        printed, derived, differs = _typeset(r)
        rows.append([r.location, r.term, r.printed, r.derived, printed, derived, differs])
    return pd.DataFrame(rows, columns=TYPESET_COLUMNS)


def _row(i: int, r, typeset: dict) -> dict:
    agrees = str(r.agrees) == "True"
    key = (r.location, r.term, r.printed, r.derived)
    printed, derived, differs = typeset[key] if key in typeset else _typeset(r)
    note = "" if pd.isna(r.note) else str(r.note)
    return {
        "i": i,
        "term": term_label(r.term),
        "printed": Markup(printed),
        "derived": Markup(derived),
        "agrees": agrees,
        "marked": bool(differs),
        "note": note,
        "fix": "" if agrees else correction_of(note),
    }


def erratum_context(err: pd.DataFrame, typeset: pd.DataFrame | None = None) -> dict:
    """Erratum rows grouped by location (paper order), typeset; counts of agreeing expressions.

    Parameters
    ----------
    err : pandas.DataFrame
        ``erratum.csv``.
    typeset : pandas.DataFrame, optional
        :func:`typeset_erratum` of it (``erratum_typeset.csv``); a row it does not hold (same
        location, term, printed and derived text) is typeset here.
    """
    known = {}
    if typeset is not None:
        for t in typeset.itertuples(index=False):
            key = (t.location, t.term, t.printed, t.derived)
            known[key] = (t.printed_mathml, t.derived_mathml, str(t.differs) == "True")
    rows = [(r.location, _row(i, r, known)) for i, r in enumerate(err.itertuples(index=False))]
    groups = []
    for loc in dict.fromkeys(err.location):
        items = [x for lo, x in rows if lo == loc]
        groups.append({"location": loc, "rows": items, "n": len(items), "n_ok": sum(x["agrees"] for x in items)})
    n_ok = sum(x["agrees"] for _, x in rows)
    return {"groups": groups, "n": len(rows), "n_ok": n_ok}
