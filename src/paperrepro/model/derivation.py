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

import sympy as sp

from paperrepro.io import atomic_path
from paperrepro.model.robot import FIBER as FIBER  # fiber equations in the order of Eq. (16), re-exported
from paperrepro.model.robot import PARAMETERS
from paperrepro.model.roller_constraint import constrain
from paperrepro.model.trig import Trig, TrigVec, derivative, simplify_ratio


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
    roller : RollerConstraint or None
        Two links: the exact roller racer's constraints in null-space form
        (:mod:`paperrepro.model.roller_constraint`), built once here; ``None`` otherwise.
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
    roller: object = field(default_factory=lambda: None)  # no class attribute: __getattr__ loads it on use

    def __getstate__(self) -> dict:
        """Pickled state with ``roller`` as a pickle of its own, unpickled on first use (:meth:`__getattr__`).

        The roller racer's constraint expressions are almost half of the two-link pickle's load
        time (0.1 s) and most jobs that load the derivation (tables, figures, claims) never use them.
        """
        state = dict(self.__dict__)
        roller = state.pop("roller", None)
        state["_roller_pickle"] = None if roller is None else pickle.dumps(roller, protocol=pickle.HIGHEST_PROTOCOL)
        return state

    def __setstate__(self, state: dict) -> None:
        state = dict(state)
        if "_roller_pickle" in state:  # else a state that holds roller itself
            self.__dict__["_roller_pickle"] = state.pop("_roller_pickle")
        self.__dict__.update(state)

    def __getattr__(self, name: str):
        """``roller`` of an unpickled derivation, unpickled now (only called when the attribute is missing)."""
        if name != "roller" or "_roller_pickle" not in self.__dict__:
            raise AttributeError(name)
        blob = self.__dict__.pop("_roller_pickle")
        self.__dict__["roller"] = None if blob is None else pickle.loads(blob)
        return self.__dict__["roller"]

    @property
    def m(self) -> int:
        """Number of shape variables, ``n_L - 1``."""
        return self.n_links - 1

    def param_symbols(self) -> list:
        """Flat list of per-link symbols in the order of :data:`paperrepro.model.robot.PARAMETERS`."""
        return [s for key in PARAMETERS for s in self.params[key]]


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
        intermediate expressions are far smaller, which keeps three links cheap.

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
    ctx = _Context.build(int(n_links), identical)
    energies = _energies(ctx)
    vel = [*ctx.xi, *ctx.dphi]  # velocity order of the reduced matrices
    Mred = ctx.hessian(energies["kinetic_t"], vel)
    Dred = ctx.hessian(energies["rayleigh_t"], vel)
    _check_block_structure(Mred, sum(ctx.P["M"]))
    drift, push, cross = _coefficients(ctx, Mred, Dred)
    accel = _accelerations(ctx, drift, push, cross)
    torque = _torques(ctx, Mred, accel[2], energies["kinetic"], energies["rayleigh"])
    der = UPMDerivation(
        n_links=ctx.n,
        params=ctx.P,
        phi=ctx.phi,
        dphi=ctx.dphi,
        ddphi=ctx.ddphi,
        xi=ctx.xi,
        alpha_body=ctx.beta,
        mass_matrix=Mred,
        damping_matrix=Dred,
        drift=drift,
        push=push,
        cross=cross,
        accel=accel,
        rayleigh=energies["rayleigh"],
        kinetic=energies["kinetic"],
        torque=torque,
        pad_velocity={"par": energies["v_par"], "perp": energies["v_perp"]},
        body_positions=energies["rho"],
    )
    if der.m == 1:  # parameter-free and seconds of sympy: once here, not in every roller-racer job
        der.roller = constrain(der)
    return der


@dataclass
class _Context:
    """Symbols and body-frame kinematics shared by the steps of :func:`derive_upm`."""

    n: int
    identical: bool
    P: dict
    phi: list
    dphi: list
    ddphi: list
    xi: list
    B: sp.Matrix
    beta: list
    u: list
    rho: list
    masses: list
    to_masses: dict

    @property
    def m(self) -> int:
        return self.n - 1

    @classmethod
    def build(cls, n: int, identical: bool) -> _Context:
        m = n - 1
        P = _link_symbols(n)
        if identical:
            for key, sym in (("M", M), ("J", J), ("L", L), ("mu", mu), ("nu", nu)):
                P[key] = [sym] * n
        phi = list(sp.symbols(f"phi1:{n}", real=True))
        B = shape_map(n)
        # Integer wave vectors: alpha_i - theta = k_i . phi with k_i integer (Eq. 1).
        u = [TrigVec.unit(tuple(int(B[i, j]) for j in range(m))) for i in range(n)]
        # Link centres in the body frame, relative to the centre of mass.
        q = [TrigVec.zero(m)]
        for i in range(n - 1):
            q.append(q[i] + u[i] * P["L"][i] + u[i + 1] * P["L"][i + 1])
        # Masses as total mass times fractions, the last fraction eliminated, so every
        # coefficient stays a polynomial and sum_i M_i rho_i = 0 cancels exactly under expand.
        Mtot = sum(P["M"])
        if identical:
            frac, masses, to_masses = [sp.Rational(1, n)] * n, list(P["M"]), {}
        else:
            m_total = sp.Symbol("M_total", positive=True)
            frac = list(sp.symbols(f"f1:{n}", positive=True))
            frac.append(1 - sum(frac))
            masses = [f * m_total for f in frac]
            to_masses = {m_total: Mtot, **{f: P["M"][i] / Mtot for i, f in enumerate(frac[:-1])}}
        com = TrigVec.zero(m)
        for i in range(n):
            com = com + q[i] * frac[i]
        return cls(
            n=n,
            identical=identical,
            P=P,
            phi=phi,
            dphi=list(sp.symbols(f"dphi1:{n}", real=True)),
            ddphi=list(sp.symbols(f"ddphi1:{n}", real=True)),
            xi=list(sp.symbols("xi_x xi_y omega", real=True)),
            B=B,
            beta=[sum(B[i, j] * phi[j] for j in range(m)) for i in range(n)],  # alpha_i - theta
            u=u,
            rho=[qi - com for qi in q],
            masses=masses,
            to_masses=to_masses,
        )

    def physical(self, trig: Trig) -> Trig:
        """Mass fractions back to link masses, coefficient by coefficient."""
        if self.identical:
            return trig
        keys = tuple(self.to_masses)
        return trig.map(lambda c: self._to_masses(c) if c.has(*keys) else c)

    def _to_masses(self, c: sp.Expr) -> sp.Expr:
        """``cancel(c.subs(to_masses))`` for a polynomial ``c`` in ``M_total`` and the fractions ``f_i``.

        With ``f_i = M_i / M`` and ``M_total = M`` (``M`` the sum of the masses) a term
        ``r M_total^b prod f_i^a_i`` is ``r prod M_i^a_i M^(b - sum a_i)``: numerator and
        denominator (a power of ``M``) are built directly and handed to ``cancel`` as a
        pair, which skips its ``signsimp``/``factor_terms`` pass over the whole expression
        (half of the cost of this step); ``cancel``'s reduced form of a rational function
        does not depend on how it was written.  Falls back to the substitution for a
        coefficient that is not such a polynomial.
        """
        m_total, *fracs = self.to_masses  # built as {M_total: M, f_1: M_1 / M, ...}
        total = self.to_masses[m_total]
        link_mass = {f: self.to_masses[f] * total for f in fracs}  # M_i
        parts = []
        for term in sp.Add.make_args(c):
            rest, dep = term.as_independent(*self.to_masses, as_Add=False)
            powers = dict(dep.as_powers_dict())
            if rest.has(*self.to_masses) or any(not (e.is_Integer and e > 0) for e in powers.values()):
                return sp.cancel(c.subs(self.to_masses))
            num = rest * sp.Mul(*[link_mass[f] ** powers.get(f, 0) for f in fracs])
            parts.append((num, powers.get(m_total, 0) - sum(powers.get(f, 0) for f in fracs)))
        shift = max(0, -min(e for _, e in parts))
        _, P, Q = sp.cancel((sp.Add(*[num * total ** (e + shift) for num, e in parts]), total**shift))
        return P / Q

    def body_velocity(self, point: TrigVec) -> TrigVec:
        """Body-frame velocity of a point fixed in a link (Eq. 3-4 before projection)."""
        xi_x, xi_y, omega = self.xi
        v = TrigVec(Trig.const(self.m, xi_x), Trig.const(self.m, xi_y)) + point.perp() * omega
        for j in range(self.m):
            v = v + point.diff(j) * self.dphi[j]
        return v

    def second(self, trig: Trig, a, b) -> sp.Expr:
        """Second derivative of a quadratic form in the velocities, as an expression in phi."""
        return self.physical(trig.map(lambda c: sp.diff(c, a, b))).expr(self.phi)

    def hessian(self, trig: Trig, vel: list) -> sp.Matrix:
        """Matrix of :meth:`second` over ``vel`` (the reduced M~ of Eq. 13, D~ of Eq. 15).

        The quadratic form's coefficients are expanded polynomials, so the second
        derivative with respect to ``v_r, v_c`` is read off term by term: the factor
        of the monomial ``v_r v_c`` (twice that of ``v_r^2``).  One pass over the terms
        instead of a ``diff`` per entry and coefficient (2 s of a two-link derivation);
        a form that is not homogeneous quadratic falls back to :meth:`second`.
        """
        groups = {key: _monomial_groups(c, vel) for key, c in _trig_items(trig)}
        if any(g is None for g in groups.values()):
            return sp.Matrix(len(vel), len(vel), lambda r, c: self.second(trig, vel[r], vel[c]))
        out = sp.zeros(len(vel), len(vel))
        for r in range(len(vel)):
            for c in range(r, len(vel)):
                mono, factor = (vel[r] ** 2, 2) if r == c else (vel[r] * vel[c], 1)
                entry = Trig(self.m)
                for k in trig.terms:
                    cs = [factor * sp.Add(*groups[(k, i)].get(mono, ())) for i in (0, 1)]
                    entry._add(k, cs[0], cs[1])
                out[r, c] = out[c, r] = self.physical(entry).expr(self.phi)
        return out


def _trig_items(trig: Trig):
    """``((k, 0), cos coefficient)`` and ``((k, 1), sin coefficient)`` of every wave vector."""
    for k, (c, s) in trig.terms.items():
        yield (k, 0), c
        yield (k, 1), s


def _monomial_groups(expr: sp.Expr, vel: list) -> dict | None:
    """Terms of an expanded polynomial grouped by their velocity monomial, or None if one is not quadratic."""
    groups: dict = {}
    vel_set = set(vel)
    for term in sp.Add.make_args(expr):
        if term == 0:
            continue
        rest, mono = term.as_independent(*vel, as_Add=False)
        powers = mono.as_powers_dict()
        if set(powers) - vel_set or sum(powers.values()) != 2 or rest.has(*vel):
            return None
        groups.setdefault(mono, []).append(rest)
    return groups


def _energies(ctx: _Context) -> dict:
    """Pad velocities (Eqs. 3-4), kinetic energy (Eq. 6) and Rayleigh function (Eq. 5)."""
    P, m, omega = ctx.P, ctx.m, ctx.xi[2]
    v_par, v_perp = [], []
    kinetic_t, rayleigh_t = Trig(m), Trig(m)
    for i in range(ctx.n):
        w = ctx.body_velocity(ctx.rho[i] + ctx.u[i] * P["d"][i])
        vp, vq = ctx.u[i].dot(w), ctx.u[i].perp().dot(w)
        v_par.append(ctx.physical(vp).expr(ctx.phi))
        v_perp.append(ctx.physical(vq).expr(ctx.phi))
        rayleigh_t = rayleigh_t + (vp * vp) * (P["mu"][i] / 2) + (vq * vq) * (P["nu"][i] / 2)
        vc = ctx.body_velocity(ctx.rho[i])
        link_rate = omega + sum(ctx.B[i, j] * ctx.dphi[j] for j in range(m))
        kinetic_t = kinetic_t + vc.dot(vc) * (ctx.masses[i] / 2) + Trig.const(m, P["J"][i] * link_rate**2 / 2)
    return {
        "v_par": v_par,
        "v_perp": v_perp,
        "kinetic_t": kinetic_t,
        "rayleigh_t": rayleigh_t,
        "kinetic": ctx.physical(kinetic_t).expr(ctx.phi),
        "rayleigh": ctx.physical(rayleigh_t).expr(ctx.phi),
        "rho": [TrigVec(ctx.physical(r.x), ctx.physical(r.y)).matrix(ctx.phi) for r in ctx.rho],
    }


def _check_block_structure(Mred: sp.Matrix, Mtot) -> None:
    """The centre-of-mass frame decouples translation from rotation and shape (Sec. 2, Eq. 13)."""
    for r in (0, 1):
        for c in range(Mred.shape[1]):
            if c != r:
                assert Mred[r, c] == 0, "centre-of-mass frame must decouple translation"
        assert sp.simplify(Mred[r, r] - Mtot) == 0


def _coefficients(ctx: _Context, Mred: sp.Matrix, Dred: sp.Matrix):
    """Drift, push and cross coefficients of Eq. (16), each simplified on its own."""
    m, phi, dphi = ctx.m, ctx.phi, ctx.dphi
    Mtot = sum(ctx.P["M"])
    m_tt = Mred[2, 2]
    m_tp = [Mred[2, 3 + j] for j in range(m)]
    drift = sp.zeros(3, 3)
    push = sp.zeros(3, 2 * m)
    for r in range(3):
        inertia = Mtot if r < 2 else m_tt
        for c in range(3):
            drift[r, c] = simplify_ratio(-Dred[r, c] / inertia)
        for j in range(m):
            push[r, j] = simplify_ratio(-Dred[r, 3 + j] / inertia)
    for j in range(m):
        push[2, m + j] = simplify_ratio(-m_tp[j] / m_tt)
    # Cross terms of the rotation row: -(d/dt dT/d omega - m_tt*theta_dd - m_tp*phi_dd)/m_tt
    s_names = ["omega"] + [str(s) for s in dphi]
    row_mass = [m_tt] + m_tp
    quad = {}
    for i_s in range(len(s_names)):
        for j in range(m):
            coef = derivative(row_mass[i_s], phi[j])
            if coef != 0:
                key = tuple(sorted((s_names[i_s], str(dphi[j]))))
                quad[key] = quad.get(key, 0) + coef
    cross = {}
    for key, coef in quad.items():
        c = simplify_ratio(-coef / m_tt)
        if c != 0:
            cross[(2, key[0], key[1])] = c
    return drift, push, cross


def _accelerations(ctx: _Context, drift, push, cross) -> sp.Matrix:
    """Body-frame fiber accelerations ``(a_x, a_y, theta_ddot)`` of Eq. (16)."""
    m, vel = ctx.m, [*ctx.xi, *ctx.dphi]
    name_to_sym = dict(zip(["omega"] + [str(s) for s in ctx.dphi], [ctx.xi[2]] + ctx.dphi))
    accel = sp.zeros(3, 1)
    for r in range(3):
        expr = sum(drift[r, c] * vel[c] for c in range(3))
        expr += sum(push[r, j] * ctx.dphi[j] + push[r, m + j] * ctx.ddphi[j] for j in range(m))
        expr += sum(c * name_to_sym[a] * name_to_sym[b] for (rr, a, b), c in cross.items() if rr == r)
        accel[r] = expr
    return accel


def _torques(ctx: _Context, Mred: sp.Matrix, theta_dd, kinetic, rayleigh) -> list:
    """Shape torques: base rows of Eq. (9), ``tau_j = d/dt(dT/d dphi_j) - dT/dphi_j + dP/d dphi_j``."""
    m, phi, dphi = ctx.m, ctx.phi, ctx.dphi
    s_dot = [ctx.xi[2]] + dphi
    s_dd = [theta_dd] + ctx.ddphi
    torque = []
    for j in range(m):
        k = 3 + j
        dd = sum(Mred[k, 2 + i] * s_dd[i] for i in range(len(s_dot)))
        rate = sum(
            derivative(Mred[k, 2 + i], phi[jj]) * dphi[jj] * s_dot[i] for i in range(len(s_dot)) for jj in range(m)
        )
        # derivative() builds what sp.diff does, without its per-node dispatch (0.7 s for P of three links)
        torque.append(dd + rate - derivative(kinetic, phi[j]) + derivative(rayleigh, dphi[j]))
    return torque


# Two-link, identical links (Sec. 4): symbols as in the paper.
M, J, L, mu, nu, d = sp.symbols("M J L mu nu d", positive=True)


d1, d2 = sp.symbols("d1 d2", real=True)


def save_derivation(der: UPMDerivation, path: str | Path) -> None:
    """Pickle a derivation (sympy objects pickle exactly)."""
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:  # a full disk: one line, no partial pickle
        pickle.dump(der, fh, protocol=pickle.HIGHEST_PROTOCOL)


@lru_cache(maxsize=8)
def load_derivation(path: str | Path) -> UPMDerivation:
    """Load a pickled derivation written by :func:`save_derivation`."""
    with open(path, "rb") as fh:
        der = pickle.load(fh)
    if not isinstance(der, UPMDerivation):
        raise TypeError(f"{path} does not hold a UPMDerivation")
    return der
