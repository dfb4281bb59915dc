"""Simulation of the fiber equations (Eq. 16) with the shape ``phi(t)`` prescribed.

The robot starts from rest at the origin, ``g(0) = g_dot(0) = 0`` (Sec. 3.2).
Integration is piecewise between the gait's breakpoints (where the input's
pieces join), so no step straddles a kink of ``phi``.

Integrators
-----------
* Viscous robot: ``LSODA`` (Adams / BDF switching), ``rtol = 1e-10``,
  ``atol = 1e-12``: tightening both tenfold moves the final ``(x, y, theta)``
  by about 1e-10 (``tests/test_simulation.py`` checks it), far below any
  quantity the claims compare.
* Roller racer penalty model (stiff, ``nu`` = 1e4): ``LSODA``, which switches
  to implicit BDF when the problem is stiff, with the analytic Jacobian
  generated from the symbolic derivation, ``rtol = 1e-8``, ``atol = 1e-10``.
  LSODA factorises only the 8x8 Newton matrix, where Radau's implicit stages
  factorise a system three times larger.

``LSODA`` runs through :func:`scipy.integrate.odeint` (ODEPACK's loop in
Fortran); any other method name through :func:`scipy.integrate.solve_ivp`.
Output is sampled every ``dt = 0.01`` s from the integrator's interpolant.
A failure raises :class:`SimulationError` naming the run, the time reached and
why it stopped (step size underflow, excess work, non-finite state, ...).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from paperrepro.dynamics.gaits import Gait
from paperrepro.model.numeric import STATE, CompiledModel, compile_model
from paperrepro.model.robot import Robot

__all__ = [
    "first_cycle",
    "SimulationError",
    "Integrator",
    "VISCOUS",
    "STIFF",
    "simulate",
    "simulate_specialised",
    "final_state",
    "COLUMNS",
]

COLUMNS = ["t", "x", "y", "theta", "phi", "dx", "dy", "dtheta", "dphi", "kinetic", "dissipated", "work"]


class SimulationError(RuntimeError):
    """Numerical failure of an integration; names the experiment and the time reached."""


@dataclass(frozen=True)
class Integrator:
    """Integrator settings: ``method`` ``"LSODA"`` runs :func:`scipy.integrate.odeint` (ODEPACK's LSODA),
    any other name :func:`scipy.integrate.solve_ivp` with that method.

    Attributes
    ----------
    method : str
        ``"LSODA"`` or a :func:`scipy.integrate.solve_ivp` method (``"DOP853"``, ``"Radau"``, ...).
    rtol, atol : float
        Relative and absolute tolerances (atol in the state's units: m, rad, m/s, J).
    use_jacobian : bool
        Pass the Jacobian generated from the derivation (stiff problems).
    """

    method: str = "LSODA"
    rtol: float = 1e-10
    atol: float = 1e-12
    use_jacobian: bool = False

    def tightened(self, factor: float = 10.0) -> Integrator:
        """Same method with both tolerances divided by ``factor``."""
        return Integrator(self.method, self.rtol / factor, self.atol / factor, self.use_jacobian)


VISCOUS = Integrator()
STIFF = Integrator("LSODA", 1e-8, 1e-10, True)


_GRID_TOL = 1e-9  # s: how far a duration may sit from a whole number of dt


def time_grid(duration: float, dt: float) -> np.ndarray:
    """Sample times ``0, dt, ..., duration`` (s), rounded to 1e-10 s so equal grids compare equal.

    Raises
    ------
    ValueError
        If ``duration`` is not a whole number of ``dt`` (within 1e-9 s).
    """
    n = int(round(duration / dt))
    if not np.isclose(n * dt, duration, rtol=0, atol=_GRID_TOL):
        raise ValueError(f"duration {duration} s is not a multiple of dt = {dt} s")
    return np.round(np.arange(n + 1) * dt, 10)


def _shape(gaits, t):
    vals = [g.at(t) for g in gaits]
    return [v[0] for v in vals], [v[1] for v in vals], [v[2] for v in vals]


def _hmax(gaits) -> float:
    """Step bound of a segment (:meth:`paperrepro.dynamics.gaits.Gait.max_step`); 0.0 means none to odeint."""
    h = min(g.max_step() for g in gaits)
    return h if np.isfinite(h) else 0.0


# Why LSODA stopped, by the start of odeint's message for its istate (ODEPACK's lsoda.f, istate < 0);
# odeint's full_output gives the message, not istate itself.
_LSODA_FAILURES = {
    "Excess work done": "excess work: more than mxstep steps before the next sample",
    "Excess accuracy requested": "excess accuracy requested: tolerances too small for double precision",
    "Illegal input": "illegal input to LSODA",
    "Repeated error test failures": "step size underflow: repeated error test failures",
    "Repeated convergence failures": "step size underflow: repeated corrector convergence failures",
    "Error weight became zero": "a solution component vanished while its absolute tolerance is 0",
}
_LSODA_SUCCESS = "Integration successful."


def failure(name: str, t: float, duration: float, reason: str) -> SimulationError:
    """The error for run ``name`` stopped at ``t`` (s) of ``duration`` (s), saying why."""
    return SimulationError(f"simulation '{name}' failed at t = {t:.4f} s (of {duration} s): {reason}")


def non_finite_failure(times, sol, t0: float, name: str, duration: float) -> SimulationError:
    """The error for the first sample whose state is NaN or inf (the integrator itself may not notice)."""
    bad = int(np.argmax(~np.all(np.isfinite(sol), axis=1)))
    reached = times[bad - 1] if bad > 0 else t0
    return failure(name, reached, duration, f"non-finite state (NaN or inf) by t = {times[bad]:.4f} s")


def check_solution(sol, t0: float, name: str, duration: float):
    """``sol`` (a :func:`scipy.integrate.solve_ivp` result from ``t0``) if it succeeded with finite states.

    Raises
    ------
    SimulationError
        If the integrator stopped (naming the time reached) or a state is NaN or inf.
    """
    if sol.status != 0:
        reached = float(sol.t[-1]) if sol.t.size else t0
        raise failure(name, reached, duration, f"integration step failed: {sol.message}")
    if not np.all(np.isfinite(sol.y)):
        raise non_finite_failure(sol.t, sol.y.T, t0, name, duration)
    return sol


def _lsoda_segment(model, gaits, params, integrator, y, t0, t1, t_sel, name, duration):
    """One segment with ODEPACK's LSODA through :func:`scipy.integrate.odeint`.

    Same method as ``solve_ivp(method="LSODA")`` but the stepping loop runs in
    Fortran, with Python only in the right-hand side; LSODA returns the
    requested sample times from its own interpolant.  A failure is reported
    from LSODA's ``istate`` (:data:`_ISTATE`), or as a non-finite state, which
    LSODA may integrate through without complaint.
    """
    import warnings

    from scipy.integrate import odeint

    rhs = model.bound_rhs(params)  # a generated model binds its constants for params once
    if len(gaits) == 1:  # one shape variable: no lists of steps per call (the hot loop of every run)
        at = gaits[0].at

        def fun(state, t):
            p, dp, ddp = at(t)
            return rhs(state.tolist(), (p,), (dp,), (ddp,))

    else:

        def fun(state, t):
            p, dp, ddp = _shape(gaits, t)
            return rhs(state.tolist(), p, dp, ddp)

    jac = None
    if integrator.use_jacobian:

        def jac(state, t):
            p, dp, ddp = _shape(gaits, t)
            return model.jac(state, p, dp, ddp, params)

    times = np.concatenate([[t0], t_sel[t_sel > t0 + 1e-12]])
    end_sampled = times[-1] >= t1 - _GRID_TOL
    if not end_sampled:
        times = np.concatenate([times, [t1]])
    with np.errstate(over="raise", invalid="raise", divide="raise"), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # odeint's warning repeats the failure raised below
        try:
            sol, info = odeint(
                fun,
                y,
                times,
                Dfun=jac,
                rtol=integrator.rtol,
                atol=integrator.atol,
                full_output=True,
                mxstep=200_000,
                printmessg=False,
                hmax=_hmax(gaits),
            )
        except (ValueError, FloatingPointError, ArithmeticError, np.linalg.LinAlgError) as exc:
            reason = f"non-finite state (overflow in the right-hand side: {exc})"
            raise failure(name, t0, duration, reason) from exc
    if info["message"] != _LSODA_SUCCESS:
        tcur = np.asarray(info["tcur"], dtype=float)
        reached = tcur[np.isfinite(tcur) & (tcur >= t0) & (tcur <= t1)]  # entries past the failure are unset
        reason = next((r for k, r in _LSODA_FAILURES.items() if info["message"].startswith(k)), info["message"])
        raise failure(name, float(reached.max()) if reached.size else t0, duration, reason)
    if not np.all(np.isfinite(sol)):
        raise non_finite_failure(times, sol, t0, name, duration)
    vals = sol if t_sel.size and t_sel[0] <= t0 + 1e-12 else sol[1:]
    if not end_sampled:
        vals = vals[:-1]
    return vals, sol[-1]


def _solve_ivp_segment(model, gaits, params, integrator, y, t0, t1, t_sel, name, duration):
    """One segment with any :func:`scipy.integrate.solve_ivp` method and dense output."""
    from scipy.integrate import solve_ivp

    def fun(t, state):
        p, dp, ddp = _shape(gaits, t)
        return model.rhs(state, p, dp, ddp, params)

    kw = dict(method=integrator.method, rtol=integrator.rtol, atol=integrator.atol, dense_output=True)
    hmax = _hmax(gaits)
    if hmax > 0:
        kw["max_step"] = hmax
    if integrator.use_jacobian:

        def jac(t, state):
            p, dp, ddp = _shape(gaits, t)
            return model.jac(state, p, dp, ddp, params)

        kw["jac"] = jac
    try:
        sol = solve_ivp(fun, (t0, t1), y, **kw)
    except (ValueError, FloatingPointError, ArithmeticError, np.linalg.LinAlgError) as exc:
        raise failure(name, t0, duration, f"non-finite state (overflow in the right-hand side: {exc})") from exc
    check_solution(sol, t0, name, duration)
    vals = sol.sol(t_sel).T if t_sel.size else np.empty((0, len(y)))
    return vals, sol.y[:, -1]


def _check_inputs(model, gaits, robot, name):
    model.check_params(robot.values(), name)
    if robot.n_links != model.n_links:
        raise ValueError(f"{name}: robot has {robot.n_links} links, model has {model.n_links}")
    if len(gaits) != model.m:
        raise ValueError(f"{name}: need {model.m} shape inputs, got {len(gaits)}")


def _march(model, gaits, params, integrator, y, breaks, t_out, name, duration):
    """Integrate from breakpoint to breakpoint; the states at ``t_out`` and the final state."""
    out = np.empty((len(t_out), len(y)))
    filled = np.zeros(len(t_out), dtype=bool)
    step = _lsoda_segment if integrator.method == "LSODA" else _solve_ivp_segment
    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        # only the steps active in this segment are evaluated (exact: the others are constant here)
        seg = [g.segment(t0, t1) for g in gaits]
        # samples within _GRID_TOL of a breakpoint belong to the segment ending there (the grid is
        # n * dt rounded; a duration read back from a table can differ from it by ~1e-10 s)
        sel = (t_out >= t0 - _GRID_TOL) & (t_out <= t1 + _GRID_TOL) & ~filled
        vals, y = step(model, seg, params, integrator, y, t0, t1, t_out[sel], name, duration)
        out[sel] = vals
        filled |= sel
    assert filled.all()
    return out, y


def _breaks(gaits, duration):
    breaks = np.unique(np.concatenate([g.breaks for g in gaits]))
    return breaks[(breaks >= 0) & (breaks <= duration)]


def final_state(
    model: CompiledModel, gait: Gait | list, robot: Robot, name: str = "simulation", integrator: Integrator = VISCOUS
) -> np.ndarray:
    """State at the end of ``gait`` from rest at the origin, without sampling the trajectory.

    Same integration as :func:`simulate` (segment by segment between the
    gait's breakpoints), for callers that need only the net motion, e.g. the
    optimiser.

    Returns
    -------
    ndarray, shape (8,)
        ``(x, y, theta, x_dot, y_dot, theta_dot, dissipated, work)`` (m, rad, m/s, rad/s, J).

    Raises
    ------
    SimulationError
        As :func:`simulate`.
    """
    gaits = list(gait) if isinstance(gait, (list, tuple)) else [gait]
    _check_inputs(model, gaits, robot, name)
    duration = float(gaits[0].duration)
    _, y = _march(
        model,
        gaits,
        robot.values(),
        integrator,
        np.zeros(len(STATE)),
        _breaks(gaits, duration),
        np.empty(0),
        name,
        duration,
    )
    return y


def simulate(
    model: CompiledModel,
    gait: Gait | list,
    robot: Robot,
    name: str = "simulation",
    dt: float = 0.01,
    integrator: Integrator = VISCOUS,
    state0=None,
) -> pd.DataFrame:
    """Integrate the fiber equations for a prescribed shape input.

    Parameters
    ----------
    model : CompiledModel
        Compiled Eq. (16) for ``robot.n_links`` links.
    gait : Gait or list of Gait
        Input ``phi_j(t)`` for each shape variable (one gait per ``phi_j``).
    robot : Robot
        Link and pad parameters.
    name : str
        Experiment name, used in error messages.
    dt : float
        Output sampling interval (s).
    integrator : Integrator
        Method and tolerances.
    state0 : array-like, optional
        Initial ``(x, y, theta, x_dot, y_dot, theta_dot)``; default rest at origin.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`COLUMNS` (``phi``/``dphi`` are ``phi_1``; for more links,
        ``phi2``, ``dphi2``, ... are appended).  Units: m, rad, s, J.

    Raises
    ------
    SimulationError
        If the integrator fails or the state becomes non-finite; the message
        names ``name`` and the time reached.
    """
    gaits = list(gait) if isinstance(gait, (list, tuple)) else [gait]
    _check_inputs(model, gaits, robot, name)
    duration = float(gaits[0].duration)
    params = robot.values()
    t_out = time_grid(duration, dt)
    breaks = _breaks(gaits, duration)

    y = np.zeros(len(STATE))
    if state0 is not None:
        y[:6] = np.asarray(state0, dtype=float)
    out, _ = _march(model, gaits, params, integrator, y, breaks, t_out, name, duration)

    vals = [g(t_out) for g in gaits]
    kinetic = np.broadcast_to(
        np.asarray(model.kinetic_vectorised(list(out.T), [v[0] for v in vals], [v[1] for v in vals], params), float),
        t_out.shape,
    )
    df = pd.DataFrame(
        {
            "t": t_out,
            "x": out[:, 0],
            "y": out[:, 1],
            "theta": out[:, 2],
            "phi": vals[0][0],
            "dx": out[:, 3],
            "dy": out[:, 4],
            "dtheta": out[:, 5],
            "dphi": vals[0][1],
            "kinetic": kinetic,
            "dissipated": out[:, 6],
            "work": out[:, 7],
        },
        columns=COLUMNS,
    )
    for j, v in enumerate(vals[1:], start=2):
        df[f"phi{j}"] = v[0]
        df[f"dphi{j}"] = v[1]
    return df


def simulate_specialised(der, gait: Gait | list, robot: Robot, **kw) -> pd.DataFrame:
    """:func:`simulate` with the model specialised to ``robot`` (compiled once per process and robot).

    Specialising costs a compile per robot and makes every right-hand-side call
    cheaper (the fixed numbers are folded into the generated code); use
    :func:`simulate` with a shared model when many robots each run only briefly.
    """
    return simulate(compile_model(der, robot), gait, robot, **kw)


def first_cycle(df: pd.DataFrame, period: float) -> pd.DataFrame:
    """The samples ``0 <= t <= period`` (s) of a multi-cycle run, as a table of its own.

    RK4 with a fixed step is deterministic and the repeated input equals the single one on
    ``[0, period]``, so this is exactly the run of one cycle (checked in ``tests/test_experiments.py``).
    """
    return df[df.t <= period + 1e-9].reset_index(drop=True)
