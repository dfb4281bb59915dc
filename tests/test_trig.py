"""Trigonometric-polynomial algebra: exact products, derivatives, parsing, canonical forms, parity (Lemma 2)."""

import numpy as np
import pytest
import sympy as sp

from paperrepro.model.normal_forms import canon, simplify_ratio
from paperrepro.model.parity import ratio_parity
from paperrepro.model.trig import Trig, TrigVec, derivative, evaluate_float

P1, P2 = sp.symbols("phi1 phi2", real=True)
PHI = [P1, P2]


def _value(expr, point):
    return float(expr.subs({P1: point[0], P2: point[1]}))


EXPRS = [
    3 * sp.cos(P1) + sp.sin(P1 - 2 * P2) / 2,
    sp.Symbol("L") * sp.cos(2 * P1 + P2) - 1,
    sp.sin(P2),
]


@pytest.mark.parametrize("a", EXPRS)
@pytest.mark.parametrize("b", EXPRS)
def test_product_is_exact(a, b):
    """Product-to-sum on the wave vectors equals the product of the expressions (rounding only, 1e-13)."""
    a, b = (e.subs(sp.Symbol("L"), sp.Rational(7, 5)) for e in (a, b))
    prod = (Trig.from_expr(a, PHI) * Trig.from_expr(b, PHI)).expr(PHI)
    for point in np.random.default_rng(0).uniform(-3, 3, size=(4, 2)):
        assert abs(_value(prod, point) - _value(a, point) * _value(b, point)) <= 1e-13


def test_cancellation_is_an_exact_zero():
    c = Trig.from_expr(sp.cos(P1), PHI)
    s = Trig.from_expr(sp.sin(P1), PHI)
    assert (c * c + s * s - Trig.const(2, 1)).is_zero()


@pytest.mark.parametrize("expr", EXPRS)
def test_derivative_and_flip(expr):
    t = Trig.from_expr(expr, PHI)
    assert sp.expand(t.diff(1).expr(PHI) - sp.diff(expr, P2)) == 0
    assert sp.expand(sp.expand_trig(t.flipped({0}).expr(PHI) - expr.subs(P1, -P1))) == 0


def test_vector_perp_and_dot():
    u = TrigVec.unit((1, 0))
    assert (u.dot(u) - Trig.const(2, 1)).is_zero()  # unit vector
    assert u.dot(u.perp()).is_zero()  # perpendicular


def test_parse_rejects_products_and_non_integer_waves():
    with pytest.raises(ValueError, match="not linear in sin/cos"):
        Trig.from_expr(sp.sin(P1) * sp.cos(P2), PHI)
    with pytest.raises(ValueError, match="not an integer combination of phi"):
        Trig.from_expr(sp.sin(P1 / 2), PHI)


def test_canon_and_simplify_ratio():
    assert canon(sp.sin(P1) ** 2 + sp.cos(P1) ** 2 - 1) == 0
    ratio = (sp.cos(P1) ** 2 - sp.sin(P1) ** 2) / (1 + sp.cos(P2) ** 2)
    out = simplify_ratio(ratio)
    for point in np.random.default_rng(1).uniform(-3, 3, size=(4, 2)):
        assert abs(_value(out, point) - _value(ratio, point)) <= 1e-14  # rounding only
    assert not any(
        isinstance(f, sp.Pow) and f.exp > 1 and isinstance(f.base, sp.cos) for f in sp.preorder_traversal(out)
    )


@pytest.mark.parametrize(
    "make, expected",
    [
        (lambda p1, p2: sp.expand((sp.cos(p1) + sp.sin(p1)) * sp.cos(p2)) / (sp.cos(p1) + sp.sin(p1)), 1),
        (lambda p1, p2: sp.expand((sp.cos(p1) + sp.sin(p1)) * sp.sin(p1)) / (sp.cos(p1) + sp.sin(p1)), -1),
        (lambda p1, p2: (sp.cos(p1) + sp.sin(p1)) / (2 + sp.cos(p2)), None),
        (lambda p1, p2: sp.sin(p1 - p2) / (3 + sp.cos(p1 + p2)), None),
        (lambda p1, p2: sp.Integer(0) / (3 + sp.cos(p2)), 0),
        (lambda p1, p2: sp.cos(p1) / (2 + sp.sin(p2)), 1),
        (lambda p1, p2: sp.sin(p1) / (2 + sp.cos(p1)), -1),
    ],
)
def test_ratio_parity(make, expected):
    """Definite numerator and denominator, and shared factors of no parity that only the exact ratio test decides."""
    assert ratio_parity(make(P1, P2), PHI, {0}) == expected


V = sp.Symbol("v", real=True)
DIFF_EXPRS = [
    (sp.Symbol("M") * V**2 / 2 + 3 * V * sp.cos(2 * P1)) * sp.sin(P1 - P2) + V,
    sp.expand((V * sp.cos(P1) + sp.Symbol("L") * V**2) ** 2 * sp.cos(P2)) - 7,
    (V + sp.sin(P1) ** 2) / (2 + sp.cos(P2 + V)),
    sp.cos(P1) * sp.Symbol("L"),
]


@pytest.mark.parametrize("expr", DIFF_EXPRS)
@pytest.mark.parametrize("var", [V, P1])
def test_derivative_builds_what_diff_builds(expr, var):
    """Not only equal: the same tree (srepr), so expressions derived with it are unchanged."""
    assert sp.srepr(derivative(expr, var)) == sp.srepr(sp.diff(expr, var))


def test_evaluate_float_matches_lambdify():
    """Tree walk in double precision against the compiled function (rounding only, rtol 1e-13)."""
    expr = (sp.Symbol("L") * sp.cos(2 * P1 - P2) ** 2 - sp.Rational(3, 2)) / (1 + sp.sin(P1) ** 2) + sp.sqrt(P2)
    syms = sorted(expr.free_symbols, key=str)
    f = sp.lambdify(syms, expr, "math")
    for point in np.random.default_rng(3).uniform(0.3, 1.7, size=(4, len(syms))):
        value = evaluate_float(expr, dict(zip(syms, map(float, point))))
        np.testing.assert_allclose(value, f(*point), rtol=1e-13)
    with pytest.raises(ZeroDivisionError):
        evaluate_float(1 / (P1 - P2), {P1: 0.5, P2: 0.5})


def _random_sums(n: int, seed: int = 11) -> list:
    """Expanded sums like the coefficient tables' numerators: rational coefficients, symbols, sin/cos of phi."""
    import random

    rng = random.Random(seed)
    syms = sp.symbols("L M mu nu d1 d2", positive=True)
    trig = [sp.cos(P1), sp.sin(P1 + 2 * P2), sp.cos(2 * P1 - 2 * P2), sp.sin(3 * P1 + 3 * P2), sp.Integer(1)]
    out = []
    for _ in range(n):
        terms = []
        for _ in range(rng.randint(1, 7)):
            coeff = sp.Rational(rng.choice([-3, -2, -1, 1, 2, 5]), rng.choice([1, 1, 2, 3, 6, 9]))
            mono = sp.Mul(*[s ** rng.randint(0, 2) for s in rng.sample(syms, 3)])
            terms.append(coeff * mono * rng.choice(trig))
        common = rng.choice([1, 1, syms[0], syms[1] ** 2 * syms[3], sp.cos(P1) / syms[2], 1 / syms[4] ** 2])
        out.append(sp.expand(sp.Add(*terms) * common))  # a base common to all terms, in numerators or denominators
    return out


FACTOR_CASES = [
    sp.Symbol("x") / 2 + 1,  # sympy leaves the 1/2 in the sum (clear=False)
    sp.Symbol("x") / 6 + sp.Symbol("y") / 3 + sp.Symbol("z") / 2,  # no common base, rational gcd 1/6
    -sp.Symbol("x") - sp.Symbol("y"),
    sp.cos(2 * P1 - 2 * P2) * sp.Symbol("nu") - 3 * sp.Symbol("mu"),  # the argument factored: cos(2*(phi1 - phi2))
    sp.exp(-sp.Symbol("x") - 2) + sp.Symbol("y") * sp.exp(-sp.Symbol("x") - 2),
    (sp.Symbol("x") + 1) * sp.Symbol("y") + (2 * sp.Symbol("x") + 2) * sp.Symbol("z"),  # sums as factors
    sp.Symbol("x") ** sp.Symbol("k") + sp.Symbol("x") ** (2 * sp.Symbol("k")),
    sp.sqrt(2) * sp.Symbol("x") + 2 * sp.Symbol("y"),
    sp.Float(0.5) * sp.Symbol("x") + sp.Symbol("y"),
]


@pytest.mark.parametrize("expr", FACTOR_CASES + _random_sums(120))
def test_factor_terms_is_sympys(expr):
    """The memoised factor_terms builds exactly sympy's expression (same tree, not only equal)."""
    from paperrepro.model.normal_forms import factor_terms

    assert sp.srepr(factor_terms(expr)) == sp.srepr(sp.factor_terms(expr))
    num, den = sp.fraction(expr / (sp.Symbol("M") * 3 + sp.Symbol("J")))
    assert sp.srepr(factor_terms(num / den)) == sp.srepr(sp.factor_terms(num / den))


@pytest.mark.parametrize("flip", [{0}, {1}, {0, 1}])
def test_flipped_is_the_term_by_term_rebuild(flip):
    """flipped moves each term without re-adding: the same canonical terms as building it with _add."""
    expr = 3 * sp.cos(P1 - 2 * P2) + sp.Symbol("L") * sp.sin(2 * P1 + P2) - sp.sin(P2) / 2 + 1
    t = Trig.from_expr(expr, PHI)
    slow = Trig(2)
    for k, (c, s) in t.terms.items():
        slow._add(tuple(-v if j in flip else v for j, v in enumerate(k)), c, s)
    assert t.flipped(flip).terms == slow.terms
