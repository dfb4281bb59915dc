"""Study: plans played in worlds that are not the model -- open loop, replanning, replanning with estimation.

For each target of :data:`TARGETS` and each seeded world (:func:`paperrepro.studies.world.draw_world`),
the three modes of :mod:`paperrepro.studies.closed_loop` are run, and the study records per world and
mode the final miss (true pose against the target: position in m, heading in rad), whether it is
within :data:`ACCEPT` (1 cm, 0.02 rad), the segments used, the input's duration, and the planning
time (all plans; the median per replan).  Every executed input is recorded (:func:`inputs_table`: each
segment's times and levels, i.e. ``phi(t)`` by Eq. 17, with the true and measured poses after it), and
every world's parameters (:func:`worlds_table`), so a world can be replayed in another simulator.

The plans every world starts from are made once per target on the planner's model: the open loop's
by :func:`paperrepro.studies.planning.search_plan` (the run's timing), the closed loops' first plan
by :func:`paperrepro.studies.replan.replan` on rest-to-rest segments; their planning time is counted
in every world's first plan.
"""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from paperrepro.catalogue.robustness import ROBUSTNESS_TARGETS
from paperrepro.config import check_config
from paperrepro.dynamics import gaits
from paperrepro.io import read_csv
from paperrepro.model.numeric import compile_model, load_numeric
from paperrepro.setup import x_gait_robot
from paperrepro.studies.closed_loop import MODES, LoopResult, closed_loop, miss, open_loop
from paperrepro.studies.estimate import ESTIMATED
from paperrepro.studies.planning import DEFAULT_MAX_TIME, MAX_SEGMENTS, Evaluator, PlanError, search_plan
from paperrepro.studies.replan import SegmentModel, replan, rest_timing
from paperrepro.studies.segments import timing_from, wrap
from paperrepro.studies.world import World, check_seed, draw_world, world_parameters

__all__ = [
    "TARGETS",
    "ACCEPT",
    "seeds_from",
    "first_plans",
    "run_world",
    "study_target",
    "summarise",
    "findings_table",
    "record_rows",
    "recorded_input",
]

TARGETS = ROBUSTNESS_TARGETS  # (m, m, rad): the catalogue's, where the workflow reads how many jobs to plan
ACCEPT = (0.01, 0.02)  # m, rad: a world's final miss counts as reached within these


def seeds_from(cfg: dict) -> list[int]:
    """The study's world seeds: ``robustness_seed`` and the ``robustness_worlds - 1`` after it."""
    return [int(cfg["robustness_seed"]) + k for k in range(int(cfg["robustness_worlds"]))]


def first_plans(model, robot, cfg: dict, target) -> dict:
    """The open loop's plan and the closed loops' first plan to ``target`` on the planner's model, timed (s)."""
    timing = timing_from(cfg)
    t0 = time.process_time()
    open_levels = search_plan(Evaluator(model, robot, timing), target, DEFAULT_MAX_TIME)
    t1 = time.process_time()
    seg = SegmentModel(model, robot, rest_timing(timing))
    closed_levels = replan(seg, (0.0, 0.0, 0.0), target, 0.0, None, MAX_SEGMENTS)
    t2 = time.process_time()
    return {"open": (tuple(open_levels), t1 - t0), "closed": (tuple(closed_levels), t2 - t1)}


def run_world(model, robot, cfg: dict, target, seed: int, plans: dict, modes=MODES) -> list[LoopResult]:
    """The ``modes`` in the world of ``seed`` (each from rest at the origin, the sensor's noise seeded alike)."""
    truth = draw_world(robot, cfg, seed)
    noise = (cfg["robustness_noise_position"], cfg["robustness_noise_angle"])
    timing = timing_from(cfg)
    out = []
    for mode in modes:
        world = World(truth, noise, seed)
        if mode == "open":
            out.append(open_loop(world, plans["open"][0], timing, plans["open"][1]))
            continue
        res = closed_loop(
            world,
            model,
            robot,
            rest_timing(timing),
            target,
            plans["closed"][0],
            int(cfg["robustness_budget"]),
            (cfg["robustness_tol_position"], cfg["robustness_tol_angle"]),
            estimate=mode == "replan+estimate",
            cfg=cfg,
        )
        if res.planning:
            res.planning[0] += plans["closed"][1]
        out.append(res)
    return out


def record_rows(seed: int, k: int, target, res: LoopResult, names=None) -> tuple[dict, list]:
    """One run's summary row and its inputs rows (each executed segment: times, levels, poses, estimate)."""
    names = names if names is not None else [f"p{i}" for i in range(len(res.estimates[0]) if res.estimates else 0)]
    d_pos, d_ang = miss(res.true[-1], target)
    replans = res.planning[1:] if res.mode != "open" else []
    row = {
        "seed": seed,
        "target": k,
        "target_x": target[0],
        "target_y": target[1],
        "target_theta": target[2],
        "mode": res.mode,
        "status": res.status,
        "miss_position": d_pos,
        "miss_angle": d_ang,
        "within": bool(d_pos <= ACCEPT[0] and d_ang <= ACCEPT[1]),
        "segments": res.segments,
        "input_time": res.input_time,
        "planning_time": float(np.sum(res.planning)),
        "first_plan_time": float(res.planning[0]) if res.planning else np.nan,
        "replans": len(replans),
        "replan_median": float(np.median(replans)) if replans else np.nan,
        "message": res.message,
    }
    tm = res.timing
    seg_rows = []
    for j, (lo, hi) in enumerate(zip(res.levels[:-1], res.levels[1:])):
        t0 = j * tm.period
        last = j == len(res.levels) - 2
        pose, meas = res.true[j + 1], res.measured[j + 1]
        est = res.estimates[j] if j < len(res.estimates) else [np.nan] * len(names)
        seg_rows.append(
            {
                "seed": seed,
                "target": k,
                "mode": res.mode,
                "segment": j + 1,
                "t_start": t0,
                "t_active_end": t0 + tm.active,
                "t_end": t0 + tm.period + (tm.settle if last else 0.0),
                "phi_from": lo,
                "phi_to": hi,
                "slope": tm.slope,
                "sigmoid": tm.kind,
                "x_true": pose[0],
                "y_true": pose[1],
                "theta_true": pose[2],
                "x_measured": meas[0],
                "y_measured": meas[1],
                "theta_measured": meas[2],
                **{f"est_{n}": float(v) for n, v in zip(names, est)},
                "planning_time": res.planning[j] if res.mode != "open" and j < len(res.planning) else np.nan,
            }
        )
    return row, seg_rows


def recorded_input(rows: pd.DataFrame):
    """The input ``phi(t)`` of one run rebuilt from its rows of the inputs table (:func:`study_target`).

    Each segment's active section is Eq. 17's step from ``phi_from`` to ``phi_to`` between ``t_start`` and
    ``t_active_end`` (slope ``slope``, reading ``sigmoid``); the input lasts until the last ``t_end``.
    """
    rows = rows.sort_values("segment")
    steps = tuple(
        gaits.sigmoid_step(r.t_start, r.t_active_end, 0.0, r.phi_to - r.phi_from, r.slope, r.sigmoid)
        for r in rows.itertuples()
        if r.phi_to != r.phi_from
    )
    return gaits.Gait(steps, float(rows.t_end.iloc[-1]), "recorded", offset=float(rows.phi_from.iloc[0]))


def _estimate_names(robot) -> list[str]:
    return [f"{key}{i + 1}" for key in ESTIMATED for i in range(robot.n_links)]


def study_target(model, robot, cfg: dict, k: int, target=None, seeds=None) -> dict:
    """Every world of the study for target ``k`` of :data:`TARGETS` (or ``target``): summary, inputs, worlds tables."""
    target = tuple(float(v) for v in (TARGETS[k] if target is None else target))
    seeds = seeds_from(cfg) if seeds is None else list(seeds)
    plans = first_plans(model, robot, cfg, target)
    names = _estimate_names(robot)
    rows, inputs, worlds = [], [], []
    for seed in seeds:
        for res in run_world(model, robot, cfg, target, seed, plans):
            row, seg_rows = record_rows(seed, k, target, res, names)
            rows.append(row)
            inputs.extend(seg_rows)
        worlds.append({"seed": seed, **world_parameters(draw_world(robot, cfg, seed))})
    return {"summary": pd.DataFrame(rows), "inputs": pd.DataFrame(inputs), "worlds": pd.DataFrame(worlds)}


def summarise(summary: pd.DataFrame) -> pd.DataFrame:
    """Per target and mode: worlds, fraction within :data:`ACCEPT`, median and largest misses, medians of the costs."""
    g = summary.groupby(["target", "target_x", "target_y", "target_theta", "mode"], sort=False)
    out = g.agg(
        worlds=("seed", "size"),
        within=("within", "mean"),
        miss_position_median=("miss_position", "median"),
        miss_position_max=("miss_position", "max"),
        miss_angle_median=("miss_angle", "median"),
        miss_angle_max=("miss_angle", "max"),
        segments_median=("segments", "median"),
        input_time_median=("input_time", "median"),
        replan_median=("replan_median", "median"),
        refused=("status", lambda s: int((s == "refused").sum())),
    )
    return out.reset_index()


def findings_table(summary: pd.DataFrame, inputs: pd.DataFrame) -> pd.DataFrame:
    """The study's findings against the targets it was set (one row each): quantity, value, bound, holds.

    ``replan_time_median`` is the median over every replan of every closed-loop run (the first plans
    of each run excluded); the other rows are on the first target of :data:`TARGETS`.
    """
    main = summary[summary.target == 0]
    est = main[main["mode"] == "replan+estimate"]
    rep = main[main["mode"] == "replan"]
    opn = main[main["mode"] == "open"]
    closed = inputs[(inputs["mode"] != "open") & (inputs.segment > 1)]
    t = TARGETS[0]
    where = f"({t[0]:g} m, {t[1]:g} m, {t[2]:.4g} rad)"
    rows = [
        (
            "estimate_within",
            f"fraction of worlds where replanning with estimation ends within 1 cm and 0.02 rad of {where}",
            float(est.within.mean()),
            ">=",
            0.95,
        ),
        (
            "replan_within",
            f"fraction of worlds where replanning alone ends within 1 cm and 0.02 rad of {where}",
            float(rep.within.mean()),
            "report",
            np.nan,
        ),
        (
            "open_miss_median",
            f"open loop: median final position miss at {where} (m)",
            float(opn.miss_position.median()),
            "report",
            np.nan,
        ),
        (
            "open_angle_median",
            f"open loop: median final heading miss at {where} (rad)",
            float(opn.miss_angle.median()),
            "report",
            np.nan,
        ),
        (
            "estimate_miss_median",
            f"replanning with estimation: median final position miss at {where} (m)",
            float(est.miss_position.median()),
            "report",
            np.nan,
        ),
        (
            "replan_time_median",
            "median planning time per replan, all closed-loop runs (s)",
            float(closed.planning_time.median()),
            "<=",
            2.0,
        ),
    ]
    df = pd.DataFrame(rows, columns=["finding", "statement", "value", "relation", "bound"])
    ok = np.where(df.relation == ">=", df.value >= df.bound, np.where(df.relation == "<=", df.value <= df.bound, True))
    df["holds"] = ok.astype(bool)
    df["worlds"] = int(est.seed.nunique())
    return df


def study_from_files(model_path, cfg: dict, k: int, part: int = 0, parts: int = 1) -> dict:
    """Rule study_robustness: :func:`study_target` for target ``k`` with the run's model and robot (x-gait pads).

    The first target takes ``robustness_worlds`` worlds, the others the first ``robustness_worlds_other``;
    of these, the job ``part`` of ``parts`` takes every ``parts``-th from its own.
    """
    cfg = check_config(dict(cfg))
    robot = x_gait_robot(cfg)
    model = compile_model(load_numeric(model_path), robot)
    seeds = seeds_from(cfg)
    if k > 0:
        seeds = seeds[: int(cfg["robustness_worlds_other"])]
    seeds = seeds[part::parts]
    if not seeds:
        empty = pd.DataFrame()
        return {"summary": empty, "inputs": empty, "worlds": empty}
    return study_target(model, robot, cfg, k, seeds=seeds)


def merge_from_files(paths: dict) -> dict:
    """Rule merge_robustness: the targets' tables concatenated, :func:`summarise` and :func:`findings_table`."""

    def joined(key):
        parts = [read_csv(p) for p in paths[key]]
        return pd.concat([p for p in parts if len(p)], ignore_index=True)

    summary, inputs, worlds = joined("summary"), joined("inputs"), joined("worlds")
    worlds = worlds.drop_duplicates("seed").sort_values("seed", ignore_index=True)
    return {
        "summary": summary,
        "inputs": inputs,
        "worlds": worlds,
        "modes": summarise(summary),
        "findings": findings_table(summary, inputs),
    }


def plan_in_world(model, robot, cfg: dict, target, seed: int) -> LoopResult:
    """``paperrepro plan X Y THETA --world SEED``: replanning with estimation in the world of ``seed``.

    Raises
    ------
    ValueError
        A seed that is not an integer in ``0 .. SEED_MAX``.
    PlanError
        A target not finite or that no plan reaches (from the planner's first plan), or a refused loop.
    """
    seed = check_seed(seed)
    target = np.asarray(target, dtype=float)
    if target.shape != (3,) or not np.all(np.isfinite(target)):
        raise PlanError(f"target must be three finite numbers X Y THETA (m, m, rad), got {tuple(target)}")
    target = (float(target[0]), float(target[1]), float(wrap(target[2])))
    timing = rest_timing(timing_from(cfg))
    t0 = time.process_time()
    first = replan(SegmentModel(model, robot, timing), (0.0, 0.0, 0.0), target, 0.0, None, MAX_SEGMENTS)
    first_s = time.process_time() - t0
    world = World(draw_world(robot, cfg, seed), (cfg["robustness_noise_position"], cfg["robustness_noise_angle"]), seed)
    res = closed_loop(
        world,
        model,
        robot,
        timing,
        target,
        first,
        int(cfg["robustness_budget"]),
        (cfg["robustness_tol_position"], cfg["robustness_tol_angle"]),
        estimate=True,
        cfg=cfg,
    )
    if res.planning:
        res.planning[0] += first_s
    if res.status == "refused":
        raise PlanError(f"world {seed}: {res.message}")
    return res
