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
from paperrepro.model.body_kinematics import BodyKinematics, energies
from paperrepro.model.body_kinematics import J as J  # the paper's symbols (Sec. 4), re-exported
from paperrepro.model.body_kinematics import L as L
from paperrepro.model.body_kinematics import M as M
from paperrepro.model.body_kinematics import d as d
from paperrepro.model.body_kinematics import d1 as d1
from paperrepro.model.body_kinematics import d2 as d2
from paperrepro.model.body_kinematics import mu as mu
from paperrepro.model.body_kinematics import nu as nu
from paperrepro.model.body_kinematics import shape_map as shape_map
from paperrepro.model.normal_forms import simplify_ratio
from paperrepro.model.robot import FIBER as FIBER  # fiber equations in the order of Eq. (16), re-exported
from paperrepro.model.robot import PARAMETERS
from paperrepro.model.roller_constraint import constrain
from paperrepro.model.trig import derivative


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
    ctx = BodyKinematics.build(int(n_links), identical)
    energy = energies(ctx)
    vel = [*ctx.xi, *ctx.dphi]  # velocity order of the reduced matrices
    Mred = ctx.hessian(energy["kinetic_t"], vel)
    Dred = ctx.hessian(energy["rayleigh_t"], vel)
    _check_block_structure(Mred, sum(ctx.P["M"]))
    drift, push, cross = _coefficients(ctx, Mred, Dred)
    accel = _accelerations(ctx, drift, push, cross)
    torque = _torques(ctx, Mred, accel[2], energy["kinetic"], energy["rayleigh"])
    derivation = UPMDerivation(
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
        rayleigh=energy["rayleigh"],
        kinetic=energy["kinetic"],
        torque=torque,
        pad_velocity={"par": energy["v_par"], "perp": energy["v_perp"]},
        body_positions=energy["rho"],
    )
    if derivation.m == 1:  # parameter-free and seconds of sympy: once here, not in every roller-racer job
        derivation.roller = constrain(derivation)
    return derivation


def _check_block_structure(Mred: sp.Matrix, Mtot) -> None:
    """The centre-of-mass frame decouples translation from rotation and shape (Sec. 2, Eq. 13)."""
    for r in (0, 1):
        for c in range(Mred.shape[1]):
            if c != r:
                assert Mred[r, c] == 0, "centre-of-mass frame must decouple translation"
        assert sp.simplify(Mred[r, r] - Mtot) == 0


def _coefficients(ctx: BodyKinematics, Mred: sp.Matrix, Dred: sp.Matrix):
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


def _accelerations(ctx: BodyKinematics, drift, push, cross) -> sp.Matrix:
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


def _torques(ctx: BodyKinematics, Mred: sp.Matrix, theta_dd, kinetic, rayleigh) -> list:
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


def save_derivation(derivation: UPMDerivation, path: str | Path) -> None:
    """Pickle a derivation (sympy objects pickle exactly)."""
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:  # a full disk: one line, no partial pickle
        pickle.dump(derivation, fh, protocol=pickle.HIGHEST_PROTOCOL)


@lru_cache(maxsize=8)
def load_derivation(path: str | Path) -> UPMDerivation:
    """Load a pickled derivation written by :func:`save_derivation`."""
    with open(path, "rb") as fh:
        derivation = pickle.load(fh)
    if not isinstance(derivation, UPMDerivation):
        raise TypeError(f"{path} does not hold a UPMDerivation")
    return derivation
