"""The parity of a coefficient under ``phi -> -phi`` (Lemma 2, Table 1), decided exactly in the :class:`~paperrepro.model.trig.Trig` algebra."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import sympy as sp

from paperrepro.model.normal_forms import has_nested_fraction
from paperrepro.model.trig import Trig, evaluate_float

__all__ = ["ratio_parity"]


def _definite_parity(T: Trig, Tf: Trig) -> int | None:
    """``1`` if ``Tf == T``, ``-1`` if ``Tf == -T``, else None (coefficients are canonical, so ``==`` is exact)."""
    if Tf.terms == T.terms:
        return 1
    # Tf == -T: the expanded coefficients cancel exactly term by term (Add collects like monomials),
    # which asks no expand of -T
    if Tf.terms.keys() == T.terms.keys() and all(
        c + Tf.terms[k][0] == 0 and s + Tf.terms[k][1] == 0 for k, (c, s) in T.terms.items()
    ):
        return -1
    return None


def _numeric_parity(expr: sp.Expr, phi: list, flip, seed: int = 7) -> int | None:
    """Parity suggested by one random point: ``1``, ``-1``, or None when it proves "neither".

    A point where ``f(-)`` differs from both ``f`` and ``-f`` by more than
    ``1e-6`` of the values (far above the ~1e-15 rounding) is a counterexample
    and proves "neither"; otherwise the suggested sign only orders the exact
    tests.  Returns ``0`` when the point says nothing (zero or not finite).
    """
    rng = np.random.default_rng(seed)
    syms = sorted(expr.free_symbols, key=str)
    pt = {v: float(rng.uniform(0.3, 1.7)) for v in syms}
    flip_syms = {phi[j] for j in flip}
    flipped = {v: (-pt[v] if v in flip_syms else pt[v]) for v in syms}
    try:
        a, b = complex(evaluate_float(expr, pt)), complex(evaluate_float(expr, flipped))
    except (TypeError, ZeroDivisionError, OverflowError, ValueError):
        return 0
    scale = max(abs(a), abs(b))
    if not (np.isfinite(scale) and scale > 0):
        return 0
    even, odd = abs(a - b) <= 1e-6 * scale, abs(a + b) <= 1e-6 * scale
    if not even and not odd:
        return None
    return 1 if even else -1


@lru_cache(maxsize=1024)
def _ratio_trigs(expr: sp.Expr, phi: tuple) -> tuple[Trig, Trig]:
    """Numerator and denominator of ``expr`` as :class:`Trig`, once per expression.

    :func:`ratio_parity` asks for every set of reversed inputs (three for three links) and
    every pad case; parsing is most of its cost.  ``fraction`` already splits a
    coefficient of :func:`simplify_ratio` (numerator over denominator, both polynomial);
    ``together`` (which also cancels common factors) runs only where a fraction is left
    inside either or the split does not parse.  Callers must not modify the returned objects.

    Raises
    ------
    ValueError
        If even after ``together`` the expression is no ratio of trigonometric polynomials.
    """
    num, den = sp.fraction(expr)
    if not (has_nested_fraction(num) or has_nested_fraction(den)):
        try:
            return Trig.from_expr(num, list(phi)), Trig.from_expr(den, list(phi))
        except ValueError:
            pass  # e.g. a product of trigonometric factors that together() cancels
    num, den = sp.fraction(sp.together(expr))
    return Trig.from_expr(num, list(phi)), Trig.from_expr(den, list(phi))


def ratio_parity(expr: sp.Expr, phi: list, flip) -> int | None:
    """Parity of a ratio of trigonometric polynomials under ``phi_j -> -phi_j``, j in ``flip``.

    Exact: with ``f = N / D``, ``f`` is even iff ``N(-) D - N D(-) = 0`` and
    odd iff ``N(-) D + N D(-) = 0``, evaluated in the :class:`Trig` algebra
    (no ``TR8``); when ``N`` and ``D`` each have a definite parity (compared
    term by term) the product of the two is returned without multiplying,
    a numeric counterexample settles "neither" before the products, and a
    numeric hint decides which product to form first.
    Returns ``0`` if ``f`` vanishes, ``None`` if neither.
    """
    N, D = _ratio_trigs(expr, tuple(phi))
    if N.is_zero():
        return 0
    Nf, Df = N.flipped(flip), D.flipped(flip)
    # numerator and denominator of definite parity (the usual case): a comparison of canonical terms
    pn, pd = _definite_parity(N, Nf), _definite_parity(D, Df)
    if pn is not None and pd is not None:
        return pn * pd
    hint = _numeric_parity(expr, phi, flip)
    if hint is None:
        return None
    for sign in (1, -1) if hint >= 0 else (-1, 1):  # the suggested sign first, both exactly
        if (Nf * D - (N * Df) * sign).is_zero():
            return sign
    return None
