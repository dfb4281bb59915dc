"""``paperrepro plan``: allowable segments from rest to a pose, verified by simulation, or replanned in a mismatched world."""

from __future__ import annotations

import math
import os
from pathlib import Path

import yaml

from paperrepro.config import ConfigError, check_config
from paperrepro.io import OutputError, atomic_paths, verify
from paperrepro.paths import run_paths, symbolic_file
from paperrepro.runlock import RunLocked, acquire_path, release

from .arguments import CliError, UsageError, check_run_name, project_root

__all__ = ["plan_prefix", "hold_plan_lock", "cmd_plan"]


def _plan_config(root: Path, run: str | None) -> dict:
    """The configuration a plan uses: the run's recorded one (``--run``), else ``config/config.yaml``."""
    if run is not None:
        path = run_paths(check_run_name(run), root).results / "analyse" / "run_config.yaml"
        if not path.is_file():
            raise CliError(f"run {run!r} has no recorded configuration ({path}); build it with snakemake first")
    else:
        path = root / "config" / "config.yaml"
    cfg = yaml.safe_load(path.read_text(encoding="utf-8")) if path.is_file() else {}
    try:
        return check_config(dict(cfg or {}))
    except ConfigError as err:
        raise CliError(f"invalid configuration in {path}: {err}") from None


def plan_prefix(out: str | None, root: Path, run: str) -> Path:
    """The files' prefix: ``--out`` (a folder, given with a trailing ``/`` or existing, gets ``plan``
    inside it), by default ``results/<run>/plans/plan`` (ignored by git with the rest of results/)."""
    if out is None:
        return run_paths(run, root).results / "plans" / "plan"
    if not out.strip():
        raise UsageError("--out must name a prefix (e.g. plans/turn), not an empty string")
    path = Path(out)
    if out.endswith(("/", os.sep)) or path.is_dir():
        return path / "plan"
    return path


def hold_plan_lock(prefix: Path):
    """One plan per output prefix at a time: a second one with the same prefix is refused, not interleaved."""
    prefix.parent.mkdir(parents=True, exist_ok=True)
    try:
        return acquire_path(
            prefix.parent / f".{prefix.name}.plan.lock",
            f"another plan is writing {prefix}.* now; wait for it or give another --out",
        )
    except RunLocked as err:
        raise CliError(str(err)) from None


def cmd_plan(args) -> int:
    """Plan allowable segments from rest at the origin to ``X Y THETA`` and verify them by a fresh simulation."""
    target = (args.x, args.y, args.theta)
    seed = None if args.world is None else _world_seed(args.world)
    if not all(math.isfinite(v) for v in target):
        raise UsageError(f"target must be finite numbers X Y THETA (m, m, rad), got {target}")
    if not (math.isfinite(args.max_time) and args.max_time > 0):
        raise UsageError(f"--max-time must be a finite number of seconds > 0, got {args.max_time}")
    root = project_root(args.root)
    from paperrepro.studies.planning import TOL_ANGLE, TOL_POSITION  # the planner (~0.3 s): only for a plan

    turn = math.remainder(args.theta, 2 * math.pi)
    if math.hypot(args.x, args.y) <= TOL_POSITION and abs(turn) <= TOL_ANGLE:
        raise UsageError(
            f"target ({args.x:g} m, {args.y:g} m, {args.theta:g} rad) is within the plan's tolerance "
            f"({TOL_POSITION:g} m, {TOL_ANGLE:g} rad) of the start at rest: nothing to plan"
        )
    cfg = _plan_config(root, args.run)
    prefix = plan_prefix(args.out, root, args.run or cfg["run"])
    model_path = root / symbolic_file("upm_n2_model.py")
    if not model_path.is_file():
        raise CliError(
            f"no generated model at {model_path}; build it with: snakemake --cores 1 {symbolic_file('upm_n2_model.py')}"
        )
    # the model, the planner and matplotlib (~0.7 s): after the arguments are checked, only for a plan
    from paperrepro.model.numeric import compile_model, load_numeric
    from paperrepro.present.turning_view import plot_plan
    from paperrepro.setup import x_gait_robot
    from paperrepro.studies.planning import PlanError, plan_motion, plan_table

    verify(model_path)  # the generated model its job wrote, not an edited or truncated one
    if seed is not None:
        robot = x_gait_robot(cfg)
        return _plan_world(compile_model(load_numeric(model_path), robot), robot, cfg, target, seed)
    lock = hold_plan_lock(prefix)
    try:
        robot = x_gait_robot(cfg)
        model = compile_model(load_numeric(model_path), robot)
        try:
            plan = plan_motion(model, robot, cfg, target, max_time=args.max_time)
        except PlanError as err:
            raise UsageError(f"refused: {err}") from None
        seg = plan_table(plan)
        files = [prefix.parent / f"{prefix.name}{tail}" for tail in (".csv", "_path.csv", ".png")]  # may hold dots
        try:  # all three or none: a full disk leaves no truncated table
            with atomic_paths(*files) as tmps:
                seg.to_csv(tmps[0], index=False)
                plan.simulation.to_csv(tmps[1], index=False)
                plot_plan(plan.simulation, seg, robot, plan.target).savefig(tmps[2], dpi=120, format="png")
        except OutputError as exc:
            raise CliError(str(exc)) from None
    finally:
        release(lock)
    print(
        f"plan to ({plan.target[0]:g} m, {plan.target[1]:g} m, {plan.target[2]:g} rad), pads d1 = {robot.d[0]:g} m, d2 = {robot.d[1]:g} m"
    )
    print(
        f"{plan.n_segments} segments, {plan.duration:g} s (each {plan.timing.active:g} s active + {plan.timing.locked:g} s locked, then {plan.timing.settle:g} s to rest):"
    )
    for r in seg.itertuples():
        print(f"  {r.segment:3d}  t = {r.t_start:7.1f} s  phi {r.phi_from:+.6f} -> {r.phi_to:+.6f} rad")
    print(
        f"reached ({plan.reached[0]:.6f} m, {plan.reached[1]:.6f} m, {plan.reached[2]:.6f} rad); error "
        f"{plan.error[0]:.1e} m, {plan.error[1]:.1e} m, {plan.error[2]:.1e} rad; end speed {plan.end_speed:.1e} m/s"
    )
    print(
        f"planning {plan.planning_s:.1f} s, verification (LSODA) {plan.verify_s:.1f} s; wrote "
        + ", ".join(map(str, files))
    )
    return 0


def _world_seed(text: str) -> int:
    """``--world`` SEED: an integer 0 .. 2**32 - 1, else a one-line usage error."""
    from paperrepro.studies.world import SEED_MAX  # MuJoCo's worlds (~0.5 s): only for plan --world

    if not text.isdigit() or int(text) > SEED_MAX:
        raise UsageError(f"--world: a world seed is an integer 0..{SEED_MAX}, got {text!r}")
    return int(text)


def _plan_world(model, robot, cfg: dict, target, seed: int) -> int:
    """``plan --world SEED``: the closed loop with estimation in one mismatched world, segment by segment."""
    # the closed loop in MuJoCo (~0.6 s): only for plan --world
    from paperrepro.studies.closed_loop import miss
    from paperrepro.studies.planning import PlanError
    from paperrepro.studies.robustness import plan_in_world

    try:
        res = plan_in_world(model, robot, cfg, target, seed)
    except PlanError as err:
        raise UsageError(f"refused: {err}") from None
    print(f"world {seed}: closed loop with estimation to ({target[0]:g} m, {target[1]:g} m, {target[2]:g} rad)")
    for k, (lo, hi) in enumerate(zip(res.levels[:-1], res.levels[1:])):
        x, y, th = res.measured[k + 1]
        print(
            f"  {k + 1:3d}  phi {lo:+.4f} -> {hi:+.4f} rad  measured ({x:+.4f} m, {y:+.4f} m, {th:+.4f} rad)  plan {res.planning[k]:.2f} s"
        )
    d_pos, d_ang = miss(res.true[-1], target)
    print(
        f"{res.status}: {res.segments} segments, {res.input_time:g} s of input; final miss {d_pos:.2e} m, {d_ang:.2e} rad"
        + (f" ({res.message})" if res.message else "")
    )
    return 0
