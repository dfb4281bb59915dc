"""The roller racer of Sec. 4.6: the paper's penalty model and an exact nonholonomic model.

Penalty model (the paper's)
    The viscous robot with ``mu = 0`` and a large ``nu`` (10000): sideways slip of
    each pad is resisted by a stiff viscous force.  Simulated by
    :func:`paperrepro.dynamics.simulation.simulate` with the stiff integrator.

Exact model
    A wheel at each pad that cannot slip sideways and rolls freely along its
    link: ``v_perp_i = 0`` (Eq. 4) at every pad, no friction.  In the body
    frame the constraints read ``C(phi) xi + c(phi) phi_dot = 0`` with ``C``
    the ``2 x 3`` matrix of the ``xi``-coefficients of ``v_perp`` taken from the
    same symbolic kinematics as the viscous model.  With ``phi`` prescribed one
    fiber degree of freedom is left:

    ``xi = N(phi) s + xi_p(phi) phi_dot``,  ``N = C_1 x C_2``,
    ``xi_p = -C^T (C C^T)^{-1} c``,

    so the constraints hold by construction.  The Lagrange-d'Alembert
    equations (the fiber rows of Eq. 9 with constraint forces ``C^T lambda``)
    projected on ``N`` remove the multipliers and give one ODE for ``s``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from paperrepro.dynamics.gaits import Gait
from paperrepro.dynamics.simulation import Integrator, check_solution, time_grid
from paperrepro.model.numeric import GeneratedDerivation, compiled
from paperrepro.model.robot import Robot

if TYPE_CHECKING:  # sympy is imported where the symbolic model is compiled
    from paperrepro.model.derivation import UPMDerivation

EXACT = Integrator("DOP853", 1e-11, 1e-13)


class ExactRoller:
    """Compiled exact roller-racer model for two links (one shape variable).

    Parameters
    ----------
    der : UPMDerivation
        The two-link derivation (kinematics and mass matrix are reused).
    """

    def __init__(self, der: UPMDerivation):
        import sympy as sp

        # sympy (~0.4 s CPU): the symbolic model only; a generated model (GeneratedRoller) needs none
        from paperrepro.model.roller_constraint import roller_constraint

        rc = roller_constraint(der)  # raises for more than two links
        phi, dphi, ddphi = der.phi[0], der.dphi[0], der.ddphi[0]
        vperp = der.pad_velocity["perp"]
        params = der.param_symbols()
        args = [rc.s, phi, dphi, ddphi, params]
        self._ds = sp.lambdify(args, rc.ds_expr, modules="math", cse=True)
        self._xi = sp.lambdify([rc.s, phi, dphi, params], list(rc.xi), modules="math", cse=True)
        self._vperp = sp.lambdify([list(der.xi), phi, dphi, params], vperp, modules="numpy", cse=True)
        self._kin = sp.lambdify([list(der.xi), phi, dphi, params], der.kinetic, modules="numpy", cse=True)
        self.N, self.xi_p, self.C, self.c = rc.N, rc.xi_p, rc.C, rc.c

    def rates(self, s, phi, dphi, ddphi, params):
        """``(xi_x, xi_y, omega, s_dot)`` for the constrained state."""
        xi = self._xi(s, phi, dphi, params)
        return xi, self._ds(s, phi, dphi, ddphi, params)

    def body_velocity(self, s, phi, dphi, params) -> list:
        """``(xi_x, xi_y, omega)`` of the constrained state (the first part of :meth:`rates`)."""
        return self._xi(s, phi, dphi, params)

    def side_velocity(self, xi, phi, dphi, params) -> np.ndarray:
        """Sideways pad velocities ``v_perp_i`` (m/s), Eq. 4: zero on the exact model."""
        return np.asarray(self._vperp(xi, phi, dphi, params), dtype=float)

    def kinetic(self, xi, phi, dphi, params) -> np.ndarray:
        """Kinetic energy (J)."""
        return np.asarray(self._kin(xi, phi, dphi, params), dtype=float)

    def bound_rates(self, params):
        """``(xi(s, phi, dphi), s_dot(s, phi, dphi, ddphi))`` with ``params`` bound: the integrator's hot loop.

        The same numbers as :meth:`rates`, without looking the parameters up at every call.
        """
        xi, ds = self._xi, self._ds
        return (lambda s, p, dp: xi(s, p, dp, params)), (lambda s, p, dp, ddp: ds(s, p, dp, ddp, params))


class GeneratedRoller(ExactRoller):
    """:class:`ExactRoller` on the generated model's roller kernels (no sympy).

    Parameters
    ----------
    gen : GeneratedDerivation
        A two-link generated model (:func:`paperrepro.model.numeric.load_model`).
    """

    def __init__(self, gen: GeneratedDerivation):
        if not gen.has("roller_ds"):
            raise ValueError("the exact roller racer is implemented for two links (one shape variable)")
        consts, k = gen.model.constants, gen.kernels
        ds, xi, vperp, kin = (k[f"roller_{n}"] for n in ("ds", "xi", "vperp", "kinetic"))
        self._ds = lambda s, phi, dphi, ddphi, params: ds(s, phi, dphi, ddphi, consts(params)["roller_ds"])
        self._xi = lambda s, phi, dphi, params: xi(s, phi, dphi, consts(params)["roller_xi"])
        self._vperp = lambda v, phi, dphi, params: vperp(v, phi, dphi, consts(params)["roller_vperp"])
        self._kin = lambda v, phi, dphi, params: kin(v, phi, dphi, consts(params)["roller_kinetic"])
        self.N = self.xi_p = self.C = self.c = None  # symbolic: on the derivation's RollerConstraint
        self._consts, self._kernels = consts, (xi, ds)

    def bound_rates(self, params):
        """:meth:`ExactRoller.bound_rates` with the kernels' constants for ``params`` computed once."""
        (xi, ds), k = self._kernels, self._consts(params)
        kx, kd = k["roller_xi"], k["roller_ds"]
        return (lambda s, p, dp: xi(s, p, dp, kx)), (lambda s, p, dp, ddp: ds(s, p, dp, ddp, kd))


def exact_roller(der) -> ExactRoller:
    """Compile (once per process and derivation) the exact roller model.

    A :class:`~paperrepro.model.numeric.GeneratedDerivation` gives a :class:`GeneratedRoller`.
    """
    if isinstance(der, GeneratedDerivation):
        return compiled(GeneratedRoller, der)
    return compiled(ExactRoller, der)


def simulate_exact(
    model: ExactRoller,
    gait: Gait,
    robot: Robot,
    name: str = "roller_exact",
    dt: float = 0.01,
    integrator: Integrator = EXACT,
) -> pd.DataFrame:
    """Integrate the exact roller racer from rest at the origin.

    Returns
    -------
    pandas.DataFrame
        The columns of :data:`paperrepro.dynamics.simulation.COLUMNS` (``dissipated`` and
        ``work`` are 0 and NaN: no dissipation, work not tracked) plus
        ``side_velocity``, the largest ``|v_perp|`` over the two pads (m/s).

    Raises
    ------
    SimulationError
        On integrator failure, naming ``name`` and the time reached.
    """
    params = robot.values()
    duration = float(gait.duration)
    t_out = time_grid(duration, dt)

    def fun(t, y):
        p, dp, ddp = gait.at(t)
        xi, ds = model.rates(y[3], p, dp, ddp, params)
        c, s = np.cos(y[2]), np.sin(y[2])
        return [c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2], ds]

    y = np.zeros(4)
    out = np.empty((len(t_out), 4))
    filled = np.zeros(len(t_out), dtype=bool)
    breaks = gait.breaks
    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        sol = _solve_segment(fun, t0, t1, y, integrator, name, duration, dense=True)
        sel = (t_out >= t0 - 1e-12) & (t_out <= t1 + 1e-12) & ~filled
        out[sel] = sol.sol(t_out[sel]).T
        filled |= sel
        y = sol.y[:, -1]
    columns, xi = _motion_columns(model, gait, params, t_out, out)
    phi, dphi = columns["phi"], columns["dphi"]
    side = np.abs(model.side_velocity([xi[:, 0], xi[:, 1], xi[:, 2]], phi, dphi, params)).max(axis=0)
    kin = model.kinetic([xi[:, 0], xi[:, 1], xi[:, 2]], phi, dphi, params)
    return pd.DataFrame(columns | {"kinetic": kin, "dissipated": 0.0, "work": np.nan, "side_velocity": side})


def _solve_segment(fun, t0: float, t1: float, y, integrator: Integrator, name: str, duration: float, dense: bool):
    """One segment of the roller racer's integration (:func:`scipy.integrate.solve_ivp`), checked."""
    from scipy.integrate import solve_ivp

    kw = dict(method=integrator.method, rtol=integrator.rtol, atol=integrator.atol, dense_output=dense)
    return check_solution(solve_ivp(fun, (t0, t1), y, **kw), t0, name, duration)


def _motion_columns(model, gait: Gait, params, t_out: np.ndarray, out: np.ndarray) -> tuple[dict, np.ndarray]:
    """Columns ``t, x, y, theta, phi, dx, dy, dtheta, dphi`` from the states ``out`` (x, y, theta, s) at ``t_out``.

    Also returns the body velocities ``xi`` (n, 3), recovered from ``s`` by the model's constraint.
    """
    phi, dphi, _ = gait(t_out)
    xi = np.array([model.body_velocity(s, p, dp, params) for s, p, dp in zip(out[:, 3], phi, dphi)])
    th = out[:, 2]
    columns = {
        "t": t_out,
        "x": out[:, 0],
        "y": out[:, 1],
        "theta": th,
        "phi": phi,
        "dx": np.cos(th) * xi[:, 0] - np.sin(th) * xi[:, 1],
        "dy": np.sin(th) * xi[:, 0] + np.cos(th) * xi[:, 1],
        "dtheta": xi[:, 2],
        "dphi": dphi,
    }
    return columns, xi


def _march_ends(rates, gait: Gait, integrator: Integrator, t_out: np.ndarray, name: str) -> np.ndarray:
    """:func:`simulate_exact`'s integration, segment by segment: the states at ``t_out`` (0 and the end), shape (2, 4)."""
    xi_of, ds_of = rates
    duration, breaks = float(gait.duration), gait.breaks
    y, ends = np.zeros(4), {}
    for i, (t0, t1) in enumerate(zip(breaks[:-1], breaks[1:])):
        at = gait.segment(t0, t1).at

        def fun(t, y, at=at):
            p, dp, ddp = at(t)
            s = y[3]
            xi = xi_of(s, p, dp)
            c, sn = np.cos(y[2]), np.sin(y[2])  # as simulate_exact: numpy's cos, sin
            return [c * xi[0] - sn * xi[1], sn * xi[0] + c * xi[1], xi[2], ds_of(s, p, dp, ddp)]

        first, last = i == 0, i == len(breaks) - 2  # only their interpolants are sampled
        sol = _solve_segment(fun, t0, t1, y, integrator, name, duration, dense=first or last)
        if first:
            ends[0] = sol.sol(t_out[:1]).T[0]
        if last:
            ends[1] = sol.sol(t_out[1:]).T[0]
        y = sol.y[:, -1]
    return np.array([ends[0], ends[1]])


def exact_ends(
    model: ExactRoller,
    gait: Gait,
    robot: Robot,
    name: str = "roller_exact",
    dt: float = 0.01,
    integrator: Integrator = EXACT,
) -> pd.DataFrame:
    """The first and last rows of :func:`simulate_exact` (``t = 0`` and ``t = duration``), without the samples between.

    The same integration, segment by segment between the gait's breakpoints,
    from the same states, so the same numbers (tested): the right-hand side
    evaluates only the segment's active step (:meth:`paperrepro.dynamics.gaits.Gait.segment`;
    the inactive steps add whole multiples of the step heights, the same sum), binds the
    model's constants once (:meth:`ExactRoller.bound_rates`), and the integrator's
    interpolant is built only on the first and the last segment.  For callers that need
    the end position and speed only (net motion, rest, sensitivity).

    Returns
    -------
    pandas.DataFrame
        Two rows, columns ``t, x, y, theta, phi, dx, dy, dtheta, dphi`` (m, rad, s).

    Raises
    ------
    SimulationError
        As :func:`simulate_exact`.
    """
    params = robot.values()
    t_out = time_grid(float(gait.duration), dt)[[0, -1]]  # the grid's ends, as simulate_exact samples them
    out = _march_ends(model.bound_rates(params), gait, integrator, t_out, name)
    return pd.DataFrame(_motion_columns(model, gait, params, t_out, out)[0])


def trajectory_distance(a: pd.DataFrame, b: pd.DataFrame, L: float = 1.0) -> np.ndarray:
    """Pointwise distance between two trajectories on the same grid: ``|dc| + L |dtheta|`` (m)."""
    if len(a) != len(b) or not np.allclose(a.t, b.t):
        raise ValueError("trajectories must share their time grid")
    return np.hypot(a.x - b.x, a.y - b.y).to_numpy() + L * np.abs(a.theta - b.theta).to_numpy()


def agreement_time(t: np.ndarray, dist: np.ndarray, tol: float = 1e-2) -> float:
    """Last time up to which ``dist <= tol`` holds continuously from t = 0 (s)."""
    bad = np.nonzero(dist > tol)[0]
    return float(t[-1]) if bad.size == 0 else float(t[bad[0] - 1] if bad[0] > 0 else t[0])
