"""Exact trigonometric-polynomial algebra used by the derivation (Sec. 2, Eqs. 6-16).

Coefficients of the equations of motion are ratios of trigonometric polynomials in the
shape angles ``phi``; :class:`Trig` keeps them as sums ``c_k cos(k.phi) + s_k sin(k.phi)``
with integer wave vectors, so products are exact and cancellations vanish identically,
and :func:`ratio_parity` decides the parity under ``phi -> -phi`` (Lemma 2, Table 1).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import sympy as sp
from sympy.core.exprtools import gcd_terms
from sympy.core.mul import _keep_coeff
from sympy.simplify.fu import TR8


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


def canon_coefficient(expr: sp.Expr) -> sp.Expr:
    """Canonical polynomial coefficient (the construction keeps coefficients polynomial)."""
    return sp.expand(expr)


def _collect(parts: dict, k: tuple, c, s) -> None:
    """Add ``c cos(k.phi) + s sin(k.phi)`` to ``parts`` with ``k`` normalised as in :meth:`Trig._add`."""
    nz = next((v for v in k if v != 0), 0)
    if nz < 0:
        k, s = tuple(-v for v in k), -s
    cs, ss = parts.setdefault(k, ([], []))
    cs.append(c)
    if nz != 0:
        ss.append(s)


def _wave_vector(f: sp.Expr, phi: list) -> tuple:
    """Integer ``k`` with ``f.args[0] == k . phi`` (``f`` a sine or cosine), else ValueError."""
    k = tuple(f.args[0].coeff(p) for p in phi)
    if any(not v.is_Integer for v in k) or sp.expand(f.args[0] - sum(v * p for v, p in zip(k, phi))) != 0:
        raise ValueError(f"argument is not an integer combination of phi: {f}")
    return tuple(int(v) for v in k)


class Trig:
    """Trigonometric polynomial ``sum_k c_k cos(k.phi) + s_k sin(k.phi)``.

    ``k`` runs over integer wave vectors (the link angles of Eq. 1 are integer
    combinations of the shape angles), normalised so that the first non-zero
    entry is positive; coefficients are expanded sympy polynomials free of
    ``phi``.  Products use the product-to-sum identities on the wave vectors,
    so the kinetic energy and Rayleigh function come out canonical (every
    cancelling term is an exact zero) without calling ``TR8``/``simplify``
    on large expanded expressions, whose cost grows quickly with the number of links.
    """

    __slots__ = ("m", "terms")

    def __init__(self, m: int, terms: dict | None = None):
        self.m = m
        self.terms = terms or {}

    @classmethod
    def const(cls, m: int, c) -> Trig:
        return cls(m)._add((0,) * m, sp.sympify(c), sp.Integer(0))

    def _add(self, k: tuple, c, s) -> Trig:
        nz = next((v for v in k if v != 0), 0)
        if nz < 0:
            k, s = tuple(-v for v in k), -s
        if nz == 0:
            s = sp.Integer(0)
        oc, os_ = self.terms.get(k, (sp.Integer(0), sp.Integer(0)))
        c, s = canon_coefficient(oc + c), canon_coefficient(os_ + s)
        if c == 0 and s == 0:
            self.terms.pop(k, None)
        else:
            self.terms[k] = (c, s)
        return self

    def __add__(self, other: Trig) -> Trig:
        # Both operands hold expanded coefficients under normalised wave vectors; the sum of
        # two expanded sums is expanded (Add only collects like terms), so no expand here.
        out = Trig(self.m, dict(self.terms))
        zero = sp.Integer(0)
        for k, (c, s) in other.terms.items():
            oc, os_ = out.terms.get(k, (zero, zero))
            c, s = oc + c, os_ + s
            if c == 0 and s == 0:
                out.terms.pop(k, None)
            else:
                out.terms[k] = (c, s)
        return out

    def __neg__(self) -> Trig:
        return self.map(lambda c: -c)

    def __sub__(self, other: Trig) -> Trig:
        return self + (-other)

    def __mul__(self, other) -> Trig:
        if not isinstance(other, Trig):
            return self.map(lambda c: c * other)
        half = sp.Rational(1, 2)
        parts: dict = {}  # wave vector -> ([cos contributions], [sin contributions]), expanded once at the end
        for ka, (ca, sa) in self.terms.items():
            for kb, (cb, sb) in other.terms.items():
                kp = tuple(x + y for x, y in zip(ka, kb))
                km = tuple(x - y for x, y in zip(ka, kb))
                # cos A cos B, sin A sin B, sin A cos B, cos A sin B
                _collect(parts, kp, half * (ca * cb - sa * sb), half * (sa * cb + ca * sb))
                _collect(parts, km, half * (ca * cb + sa * sb), half * (sa * cb - ca * sb))
        out = Trig(self.m)
        for k, (cs, ss) in parts.items():
            out._add(k, sp.Add(*cs), sp.Add(*ss))
        return out

    def map(self, f) -> Trig:
        """Apply ``f`` to every coefficient."""
        out = Trig(self.m)
        for k, (c, s) in self.terms.items():
            out._add(k, f(c), f(s))
        return out

    def diff(self, j: int) -> Trig:
        """Derivative with respect to ``phi_j`` (coefficients are phi-free)."""
        out = Trig(self.m)
        for k, (c, s) in self.terms.items():
            if k[j]:
                out._add(k, k[j] * s, -k[j] * c)
        return out

    def flipped(self, js) -> Trig:
        """The polynomial with ``phi_j -> -phi_j`` for every ``j`` in ``js``."""
        # Flipping is injective on normalised wave vectors (k1' = -k2' would need k1 = -k2, both normalised):
        # each term moves to its own place, its coefficients already expanded; only a sine whose wave
        # vector is renormalised changes sign (and is expanded as _add would).
        out = Trig(self.m)
        for k, (c, s) in self.terms.items():
            kf = tuple(-v if j in js else v for j, v in enumerate(k))
            if next((v for v in kf if v != 0), 0) < 0:
                kf, s = tuple(-v for v in kf), canon_coefficient(-s)
            out.terms[kf] = (c, s)
        return out

    @classmethod
    def from_expr(cls, expr: sp.Expr, phi: list) -> Trig:
        """Parse an expression linear in sin/cos of integer combinations of ``phi``.

        Terms are gathered per wave vector and each coefficient expanded once (not once per
        term, which made parsing quadratic in the terms of a wave vector), and each distinct
        trigonometric argument is resolved into its wave vector once.

        Raises
        ------
        ValueError
            If a term multiplies two trigonometric factors or an argument is
            not an integer combination of ``phi``.
        """
        m = len(phi)
        parts: dict = {}  # wave vector -> ([cos coefficients], [sin coefficients]), as in __mul__
        waves: dict = {}  # trigonometric argument -> wave vector
        zero = sp.Integer(0)
        for term in sp.Add.make_args(sp.expand(expr)):
            factors = sp.Mul.make_args(term)
            trig = [f for f in factors if isinstance(f, (sp.sin, sp.cos))]
            if len(trig) > 1 or any(
                isinstance(f.as_base_exp()[0], (sp.sin, sp.cos)) and f.as_base_exp()[1] != 1 for f in factors
            ):
                raise ValueError(f"not linear in sin/cos: {term}")
            if not trig:
                _collect(parts, (0,) * m, term, zero)
                continue
            f = trig[0]
            if f.args[0] not in waves:
                waves[f.args[0]] = _wave_vector(f, phi)
            k, coef = waves[f.args[0]], term / f
            _collect(parts, k, *((coef, zero) if isinstance(f, sp.cos) else (zero, coef)))
        out = cls(m)
        for k, (cs, ss) in parts.items():
            out._add(k, sp.Add(*cs), sp.Add(*ss))
        return out

    def is_zero(self) -> bool:
        return not self.terms

    def expr(self, phi: list) -> sp.Expr:
        total = sp.Integer(0)
        for k, (c, s) in self.terms.items():
            arg = sum(v * p for v, p in zip(k, phi))
            total += c * sp.cos(arg) + s * sp.sin(arg)
        return total


class TrigVec:
    """Planar vector with :class:`Trig` components."""

    __slots__ = ("x", "y")

    def __init__(self, x: Trig, y: Trig):
        self.x, self.y = x, y

    @classmethod
    def zero(cls, m: int) -> TrigVec:
        return cls(Trig(m), Trig(m))

    @classmethod
    def unit(cls, k: tuple) -> TrigVec:
        """``(cos(k.phi), sin(k.phi))``."""
        m = len(k)
        return cls(Trig(m)._add(k, sp.Integer(1), sp.Integer(0)), Trig(m)._add(k, sp.Integer(0), sp.Integer(1)))

    def __add__(self, o: TrigVec) -> TrigVec:
        return TrigVec(self.x + o.x, self.y + o.y)

    def __sub__(self, o: TrigVec) -> TrigVec:
        return TrigVec(self.x - o.x, self.y - o.y)

    def __mul__(self, c) -> TrigVec:
        return TrigVec(self.x * c, self.y * c)

    def perp(self) -> TrigVec:
        """Rotation by +90 degrees (the matrix ``[[0, -1], [1, 0]]``)."""
        return TrigVec(-self.y, self.x)

    def diff(self, j: int) -> TrigVec:
        return TrigVec(self.x.diff(j), self.y.diff(j))

    def dot(self, o: TrigVec) -> Trig:
        return self.x * o.x + self.y * o.y

    def matrix(self, phi: list) -> sp.Matrix:
        return sp.Matrix([self.x.expr(phi), self.y.expr(phi)])


def derivative(expr: sp.Expr, v: sp.Symbol) -> sp.Expr:
    """``sympy.diff(expr, v)`` for sums, products, integer powers, sin and cos: the same result.

    The same rules as sympy's ``_eval_derivative`` of ``Add``, ``Pow`` and ``sin``/``cos``
    (chain rule) and the first-order Leibniz rule of ``Mul._eval_derivative_n_times``,
    so the expression built is identical (tested against ``diff``); only the ``Derivative``
    object and dispatch that ``diff`` creates for every node are skipped (most of the
    cost on the Rayleigh function of three links, ~2000 operations).  Any other node
    goes to ``diff``.
    """
    if not expr.has(v):
        return sp.Integer(0)
    if expr == v:
        return sp.Integer(1)
    if expr.is_Add:
        return expr.func(*[derivative(a, v) for a in expr.args])
    if expr.is_Mul:  # the Leibniz rule of Mul._eval_derivative_n_times, n = 1
        args = list(expr.args)
        terms = []
        for i in range(len(args)):
            d = derivative(args[i], v)
            terms.append(sp.Mul(*args[:i], d, *args[i + 1 :]))
        return sp.Add(*terms)
    if expr.is_Pow and expr.exp.is_Integer:
        return expr * (derivative(expr.base, v) * expr.exp / expr.base)
    if isinstance(expr, (sp.sin, sp.cos)):
        arg = expr.args[0]
        da = derivative(arg, v)
        if da.is_zero:
            return sp.Add()
        df = sp.cos(arg) if isinstance(expr, sp.sin) else -sp.sin(arg)
        return sp.Add(df * da)
    return sp.diff(expr, v)


_FLOAT_FUNCS = {sp.sin: math.sin, sp.cos: math.cos, sp.tan: math.tan, sp.exp: math.exp, sp.log: math.log}


def evaluate_float(expr: sp.Expr, values: dict) -> complex | float:
    """Value of ``expr`` at ``values`` (symbol -> float), in double precision.

    A direct walk of the expression tree: what ``lambdify(syms, expr, "math")`` computes,
    without generating and compiling code for a single evaluation (that costs ~20 ms
    per expression, the walk a fraction of a millisecond).  Nodes other than numbers,
    symbols, ``Add``, ``Mul``, ``Pow`` and sin/cos/tan/exp/log fall back to sympy's
    own numeric evaluation of the node.

    Raises
    ------
    ZeroDivisionError
        Where the expression divides by an exact zero (as the lambdified function would).
    """
    if expr.is_Symbol:
        return values[expr]
    if expr.is_Number:
        return float(expr) if expr.is_real else complex(expr)
    args = [evaluate_float(a, values) for a in expr.args]
    if expr.is_Add:
        return sum(args)
    if expr.is_Mul:
        return math.prod(args)
    if expr.is_Pow:
        base, exp = args
        return base ** int(exp) if expr.exp.is_Integer else base**exp
    f = _FLOAT_FUNCS.get(type(expr))
    if f is not None:
        return f(args[0])
    return complex(expr.xreplace({k: sp.Float(v) for k, v in values.items()}))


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
