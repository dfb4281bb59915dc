"""An independent formulation of the equations of motion: Euler-Lagrange in inertial coordinates.

The Lagrangian of the full system in ``(x, y, theta, phi)`` with the Rayleigh function of
Eq. (5), the three fiber accelerations from :func:`sympy.solve`.  It shares nothing with
:mod:`paperrepro.model.derivation` but the kinematics of Eqs. (1)-(4), so it checks the
body-frame derivation (tests) and is the naive baseline of the benchmarks.
"""

from __future__ import annotations

import sympy as sp


def naive_model():
    """The naive baseline's right-hand side: sympy-solved accelerations, lambdify without cse."""
    t = sp.Symbol("t")
    x, y, th, ph = (sp.Function(n)(t) for n in ("x", "y", "th", "ph"))
    M, J, L, mu, nu, d1, d2 = sp.symbols("M J L mu nu d1 d2")
    a1, a2 = th - ph, th + ph
    e1 = sp.Matrix([sp.cos(a1), sp.sin(a1)])
    e2 = sp.Matrix([sp.cos(a2), sp.sin(a2)])
    c = sp.Matrix([x, y])
    p1, p2 = c - L / 2 * (e1 + e2), c + L / 2 * (e1 + e2)
    T = (M * (p1.diff(t).dot(p1.diff(t)) + p2.diff(t).dot(p2.diff(t))) + J * (a1.diff(t) ** 2 + a2.diff(t) ** 2)) / 2
    P = 0
    for p, e, dd in ((p1, e1, d1), (p2, e2, d2)):
        v = (p + dd * e).diff(t)
        P += (mu * e.dot(v) ** 2 + nu * sp.Matrix([-e[1], e[0]]).dot(v) ** 2) / 2
    q = [x, y, th]
    qd = [s.diff(t) for s in q]
    eqs = [sp.diff(T, qdi).diff(t) - sp.diff(T, qi) + sp.diff(P, qdi) for qi, qdi in zip(q, qd)]
    X, Y, TH, VX, VY, W, PH, DPH, DDPH, AX, AY, AT = sp.symbols("X Y TH VX VY W PH DPH DDPH AX AY AT")
    rep = {
        ph.diff(t, 2): DDPH,
        ph.diff(t): DPH,
        x.diff(t, 2): AX,
        y.diff(t, 2): AY,
        th.diff(t, 2): AT,
        x.diff(t): VX,
        y.diff(t): VY,
        th.diff(t): W,
    }
    eqs = [e.subs(rep).subs({x: X, y: Y, th: TH, ph: PH}) for e in eqs]
    sol = sp.solve(eqs, [AX, AY, AT], dict=True)[0]
    f = sp.lambdify(
        [X, Y, TH, VX, VY, W, PH, DPH, DDPH, M, J, L, mu, nu, d1, d2],
        [sol[AX], sol[AY], sol[AT]],
        modules="numpy",
        cse=False,
    )
    return f
