"""Exact trigonometric-polynomial algebra used by the derivation (Sec. 2, Eqs. 6-16).

Coefficients of the equations of motion are ratios of trigonometric polynomials in the
shape angles ``phi``; :class:`Trig` keeps them as sums ``c_k cos(k.phi) + s_k sin(k.phi)``
with integer wave vectors, so products are exact and cancellations vanish identically
(:mod:`paperrepro.model.parity` decides the parity under ``phi -> -phi`` in it, Lemma 2).
"""

from __future__ import annotations

import math

import sympy as sp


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
