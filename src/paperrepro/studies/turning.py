"""Turning in place, which the paper says cannot be done (Sec. 1.2), and the pad placement that allows it.

The paper states that the two-link robot "cannot change its orientation".  For its own model
that is false: with the x-gait's pads (``d1 = d2 = d``, Eq. 29) one stroke of the y-gait's
input (``phi`` 0 -> B -> 0 with active and locked sections, Eq. 27) ends at rest turned and
displaced; with the y-gait's pads (``d1 = -d2``, Eq. 25) it does not turn (the theta push and
cross terms vanish).  So sequences of allowable segments can cancel the translation and keep a
rotation: a **theta-gait**.

Finding the theta-gait (:func:`find_theta_gait`)
-----------------------------------------------
Inputs are level sequences ``0, phi_1, ..., phi_{n-1}, 0`` (:mod:`paperrepro.studies.planning`:
one monotone active section per segment, each locked, a settling lock at the end).

1. For each number of segments ``n`` in :data:`SEGMENTS`, every sequence of interior levels on
   the grid :data:`paperrepro.studies.planning.GRID` is scored by composing the segments'
   SE(2) motions (:func:`paperrepro.studies.planning.primitive_table`); those ending within
   :data:`NEAR` m of the origin are ranked by ``|theta|``.
2. The best :data:`STARTS` of each ``n`` are refined by SLSQP (:func:`scipy.optimize.minimize`):
   maximise ``|theta|`` subject to ``x = y = 0`` at the end of the whole input (integrated from
   rest by the compiled kernel), levels within ``+-PHI_MAX``.
3. The refined gait with the largest ``|theta|`` per unit time that meets ``|x|, |y| <=``
   :data:`TOL_XY` is simulated from rest with the paper runs' integrator (LSODA), which decides.
"""

from __future__ import annotations

import logging
import math

import numpy as np
import pandas as pd

from paperrepro.dynamics.gaits import repeat
from paperrepro.dynamics.mujoco_engine import EngineSettings, simulate_mujoco
from paperrepro.dynamics.simulation import first_cycle
from paperrepro.io import read_csv
from paperrepro.model.numeric import compile_model, load_numeric
from paperrepro.setup import robot_from, x_gait_robot
from paperrepro.studies import planning

__all__ = [
    "PAD_GRID",
    "theta_gait_experiment",
    "run_mujoco_theta_gait",
    "study_from_files",
    "summary_from_files",
    "summary_table",
    "SEGMENTS",
    "TOL_XY",
    "MIN_TURN",
    "find_theta_gait",
    "theta_gait_table",
    "turns_in_place",
    "stroke_rotation_sweep",
    "theta_gait_from_files",
    "levels_from_table",
]

SEGMENTS = (3, 4, 5, 6)  # numbers of segments searched (the grid has 15 levels: 15^(n-1) sequences)
NEAR = 0.2  # m: composed end distance from the origin for a sequence to be refined
STARTS = 3  # refined sequences per number of segments
REFINE_ITER = 30  # SLSQP iterations at most: the refinements that succeed need 7-23 (paper's values)
TOL_XY = 1e-3  # m: |x|, |y| at the end
MIN_TURN = 0.1  # rad: smallest net rotation that counts as turning


def turns_in_place(x: float, y: float, theta: float) -> bool:
    """An end state (m, m, rad) within :data:`TOL_XY` of the origin, turned by at least :data:`MIN_TURN`."""
    return bool(max(abs(x), abs(y)) <= TOL_XY and abs(theta) >= MIN_TURN)


def _enumerate(table: np.ndarray, grid, n: int) -> tuple[np.ndarray, np.ndarray]:
    """All level-index sequences ``0, i_1, ..., i_{n-1}, 0`` (no level repeated consecutively) and their composed poses."""
    return planning.sequences(table, grid, n)


def _refine_turn(ev: planning.Evaluator, levels: tuple, sign: float):
    """SLSQP: maximise ``sign * theta`` subject to ``x = y = 0`` (equality constraints); (levels, final state)."""
    from scipy.optimize import minimize  # ~0.45 s of import the MuJoCo run and the plots of this module skip

    cache: dict = {}

    def final(z):
        key = np.asarray(z, float).tobytes()
        if key not in cache:
            cache[key] = ev.final([0.0, *z, 0.0])
        return cache[key]

    cons = [{"type": "eq", "fun": lambda z: final(z)[:2]}]
    res = minimize(
        lambda z: -sign * final(z)[2],
        np.array(levels[1:-1], dtype=float),
        method="SLSQP",
        bounds=[(-planning.PHI_MAX, planning.PHI_MAX)] * (len(levels) - 2),
        constraints=cons,
        options={"maxiter": REFINE_ITER, "ftol": 1e-10, "eps": 1e-6},
    )
    z = np.clip(res.x, -planning.PHI_MAX, planning.PHI_MAX)
    return (0.0, *map(float, z), 0.0), final(z)


def find_theta_gait(model, robot, cfg: dict, segments=SEGMENTS) -> dict:
    """Search and refine the theta-gait (module docstring) and verify it with LSODA.

    Parameters
    ----------
    model : CompiledModel or GeneratedModel
        Two-link Eq. 16.
    robot : Robot
        The robot (pads ``d1, d2``) the gait is found for.
    cfg : dict
        The run's configuration (segment timing, reading of Eq. 17, ``dt``, tolerances).
    segments : sequence of int
        Numbers of segments to search.

    Returns
    -------
    dict
        ``levels`` (rad), ``timing`` (:class:`paperrepro.studies.planning.Timing`), ``reached`` (x, y,
        theta of the LSODA run), ``end_speed`` (m/s), ``rate`` (|theta| per second, rad/s),
        ``simulation`` (DataFrame), ``candidates`` (DataFrame: every refined sequence with its kernel result),
        ``evaluations`` (kernel integrations).

    Notes
    -----
    If no refined sequence ends within :data:`TOL_XY` of the origin turned by at least :data:`MIN_TURN`, the
    one ending nearest the origin is returned with ``meets`` False (and a warning is logged).
    """
    timing = planning.timing_from(cfg)
    ev = planning.Evaluator(model, robot, timing)
    grid = planning.GRID
    table = planning.primitive_table(ev, grid)
    rows = []
    for n in segments:
        full, pose = _enumerate(table, grid, n)
        near = np.flatnonzero(np.hypot(pose[:, 0], pose[:, 1]) <= NEAR)
        order = near[np.argsort(-np.abs(pose[near, 2]))][:STARTS]
        for i in order:
            start = tuple(float(v) for v in grid[full[i]])
            levels, s = _refine_turn(ev, start, float(np.sign(pose[i, 2]) or 1.0))
            duration = n * timing.period + timing.settle
            rows.append(
                {
                    "segments": n,
                    "start": " ".join(f"{v:g}" for v in start),
                    "levels": " ".join(f"{v + 0.0:.6f}" for v in levels),
                    "x": s[0],
                    "y": s[1],
                    "theta": s[2],
                    "duration": duration,
                    "rate": abs(s[2]) / duration,
                    "meets": turns_in_place(*s[:3]),
                }
            )
    cand = pd.DataFrame(rows)
    good = cand[cand.meets]
    if good.empty:  # reported as a finding that does not hold, not a failed run (e.g. a run's short locks)
        logging.warning("no refined sequence of %s segments ends within %g m of the origin", tuple(segments), TOL_XY)
        good = cand.assign(miss=np.hypot(cand.x, cand.y)).nsmallest(1, "miss")
    best = good.loc[good.rate.idxmax()]
    levels = tuple(float(v) for v in best.levels.split())
    checked = planning.verify(model, robot, levels, timing, cfg, name="theta_gait")
    x, y, theta = checked["reached"]
    return {
        "levels": levels,
        "timing": timing,
        "reached": checked["reached"],
        "end_speed": checked["end_speed"],
        "rate": abs(theta) / float(best.duration),
        "duration": float(best.duration),
        "simulation": checked["simulation"],
        "candidates": cand,
        "evaluations": ev.calls,
        "meets": turns_in_place(x, y, theta),
    }


def theta_gait_table(found: dict, robot) -> pd.DataFrame:
    """``simulate/theta_gait.csv``: the LSODA simulation (``t, x, y, theta, phi, ...``) with the pads ``d1, d2`` (m)."""
    df = found["simulation"].copy()
    df["d1"], df["d2"] = float(robot.d[0]), float(robot.d[1])
    return df


def levels_from_table(df: pd.DataFrame, timing: planning.Timing) -> tuple:
    """The levels of a theta-gait read back from its simulation table (``phi`` at the end of each segment)."""
    t = df.t.to_numpy()
    n = int(round((t[-1] - timing.settle) / timing.period))
    ends = [int(np.argmin(np.abs(t - k * timing.period))) for k in range(n + 1)]
    return tuple(float(np.round(df.phi.iloc[i], 12)) if k else 0.0 for k, i in enumerate(ends))


def summary_table(found: dict, robot, mujoco: pd.DataFrame | None = None) -> pd.DataFrame:
    """``analyse/theta_gait.csv``: the finding (ours and, when given, the MuJoCo run of the same input)."""
    x, y, theta = found["reached"]
    row = {
        "engine": "ours (Eq. 16, LSODA)",
        "segments": len(found["levels"]) - 1,
        "levels": " ".join(f"{v + 0.0:.6f}" for v in found["levels"]),
        "d1": float(robot.d[0]),
        "d2": float(robot.d[1]),
        "duration": found["duration"],
        "x": x,
        "y": y,
        "theta": theta,
        "rate": abs(theta) / found["duration"],
        "end_speed": found["end_speed"],
        "meets": found["meets"],
    }
    rows = [row]
    if mujoco is not None:
        last = mujoco[mujoco.t <= found["duration"] + 1e-9].iloc[-1]
        rows.append(
            row
            | {
                "engine": "MuJoCo (RK4)",
                "x": float(last.x),
                "y": float(last.y),
                "theta": float(last.theta),
                "rate": abs(float(last.theta)) / found["duration"],
                "end_speed": float(math.sqrt(last.dx**2 + last.dy**2 + (robot.L[0] * last.dtheta) ** 2)),
                "meets": turns_in_place(last.x, last.y, last.theta),
            }
        )
    return pd.DataFrame(rows)


PAD_GRID = tuple(np.round(np.linspace(-1.0, 1.0, 9), 10))  # d/L of the pad sweep


def stroke_rotation_sweep(model_for, cfg: dict, pads_over_L=PAD_GRID, amplitude: float = 1.0):
    """Net motion of one y-gait stroke (``phi`` 0 -> B -> 0, at rest) over pad positions ``d1, d2``.

    Parameters
    ----------
    model_for : callable
        ``robot -> model`` (a model the kernel can take for that robot).
    pads_over_L : sequence of float
        ``d / L`` values of both pads (a square grid).
    amplitude : float
        ``B`` (rad).

    Returns
    -------
    DataFrame
        ``d1, d2`` (m), ``x, y, theta`` (m, m, rad) at rest after the stroke.
    """
    timing = planning.timing_from(cfg)
    L = float(cfg["half_length"])
    rows = []
    for a in pads_over_L:
        for b in pads_over_L:
            robot = robot_from(cfg, (a * L, b * L))
            s = planning.Evaluator(model_for(robot), robot, timing).final([0.0, amplitude, 0.0])
            rows.append({"d1": a * L, "d2": b * L, "x": s[0], "y": s[1], "theta": s[2]})
    return pd.DataFrame(rows)


def theta_gait_from_files(model_path, cfg: dict) -> dict:
    """Find the theta-gait for the x-gait's pads (``d1 = d2 = d``) from the generated model at ``model_path``."""
    robot = x_gait_robot(cfg)
    model = compile_model(load_numeric(model_path), robot)
    found = find_theta_gait(model, robot, cfg)
    return {"found": found, "table": theta_gait_table(found, robot), "robot": robot}


def theta_gait_experiment(p: dict, model_path) -> pd.DataFrame:
    """Experiment ``theta_gait`` (rule ``simulate_theta_gait``): the found gait's LSODA simulation table."""
    out = theta_gait_from_files(model_path, p)
    f = out["found"]
    logging.info(
        "theta_gait: levels %s, end (%.2e, %.2e) m, theta %.6f rad in %g s, %d kernel integrations",
        f["levels"],
        *f["reached"],
        f["duration"],
        f["evaluations"],
    )
    return out["table"]


def run_mujoco_theta_gait(p: dict, theta_gait_csv) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Experiment ``mujoco_theta_gait``: the same input (levels read back from ``theta_gait.csv``) in MuJoCo.

    ``cycles`` repeats, RK4 with step ``mujoco_step``; returns ``(first cycle, all cycles)`` as
    :func:`paperrepro.studies.experiments.run_mujoco_experiment`.
    """
    timing = planning.timing_from(p)
    levels = levels_from_table(pd.read_csv(theta_gait_csv), timing)
    gait = planning.levels_gait(levels, timing, "theta_gait")
    df = simulate_mujoco(
        x_gait_robot(p),
        repeat(gait, p["cycles"]),
        dt=p["dt"],
        name="mujoco_theta_gait",
        settings=EngineSettings(h=p["mujoco_step"]),
    )
    return first_cycle(df, gait.duration), df


def summary_from_files(theta_gait_csv, mujoco_csv, cfg: dict) -> pd.DataFrame:
    """``analyse/theta_gait.csv`` (:func:`summary_table`) from ``simulate/theta_gait.csv`` and ``mujoco_theta_gait.csv``.

    Rule simulate_mujoco_theta_gait writes it beside the MuJoCo run, where both its inputs are.
    """
    robot = x_gait_robot(cfg)
    ours = read_csv(theta_gait_csv)
    last = ours.iloc[-1]
    found = {
        "levels": levels_from_table(ours, planning.timing_from(cfg)),
        "reached": (float(last.x), float(last.y), float(last.theta)),
        "duration": float(last.t),
        "end_speed": float(math.sqrt(last.dx**2 + last.dy**2 + (robot.L[0] * last.dtheta) ** 2)),
        "meets": turns_in_place(last.x, last.y, last.theta),
    }
    return summary_table(found, robot, read_csv(mujoco_csv))


def study_from_files(paths: dict, cfg: dict, target) -> dict[str, pd.DataFrame]:
    """Rule study_turning: the stroke's motion over the pads and one planned motion.

    Returns
    -------
    dict
        ``pads`` (:func:`stroke_rotation_sweep`), ``plan`` (segments of the plan to ``target``, with its
        reached pose and times) and ``plan_path`` (its verifying simulation).
    """
    der = load_numeric(paths["model"])
    robot = x_gait_robot(cfg)
    pads = stroke_rotation_sweep(lambda r: compile_model(der, r), cfg)
    model = compile_model(der, robot)
    try:
        plan = planning.plan_motion(model, robot, cfg, target, max_time=planning.DEFAULT_MAX_TIME)
    except planning.PlanError as err:  # the run's robot or timing may not reach it: say so, do not fail the run
        logging.warning("plan to %s refused: %s", tuple(target), err)
        seg = pd.DataFrame([{"segment": 0, "refused": str(err)}])
        path = pd.DataFrame(columns=["t", "x", "y", "theta", "phi"])
    else:
        seg, path = planning.plan_table(plan), plan.simulation
        seg["planning_s"], seg["verify_s"], seg["error_xy"], seg["error_theta"] = (
            plan.planning_s,
            plan.verify_s,
            max(plan.error[:2]),
            plan.error[2],
        )
    for k, v in zip(("target_x", "target_y", "target_theta"), target):
        seg[k] = float(v)
    return {"pads": pads, "plan": seg, "plan_path": path}
