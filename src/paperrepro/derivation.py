"""Symbolic derivation of the equations of motion of an n_L-link UPM system.

Implements Sec. 2 of the paper (Eqs. 1-16) with sympy, for any number of links
``n_L >= 2``.  Nothing here is copied from the paper's printed results: the
equations are built from the kinematics (Eqs. 1-4), the kinetic energy
(Eq. 6) and the Rayleigh dissipation function (Eq. 5).

Conventions (tested against Eqs. 1-5 in ``tests/test_derivation.py``)
---------------------------------------------------------------------
* Link ``i`` has absolute angle ``alpha_i``, unit vector
  ``e_i = (cos alpha_i, sin alpha_i)``, centre ``p_i``, half-length ``L_i``.
  Joint ``i`` connects the front end of link ``i`` to the back end of link
  ``i+1``: ``p_i + L_i e_i = p_{i+1} - L_{i+1} e_{i+1}``.
* ``theta = mean(alpha_i)`` and ``phi_i = (alpha_{i+1} - alpha_i) / n_L``
  (Eq. 1); for two links ``alpha_1 = theta - phi``, ``alpha_2 = theta + phi``.
* Pad ``i`` sits at ``p_i + d_i e_i``: ``d_i`` is a signed distance along the
  link's own unit vector, so ``d_1 = -d_2`` puts both pads at the same distance
  from the joint (Eq. 25) and ``d_1 = d_2`` gives identical links (Eq. 29).
* Friction: ``-mu_i v_par`` along the link, ``-nu_i v_perp`` across it (Eqs. 3-5).
* Body frame (Eq. 14): origin at the system's centre of mass, first axis at
  angle ``theta``.  ``xi = (xi_x, xi_y, omega) = (R(theta)^T c_dot, theta_dot)``.

Reduced equations (Eq. 16)
--------------------------
Because the origin is the centre of mass, the reduced mass matrix is
block-diagonal: ``M_tot`` on both translations and the rotation/shape block
``M_s(phi)``.  The fiber equations are therefore

* translation: ``M_tot * a = -dP/dxi`` where ``a = R(theta)^T c_ddot`` is the
  inertial acceleration of the centre of mass expressed in the body frame;
* rotation: ``d/dt(dT/d theta_dot) = -dP/d theta_dot``.

Following Sec. 4.2 of the paper ("solve for the accelerations of the fiber
variables, then represent them in the body frame by Eq. 14") the left-hand
side of Eq. 16 is read as ``(R^T c_ddot, theta_ddot)``.  The true time
derivative of the body velocity differs by ``omega x xi`` (quadratic terms
``+omega*xi_y`` and ``-omega*xi_x``); the simulation integrates inertial
coordinates, so the choice only affects how coefficients are tabulated, not
trajectories.

Each coefficient is built directly from this block structure (one scalar
division, no matrix inversion, no ``solve``) and simplified on its own.
"""

from __future__ import annotations

import pickle
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.simplify.fu import TR8

__all__ = [
    "UPMDerivation",
    "derive_upm",
    "identical_substitution",
    "PAD_CASES",
    "PAD_CASES_3",
    "pad_cases",
    "reduced_terms_table",
    "save_derivation",
    "load_derivation",
]

# Fiber equations in the order of Eq. (16)
FIBER = ("x", "y", "theta")


def _canon(expr: sp.Expr) -> sp.Expr:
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


def _nested(expr: sp.Expr) -> bool:
    """True if ``expr`` contains a reciprocal of a sum (a fraction inside a sum)."""
    return any(p.exp.is_negative and p.base.is_Add for p in expr.atoms(sp.Pow))


def _simp(expr: sp.Expr) -> sp.Expr:
    """Simplify one coefficient: canonical numerator over canonical denominator.

    The derivation produces ratios of trigonometric polynomials that are already
    linear in sin/cos (see :class:`_Trig`), so ``expand`` alone is canonical and
    exact; ``together``/``TR8`` run only where a nested fraction or a product of
    trigonometric factors is actually present.
    """
    num, den = sp.fraction(expr)
    if _nested(num) or _nested(den):
        num, den = sp.fraction(sp.together(expr))
    num, den = sp.expand(num), sp.expand(den)
    if not _trig_linear(num):
        num = sp.expand(TR8(num))
    if not _trig_linear(den):
        den = sp.expand(TR8(den))
    if num == 0:
        return sp.Integer(0)
    return sp.factor_terms(num) / sp.factor_terms(den)


def _coef(expr: sp.Expr) -> sp.Expr:
    """Canonical polynomial coefficient (the construction keeps coefficients polynomial)."""
    return sp.expand(expr)


class _Trig:
    """Trigonometric polynomial ``sum_k c_k cos(k.phi) + s_k sin(k.phi)``.

    ``k`` runs over integer wave vectors (the link angles of Eq. 1 are integer
    combinations of the shape angles), normalised so that the first non-zero
    entry is positive; coefficients are expanded sympy polynomials free of
    ``phi``.  Products use the product-to-sum identities on the wave vectors,
    so the kinetic energy and Rayleigh function come out canonical (every
    cancelling term is an exact zero) without calling ``TR8``/``simplify``
    on large expanded expressions -- the cost that made three links slow.
    """

    __slots__ = ("m", "terms")

    def __init__(self, m: int, terms: dict | None = None):
        self.m = m
        self.terms = terms or {}

    @classmethod
    def const(cls, m: int, c) -> _Trig:
        return cls(m)._add((0,) * m, sp.sympify(c), sp.Integer(0))

    def _add(self, k: tuple, c, s) -> _Trig:
        nz = next((v for v in k if v != 0), 0)
        if nz < 0:
            k, s = tuple(-v for v in k), -s
        if nz == 0:
            s = sp.Integer(0)
        oc, os_ = self.terms.get(k, (sp.Integer(0), sp.Integer(0)))
        c, s = _coef(oc + c), _coef(os_ + s)
        if c == 0 and s == 0:
            self.terms.pop(k, None)
        else:
            self.terms[k] = (c, s)
        return self

    def __add__(self, other: _Trig) -> _Trig:
        out = _Trig(self.m, dict(self.terms))
        for k, (c, s) in other.terms.items():
            out._add(k, c, s)
        return out

    def __neg__(self) -> _Trig:
        return self.map(lambda c: -c)

    def __sub__(self, other: _Trig) -> _Trig:
        return self + (-other)

    def __mul__(self, other) -> _Trig:
        if not isinstance(other, _Trig):
            return self.map(lambda c: c * other)
        out = _Trig(self.m)
        half = sp.Rational(1, 2)
        for ka, (ca, sa) in self.terms.items():
            for kb, (cb, sb) in other.terms.items():
                kp = tuple(x + y for x, y in zip(ka, kb))
                km = tuple(x - y for x, y in zip(ka, kb))
                # cos A cos B, sin A sin B, sin A cos B, cos A sin B
                out._add(kp, half * (ca * cb - sa * sb), half * (sa * cb + ca * sb))
                out._add(km, half * (ca * cb + sa * sb), half * (sa * cb - ca * sb))
        return out

    def map(self, f) -> _Trig:
        """Apply ``f`` to every coefficient."""
        out = _Trig(self.m)
        for k, (c, s) in self.terms.items():
            out._add(k, f(c), f(s))
        return out

    def diff(self, j: int) -> _Trig:
        """Derivative with respect to ``phi_j`` (coefficients are phi-free)."""
        out = _Trig(self.m)
        for k, (c, s) in self.terms.items():
            if k[j]:
                out._add(k, k[j] * s, -k[j] * c)
        return out

    def flipped(self, js) -> _Trig:
        """The polynomial with ``phi_j -> -phi_j`` for every ``j`` in ``js``."""
        out = _Trig(self.m)
        for k, (c, s) in self.terms.items():
            out._add(tuple(-v if j in js else v for j, v in enumerate(k)), c, s)
        return out

    @classmethod
    def from_expr(cls, expr: sp.Expr, phi: list) -> _Trig:
        """Parse an expression linear in sin/cos of integer combinations of ``phi``.

        Raises
        ------
        ValueError
            If a term multiplies two trigonometric factors or an argument is
            not an integer combination of ``phi``.
        """
        m = len(phi)
        out = cls(m)
        for term in sp.Add.make_args(sp.expand(expr)):
            trig = [f for f in sp.Mul.make_args(term) if isinstance(f, (sp.sin, sp.cos))]
            if len(trig) > 1 or any(isinstance(f.as_base_exp()[0], (sp.sin, sp.cos)) and f.as_base_exp()[1] != 1
                                    for f in sp.Mul.make_args(term)):
                raise ValueError(f"not linear in sin/cos: {term}")
            if not trig:
                out._add((0,) * m, term, sp.Integer(0))
                continue
            f = trig[0]
            coef = term / f
            k = tuple(f.args[0].coeff(p) for p in phi)
            if any(not v.is_Integer for v in k) or sp.expand(f.args[0] - sum(v * p for v, p in zip(k, phi))) != 0:
                raise ValueError(f"argument is not an integer combination of phi: {f}")
            k = tuple(int(v) for v in k)
            if isinstance(f, sp.cos):
                out._add(k, coef, sp.Integer(0))
            else:
                out._add(k, sp.Integer(0), coef)
        return out

    def is_zero(self) -> bool:
        return not self.terms

    def expr(self, phi: list) -> sp.Expr:
        total = sp.Integer(0)
        for k, (c, s) in self.terms.items():
            arg = sum(v * p for v, p in zip(k, phi))
            total += c * sp.cos(arg) + s * sp.sin(arg)
        return total


class _TrigVec:
    """Planar vector with :class:`_Trig` components."""

    __slots__ = ("x", "y")

    def __init__(self, x: _Trig, y: _Trig):
        self.x, self.y = x, y

    @classmethod
    def zero(cls, m: int) -> _TrigVec:
        return cls(_Trig(m), _Trig(m))

    @classmethod
    def unit(cls, k: tuple) -> _TrigVec:
        """``(cos(k.phi), sin(k.phi))``."""
        m = len(k)
        return cls(_Trig(m)._add(k, sp.Integer(1), sp.Integer(0)), _Trig(m)._add(k, sp.Integer(0), sp.Integer(1)))

    def __add__(self, o: _TrigVec) -> _TrigVec:
        return _TrigVec(self.x + o.x, self.y + o.y)

    def __sub__(self, o: _TrigVec) -> _TrigVec:
        return _TrigVec(self.x - o.x, self.y - o.y)

    def __mul__(self, c) -> _TrigVec:
        return _TrigVec(self.x * c, self.y * c)

    def perp(self) -> _TrigVec:
        """Rotation by +90 degrees (the matrix ``[[0, -1], [1, 0]]``)."""
        return _TrigVec(-self.y, self.x)

    def diff(self, j: int) -> _TrigVec:
        return _TrigVec(self.x.diff(j), self.y.diff(j))

    def dot(self, o: _TrigVec) -> _Trig:
        return self.x * o.x + self.y * o.y

    def matrix(self, phi: list) -> sp.Matrix:
        return sp.Matrix([self.x.expr(phi), self.y.expr(phi)])


@dataclass
class UPMDerivation:
    """Result of :func:`derive_upm`: symbols and reduced-equation coefficients.

    All expressions depend on the shape ``phi`` and the link/pad symbols only
    (G-invariance, Sec. 2.6).

    Attributes
    ----------
    n_links : int
        Number of links n_L.
    params : dict[str, list[sympy.Symbol]]
        Per-link symbols ``M, J, L, mu, nu, d`` (units kg, kg m^2, m, N s/m,
        N s/m, m).
    phi, dphi, ddphi : list[sympy.Symbol]
        Shape angles ``phi_j`` (rad) and their first and second derivatives.
    xi : list[sympy.Symbol]
        Body velocities ``(xi_x, xi_y, omega)``.
    mass_matrix : sympy.Matrix
        Reduced mass matrix ``M~(r)`` of Eq. (13) in the velocity order
        ``(xi_x, xi_y, omega, dphi_1..dphi_m)``.
    damping_matrix : sympy.Matrix
        Reduced Rayleigh matrix ``D~(r)`` of Eq. (15), same order.
    drift : sympy.Matrix
        3x3 drift coefficients ``A~_D`` (Eq. 16): rows x, y, theta equation,
        columns ``xi_x, xi_y, omega``.
    push : sympy.Matrix
        3x2m push coefficients ``A~_P``: columns ``dphi_1..dphi_m``, then
        ``ddphi_1..ddphi_m``.
    cross : dict[tuple[int, str, str], sympy.Expr]
        Cross-term coefficients: key ``(row, var1, var2)``; the term in the
        acceleration is ``coef * var1 * var2``.
    accel : sympy.Matrix
        Body-frame fiber accelerations ``(a_x, a_y, theta_ddot)``.
    rayleigh : sympy.Expr
        Rayleigh function ``P`` of Eq. (5) in body velocities.
    kinetic : sympy.Expr
        Kinetic energy ``T`` (Eq. 6) in body velocities.
    torque : list[sympy.Expr]
        Shape torques ``tau_j`` from the base-variable rows of Eq. (9), with
        ``theta_ddot`` substituted from the fiber equation.
    pad_velocity : dict[str, list[sympy.Expr]]
        ``"par"``/``"perp"``: pad velocities ``v_i`` (Eqs. 3-4) in body
        velocities.
    """

    n_links: int
    params: dict
    phi: list
    dphi: list
    ddphi: list
    xi: list
    alpha_body: list
    mass_matrix: sp.Matrix
    damping_matrix: sp.Matrix
    drift: sp.Matrix
    push: sp.Matrix
    cross: dict
    accel: sp.Matrix
    rayleigh: sp.Expr
    kinetic: sp.Expr
    torque: list
    pad_velocity: dict
    body_positions: list = field(default_factory=list)

    @property
    def m(self) -> int:
        """Number of shape variables, ``n_L - 1``."""
        return self.n_links - 1

    def param_symbols(self) -> list:
        """Flat list of per-link symbols in the order M, J, L, mu, nu, d."""
        return [s for key in ("M", "J", "L", "mu", "nu", "d") for s in self.params[key]]


def _link_symbols(n: int) -> dict:
    pos = dict(positive=True)
    return {
        "M": list(sp.symbols(f"M1:{n + 1}", **pos)),
        "J": list(sp.symbols(f"J1:{n + 1}", **pos)),
        "L": list(sp.symbols(f"L1:{n + 1}", **pos)),
        "mu": list(sp.symbols(f"mu1:{n + 1}", nonnegative=True)),
        "nu": list(sp.symbols(f"nu1:{n + 1}", nonnegative=True)),
        "d": list(sp.symbols(f"d1:{n + 1}", real=True)),
    }


def shape_map(n: int) -> sp.Matrix:
    """Matrix ``B`` with ``alpha - theta = B phi`` (inverse of Eq. 1).

    Parameters
    ----------
    n : int
        Number of links.

    Returns
    -------
    sympy.Matrix
        ``n x (n-1)`` rational matrix.
    """
    a = sp.symbols(f"a1:{n + 1}")
    th = sp.Symbol("th")
    ph = sp.symbols(f"p1:{n}")
    eqs = [sp.Eq(th, sum(a) / n)] + [sp.Eq(ph[i], (a[i + 1] - a[i]) / n) for i in range(n - 1)]
    sol = sp.solve(eqs, a, dict=True)[0]
    B = sp.zeros(n, n - 1)
    for i in range(n):
        rel = sp.expand(sol[a[i]] - th)
        for j in range(n - 1):
            B[i, j] = rel.coeff(ph[j])
    return B


def derive_upm(n_links: int = 2, identical: bool = False) -> UPMDerivation:
    """Derive the reduced equations of motion (Eq. 16) of an n_L-link UPM system.

    Parameters
    ----------
    n_links : int
        Number of links, ``n_L >= 2``.
    identical : bool
        If True, all links share the paper's symbols ``M, J, L, mu, nu`` from
        the start (pads ``d_i`` stay general).  Same equations as substituting
        identical links at the end (tested for two links), but the
        intermediate expressions are far smaller: this is what makes three
        links take seconds instead of minutes.

    Returns
    -------
    UPMDerivation
        Symbols, reduced mass and damping matrices, drift/push/cross
        coefficients, accelerations, energies and shape torques.

    Raises
    ------
    ValueError
        If ``n_links < 2``.
    """
    if int(n_links) != n_links or n_links < 2:
        raise ValueError(f"n_links must be an integer >= 2, got {n_links!r}")
    n = int(n_links)
    m = n - 1
    P = _link_symbols(n)
    if identical:
        for key, sym in (("M", M), ("J", J), ("L", L), ("mu", mu), ("nu", nu)):
            P[key] = [sym] * n
    phi = list(sp.symbols(f"phi1:{n}", real=True))
    dphi = list(sp.symbols(f"dphi1:{n}", real=True))
    ddphi = list(sp.symbols(f"ddphi1:{n}", real=True))
    xi_x, xi_y, omega = sp.symbols("xi_x xi_y omega", real=True)
    vel = [xi_x, xi_y, omega] + dphi  # velocity order of the reduced matrices

    B = shape_map(n)
    beta = [sum(B[i, j] * phi[j] for j in range(m)) for i in range(n)]  # alpha_i - theta
    # Integer wave vectors: alpha_i - theta = k_i . phi with k_i integer (Eq. 1).
    waves = [tuple(int(B[i, j]) for j in range(m)) for i in range(n)]
    u = [_TrigVec.unit(k) for k in waves]

    # Link centres in the body frame, relative to the centre of mass.
    q = [_TrigVec.zero(m)]
    for i in range(n - 1):
        q.append(q[i] + u[i] * P["L"][i] + u[i + 1] * P["L"][i + 1])
    # Masses as total mass times fractions, the last fraction eliminated, so every
    # coefficient stays a polynomial and sum_i M_i rho_i = 0 cancels exactly under expand.
    Mtot = sum(P["M"])
    if identical:
        m_total, frac = Mtot, [sp.Rational(1, n)] * n
        masses = list(P["M"])
    else:
        m_total = sp.Symbol("M_total", positive=True)
        frac = list(sp.symbols(f"f1:{n}", positive=True))
        frac.append(1 - sum(frac))
        masses = [f * m_total for f in frac]
    com = _TrigVec.zero(m)
    for i in range(n):
        com = com + q[i] * frac[i]
    rho = [qi - com for qi in q]
    def physical(trig: _Trig) -> _Trig:
        """Mass fractions back to link masses, coefficient by coefficient."""
        if identical:
            return trig
        to_masses = {m_total: Mtot, **{f: P["M"][i] / Mtot for i, f in enumerate(frac[:-1])}}
        return trig.map(lambda c: sp.cancel(c.subs(to_masses)) if c.has(m_total, *frac[:-1]) else c)
    xi_vec = _TrigVec(_Trig.const(m, xi_x), _Trig.const(m, xi_y))

    def body_velocity(point: _TrigVec) -> _TrigVec:
        """Body-frame velocity of a point fixed in a link (Eq. 3-4 before projection)."""
        v = xi_vec + point.perp() * omega
        for j in range(m):
            v = v + point.diff(j) * dphi[j]
        return v

    v_par, v_perp = [], []
    kinetic_t = _Trig(m)
    rayleigh_t = _Trig(m)
    for i in range(n):
        w = body_velocity(rho[i] + u[i] * P["d"][i])
        vp, vq = u[i].dot(w), u[i].perp().dot(w)
        v_par.append(physical(vp).expr(phi))
        v_perp.append(physical(vq).expr(phi))
        rayleigh_t = rayleigh_t + (vp * vp) * (P["mu"][i] / 2) + (vq * vq) * (P["nu"][i] / 2)
        vc = body_velocity(rho[i])
        link_rate = omega + sum(B[i, j] * dphi[j] for j in range(m))
        kinetic_t = kinetic_t + vc.dot(vc) * (masses[i] / 2) + _Trig.const(m, P["J"][i] * link_rate**2 / 2)
    kinetic = physical(kinetic_t).expr(phi)
    rayleigh = physical(rayleigh_t).expr(phi)
    rho = [_TrigVec(physical(r.x), physical(r.y)).matrix(phi) for r in rho]

    def second(trig: _Trig, a, b) -> sp.Expr:
        return physical(trig.map(lambda c: sp.diff(c, a, b))).expr(phi)

    Mred = sp.Matrix(len(vel), len(vel), lambda r, c: second(kinetic_t, vel[r], vel[c]))
    Dred = sp.Matrix(len(vel), len(vel), lambda r, c: second(rayleigh_t, vel[r], vel[c]))
    # Block structure: translation decouples from rotation and shape.
    for r in (0, 1):
        for c in range(len(vel)):
            if c != r:
                assert Mred[r, c] == 0, "centre-of-mass frame must decouple translation"
        assert sp.simplify(Mred[r, r] - Mtot) == 0

    m_tt = Mred[2, 2]
    m_tp = [Mred[2, 3 + j] for j in range(m)]
    drift = sp.zeros(3, 3)
    push = sp.zeros(3, 2 * m)
    for r in range(3):
        inertia = Mtot if r < 2 else m_tt
        for c in range(3):
            drift[r, c] = _simp(-Dred[r, c] / inertia)
        for j in range(m):
            push[r, j] = _simp(-Dred[r, 3 + j] / inertia)
    for j in range(m):
        push[2, m + j] = _simp(-m_tp[j] / m_tt)
    # Cross terms of the rotation row: -(d/dt dT/d omega - m_tt*theta_dd - m_tp*phi_dd)/m_tt
    cross = {}
    s_dot = [omega] + dphi
    s_names = ["omega"] + [str(s) for s in dphi]
    row_mass = [m_tt] + m_tp
    quad = {}
    for i_s in range(len(s_dot)):
        for j in range(m):
            coef = sp.diff(row_mass[i_s], phi[j])
            if coef != 0:
                key = tuple(sorted((s_names[i_s], str(dphi[j]))))
                quad[key] = quad.get(key, 0) + coef
    for key, coef in quad.items():
        c = _simp(-coef / m_tt)
        if c != 0:
            cross[(2, key[0], key[1])] = c

    name_to_sym = dict(zip(s_names, s_dot))
    accel = sp.zeros(3, 1)
    for r in range(3):
        expr = sum(drift[r, c] * vel[c] for c in range(3))
        expr += sum(push[r, j] * dphi[j] + push[r, m + j] * ddphi[j] for j in range(m))
        expr += sum(c * name_to_sym[a] * name_to_sym[b] for (rr, a, b), c in cross.items() if rr == r)
        accel[r] = expr

    # Shape torques: base rows of Eq. (9), tau_j = d/dt(dT/d dphi_j) - dT/dphi_j + dP/d dphi_j
    theta_dd = accel[2]
    s_dd = [theta_dd] + ddphi
    torque = []
    for j in range(m):
        k = 3 + j
        dd = sum(Mred[k, 2 + i] * s_dd[i] for i in range(len(s_dot)))
        rate = sum(
            sp.diff(Mred[k, 2 + i], phi[jj]) * dphi[jj] * s_dot[i]
            for i in range(len(s_dot))
            for jj in range(m)
        )
        dT_dphi = sp.diff(kinetic, phi[j])
        torque.append(dd + rate - dT_dphi + sp.diff(rayleigh, dphi[j]))

    return UPMDerivation(
        n_links=n,
        params=P,
        phi=phi,
        dphi=dphi,
        ddphi=ddphi,
        xi=[xi_x, xi_y, omega],
        alpha_body=beta,
        mass_matrix=Mred,
        damping_matrix=Dred,
        drift=drift,
        push=push,
        cross=cross,
        accel=accel,
        rayleigh=rayleigh,
        kinetic=kinetic,
        torque=torque,
        pad_velocity={"par": v_par, "perp": v_perp},
        body_positions=rho,
    )


# Two-link, identical links (Sec. 4): symbols as in the paper.
M, J, L, mu, nu, d = sp.symbols("M J L mu nu d", positive=True)
d1, d2 = sp.symbols("d1 d2", real=True)
PAD_CASES = {
    "general": {},
    "d1=-d2": {"d1": -d, "d2": d},
    "d1=d2": {"d1": d, "d2": d},
}
# Three identical links: identical pads, and the front-back mirror-symmetric pads
# (link 1 the mirror image of link 3, middle pad at the centre; see three_link.py).
PAD_CASES_3 = {
    "general": {},
    "d1=d2=d3": {"d1": d, "d2": d, "d3": d},
    "d1=-d3,d2=0": {"d1": -d, "d2": sp.Integer(0), "d3": d},
}


def pad_cases(n_links: int) -> dict:
    """Named pad cases tabulated for ``n_links`` links (two: Eqs. 25 and 29)."""
    if n_links == 2:
        return PAD_CASES
    if n_links == 3:
        return PAD_CASES_3
    return {"general": {}}


def identical_substitution(der: UPMDerivation, pads: str = "general") -> dict:
    """Substitution dict making all links identical (M, J, L, mu, nu) with pads.

    Parameters
    ----------
    der : UPMDerivation
        A derivation (any n_L).
    pads : str
        A key of :func:`pad_cases`.  Two links: general ``d_i``, symmetric
        about the joint (Eq. 25) with ``d = -d1 = d2`` (Eq. 26), or identical
        links with ``d = d1 = d2`` (Eq. 29).  Three links: see
        :data:`PAD_CASES_3`.

    Returns
    -------
    dict
        Mapping from per-link symbols to the paper's symbols.
    """
    cases = pad_cases(der.n_links)
    if pads not in cases:
        raise ValueError(f"pads must be one of {sorted(cases)} for {der.n_links} links, got {pads!r}")
    P = der.params
    sub = {}
    for key, sym in (("M", M), ("J", J), ("L", L), ("mu", mu), ("nu", nu)):
        for s in P[key]:
            sub[s] = sym
    case = cases[pads]
    for i, s in enumerate(P["d"]):
        name = f"d{i + 1}"
        sub[s] = case.get(name, sp.Symbol(name, real=True))
    return sub


def _cross_order(name: str) -> tuple:
    """Order factors of a cross term as in the paper: ``dphi`` first, ``theta`` last."""
    return (name == "omega", name)


def coefficient_table(der: UPMDerivation, pads: str = "general") -> list[dict]:
    """Drift, push and cross coefficients of Eq. (16) as rows.

    Parameters
    ----------
    der : UPMDerivation
        The derivation.
    pads : str
        Pad case of :func:`pad_cases`.

    Returns
    -------
    list of dict
        Keys ``equation, term, expr`` (sympy expression, identical links).
        Computed once per derivation object and pad case (a fresh list each call).
    """
    key = (id(der), pads)
    hit = _COEFFICIENT_TABLES.get(key)
    if hit is None or hit[0] is not der:
        hit = (der, _coefficient_rows(der, pads))
        _COEFFICIENT_TABLES[key] = hit
    return [dict(row) for row in hit[1]]


_COEFFICIENT_TABLES: dict = {}


def _coefficient_rows(der: UPMDerivation, pads: str) -> list[dict]:
    sub = identical_substitution(der, pads)
    m = der.m
    cols = ["x", "y", "theta"]
    rows = []
    for r, eq in enumerate(FIBER):
        for c in range(3):
            rows.append({"equation": eq, "term": f"drift_{cols[c]}", "expr": der.drift[r, c]})
        for j in range(m):
            rows.append({"equation": eq, "term": f"push_dphi{j + 1}", "expr": der.push[r, j]})
            rows.append({"equation": eq, "term": f"push_ddphi{j + 1}", "expr": der.push[r, m + j]})
        names = [("omega", f"dphi{j + 1}") for j in range(m)]
        names += [(f"dphi{i + 1}", f"dphi{j + 1}") for i in range(m) for j in range(i, m)]
        for a, b in names:
            key = (r, *sorted((a, b)))
            expr = der.cross.get(key, sp.Integer(0))
            label = "cross_" + "_".join("theta" if v == "omega" else v for v in sorted((a, b), key=_cross_order))
            rows.append({"equation": eq, "term": label, "expr": expr})
    for row in rows:
        row["expr"] = _simp(row["expr"].xreplace(sub))
    return rows


def reduced_terms_table(ders: list[UPMDerivation]):
    """Rows of ``reduced_terms.csv`` for every derivation and pad case.

    Parameters
    ----------
    ders : list of UPMDerivation

    Returns
    -------
    pandas.DataFrame
        Columns ``n_links, pads, equation, term, expression``.
    """
    import pandas as pd

    out = []
    for der in ders:
        for pads in pad_cases(der.n_links):
            for row in coefficient_table(der, pads):
                out.append(
                    {
                        "n_links": der.n_links,
                        "pads": pads,
                        "equation": row["equation"],
                        "term": row["term"],
                        "expression": str(row["expr"]),
                    }
                )
    return pd.DataFrame(out, columns=["n_links", "pads", "equation", "term", "expression"])


def save_derivation(der: UPMDerivation, path: str | Path) -> None:
    """Pickle a derivation (sympy objects pickle exactly)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "wb") as fh:
        pickle.dump(der, fh, protocol=pickle.HIGHEST_PROTOCOL)
    tmp.replace(path)


@lru_cache(maxsize=8)
def load_derivation(path: str | Path) -> UPMDerivation:
    """Load a pickled derivation written by :func:`save_derivation`."""
    with open(path, "rb") as fh:
        der = pickle.load(fh)
    if not isinstance(der, UPMDerivation):
        raise TypeError(f"{path} does not hold a UPMDerivation")
    return der


def _definite_parity(T: _Trig, Tf: _Trig) -> int | None:
    """``1`` if ``Tf == T``, ``-1`` if ``Tf == -T``, else None (coefficients are canonical, so ``==`` is exact)."""
    if Tf.terms == T.terms:
        return 1
    if Tf.terms == (-T).terms:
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
    pt = {v: sp.Float(rng.uniform(0.3, 1.7)) for v in syms}
    flip_syms = {phi[j] for j in flip}
    flipped = {v: (-pt[v] if v in flip_syms else pt[v]) for v in syms}
    try:
        a, b = complex(expr.xreplace(pt)), complex(expr.xreplace(flipped))
    except (TypeError, ZeroDivisionError):
        return 0
    scale = max(abs(a), abs(b))
    if not (np.isfinite(scale) and scale > 0):
        return 0
    even, odd = abs(a - b) <= 1e-6 * scale, abs(a + b) <= 1e-6 * scale
    if not even and not odd:
        return None
    return 1 if even else -1


def ratio_parity(expr: sp.Expr, phi: list, flip) -> int | None:
    """Parity of a ratio of trigonometric polynomials under ``phi_j -> -phi_j``, j in ``flip``.

    Exact: with ``f = N / D``, ``f`` is even iff ``N(-) D - N D(-) = 0`` and
    odd iff ``N(-) D + N D(-) = 0``, evaluated in the :class:`_Trig` algebra
    (no ``TR8``); when ``N`` and ``D`` each have a definite parity (compared
    term by term) the product of the two is returned without multiplying,
    a numeric counterexample settles "neither" before the products, and a
    numeric hint decides which product to form first.
    Returns ``0`` if ``f`` vanishes, ``None`` if neither.
    """
    num, den = sp.fraction(sp.together(expr)) if _nested(expr) else sp.fraction(expr)
    N, D = _Trig.from_expr(num, phi), _Trig.from_expr(den, phi)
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
    for sign in ((1, -1) if hint >= 0 else (-1, 1)):  # the suggested sign first, both exactly
        if (Nf * D - (N * Df) * sign).is_zero():
            return sign
    return None


def check_numerically(a: sp.Expr, b: sp.Expr, symbols, n: int = 6, seed: int = 0) -> float:
    """Max |a - b| at ``n`` random points (used to guard every simplification)."""
    rng = np.random.default_rng(seed)
    syms = sorted(symbols, key=str)
    fa = sp.lambdify(syms, a, "numpy")
    fb = sp.lambdify(syms, b, "numpy")
    worst = 0.0
    for _ in range(n):
        vals = rng.uniform(0.2, 1.7, size=len(syms))
        worst = max(worst, abs(complex(fa(*vals)) - complex(fb(*vals))))
    return worst
