"""Normal forms of the derivation's coefficients: canonical trigonometric polynomials, ratios, sympy's factor_terms memoised.

A coefficient of the equations of motion is a ratio of trigonometric polynomials; :func:`canon`
turns products of sines and cosines into sums, :func:`simplify_ratio` puts one coefficient in
the canonical form the tables print, and :func:`factor_terms` is ``sympy.factor_terms`` with each
distinct node worked once.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.core.exprtools import gcd_terms
from sympy.core.mul import _keep_coeff
from sympy.simplify.fu import TR8

__all__ = ["canon", "has_nested_fraction", "simplify_ratio", "factor_terms"]


def canon(expr: sp.Expr) -> sp.Expr:
    """Canonical trigonometric polynomial: products of sin/cos turned into sums.

    ``TR8`` (product-to-sum) followed by ``expand`` is exact and cheap, and makes
    every term that cancels vanish identically, unlike a blanket ``simplify``.
    """
    num, den = sp.fraction(sp.together(sp.expand(expr)))
    num = sp.expand(TR8(sp.expand(num)))
    if num == 0:
        return sp.Integer(0)
    return num / sp.expand(TR8(sp.expand(den)))


def _trig_linear(expr: sp.Expr) -> bool:
    """True if no term of the expanded ``expr`` multiplies two sin/cos factors."""
    for term in sp.Add.make_args(expr):
        count = 0
        for f in sp.Mul.make_args(term):
            base, exp = f.as_base_exp()
            if isinstance(base, (sp.sin, sp.cos)):
                count += int(exp) if exp.is_Integer and exp > 0 else 2
        if count > 1:
            return False
    return True


def has_nested_fraction(expr: sp.Expr) -> bool:
    """True if ``expr`` contains a reciprocal of a sum (a fraction inside a sum)."""
    return any(p.exp.is_negative and p.base.is_Add for p in expr.atoms(sp.Pow))


@lru_cache(maxsize=2048)
def simplify_ratio(expr: sp.Expr) -> sp.Expr:
    """Simplify one coefficient: canonical numerator over canonical denominator.

    The derivation produces ratios of trigonometric polynomials that are already
    linear in sin/cos (see :class:`Trig`), so ``expand`` alone is canonical and
    exact; ``together``/``TR8`` run only where a nested fraction or a product of
    trigonometric factors is actually present.  Once per expression: the coefficient
    tables ask for the same one under every pad case it does not depend on (67
    distinct of 171 for two and three links), and ``factor_terms`` is most of the cost.
    """
    num, den = sp.fraction(expr)
    if has_nested_fraction(num) or has_nested_fraction(den):
        num, den = sp.fraction(sp.together(expr))
    num, den = sp.expand(num), sp.expand(den)
    if not _trig_linear(num):
        num = sp.expand(TR8(num))
    if not _trig_linear(den):
        den = sp.expand(TR8(den))
    if num == 0:
        return sp.Integer(0)
    return factor_terms(num) / factor_terms(den)


def factor_terms(expr: sp.Expr) -> sp.Expr:
    """``sympy.factor_terms(expr)`` (default flags): the same expression, each distinct node worked once.

    A copy of sympy's recursion (``exprtools.factor_terms``) memoised per node: the coefficient
    tables ask for thousands of terms that repeat (the same ``cos(phi1 + 2*phi2)`` argument
    in every term, the same terms under several pad cases).  For a sum of monomials (symbols and
    functions to integer powers) sympy's ``gcd_terms`` is done here without its ``Term``/``Factors``
    objects (:func:`_gcd_free_terms`).  Anything unusual (sums, integrals, non-commutative or
    non-``Expr`` objects) goes to sympy.
    """
    if not isinstance(expr, sp.Expr) or not expr.is_commutative or expr.has(sp.Sum, sp.Integral):
        return sp.factor_terms(expr)
    return _factor_terms_node(expr)


@lru_cache(maxsize=16384)
def _factor_terms_node(expr: sp.Expr) -> sp.Expr:
    """``do`` of sympy's ``factor_terms`` (radical=False, clear=False, fraction=False, sign=True)."""
    if expr.is_Atom:
        return expr
    if expr.is_Pow or expr.is_Function or not hasattr(expr, "args_cnc"):
        args = expr.args
        new = tuple([_factor_terms_node(a) for a in args])
        return expr if new == args else expr.func(*new)
    cont, p = expr.as_content_primitive(radical=False, clear=False)
    if p.is_Add:
        terms = [_factor_terms_node(a) for a in sp.Add.make_args(p)]
        if not any(a.as_coeff_Mul()[0].extract_multiplicatively(-1) is None for a in terms):
            cont, terms = -cont, [-a for a in terms]
        special = {}
        for i, a in enumerate(terms):
            e = a.as_base_exp()[1]
            if e.is_Mul and e != sp.Mul(*e.args):
                terms[i] = sp.Dummy()
                special[terms[i]] = a
        p = None if special else _gcd_free_terms(terms)
        if p is None:
            p = gcd_terms(sp.Add._from_args(terms), isprimitive=True, clear=False, fraction=False).xreplace(special)
    elif p.args:
        p = p.func(*[_factor_terms_node(a) for a in p.args])
    return _keep_coeff(cont, p, clear=False, sign=True)


def _gcd_free_terms(terms: list) -> sp.Expr | None:
    """``gcd_terms(Add(*terms), isprimitive=True, clear=False, fraction=False)`` for monomial terms, else None.

    With every factor a symbol or function to an integer power and rational coefficients, sympy's
    ``Term`` gcd is the rational gcd ``g`` of the coefficients times each base common to all
    numerators (denominators) at its least power; the terms are divided by it, and sympy's
    ``not clear`` rule puts a rational ``g`` back into the sum when a term is then left with an
    integer coefficient.  The same steps without the ``Term``/``Factors`` objects.
    """
    if len(terms) < 2:
        return None
    coeffs, powers = [], []
    for t in terms:
        coeff, rest = t.as_coeff_Mul()
        pw = dict(f.as_base_exp() for f in sp.Mul.make_args(rest))
        if not coeff.is_Rational or any(not ((b.is_Symbol or b.is_Function) and e.is_Integer) for b, e in pw.items()):
            return None  # Term would treat the factor otherwise (a sum's content, a symbolic power)
        coeffs.append(coeff)
        powers.append(pw)
    g = coeffs[0]
    for k in coeffs[1:]:
        g = g.gcd(k)
    common = {}
    for sign in (1, -1):  # numerator bases (positive powers), then denominator bases
        shared = set.intersection(*[{b for b, e in pw.items() if e * sign > 0} for pw in powers])
        common.update({b: sign * min(pw[b] * sign for pw in powers) for b in shared})
    cont = (
        g * sp.Mul(*[b**e for b, e in common.items() if e > 0]) / sp.Mul(*[b**-e for b, e in common.items() if e < 0])
    )
    numer = sp.Add(*[t / cont for t in terms])
    coeff, factors = cont.as_coeff_Mul()
    if not coeff.is_Integer and numer.is_Add:
        n, den = coeff.as_numer_denom()
        scaled = numer / den
        if any(a.as_coeff_Mul()[0].is_Integer for a in scaled.args):
            numer, coeff = scaled, n
    return _keep_coeff(coeff, factors * numer, clear=False)
