"""Printed vs derived expressions as presentation MathML, in the paper's notation.

The erratum table (``derive/erratum.csv``) holds both sides as sympy strings;
the derived side comes out of the derivation in multiple-angle form
(``cos(2*phi1)``).  For a reader to set it beside the paper's Eq. (22),
Eq. (26) and the A_D matrix of Sec. 4.5.2 it is rewritten in powers of
``sin phi_1`` and ``cos phi_1`` (the paper's ``s_phi1``, ``c_phi1``), choosing among
a few equivalent forms the one closest to the printed expression, and the
sub-expressions where the two differ are marked (``<mrow class="diff">``).

Rendering uses sympy's presentation MathML printer (``printer='presentation'``)
with three changes of notation: ``sin^2 phi_1`` instead of ``sin(phi_1)^2``,
dotted velocities (``dphi1`` -> phi_1 with a dot) and a marker function for the
difference.  Chromium renders the result natively (MathML Core); no script.
"""

from __future__ import annotations

import itertools
from collections import Counter
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from sympy.printing.mathml import MathMLPresentationPrinter

from paperrepro.model.normal_forms import factor_terms  # sympy's factor_terms, memoised per node

__all__ = ["SYMBOLS", "parse", "paper_form", "mark_differences", "to_mathml", "ErratumFormula", "erratum_formula"]

_NAMES = ("M", "J", "L", "mu", "nu", "d", "d1", "d2", "d3", "phi1", "theta", "dx", "dy", "dtheta", "dphi1")
SYMBOLS = {n: sp.Symbol(n, real=True) for n in _NAMES}
"""The symbols of ``erratum.csv`` (the derivation's names, all real)."""

PHI = SYMBOLS["phi1"]
_S, _C = sp.symbols("_s _c")

_DOTTED = {"dx": ("x", None), "dy": ("y", None), "dtheta": ("θ", None), "dphi1": ("φ", "1")}


class Marked(sp.Function):
    """Unevaluated marker around a sub-expression that differs between printed and derived."""

    nargs = 1


def parse(text: str) -> sp.Expr:
    """A sympy expression from its ``str`` in ``erratum.csv`` (only :data:`SYMBOLS` allowed).

    Raises
    ------
    ValueError
        If ``text`` uses a name that is not one of the derivation's symbols.
    """
    expr = sp.sympify(str(text), locals=dict(SYMBOLS))
    unknown = {s.name for s in expr.free_symbols} - set(_NAMES)
    if unknown:
        raise ValueError(f"unknown symbol(s) {sorted(unknown)} in expression {text!r}")
    return expr


# ----------------------------------------------------------------------------------------
# sin^2 / cos^2 forms
# ----------------------------------------------------------------------------------------


def _to_sc(expr: sp.Expr) -> sp.Expr:
    """``expr`` with multiple angles of phi_1 expanded and sin/cos(phi_1) replaced by ``_s``, ``_c``."""
    e = sp.expand_trig(expr)
    return e.xreplace({sp.sin(PHI): _S, sp.cos(PHI): _C})


@lru_cache(maxsize=1024)
def _reduce(poly: sp.Expr, eliminate: str) -> sp.Expr:
    """Reduce a polynomial in ``_s, _c`` modulo sin^2 + cos^2 = 1.

    ``eliminate`` is ``"c"`` (no even power of cos left), ``"s"`` (no even power of sin) or
    ``"homogeneous"`` (every term raised to the top trigonometric degree by (sin^2 + cos^2)^k).
    """
    p = sp.expand(poly)
    if eliminate in ("c", "s"):
        gens = (_C, _S) if eliminate == "c" else (_S, _C)
        _, rem = sp.reduced(p, [_S**2 + _C**2 - 1], *gens, order="lex")
        return rem
    terms = sp.Add.make_args(p)
    degree = [sp.Poly(t, _S, _C).total_degree() for t in terms]
    top = max(degree)
    if any((top - k) % 2 for k in degree):
        return p
    return sp.expand(sp.Add(*[t * (_S**2 + _C**2) ** ((top - k) // 2) for t, k in zip(terms, degree)]))


@lru_cache(maxsize=1024)
def _from_sc(expr: sp.Expr) -> sp.Expr:
    return factor_terms(sp.factor(expr)).xreplace({_S: sp.sin(PHI), _C: sp.cos(PHI)})


@lru_cache(maxsize=1024)
def _trig_form(expr: sp.Expr) -> sp.Expr:
    """``factor_terms(trigsimp(expr))``, once per expression."""
    return factor_terms(sp.trigsimp(expr))


def _forms(expr: sp.Expr, trigsimp: bool = True) -> list[sp.Expr]:
    """Equivalent forms of ``expr`` in powers of sin phi_1 and cos phi_1 (numerator and denominator reduced apart).

    With ``trigsimp``, :func:`_trig_form` of ``expr`` is a candidate too (it recombines
    products of sines and cosines of phi_1 and theta into sums of angles, as the paper prints
    the pad velocities of Sec. 4.1, and keeps multiple angles).
    """
    sc = list(_sc_forms(expr))
    return [_trig_form(expr), *sc] if trigsimp else sc


@lru_cache(maxsize=1024)
def _sc_forms(expr: sp.Expr) -> tuple[sp.Expr, ...]:
    """The powers-of-sin/cos forms of :func:`_forms`, once per expression: erratum rows repeat derived terms
    (Sec. 4.2 and 4.4.1, the pad cases of Sec. 4.5.2) and pad velocities share coefficients."""
    num, den = sp.fraction(sp.together(_to_sc(expr)))
    kinds = ("homogeneous", "c", "s")
    # the three reductions often coincide (a constant denominator): each distinct one is factored once
    nums = {_from_sc(r) for r in {_reduce(num, k) for k in kinds}}
    dens = {_from_sc(r) for r in {_reduce(den, k) for k in kinds}}
    return tuple(factor_terms(n / d) for n, d in itertools.product(nums, dens))


def _closest(forms: list[sp.Expr], like: sp.Expr | None) -> sp.Expr:
    """The first form of least ``(marked size against like, count_ops, srepr)``, each key computed only for ties."""
    forms = list(dict.fromkeys(forms))  # equal forms cost the same: the first one stands for them
    if like is not None:
        sizes = [_marked_size(mark_differences(like, f)[1]) for f in forms]
        forms = [f for f, k in zip(forms, sizes) if k == min(sizes)]
    if len(forms) > 1:
        ops = [sp.count_ops(f) for f in forms]
        forms = [f for f, k in zip(forms, ops) if k == min(ops)]
    return forms[0] if len(forms) == 1 else min(forms, key=sp.srepr)


_VELOCITIES = tuple(SYMBOLS[n] for n in ("dx", "dy", "dtheta", "dphi1"))


def _by_velocity(expr: sp.Expr, like: sp.Expr | None) -> sp.Expr:
    """A polynomial in the velocities (pad velocities, kinetic energy): each coefficient in its closest form."""
    vel = [v for v in _VELOCITIES if expr.has(v) or (like is not None and like.has(v))]
    poly = sp.Poly(sp.expand(expr), *vel)
    ref = sp.Poly(sp.expand(like), *vel) if like is not None else None
    terms = []
    for monom, coeff in poly.terms():
        target = ref.coeff_monomial(monom) if ref is not None else None
        target = _trig_form(target) if target is not None else None
        mono = sp.Mul(*[v**k for v, k in zip(vel, monom)])
        terms.append(_closest(_forms(coeff), target) * mono)
    return sp.Add(*terms)


def paper_form(expr: sp.Expr, like: sp.Expr | None = None) -> sp.Expr:
    """``expr`` in powers of sin phi_1, cos phi_1 (no multiple angles), closest to ``like``.

    Parameters
    ----------
    expr : sympy.Expr
        A derived expression (e.g. a drift coefficient of Eq. 16).
    like : sympy.Expr, optional
        The printed expression: among the equivalent forms, the one with the fewest
        marked differences from it is returned (ties: the shortest).

    Returns
    -------
    sympy.Expr
        Mathematically equal to ``expr``; without multiple angles unless ``expr`` is a polynomial in
        the velocities (kinetic energy, pad velocities), whose coefficients may keep trigsimp's form.
    """
    like = factor_terms(like) if like is not None else None
    if any(expr.has(v) for v in _VELOCITIES):
        return _by_velocity(expr, like)
    # A coefficient of Eq. 16 (a ratio of polynomials in sin, cos of phi_1): only the powers-of-sin/cos
    # forms, as the paper prints Eq. 22, Eq. 26 and A_D.  trigsimp's form keeps the multiple angles of the
    # derivation (cos(4 phi_1) over a simplified denominator); it is not the closest and costs ~2.7 s.
    return _closest(_forms(expr, trigsimp=False), like)


# ----------------------------------------------------------------------------------------
# marking the differences
# ----------------------------------------------------------------------------------------


def _marked_size(expr: sp.Expr) -> int:
    return sum(sp.count_ops(m.args[0]) + 1 for m in expr.atoms(Marked))


def _mark(expr: sp.Expr) -> sp.Expr:
    """Mark ``expr`` whole; a negative term keeps its sign outside the mark (so it prints as ``- [..]``)."""
    if expr.could_extract_minus_sign() and expr != -1:
        return -Marked(-expr)
    return Marked(expr)


def _common(a: list, b: list) -> tuple[list, list, list]:
    ca, cb = Counter(a), Counter(b)
    both = ca & cb
    return list(both.elements()), list((ca - both).elements()), list((cb - both).elements())


def _pair_terms(ra: list, rb: list) -> list[tuple]:
    """Pair the remaining terms of two sums by the number of factors they share (greedy)."""
    pairs, rb = [], list(rb)
    for ta in ra:
        score = [len(_common(list(sp.Mul.make_args(ta)), list(sp.Mul.make_args(tb)))[0]) for tb in rb]
        if score and max(score) > 0:
            k = score.index(max(score))
            pairs.append((ta, rb.pop(k)))
        else:
            pairs.append((ta, None))
    pairs += [(None, tb) for tb in rb]
    return pairs


def _diff_add(a: sp.Expr, b: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    same, ra, rb = _common(list(sp.Add.make_args(a)), list(sp.Add.make_args(b)))
    out_a, out_b = list(same), list(same)
    for ta, tb in _pair_terms(ra, rb):
        if ta is None:
            out_b.append(_mark(tb))
        elif tb is None:
            out_a.append(_mark(ta))
        else:
            ma, mb = mark_differences(ta, tb)
            out_a.append(ma)
            out_b.append(mb)
    return sp.Add(*out_a, evaluate=False), sp.Add(*out_b, evaluate=False)


def _kind(f: sp.Expr) -> tuple:
    """What a factor is, for pairing the factors of two products (bases of powers compared by exponent)."""
    if f.is_Pow:
        return ("pow", f.exp, _kind(f.base))
    if f.is_Add:
        return ("add",)
    if f.is_Symbol:
        return ("symbol",)
    return ("other", type(f).__name__)


def _pair_factors(ra: list, rb: list) -> tuple[list, list]:
    out_a, out_b, rb = [], [], list(rb)
    for fa in ra:
        match = [k for k, fb in enumerate(rb) if _kind(fb) == _kind(fa)]
        if match and len(ra) == len(rb) or len(match) == 1:
            ma, mb = mark_differences(fa, rb.pop(match[0]))
            out_a.append(ma)
            out_b.append(mb)
        else:
            out_a.append(_mark(fa))
    return out_a, out_b + [_mark(f) for f in rb]


def _product(k, factors: list) -> sp.Expr:
    if k != -1 and k.could_extract_minus_sign() and k.is_Mul:  # -[2]: keep the -1 first, so it prints as a sign
        return sp.Mul(*k.args, *factors, evaluate=False)
    head = [k] if k != 1 else []
    if not head and len(factors) == 1:
        return factors[0]
    return sp.Mul(*head, *factors, evaluate=False)


def _mark_coefficient(k: sp.Expr) -> sp.Expr:
    """A differing numeric coefficient marked, its sign kept outside (``-[2]``), or a marked sign alone."""
    if k == -1:
        return Marked(sp.Integer(-1))
    return -Marked(-k) if k < 0 else Marked(k)


def _diff_mul_once(a: sp.Expr, b: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    ka, fa = a.as_coeff_mul()
    kb, fb = b.as_coeff_mul()
    same, ra, rb = _common(list(fa), list(fb))
    ra, rb = _pair_factors(ra, rb)
    if ka != kb:
        ka, kb = (_mark_coefficient(ka) if ka != 1 else ka), (_mark_coefficient(kb) if kb != 1 else kb)
    return _product(ka, same + ra), _product(kb, same + rb)


def _flip_sum(b: sp.Expr) -> sp.Expr | None:
    """``b`` with its coefficient and one sum factor both negated (the same value), if it has a sum factor."""
    k, fb = b.as_coeff_mul()
    for i, f in enumerate(fb):
        if f.is_Add:
            return sp.Mul(-k, *fb[:i], -f, *fb[i + 1 :], evaluate=False)
    return None


def _diff_mul(a: sp.Expr, b: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    best = _diff_mul_once(a, b)
    flipped = _flip_sum(b) if a.as_coeff_mul()[0] != b.as_coeff_mul()[0] else None
    if flipped is not None:
        other = _diff_mul_once(a, flipped)
        if _marked_size(other[0]) + _marked_size(other[1]) < _marked_size(best[0]) + _marked_size(best[1]):
            best = other
    return best


def mark_differences(a: sp.Expr, b: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """Wrap the sub-expressions where ``a`` and ``b`` differ in :class:`Marked`.

    The comparison is structural (the two are displayed as they are): common
    factors of products and common terms of sums stay unmarked, remaining terms
    of two sums are paired by the factors they share, and the pairs compared in
    turn.  With ``mu`` and ``nu`` swapped in ``-(nu c^2 + mu s^2)/M`` only the
    two friction coefficients end up marked.
    """
    if a == b:
        return a, b
    if a.is_Add and b.is_Add:
        return _diff_add(a, b)
    if a.is_Mul and b.is_Mul:
        return _diff_mul(a, b)
    if a.is_Pow and b.is_Pow and a.exp == b.exp and (a.base.is_Add or a.base.is_Mul):
        ma, mb = mark_differences(a.base, b.base)
        return sp.Pow(ma, a.exp, evaluate=False), sp.Pow(mb, b.exp, evaluate=False)
    if a.is_Mul and not b.is_Add:
        return _diff_mul(a, sp.Mul(1, b, evaluate=False))
    if b.is_Mul and not a.is_Add:
        return _diff_mul(sp.Mul(1, a, evaluate=False), b)
    return _mark(a), _mark(b)


# ----------------------------------------------------------------------------------------
# printing
# ----------------------------------------------------------------------------------------


def _negate(term: sp.Expr) -> sp.Expr:
    """``-term`` without reordering an unevaluated product that starts with -1."""
    if term.is_Mul and term.args and term.args[0] == -1:
        rest = term.args[1:]
        return rest[0] if len(rest) == 1 else sp.Mul(*rest, evaluate=False)
    return -term


class _PaperPrinter(MathMLPresentationPrinter):
    """sympy's presentation printer with the paper's trig and velocity notation and :class:`Marked`."""

    def _el(self, tag: str, text: str | None = None, **attrs):
        el = self.dom.createElement(tag)
        if text is not None:
            el.appendChild(self.dom.createTextNode(text))
        for k, v in attrs.items():
            el.setAttribute(k, v)
        return el

    def _row(self, *children):
        row = self._el("mrow")
        for c in children:
            row.appendChild(c)
        return row

    def _trig_arg(self, arg):
        return self._print(arg) if arg.is_Symbol else self._row(self._l_paren(), self._print(arg), self._r_paren())

    def _print_Function(self, e):
        if isinstance(e, sp.sin | sp.cos):
            return self._row(self._el("mi", type(e).__name__), self._el("mo", "\u2061"), self._trig_arg(e.args[0]))
        return super()._print_Function(e)

    def _print_Pow(self, e):
        if isinstance(e.base, sp.sin | sp.cos) and e.exp.is_Integer and e.exp > 0:
            sup = self._el("msup")
            sup.appendChild(self._el("mi", type(e.base).__name__))
            sup.appendChild(self._print(e.exp))
            return self._row(sup, self._el("mo", "\u2061"), self._trig_arg(e.base.args[0]))
        return super()._print_Pow(e)

    def _print_Symbol(self, sym, style="plain"):
        if sym.name in _DOTTED:
            name, sub = _DOTTED[sym.name]
            over = self._el("mover", accent="true")
            over.appendChild(self._el("mi", name))
            over.appendChild(self._el("mo", "\u02d9"))
            if sub is None:
                return over
            msub = self._el("msub")
            msub.appendChild(over)
            msub.appendChild(self._el("mn", sub))
            return msub
        return super()._print_Symbol(sym, style)

    def _print_Add(self, expr, order=None):
        """As sympy's, with a term led by a factor -1 (kept unevaluated) printed as a subtraction."""
        row = self._el("mrow")
        for k, term in enumerate(self._as_ordered_terms(expr, order=order)):
            negative = term.could_extract_minus_sign() or (term.is_Mul and term.args and term.args[0] == -1)
            if k:
                row.appendChild(self._el("mo", "\u2212" if negative else "+"))
            elif negative:
                row.appendChild(self._el("mo", "\u2212"))
            row.appendChild(self._print(_negate(term) if negative else term))
        return row

    def _print_Marked(self, e):
        inner = e.args[0]
        if inner == -1:
            body = self._row(self._l_paren(), self._el("mo", "\u2212"), self._el("mn", "1"), self._r_paren())
        elif inner.is_Add:
            body = self._row(self._l_paren(), self._print(inner), self._r_paren())
        else:
            body = self._print(inner)
        row = self._row(body)
        row.setAttribute("class", "diff")
        row.setAttribute("mathbackground", "#ffe08a")
        return row


def to_mathml(expr: sp.Expr, display: bool = False) -> str:
    """A ``<math>`` element for ``expr`` (presentation MathML, paper notation)."""
    body = _PaperPrinter({"order": "old"}).doprint(expr).replace("&InvisibleTimes;", "&#8290;")  # valid XML too
    mode = ' display="block"' if display else ' displaystyle="true"'
    return f'<math xmlns="http://www.w3.org/1998/Math/MathML"{mode}>{body}</math>'


@dataclass(frozen=True)
class ErratumFormula:
    """One erratum row typeset: printed and derived MathML, whether they differ."""

    printed: str
    derived: str
    differs: bool


def erratum_formula(printed: str, derived: str) -> ErratumFormula:
    """Typeset one row of ``erratum.csv``: derived in the form closest to printed, differences marked."""
    p = factor_terms(parse(printed))
    d = paper_form(parse(derived), like=p)
    mp, md = mark_differences(p, d)
    return ErratumFormula(to_mathml(mp), to_mathml(md), bool(mp.atoms(Marked) or md.atoms(Marked)))
