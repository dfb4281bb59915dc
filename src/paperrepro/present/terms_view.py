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


def _mathml_by_key(typeset: pd.DataFrame) -> dict:
    """``(pads, equation, term, expression) -> MathML`` of a :func:`typeset_terms` table."""
    return dict(zip(typeset[_KEY].itertuples(index=False, name=None), typeset.mathml))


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
    keys = [tuple(getattr(r, k) for k in _KEY) for r in t.itertuples(index=False)]
    known = {} if typeset is None else _mathml_by_key(typeset)
    missing = [k not in known for k in keys]
    if any(missing):
        known |= _mathml_by_key(typeset_terms(t[missing]))
    rows = "".join(
        f"<tr><td>{r.pads}</td><td>{symbols_html(f'{r.equation}:{r.term}')}</td><td>{known[k]}</td></tr>"
        for r, k in zip(t.itertuples(index=False), keys)
    )
    return (
        '<details><summary>Derived coefficients of Eq. 16 (two links)</summary><div class="scroll"><table>'
        f"<thead><tr><th>pads</th><th>term</th><th>expression</th></tr></thead><tbody>{rows}</tbody></table></div>"
        "</details>"
    )
