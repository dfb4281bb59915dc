"""Replaying an executed input on the inertial Euler-Lagrange model: an independent check of a world's end pose.

:func:`replay` integrates the three fiber rows of :func:`paperrepro.model.naive.inertial_lagrangian`
(Eq. 9 written in inertial coordinates, every link with its own ``M, J, L, mu, nu, d``), which are
linear in the accelerations, ``A(q, phi) q_dd = -b(q, q_dot, phi, phi_dot, phi_ddot)``, through the
recorded shape input ``phi(t)`` from rest at the origin, piece by piece between the input's breakpoints
(:meth:`paperrepro.dynamics.gaits.Gait.breaks`), with :func:`scipy.integrate.solve_ivp` (DOP853).  It
shares no code with the body-frame model or with MuJoCo.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from paperrepro.model.robot import Robot

__all__ = ["inertial_rhs", "replay"]


@lru_cache(maxsize=1)
def inertial_rhs():
    """``(A, b)`` lambdified: ``A(q, dq, phi, dphi, ddphi, params)`` (3, 3) and ``b(...)`` (3,), ``params`` per link."""
    import sympy as sp

    from paperrepro.model.naive import inertial_lagrangian  # sympy (~1 s): only where the replay is built

    lag = inertial_lagrangian()
    eqs = sp.Matrix(lag.equations)
    A = eqs.jacobian(lag.ddq)
    b = eqs.subs({a: 0 for a in lag.ddq})
    args = [*lag.q, *lag.dq, lag.phi, lag.dphi, lag.ddphi, *lag.params]
    return sp.lambdify(args, A, modules="numpy", cse=True), sp.lambdify(args, b, modules="numpy", cse=True)


def replay(gait, robot: Robot, rtol: float = 1e-10, atol: float = 1e-12) -> np.ndarray:
    """End pose ``(x, y, theta)`` (m, m, rad) of ``gait`` (``phi(t)``) on ``robot``, from rest at the origin.

    Parameters
    ----------
    gait : Gait
        The shape input (e.g. :func:`paperrepro.studies.segments.levels_gait` of recorded levels).
    robot : Robot
        Two links, each with its own parameters (a recorded world's).
    """
    from scipy.integrate import solve_ivp

    A_f, b_f = inertial_rhs()
    params = robot.values()

    def rhs(t, s, piece):
        phi, dphi, ddphi = piece.at(t)
        args = (*s, phi, dphi, ddphi, *params)
        acc = np.linalg.solve(np.asarray(A_f(*args), dtype=float), -np.asarray(b_f(*args), dtype=float).ravel())
        return np.concatenate([s[3:], acc])

    state = np.zeros(6)
    breaks = gait.breaks
    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        piece = gait.segment(t0, t1)
        sol = solve_ivp(rhs, (t0, t1), state, method="DOP853", rtol=rtol, atol=atol, args=(piece,))
        if not sol.success:
            raise RuntimeError(f"inertial replay failed on [{t0}, {t1}] s: {sol.message}")
        state = sol.y[:, -1]
    return state[:3]
