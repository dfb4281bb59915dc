"""The report's table of Eq. 16's derived coefficients (two links), typeset as MathML.

Typesetting is sympy (parse the stored text, print MathML: about a second with sympy's import)
and a function of the expressions only, so the pipeline does it once beside the derivation
(:func:`typeset_terms`, rule ``tabulate_derivation``: ``results/symbolic/reduced_terms_typeset.csv``)
and every run's report only reads it (:func:`terms_html`), as it does the erratum's.
"""

from __future__ import annotations

import pandas as pd

from .inline_math import symbols_html

__all__ = ["TERMS_TYPESET_COLUMNS", "typeset_terms", "terms_html"]

TERMS_TYPESET_COLUMNS = ["pads", "equation", "term", "expression", "mathml"]
"""Columns of ``reduced_terms_typeset.csv``: a two-link row of ``reduced_terms.csv`` and its MathML."""

_KEY = ["pads", "equation", "term", "expression"]


def _two_link(terms: pd.DataFrame) -> pd.DataFrame:
    return terms[terms.n_links == 2] if "n_links" in terms else terms


def typeset_terms(terms: pd.DataFrame) -> pd.DataFrame:
    """The two-link rows of ``reduced_terms.csv``, each expression typeset (columns :data:`TERMS_TYPESET_COLUMNS`)."""
    from .mathml import parse, to_mathml  # sympy: only where expressions are typeset, not in the report

    t = _two_link(terms)
    rows = [[*(getattr(r, k) for k in _KEY), to_mathml(parse(r.expression))] for r in t.itertuples(index=False)]
    return pd.DataFrame(rows, columns=TERMS_TYPESET_COLUMNS)


def terms_html(terms: pd.DataFrame, typeset: pd.DataFrame | None = None) -> str:
    """The derived coefficients of Eq. 16 (two links) as a collapsed HTML table.

    Parameters
    ----------
    terms : pandas.DataFrame
        ``reduced_terms.csv``.
    typeset : pandas.DataFrame, optional
        :func:`typeset_terms` of it (``reduced_terms_typeset.csv``); a row it does not hold (same
        pads, equation, term and expression text) is typeset here.
    """
    t = _two_link(terms)
    known = (
        {} if typeset is None else {tuple(r[:4]): r[4] for r in typeset[TERMS_TYPESET_COLUMNS].itertuples(index=False)}
    )
    missing = [tuple(getattr(r, k) for k in _KEY) not in known for r in t.itertuples(index=False)]
    if any(missing):
        for r in typeset_terms(t[missing]).itertuples(index=False):
            known[tuple(r[:4])] = r[4]
    rows = "".join(
        f"<tr><td>{r.pads}</td><td>{symbols_html(f'{r.equation}:{r.term}')}</td>"
        f"<td>{known[tuple(getattr(r, k) for k in _KEY)]}</td></tr>"
        for r in t.itertuples(index=False)
    )
    return (
        '<details><summary>Derived coefficients of Eq. 16 (two links)</summary><div class="scroll"><table>'
        f"<thead><tr><th>pads</th><th>term</th><th>expression</th></tr></thead><tbody>{rows}</tbody></table></div>"
        "</details>"
    )
