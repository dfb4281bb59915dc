"""Motion planning to any pose ``(X, Y, Theta)`` with the paper's allowable segments (Eqs. 17-18).

Inputs
------
A plan is a sequence of shape levels ``0 = phi_0, phi_1, ..., phi_n = 0`` (rad).  Segment ``k``
is one active section of the run's timing (``a = 0``, ``b = active_end - active_start``,
slope ``s``, the run's reading of Eq. 17) in which ``phi`` goes monotonically from ``phi_{k-1}``
to ``phi_k`` (``phi_dot`` keeps its sign, Sec. 3.1), followed by a locked section of
``kappa - (b - a)`` s (``phi_dot = 0``) in which the robot comes to rest (Sec. 4.5.2).  A plan
of ``n`` segments lasts ``n kappa`` s (15 s each with the paper's values) and ends straight
(``phi = 0``) and at rest.  Levels are bounded by :data:`PHI_MAX` (the joint angle ``2 phi``
stays below ``pi``).

Method
------
1. **Stroke primitives.**  With the pads and links fixed, the net motion of one segment from
   rest depends only on its two levels, and is an element of SE(2) in the robot's body frame
   (the fiber dynamics do not depend on the pose).  Every segment between two levels of a grid
   (:data:`GRID`) is integrated once from rest (:func:`primitive_table`) with the compiled
   fixed-step order-8 kernel of the optimiser (:class:`Evaluator`: the numba kernel of
   :func:`paperrepro.dynamics.kernels.x_final_state` on Eq. 16's body-frame coefficients read off
   the model's right-hand side, :func:`paperrepro.dynamics.kernels.body_rows`).
2. **Discrete search** (:mod:`paperrepro.studies.sequence_search`).  Every cycle (``0 -> ... -> 0``)
   of up to :data:`~paperrepro.studies.sequence_search.CYCLE_SEGMENTS` segments on the grid is composed
   in SE(2) (:func:`cycles`); a beam search chains cycles and completes each chain with the cycle
   nearest (k-d tree) to what is left of the target (meet in the middle, :func:`beam_search`).
   Composition is exact up to the little motion left at the end of each locked section
   (velocities decay like ``exp(-t/tau)``, Sec. 4.5.2), which step 3 removes.
3. **Continuous refinement.**  The interior levels of the best sequences (shortest first) are
   refined by :func:`scipy.optimize.least_squares` on the integration of the *whole* input from
   rest (the same kernel), to :data:`REFINE_TOL`.
4. **Verification.**  The refined input is simulated from rest with the paper runs' integrator
   (LSODA through :func:`paperrepro.dynamics.simulation.simulate`, the run's ``rtol``, ``atol``);
   the plan is accepted only if that simulation ends within :data:`TOL_POSITION` m and
   :data:`TOL_ANGLE` rad of the target.

Limits: plans end straight and at rest and have at most :data:`MAX_SEGMENTS` segments; ``Theta``
is taken modulo ``2 pi`` (wrapped to
``(-pi, pi]``); the segment timing is the run's (not optimised); a target is refused when no
plan of at most ``max_time`` s is found, or when it lies beyond ``n`` times the largest
single-segment displacement (a necessary condition, checked first).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from paperrepro.dynamics.simulation import simulate
from paperrepro.model.robot import Robot
from paperrepro.setup import integrator_from
from paperrepro.studies.segments import (
    GRID,
    KERNEL_STEPS,
    PHI_MAX,
    SETTLE_LOCKS,
    Evaluator,
    Timing,
    compose,
    levels_gait,
    primitive_table,
    relative,
    timing_from,
    wrap,
)
from paperrepro.studies.sequence_search import beam_search, cycles, reach_bound, sequences

__all__ = [
    "KERNEL_STEPS",
    "SETTLE_LOCKS",
    "relative",
    "DEFAULT_MAX_TIME",
    "search_plan",
    "verify",
    "cycles",
    "sequences",
    "PHI_MAX",
    "GRID",
    "TOL_POSITION",
    "TOL_ANGLE",
    "REFINE_TOL",
    "PlanError",
    "Timing",
    "timing_from",
    "levels_gait",
    "Evaluator",
    "compose",
    "wrap",
    "primitive_table",
    "beam_search",
    "Plan",
    "plan_motion",
    "plan_table",
    "reach_bound",
]

DEFAULT_MAX_TIME = 600.0  # s: longest planned input unless told (--max-time)
TOL_POSITION = 1e-3  # m: accepted error of the reached (x, y)
TOL_ANGLE = 1e-3  # rad: accepted error of the reached theta
REFINE_TOL = 1e-7  # m and rad: target of the continuous refinement (the verification differs by ~1e-9)
MAX_SEGMENTS = 40  # most segments of a plan (the refinement's cost grows with their number)
REFINE_BELOW = 0.3  # refine only sequences whose composed error is below this (m, with L rad)
CANDIDATES = 12  # sequences refined at most
ERROR_BIN = 0.05  # m: candidates are refined nearest first in bins of this composed error, shortest first in a bin


class PlanError(ValueError):
    """A target that cannot be planned: not finite, out of reach, or no plan found within the time."""


@dataclass
class Plan:
    """A planned input and its verification.

    Attributes
    ----------
    target : tuple
        ``(X, Y, Theta)`` (m, m, rad; Theta wrapped to ``(-pi, pi]``).
    levels : tuple
        ``phi_0 = 0, ..., phi_n = 0`` (rad).
    timing : Timing
    reached : tuple
        ``(x, y, theta)`` at the end of the verifying simulation (m, m, rad).
    error : tuple
        ``(|dx|, |dy|, |dtheta|)`` (m, m, rad; angle difference wrapped).
    end_speed : float
        ``sqrt(x_dot^2 + y_dot^2 + (L theta_dot)^2)`` at the end (m/s).
    planning_s : float
        Wall time of the planning (primitives, search, refinement), s; ``verify_s`` of the verification.
    simulation : DataFrame
        The verifying simulation (:data:`paperrepro.dynamics.simulation.COLUMNS`).
    """

    target: tuple
    levels: tuple
    timing: Timing
    reached: tuple = ()
    error: tuple = ()
    end_speed: float = float("nan")
    planning_s: float = float("nan")
    verify_s: float = float("nan")
    evaluations: int = 0
    simulation: pd.DataFrame | None = field(default=None, repr=False)

    @property
    def n_segments(self) -> int:
        return len(self.levels) - 1

    @property
    def duration(self) -> float:
        return self.n_segments * self.timing.period + self.timing.settle

    @property
    def ok(self) -> bool:
        return bool(self.error) and max(self.error[:2]) <= TOL_POSITION and self.error[2] <= TOL_ANGLE


def _residuals(ev: Evaluator, target: np.ndarray, length: float):
    """``(residual, jacobian)`` of the refinement in the interior levels ``z`` (rad): end pose minus ``target``.

    ``residual(z)`` is ``(x - X, y - Y, L wrap(theta - Theta))`` (m) at the end of the whole input
    integrated from rest.  ``jacobian(z)`` is least_squares' own 2-point differences of it
    (:func:`scipy.optimize._numdiff.approx_derivative`: its steps, its handling of the bounds
    ``+-PHI_MAX``), but a step in interior level ``i`` changes segments ``i`` and ``i + 1`` only, so each
    stepped input is integrated from segment ``i`` on, starting in the state ``residual(z)`` reached
    there (:meth:`Evaluator.final`'s ``trace``): the same numbers as the whole integration, to the bit,
    for about half its cost.
    """
    from scipy.optimize._numdiff import approx_derivative  # scipy.optimize: ~0.45 s the jobs not planning skip

    bounds = (-PHI_MAX, PHI_MAX)
    seen: dict = {}  # the last few points: their residual and the state at the end of each segment

    def error(s):
        return np.array([s[0] - target[0], s[1] - target[1], length * wrap(s[2] - target[2])])

    def residual(z):
        trace = np.empty((len(z) + 1, 7))
        f = error(ev.final([0.0, *z, 0.0], trace=trace))
        if len(seen) > 8:
            seen.clear()
        seen[np.asarray(z, dtype=float).tobytes()] = (f, trace)
        return f

    def jacobian(z):
        z = np.asarray(z, dtype=float)
        if z.tobytes() not in seen:
            residual(z)
        f0, trace = seen[z.tobytes()]

        def stepped(z1):
            moved = np.flatnonzero(z1 != z)
            if len(moved) != 1:
                return residual(z1)
            i = int(moved[0])
            return error(ev.final([0.0, *z1, 0.0], start=i, state=trace[i - 1] if i else None))

        return approx_derivative(stepped, z, method="2-point", f0=f0, bounds=bounds)

    return residual, jacobian


def _refine(ev: Evaluator, levels: tuple, target: np.ndarray, length: float):
    """Interior levels refined by least squares on the whole input's kernel integration; (levels, residual).

    Least squares runs to its own 1e-12 tolerances, past the plan's acceptance :data:`REFINE_TOL`:
    stopping at the first accepted iterate would save about a tenth of the integrations but move the
    plan's levels by ~1e-9, and the pipeline's results are kept identical to 1e-12.  Its Jacobian is
    :func:`_residuals`' (the finite differences it takes itself, each integrated from the first
    segment the step changes).
    """
    from scipy.optimize import least_squares  # ~0.45 s of import that the jobs not planning skip

    residual, jacobian = _residuals(ev, target, length)
    res = least_squares(
        residual,
        np.array(levels[1:-1], dtype=float),
        jac=jacobian,
        bounds=(-PHI_MAX, PHI_MAX),
        xtol=1e-12,
        ftol=1e-12,
        gtol=1e-12,
        max_nfev=60 * (len(levels) - 2),
    )
    return (0.0, *map(float, res.x), 0.0), float(np.abs(res.fun).max())


def _checked_target(target) -> np.ndarray:
    t = np.asarray(target, dtype=float)
    if t.shape != (3,) or not np.all(np.isfinite(t)):
        raise PlanError(f"target must be three finite numbers X Y THETA (m, m, rad), got {tuple(target)}")
    return np.array([t[0], t[1], float(wrap(t[2]))])


def search_plan(ev: Evaluator, target, max_time: float, table: np.ndarray | None = None, grid=GRID) -> tuple:
    """Steps 1-3 of the module docstring: the refined levels reaching ``target`` (kernel residual <= REFINE_TOL).

    Raises
    ------
    PlanError
        Target not finite, beyond :func:`reach_bound` within ``max_time``, or no sequence refined to the target.
    """
    target = _checked_target(target)
    length = float(np.mean(ev.robot.L))
    n_max = min(MAX_SEGMENTS, int(math.floor((max_time - ev.timing.settle) / ev.timing.period + 1e-9)))
    if n_max < 1:
        raise PlanError(
            f"--max-time {max_time:g} s is shorter than one segment and the final settling lock "
            f"({ev.timing.period + ev.timing.settle:g} s)"
        )
    if np.all(np.abs(target) <= [TOL_POSITION, TOL_POSITION, TOL_ANGLE]):
        return (0.0, 0.0)
    table = primitive_table(ev, grid) if table is None else table
    dist, rot = reach_bound(table, n_max)
    if math.hypot(target[0], target[1]) > dist or abs(target[2]) > rot:
        raise PlanError(
            f"target ({target[0]:g} m, {target[1]:g} m, {target[2]:g} rad) is out of reach within {max_time:g} s "
            f"(at most {MAX_SEGMENTS} segments): "
            f"{n_max} segments move at most {dist:.3g} m and turn at most {rot:.3g} rad"
        )
    found = beam_search(table, grid, target, n_max, length)
    tried = 0
    # nearest first in bins of ERROR_BIN, shortest first within a bin; 3 interior levels for 3 equations
    ranked = sorted(
        (f for f in found if f[0] <= REFINE_BELOW and len(f[1]) >= 5), key=lambda f: (f[0] // ERROR_BIN, len(f[1]))
    )
    for _err, seq in ranked:
        if tried >= CANDIDATES:
            break
        tried += 1
        levels, resid = _refine(ev, seq, target, length)
        if resid <= REFINE_TOL:
            return levels
    raise PlanError(
        f"no plan reaches ({target[0]:g} m, {target[1]:g} m, {target[2]:g} rad) within {max_time:g} s "
        f"({tried} candidate sequences refined)"
    )


def verify(model, robot: Robot, levels, timing: Timing, cfg: dict, target=None, name: str = "plan") -> dict:
    """Step 4: simulate the whole input from rest with the paper runs' integrator (LSODA, the run's tolerances).

    Returns
    -------
    dict
        ``simulation`` (DataFrame), ``reached`` (x, y, theta), ``error`` (|dx|, |dy|, |dtheta| wrapped, when
        ``target`` is given) and ``end_speed`` (m/s).
    """
    df = simulate(
        model, levels_gait(levels, timing, name), robot, name=name, dt=cfg["dt"], integrator=integrator_from(cfg)
    )
    last = df.iloc[-1]
    out = {
        "simulation": df,
        "reached": (float(last.x), float(last.y), float(last.theta)),
        "end_speed": float(np.sqrt(last.dx**2 + last.dy**2 + (float(np.mean(robot.L)) * last.dtheta) ** 2)),
    }
    if target is not None:
        t = _checked_target(target)
        out["error"] = (abs(last.x - t[0]), abs(last.y - t[1]), float(abs(wrap(last.theta - t[2]))))
    return out


def plan_motion(model, robot: Robot, cfg: dict, target, max_time: float = DEFAULT_MAX_TIME, table=None) -> Plan:
    """Plan an input from rest at the origin to ``target`` and verify it (module docstring, steps 1-4).

    Parameters
    ----------
    model : CompiledModel or GeneratedModel
        Two-link Eq. 16.
    robot : Robot
        Links and pads of the run (the planner's and the verification's).
    cfg : dict
        The run's configuration (timing, reading of Eq. 17, ``dt``, ``rtol``, ``atol``).
    target : sequence of 3 float
        ``(X, Y, Theta)`` (m, m, rad).
    max_time : float
        Longest input allowed (s).
    table : ndarray, optional
        A :func:`primitive_table` for this robot and timing (computed if not given).

    Raises
    ------
    PlanError
        See :func:`search_plan`; also if the verification misses the tolerance.
    """
    target = _checked_target(target)  # before any work: a target that is not finite is refused at once
    t0 = time.perf_counter()
    timing = timing_from(cfg)
    ev = Evaluator(model, robot, timing)
    levels = search_plan(ev, target, max_time, table)
    planning = time.perf_counter() - t0
    t1 = time.perf_counter()
    checked = verify(model, robot, levels, timing, cfg, target)
    plan = Plan(
        tuple(float(t) for t in target),
        tuple(levels),
        timing,
        checked["reached"],
        checked["error"],
        checked["end_speed"],
        planning,
        time.perf_counter() - t1,
        ev.calls,
        checked["simulation"],
    )
    if not plan.ok:
        raise PlanError(
            f"the planned input misses the target when simulated from rest: error {plan.error[0]:.2e} m, "
            f"{plan.error[1]:.2e} m, {plan.error[2]:.2e} rad"
        )
    return plan


def plan_table(plan: Plan) -> pd.DataFrame:
    """One row per segment: index, start and end (s), levels from and to (rad), and the pose at its end."""
    df = plan.simulation
    rows = []
    for k, (lo, hi) in enumerate(zip(plan.levels[:-1], plan.levels[1:])):
        t_end = (k + 1) * plan.timing.period
        last = df.iloc[int(np.argmin(np.abs(df.t.to_numpy() - t_end)))] if df is not None else None
        rows.append(
            {
                "segment": k + 1,
                "t_start": k * plan.timing.period,
                "t_active_end": k * plan.timing.period + plan.timing.active,
                "t_end": t_end,
                "phi_from": lo,
                "phi_to": hi,
                "x": float(last.x) if last is not None else np.nan,
                "y": float(last.y) if last is not None else np.nan,
                "theta": float(last.theta) if last is not None else np.nan,
            }
        )
    return pd.DataFrame(rows)
