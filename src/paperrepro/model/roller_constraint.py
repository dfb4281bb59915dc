"""The exact roller racer's constraints in null-space form (Sec. 4.6), symbolically, for two links.

Both wheels roll without sideways slip: ``v_perp_i = 0`` (Eq. 4) for ``i = 1, 2``. The two
constraints are linear in the body velocities, ``C(phi) xi + c(phi) dphi = 0``, so the allowed
``xi`` form the line ``xi = N(phi) s + xi_p(phi) dphi`` (``N`` spans the null space of ``C``,
``xi_p`` is the least-norm particular solution). The fiber equation projected on ``N`` gives
the one remaining rate ``ds/dt``.

Parameter-free and seconds of sympy: :func:`paperrepro.model.derivation.derive_upm` does it once
for two links and the derivation pickle carries it; every job that simulates the exact roller
racer only compiles it.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from paperrepro.model.normal_forms import canon
from paperrepro.model.trig import derivative

__all__ = ["RollerConstraint", "roller_constraint"]


@dataclass(frozen=True)
class RollerConstraint:
    """Null-space form of the two no-slip constraints (Sec. 4.6).

    Attributes
    ----------
    s, ds : sympy.Symbol
        Coordinate along the null space (m/s) and its time derivative.
    C, c : sympy.Matrix
        Constraint rows ``d v_perp_i / d xi`` (2x3) and ``d v_perp_i / d dphi`` (2x1).
    N, xi_p : sympy.Matrix
        Null-space direction ``C[0] x C[1]`` and particular solution ``-C^T (C C^T)^-1 c``.
    xi : sympy.Matrix
        Body velocities on the constraint, ``N s + xi_p dphi``.
    ds_expr : sympy.Expr
        ``ds/dt`` from the fiber equation (Eq. 16) projected on ``N``.
    """

    s: sp.Symbol
    ds: sp.Symbol
    C: sp.Matrix
    c: sp.Matrix
    N: sp.Matrix
    xi_p: sp.Matrix
    xi: sp.Matrix
    ds_expr: sp.Expr


def constrain(derivation) -> RollerConstraint:
    """Build :class:`RollerConstraint` from a two-link derivation (the costly symbolic part).

    Parameters
    ----------
    derivation : paperrepro.model.derivation.UPMDerivation
        The derivation (its pad velocities, mass matrix and symbols); :func:`derive_upm` calls
        this module, not the other way round.

    Raises
    ------
    ValueError
        For more than two links (one shape variable).
    """
    if derivation.m != 1:
        raise ValueError("the exact roller racer is implemented for two links (one shape variable)")
    phi, dphi, ddphi = derivation.phi[0], derivation.dphi[0], derivation.ddphi[0]
    vperp = derivation.pad_velocity["perp"]
    C = sp.Matrix([[canon(sp.diff(v, q)) for q in derivation.xi] for v in vperp])
    c = sp.Matrix([canon(sp.diff(v, dphi)) for v in vperp])
    N = C[0, :].T.cross(C[1, :].T).applyfunc(canon)
    G = C * C.T
    # explicit 2x2 inverse (a symbolic .inv() with its simplification is needlessly slow)
    det = G[0, 0] * G[1, 1] - G[0, 1] * G[1, 0]
    G_inv = sp.Matrix([[G[1, 1], -G[0, 1]], [-G[1, 0], G[0, 0]]]) / det
    xi_p = -C.T * G_inv * c
    s, ds = sp.symbols("s ds", real=True)
    xi_sub = N * s + xi_p * dphi
    # time derivative of xi along the motion: d/dt = ds d/ds + dphi d/dphi + ddphi d/d(dphi)
    # derivative() builds what sp.diff does, without its per-node dispatch (0.3 s on xi_p)
    d_N, d_xi_p = N.applyfunc(lambda e: derivative(e, phi)), xi_p.applyfunc(lambda e: derivative(e, phi))
    xi_dot = N * ds + d_N * dphi * s + d_xi_p * dphi**2 + xi_p * ddphi
    Mtot = derivation.mass_matrix[0, 0]
    m_tt = derivation.mass_matrix[2, 2]
    m_tp = derivation.mass_matrix[2, 3]
    om = xi_sub[2]
    E = sp.Matrix(
        [
            Mtot * (xi_dot[0] - om * xi_sub[1]),
            Mtot * (xi_dot[1] + om * xi_sub[0]),
            m_tt * xi_dot[2] + sp.diff(m_tt, phi) * dphi * om + m_tp * ddphi + sp.diff(m_tp, phi) * dphi**2,
        ]
    )
    # E is linear in ds through xi_dot = N ds + ...: the coefficient is N^T diag(M, M, m_tt) N
    lin = Mtot * (N[0] ** 2 + N[1] ** 2) + m_tt * N[2] ** 2
    rest = (N.T * E.xreplace({ds: 0}))[0]  # ds is a plain symbol: no subs machinery (0.6 s)
    return RollerConstraint(s, ds, C, c, N, xi_p, xi_sub, -rest / lin)


def roller_constraint(derivation) -> RollerConstraint:
    """The derivation's :class:`RollerConstraint`: the one it carries, or built now if it carries none."""
    return derivation.roller if getattr(derivation, "roller", None) is not None else constrain(derivation)
