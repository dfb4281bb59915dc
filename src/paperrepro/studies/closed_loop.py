"""Playing a plan in a mismatched world: open loop, closed loop with replanning, and with estimation.

Three modes (:data:`MODES`):

* ``open`` -- the planner's plan (:func:`paperrepro.studies.planning.search_plan`, the run's timing) is
  played in the world as one input; nothing is measured.
* ``replan`` -- every segment ends at rest (:func:`paperrepro.studies.replan.rest_timing`); after each,
  the pose is measured and the rest of the motion is replanned from there with the planner's model
  (:func:`paperrepro.studies.replan.replan`, warm-started from the previous plan's tail).
* ``replan+estimate`` -- as ``replan``, but the world's parameters are estimated from the segments
  observed so far (:func:`paperrepro.studies.estimate.estimate_robot`: after each of the first segments,
  then after every few, :data:`ESTIMATE_EVERY`, once the estimate has settled) and the plan is made on
  the estimate.

A closed loop stops when the robot is straight (``phi = 0``) and the measured pose is within the
stopping tolerance of the target (``reached``), after ``budget`` segments (``budget``), or when no plan of
the remaining budget reaches the target (``refused``, with the planner's reason: before the first
segment, the target is out of reach; later, what is left of the budget is too short for a new plan).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from paperrepro.studies.estimate import estimate_robot, observed_motions, prior_widths
from paperrepro.studies.planning import PlanError
from paperrepro.studies.replan import SegmentModel, replan
from paperrepro.studies.segments import Timing, wrap
from paperrepro.studies.world import World

__all__ = ["MODES", "LoopResult", "miss", "open_loop", "closed_loop"]

MODES = ("open", "replan", "replan+estimate")
ESTIMATE_EVERY = (8, 4)  # the estimate is updated after each of the first 8 segments, then after every 4th


def miss(pose, target) -> tuple[float, float]:
    """Position (m) and heading (rad, wrapped) distance of ``pose`` from ``target``."""
    pose, target = np.asarray(pose, dtype=float), np.asarray(target, dtype=float)
    return float(np.hypot(*(pose[:2] - target[:2]))), float(abs(wrap(pose[2] - target[2])))


@dataclass
class LoopResult:
    """What one mode did in one world.

    Attributes
    ----------
    mode : str
        One of :data:`MODES`.
    status : str
        ``reached``, ``budget``, ``refused`` (closed loops) or ``played`` (open loop).
    message : str
        Why a loop was refused or ran out of budget (empty otherwise).
    levels : list of float
        The executed levels ``0, phi_1, ..., phi_n`` (rad); with ``timing`` they are the input phi(t)
        (:func:`paperrepro.studies.segments.levels_gait`).
    timing : Timing
    true, measured : ndarray (n + 1, 3)
        True and measured poses at rest before and after each segment (open loop: true poses at the end
        of each period, the last at rest; nothing measured).
    planning : list of float
        Wall time of each (re)plan, estimation included (s).
    estimates : list
        The parameters (:func:`paperrepro.studies.estimate.parameters_of`) the plan before each segment
        used (NaN for the planner's own values).
    """

    mode: str
    status: str
    levels: list
    timing: Timing
    true: np.ndarray
    measured: np.ndarray
    planning: list = field(default_factory=list)
    estimates: list = field(default_factory=list)
    message: str = ""

    @property
    def segments(self) -> int:
        return len(self.levels) - 1

    @property
    def input_time(self) -> float:
        """Duration of the executed input (s)."""
        return self.segments * self.timing.period + self.timing.settle


def open_loop(world: World, levels, timing: Timing, planning_s: float) -> LoopResult:
    """Play ``levels`` (the planner's plan, ``timing``) in ``world`` from its pose; no measurement."""
    true = world.play(levels, timing)
    return LoopResult(
        "open", "played", [float(v) for v in levels], timing, true, np.full_like(true, np.nan), [planning_s]
    )


def closed_loop(
    world: World,
    model,
    robot,
    timing: Timing,
    target,
    first_plan,
    budget: int,
    tol: tuple,
    estimate: bool = False,
    cfg: dict | None = None,
) -> LoopResult:
    """Measure, replan, execute one segment; repeat (module docstring).

    Parameters
    ----------
    world : World
        The world (its pose is the start; it is advanced).
    model, robot
        The planner's model and parameters.
    timing : Timing
        Rest-to-rest segment timing (:func:`paperrepro.studies.replan.rest_timing`).
    target : sequence of 3 float
        ``(X, Y, Theta)`` (m, m, rad).
    first_plan : sequence of float
        Levels from 0 planned on the planner's model (the first replan's warm start).
    budget : int
        Most segments executed.
    tol : tuple
        Stopping tolerance on the measured pose (m, rad).
    estimate : bool
        Plan on :func:`estimate_robot`'s estimate (``replan+estimate``).
    cfg : dict, optional
        The world's ranges (``robustness_*``), the prior of the estimate (needed with ``estimate``).
    """
    mode = "replan+estimate" if estimate else "replan"
    seg = SegmentModel(model, robot, timing)
    level, tail, levels = 0.0, list(first_plan), [0.0]
    true, measured = [world.pose.copy()], [world.measure()]
    planning, estimates, p = [], [], None
    widths = prior_widths(robot, cfg) if estimate else None
    status, message = "budget", f"not within tolerance after the budget of {budget} segments"
    while True:
        pose = measured[-1]
        d_pos, d_ang = miss(pose, target)
        if level == 0.0 and d_pos <= tol[0] and d_ang <= tol[1]:
            status, message = "reached", ""
            break
        if len(levels) - 1 >= budget:
            break
        t0 = time.process_time()
        done = len(levels) - 1
        if estimate and done and (done <= ESTIMATE_EVERY[0] or done % ESTIMATE_EVERY[1] == 0):
            obs = observed_motions(measured, levels)
            est, p = estimate_robot(model, robot, timing, obs, world.noise, widths, start=p)
            seg = SegmentModel(model, est, timing)
        try:
            tail = list(replan(seg, pose, target, level, tail, n_max=budget - (len(levels) - 1)))
        except PlanError as err:
            status, message = "refused", str(err)
            break
        planning.append(time.process_time() - t0)
        estimates.append(tuple(p) if p is not None else (np.nan,) * (5 * robot.n_links))
        hi = tail[1]
        true.append(world.segment(level, hi, timing))
        measured.append(world.measure())
        levels.append(hi)
        level, tail = hi, tail[1:]
    return LoopResult(mode, status, levels, timing, np.array(true), np.array(measured), planning, estimates, message)
