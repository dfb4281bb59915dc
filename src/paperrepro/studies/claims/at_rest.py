"""States at rest: the paper argues its cancellations (Sec. 4.5.4) for a robot at rest.

A simulation's last sample may still drift (the x-gait's y velocity is about -2e-3 m/s at 120 s),
so a zero the paper argues at rest is judged on the state continued with the shape locked
(``phi_dot = 0``, Eq. 16 with the push terms off) until every velocity is below the ``at_rest``
rule of :data:`~paperrepro.catalogue.claims.TOLERANCE_RULES`.  The continuation uses the package's
own integrator (:func:`paperrepro.dynamics.simulation.simulate`) in windows of a few time
constants; the slowest decay rate is that of the drift matrix ``A_D(phi)`` at the held shape.
"""

from __future__ import annotations

import numpy as np

from paperrepro.catalogue.claims import rule_tolerance
from paperrepro.dynamics.gaits import Gait
from paperrepro.dynamics.simulation import simulate

__all__ = ["continue_to_rest", "slowest_rate", "speed"]

_WINDOW = 20.0  # s of continued locking per integration window (about 7 time constants of the slow mode)
_LIMIT = 2000.0  # s: give up (the robot does not come to rest: no dissipation along some direction)


def speed(row) -> float:
    """Largest of ``|x_dot|, |y_dot|, |theta_dot|`` (m/s, rad/s) of a simulation row."""
    return float(max(abs(row["dx"]), abs(row["dy"]), abs(row["dtheta"])))


def continue_to_rest(model, robot, row, name: str = "at_rest", tol: float | None = None) -> dict:
    """Continue a simulation state with the shape locked at ``row.phi`` until its velocities are below ``tol``.

    Parameters
    ----------
    model : CompiledModel
        Compiled Eq. (16).
    robot : Robot
        The experiment's robot.
    row : mapping
        A simulation row (``x, y, theta, phi, dx, dy, dtheta``).
    tol : float, optional
        Speed at rest (m/s, rad/s); default the ``at_rest`` rule (1e-9).

    Returns
    -------
    dict
        ``x, y, theta`` at rest (m, rad); ``t_rest``: seconds of locking it took (``inf`` if the
        robot keeps moving for ``_LIMIT`` s, with the last state); ``speed``: velocity at the start.
    """
    tol = rule_tolerance("at_rest") if tol is None else tol
    state = np.array([row[k] for k in ("x", "y", "theta", "dx", "dy", "dtheta")], dtype=float)
    start, waited = speed(row), 0.0
    if start <= tol:
        return {"x": state[0], "y": state[1], "theta": state[2], "t_rest": 0.0, "speed": start}
    held = Gait((), _WINDOW, f"{name}_locked", offset=float(row["phi"]))
    while waited < _LIMIT:
        df = simulate(model, held, robot, name=name, dt=0.05, state0=state)
        v = np.max(np.abs(df[["dx", "dy", "dtheta"]].to_numpy()), axis=1)
        below = np.nonzero(v <= tol)[0]
        if below.size:
            r = df.iloc[below[0]]
            return {"x": r.x, "y": r.y, "theta": r.theta, "t_rest": waited + float(r.t), "speed": start}
        state, waited = df.iloc[-1][["x", "y", "theta", "dx", "dy", "dtheta"]].to_numpy(float), waited + _WINDOW
    return {"x": state[0], "y": state[1], "theta": state[2], "t_rest": float("inf"), "speed": start}


def slowest_rate(model, robot, phi: float) -> float:
    """Slowest decay rate (1/s) of the body velocities with the shape held at ``phi`` (rad).

    With ``phi_dot = 0`` the fiber velocities obey ``xi_dot = A_D(phi) xi`` to first order
    (Eq. 16; the cross terms vanish with ``phi_dot``), so the rates are ``-Re`` of the
    eigenvalues of the drift matrix; the slowest is the one a locked section must outlast.
    """
    return float(np.min(-np.linalg.eigvals(model.drift([phi], robot.values())).real))
