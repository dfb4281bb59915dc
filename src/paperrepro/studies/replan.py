"""Planning from a pose at rest at any level: rest-to-rest segments composed in SE(2), warm-started replans.

A closed loop measures the pose after every segment, so each executed segment is followed by a lock
long enough to come to rest (:func:`rest_timing`: the run's locked section plus its settling time,
Sec. 4.5.2).  A segment from rest to rest moves the robot by an element of SE(2) in its body frame that
depends only on its two levels (the fiber dynamics do not depend on the pose), so the motion of a
level sequence is the product of its segments' motions (:func:`paperrepro.studies.segments.compose`),
exactly up to the residual speed after the settling lock (~1e-6 m/s).  :class:`SegmentModel` computes
and keeps each segment's motion with the planner's compiled kernel (:class:`Evaluator`).

:func:`replan` plans the rest of a motion from the robot's level ``phi_c`` and measured pose:

1. **Warm start.**  The levels still to execute (the previous plan's tail) are moved the least that
   makes their composed motion reach the target (:func:`refine_levels`, Gauss-Newton with minimum-norm
   steps), first and last level fixed; a finite-difference column changes two segments only, so it
   costs two kernel calls.
2. **Search.**  If that misses (fewer than three free levels, or the model changed too much), the
   segment ``phi_c -> 0`` is followed by the beam search of :func:`paperrepro.studies.planning.beam_search`
   over the model's table of segments (:func:`primitive_table`, computed once per model), and the
   candidates are refined as in step 1.

The last segments of a plan (fewer than three free levels) are not searched again: their free levels
are refined as far as they go (least squares) and the loop measures again at ``phi = 0``, where a miss
beyond the tolerance is a new search.  (Searching from every short tail would start a new plan before
every last segment, and no plan would ever end.)

A target that no plan of the remaining budget of segments reaches raises :class:`PlanError`.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from paperrepro.model.robot import Robot
from paperrepro.studies.planning import (
    CANDIDATES,
    ERROR_BIN,
    REFINE_BELOW,
    PlanError,
    beam_search,
    reach_bound,
)
from paperrepro.studies.segments import GRID, PHI_MAX, Evaluator, Timing, compose, primitive_table, relative, wrap

__all__ = ["REFINE_TOL", "rest_timing", "SegmentModel", "refine_levels", "replan"]

REFINE_TOL = 1e-7  # m and rad (theta scaled by L): composed residual an accepted plan reaches on its model
MIN_FREE = 3  # free levels a refinement needs for the three pose equations


def rest_timing(timing: Timing) -> Timing:
    """Segments that each end at rest: the lock of every segment is ``locked + settle`` s, no extra settling."""
    return replace(timing, locked=timing.locked + timing.settle, settle=0.0)


class SegmentModel:
    """Rest-to-rest motion of segments on one robot model, by the planner's kernel, kept per pair of levels.

    Parameters
    ----------
    model : CompiledModel or GeneratedModel
        The two-link Eq. 16.
    robot : Robot
        The parameters this model assumes (the planner's, or an estimate).
    timing : Timing
        Segment timing with rest at the end of every segment (:func:`rest_timing`).
    """

    def __init__(self, model, robot: Robot, timing: Timing):
        if timing.settle != 0.0:
            raise ValueError("SegmentModel needs a rest timing (rest_timing): every lock ends at rest")
        self.model, self.robot, self.timing = model, robot, timing
        self.ev = Evaluator(model, robot, timing)
        self.length = float(np.mean(robot.L))
        self._motion: dict = {}
        self._table = None

    def motion(self, lo: float, hi: float) -> np.ndarray:
        """``(x, y, theta)`` of the segment ``lo -> hi`` from rest, in the body frame at its start (m, m, rad)."""
        key = (float(lo), float(hi))
        if key not in self._motion:
            if len(self._motion) > 20000:
                self._motion.clear()
            self._motion[key] = np.zeros(3) if key[0] == key[1] else self.ev.final(key)[:3].copy()
        return self._motion[key]

    def path(self, levels, start=(0.0, 0.0, 0.0)) -> np.ndarray:
        """Poses ``(n + 1, 3)`` at rest before and after each segment of ``levels``, from ``start``."""
        poses = [np.asarray(start, dtype=float)]
        for lo, hi in zip(levels[:-1], levels[1:]):
            poses.append(compose(poses[-1], self.motion(lo, hi)))
        return np.array(poses)

    def end(self, levels) -> np.ndarray:
        """The composed motion of ``levels`` from the origin (m, m, rad)."""
        return self.path(levels)[-1]

    @property
    def table(self) -> np.ndarray:
        """:func:`primitive_table` on :data:`GRID` (computed once, on first use)."""
        if self._table is None:
            self._table = primitive_table(self.ev, GRID)
        return self._table


def _jacobian(seg: SegmentModel, levels: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """``d end / d levels[1:-1]`` (3, n - 1) by forward differences, through the poses before and after each level.

    ``end = P_{j-1} g(l_{j-1}, l_j) g(l_j, l_{j+1}) S_{j+1}`` with ``P`` the poses at rest and ``S`` the
    composed motions of the remaining segments, so a column costs two kernel calls and two products.
    """
    n = len(levels) - 1
    path = seg.path(levels)
    suffix = [np.zeros(3)] * (n + 1)
    for k in range(n - 1, -1, -1):
        suffix[k] = compose(seg.motion(levels[k], levels[k + 1]), suffix[k + 1])
    end = path[-1]
    jac = np.empty((3, n - 1))
    for j in range(1, n):
        dz = h if levels[j] + h <= PHI_MAX else -h
        v = levels[j] + dz
        e = compose(
            compose(path[j - 1], seg.motion(levels[j - 1], v)), compose(seg.motion(v, levels[j + 1]), suffix[j + 1])
        )
        d = e - end
        d[2] = float(wrap(d[2]))
        jac[:, j - 1] = d / dz
    return jac


def refine_levels(seg: SegmentModel, levels, goal, iterations: int = 20) -> tuple[tuple, float]:
    """Interior levels of ``levels`` moved the least so that their composed motion reaches ``goal`` (body frame).

    Gauss-Newton with the minimum-norm step ``dz = -J^+ r`` (three equations, any number of free levels),
    levels at ``+-PHI_MAX`` whose step points outwards held (projected), steps halved until the residual
    falls; ``J`` from :func:`_jacobian`.

    Returns
    -------
    (tuple, float)
        The refined levels and the largest residual (m; theta scaled by the half-length).
    """
    levels = np.clip(np.array([float(v) for v in levels]), -PHI_MAX, PHI_MAX)
    goal = np.asarray(goal, dtype=float)
    scale = np.array([1.0, 1.0, seg.length])

    def residual(lv):
        r = seg.end(lv) - goal
        r[2] = float(wrap(r[2]))
        return r * scale

    r = residual(levels)
    if len(levels) < 3:
        return tuple(map(float, levels)), float(np.abs(r).max())
    for _ in range(iterations):
        if np.abs(r).max() <= REFINE_TOL / 10:
            break
        jac = scale[:, None] * _jacobian(seg, levels)
        z = levels[1:-1]
        held = np.zeros(len(z), dtype=bool)
        for _pass in range(3):
            step = -np.linalg.lstsq(np.where(held, 0.0, jac), r, rcond=None)[0]
            out = ((z >= PHI_MAX - 1e-12) & (step > 0)) | ((z <= -PHI_MAX + 1e-12) & (step < 0))
            if not (out & ~held).any():
                break
            held |= out
        t = 1.0
        while t > 1e-3:
            trial = levels.copy()
            trial[1:-1] = np.clip(z + t * step, -PHI_MAX, PHI_MAX)
            rt = residual(trial)
            if np.abs(rt).max() < np.abs(r).max():
                levels, r = trial, rt
                break
            t /= 2
        else:
            break
    return tuple(map(float, levels)), float(np.abs(r).max())


def _search(seg: SegmentModel, level: float, goal: np.ndarray, n_max: int):
    """Step 2 of the module docstring: ``level -> 0``, then cycles found by the beam search, refined."""
    prefix = [] if level == 0.0 else [level]
    n_cycles = n_max - len(prefix)
    if n_cycles < 2:
        return None
    rest = relative(seg.motion(level, 0.0), goal) if prefix else goal
    dist, rot = reach_bound(seg.table, n_max)
    if np.hypot(goal[0], goal[1]) > dist or abs(goal[2]) > rot:
        raise PlanError(
            f"the target is out of reach: {n_max} segments move at most {dist:.3g} m and turn at most {rot:.3g} rad, "
            f"it lies {np.hypot(goal[0], goal[1]):.3g} m and {abs(goal[2]):.3g} rad away"
        )
    found = beam_search(seg.table, GRID, rest, n_cycles, seg.length)
    ranked = sorted(
        (f for f in found if f[0] <= REFINE_BELOW and len(prefix) + len(f[1]) - 2 >= MIN_FREE),
        key=lambda f: (f[0] // ERROR_BIN, len(f[1])),
    )
    for _err, seq in ranked[:CANDIDATES]:
        levels, resid = refine_levels(seg, (*prefix, *seq), goal)
        if resid <= REFINE_TOL:
            return levels
    return None


def replan(seg: SegmentModel, pose, target, level: float, tail=None, n_max: int = 40) -> tuple:
    """Levels from ``level`` (rad, at rest at ``pose``) to ``target`` ending straight, by :data:`seg`'s model.

    Parameters
    ----------
    seg : SegmentModel
        The model planned with.
    pose, target : sequence of 3 float
        Measured pose and target ``(x, y, theta)`` (m, m, rad), in the world frame.
    level : float
        The shape level the robot rests at (rad); the plan's first level.
    tail : sequence of float, optional
        The previous plan's levels still to execute (first = ``level``): the warm start.
    n_max : int
        Most segments of the plan (the loop's remaining budget).

    Returns
    -------
    tuple of float
        ``level, phi_1, ..., 0``.

    Raises
    ------
    PlanError
        Out of reach within ``n_max`` segments, or no candidate refined to :data:`REFINE_TOL`.
    """
    goal = relative(np.asarray(pose, dtype=float), np.asarray(target, dtype=float))
    goal[2] = float(wrap(goal[2]))
    level = float(level)
    if tail is not None and len(tail) >= 2 and len(tail) - 1 <= n_max:
        tail = (level, *list(tail)[1:])
        if len(tail) - 2 >= MIN_FREE:
            levels, resid = refine_levels(seg, tail, goal)
            if resid <= REFINE_TOL:
                return levels
        else:  # the last segments: their free levels do the best they can, the loop corrects at phi = 0
            return refine_levels(seg, tail, goal)[0]
    levels = _search(seg, level, goal, n_max)
    if levels is None:
        raise PlanError(
            f"no plan of at most {n_max} segments reaches the target from phi = {level:.3g} rad "
            f"(it lies {np.hypot(goal[0], goal[1]):.3g} m and {abs(goal[2]):.3g} rad away in the body frame)"
        )
    return levels
