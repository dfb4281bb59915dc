"""An independent formulation of the two-link equations of motion: Euler-Lagrange in inertial coordinates.

The Lagrangian (kinetic energy only) of the full system in ``(x, y, theta, phi)`` with the
Rayleigh function of Eq. (5), written from the kinematics of Eqs. (1)-(4) in the plane
(no body frame, no trigonometric-polynomial algebra).  It shares nothing with
:mod:`paperrepro.model.derivation`, so it checks the body-frame derivation (tests) and is
the naive baseline of the benchmarks (:func:`naive_model`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from paperrepro.model.robot import PARAMETERS


@dataclass(frozen=True)
class InertialLagrangian:
    """The two-link robot in inertial coordinates ``q = (x, y, theta)`` with ``phi`` prescribed.

    Attributes
    ----------
    q, dq, ddq : list of sympy.Symbol
        ``(x, y, theta)`` (m, m, rad) and their first and second time derivatives.
    phi, dphi, ddphi : sympy.Symbol
        The shape angle of Eq. (1) (rad) and its derivatives.
    params : list of sympy.Symbol
        Per-link parameters in the order of :data:`paperrepro.model.robot.PARAMETERS`
        (``M1, M2, J1, J2, ...``), as :meth:`paperrepro.model.robot.Robot.values`.
    kinetic : sympy.Expr
        Kinetic energy ``T`` (J).
    rayleigh : sympy.Expr
        Rayleigh function ``P`` of Eq. (5) (W).
    equations : list of sympy.Expr
        The three fiber rows of Eq. (9), ``d/dt dT/dq_dot - dT/dq + dP/dq_dot`` (zero on a motion).
    side_velocity : list of sympy.Expr
        ``v_perp`` of each pad (Eq. 4), m/s.
    """

    q: list
    dq: list
    ddq: list
    phi: sp.Symbol
    dphi: sp.Symbol
    ddphi: sp.Symbol
    params: list
    kinetic: sp.Expr
    rayleigh: sp.Expr
    equations: list
    side_velocity: list


def _time_functions():
    t = sp.Symbol("t")
    return t, [sp.Function(n)(t) for n in ("x", "y", "th", "ph")]


@lru_cache(maxsize=1)
def inertial_lagrangian() -> InertialLagrangian:
    """Build (once per process) :class:`InertialLagrangian` for two links with their own ``M, J, L, mu, nu, d``."""
    t, (x, y, th, ph) = _time_functions()
    par = {key: sp.symbols(f"{key}1 {key}2", real=True) for key in PARAMETERS}
    M, J, L = par["M"], par["J"], par["L"]
    a = (th - ph, th + ph)  # Eq. (1): theta = mean angle, phi = (alpha_2 - alpha_1)/2
    e = [sp.Matrix([sp.cos(ai), sp.sin(ai)]) for ai in a]
    c = sp.Matrix([x, y])  # centre of mass of the system
    p1 = c - M[1] / (M[0] + M[1]) * (L[0] * e[0] + L[1] * e[1])  # joint: p1 + L1 e1 = p2 - L2 e2
    centres = (p1, p1 + L[0] * e[0] + L[1] * e[1])
    T = sum(M[i] * centres[i].diff(t).dot(centres[i].diff(t)) + J[i] * a[i].diff(t) ** 2 for i in range(2)) / 2
    P, side = 0, []
    for i in range(2):
        v = (centres[i] + par["d"][i] * e[i]).diff(t)  # pad velocity (Eqs. 3-4)
        normal = sp.Matrix([-e[i][1], e[i][0]])
        P += (par["mu"][i] * e[i].dot(v) ** 2 + par["nu"][i] * normal.dot(v) ** 2) / 2
        side.append(normal.dot(v))
    q = [x, y, th]
    eqs = [sp.diff(T, qi.diff(t)).diff(t) - sp.diff(T, qi) + sp.diff(P, qi.diff(t)) for qi in q]
    Q = list(sp.symbols("x y theta", real=True))
    dQ = list(sp.symbols("dx dy dtheta", real=True))
    ddQ = list(sp.symbols("ddx ddy ddtheta", real=True))
    PH, DPH, DDPH = sp.symbols("phi dphi ddphi", real=True)
    rep = {ph.diff(t, 2): DDPH, ph.diff(t): DPH, **{qi.diff(t, 2): s for qi, s in zip(q, ddQ)}}
    rep |= {qi.diff(t): s for qi, s in zip(q, dQ)}
    to_symbols = {**dict(zip(q, Q)), ph: PH}

    def plain(expr):
        return expr.subs(rep).subs(to_symbols)

    return InertialLagrangian(
        q=Q,
        dq=dQ,
        ddq=ddQ,
        phi=PH,
        dphi=DPH,
        ddphi=DDPH,
        params=[s for key in PARAMETERS for s in par[key]],
        kinetic=plain(T),
        rayleigh=plain(P),
        equations=[plain(eq) for eq in eqs],
        side_velocity=[plain(v) for v in side],
    )


def naive_model():
    """The naive baseline's right-hand side: sympy-solved accelerations, lambdify without cse.

    Identical links (``M, J, L, mu, nu`` shared, pads ``d1, d2``); returns
    ``f(X, Y, TH, VX, VY, W, PH, DPH, DDPH, M, J, L, mu, nu, d1, d2) -> [x_dd, y_dd, theta_dd]``.
    """
    lag = inertial_lagrangian()
    M, J, L, mu, nu, d1, d2 = sp.symbols("M J L mu nu d1 d2")
    shared = dict(zip(lag.params, [M, M, J, J, L, L, mu, mu, nu, nu, d1, d2]))
    eqs = [eq.xreplace(shared) for eq in lag.equations]
    sol = sp.solve(eqs, lag.ddq, dict=True)[0]
    return sp.lambdify(
        [*lag.q, *lag.dq, lag.phi, lag.dphi, lag.ddphi, M, J, L, mu, nu, d1, d2],
        [sol[a] for a in lag.ddq],
        modules="numpy",
        cse=False,
    )
