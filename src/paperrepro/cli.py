"""Command line of paperrepro: open a run's report, list the runs, compare two runs, check a configuration, plan a motion.

paperrepro view [RUN]        print the report's path and open it in the browser
paperrepro runs              the runs under results/ with their parameters and claim counts
paperrepro compare RUN RUN   the claims of two runs side by side, also written as a page
                             report/<RUN_A>/compare-<RUN_B>.html
paperrepro check [KEY=VALUE ...] [--configfile FILE]
                             validate a configuration as the workflow does, without Snakemake
paperrepro plan X Y THETA [--run RUN] [--max-time S] [--out PREFIX] [--world SEED]
                             plan allowable segments from rest to the pose (m, m, rad), verify by simulation;
                             writes PREFIX.csv, PREFIX_path.csv, PREFIX.png (default results/RUN/plans/plan);
                             --world: replan after every segment in a mismatched MuJoCo world

exit status: 0 done; 1 the run, its report or claims do not exist (the runs are listed), the
configuration is invalid, or a file cannot be written; 2 a usage error (unknown flag or
command, missing or malformed argument) or a plan refused; 130 interrupted (Ctrl-C)
"""

from __future__ import annotations

import argparse
import os
import sys
import webbrowser
from pathlib import Path
from typing import TYPE_CHECKING

from paperrepro.io import DamagedFile, OutputError, read_csv
from paperrepro.paths import run_names, run_paths

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["main", "run_table", "compare_runs", "rebuild_command"]

VERDICTS = ("reproduced", "not_reproduced", "not_judged", "not_meaningful")
"""The verdict words of ``claims.csv``'s ``verdict`` column (those of :data:`paperrepro.catalogue.claim_rules.VERDICTS`,
written out: importing the catalogue would slow every command's start)."""
VERDICT_NOTE = (
    "not_judged: the paper's number assumes parameters this run changed (shown for comparison); "
    "not_meaningful: a cause makes the measured value meaningless (a roller racer that never comes to rest)"
)


class CliError(Exception):
    """A user-facing error: printed as one line ``paperrepro: ...``, exit status 1 (2 for a usage error)."""

    status = 1


class UsageError(CliError):
    """A malformed argument (argparse's convention: exit status 2)."""

    status = 2


def _unknown_run(root: Path, run: str) -> CliError:
    runs = run_names(root)
    listed = ", ".join(runs) if runs else "none yet; make one with: snakemake --cores 2"
    return CliError(f"no run '{run}' under {run_paths(run, root).results.parent} (runs: {listed})")


def _root(path: str | None) -> Path:
    return Path(path or ".").resolve()


def _check_run_name(run: str) -> str:
    if not run or "/" in run or "\\" in run or ".." in run:
        raise UsageError(f"invalid run name {run!r}: no path separators or '..'")
    return run


def _version() -> str:
    from importlib import metadata

    try:
        return metadata.version("paperrepro")
    except metadata.PackageNotFoundError:  # pragma: no cover - running from a source tree without install
        return "unknown (not installed)"


def rebuild_command(root: Path, run: str, target: str = "report") -> str:
    """The command that builds ``target`` of ``run`` with the run's own recorded parameters."""
    from paperrepro.config import ConfigError, differences, recorded_config

    cmd = f"snakemake --cores 2 {target}"
    try:
        cfg = recorded_config(run_paths(run, root).results)
    except ConfigError:
        cfg = None
    if cfg is not None:
        diff = differences(cfg)
        overrides = " ".join(f"{k}={v}" for k, (v, _) in diff.items() if k != "run")
        if run != "paper" or overrides:
            cmd += f" --config run={run}" + (f" {overrides}" if overrides else "")
    elif run != "paper":
        cmd += f" --config run={run} KEY=VALUE ...  (the parameters of run '{run}' are not recorded)"
    return cmd


def cmd_view(args) -> int:
    """Print the report's path and open it in the default browser."""
    run = _check_run_name(args.run)
    root = _root(args.root)
    path = run_paths(run, root).report
    if not path.exists() and not run_paths(run, root).results.is_dir():
        raise CliError(f"{_unknown_run(root, run)}; build it with: {rebuild_command(root, run)}")
    if not path.exists():
        print(
            f"paperrepro: no report for run '{run}' yet ({path} does not exist). Build it with:\n"
            f"  {rebuild_command(root, run)}",
            file=sys.stderr,
        )
        return 1
    print(path)
    if not args.no_browser:
        webbrowser.open(path.as_uri())
    return 0


def _run_row(d: Path, defaults: dict) -> dict:
    """One row of :func:`run_table`; a damaged file marks the run damaged instead of stopping.

    Every file of the run that has a sidecar is verified against it (its bytes), so a truncated
    or edited simulation marks the run damaged, not only a damaged claims table.
    """
    from paperrepro.catalogue.claim_rules import verdicts  # the catalogue package: not on every command's start
    from paperrepro.config import ConfigError, recorded_config
    from paperrepro.io import verify

    row = {"run": d.name, **{k: "" for k in VERDICTS}, "parameters": "", "state": "complete"}
    problems = []
    claims = d / "analyse" / "claims.csv"
    if claims.exists():
        try:
            verdict = verdicts(read_csv(claims, columns=["status"], within=d))
            for k in VERDICTS:
                row[k] = int((verdict == k).sum())
        except DamagedFile:
            problems.append("analyse/claims.csv damaged or unrecorded")
    else:
        row["state"] = "incomplete"
    try:
        cfg = recorded_config(d)
    except ConfigError:
        cfg, _ = None, problems.append("analyse/run_config.yaml unreadable")
    if cfg is not None:
        diff = {k: cfg[k] for k in defaults if k in cfg and cfg[k] != defaults[k]}
        row["parameters"] = ", ".join(f"{k}={v}" for k, v in diff.items()) or "paper's"
    for meta in sorted(d.glob("*/.*.meta.json")):
        path = meta.with_name(meta.name[1 : -len(".meta.json")])
        if path == claims:
            continue
        try:
            verify(path, within=d)
        except DamagedFile:
            problems.append(f"{path.relative_to(d)} damaged")
    if problems:
        row["state"] = "damaged: " + "; ".join(problems)
    return row


def run_table(root: Path) -> pd.DataFrame:
    """Runs under ``results/`` with their parameters (differences from the paper's), claim counts and state."""
    import pandas as pd

    from paperrepro.config import paper_defaults

    defaults = paper_defaults()
    rows = [_run_row(run_paths(run, root).results, defaults) for run in run_names(root)]
    return pd.DataFrame(rows, columns=["run", *VERDICTS, "parameters", "state"])


def cmd_runs(args) -> int:
    """List the runs."""
    table = run_table(_root(args.root))
    if table.empty:
        print("paperrepro: no runs under results/ yet; make one with: snakemake --cores 2", file=sys.stderr)
        return 1
    print(table.to_string(index=False))
    print(VERDICT_NOTE)
    return 0


def compare_runs(root: Path, a: str, b: str) -> pd.DataFrame:
    """Claims of two runs side by side (value and verdict of each); a run compared with itself gives one set."""

    from paperrepro.catalogue.claim_rules import verdicts  # the catalogue package: not on every command's start

    frames = []
    for run in dict.fromkeys((a, b)):
        path = run_paths(_check_run_name(run), root).file("analyse", "claims.csv")
        if not run_paths(run, root).results.is_dir():
            raise _unknown_run(root, run)
        if not path.exists():
            raise CliError(f"run '{run}' has no claims yet ({path}); build it with: {rebuild_command(root, run)}")
        columns = ["claim_id", "paper_value", "reproduced_value", "status"]
        try:
            c = read_csv(path, columns=columns, within=run_paths(run, root).results)
        except DamagedFile as exc:
            raise CliError(str(exc)) from None
        c = c.assign(verdict=verdicts(c))[["claim_id", "paper_value", "reproduced_value", "verdict"]]
        frames.append(c.rename(columns={"reproduced_value": run, "verdict": f"{run} verdict"}))
    out = frames[0]
    for other in frames[1:]:
        out = out.merge(other.drop(columns="paper_value"), on="claim_id", how="outer")
    return out.rename(columns={"claim_id": "claim", "paper_value": "paper value"})


def _fit_columns(table: pd.DataFrame, width: int, keep: tuple = (), floor: int = 8) -> str:
    """``table`` as text no wider than ``width`` where it can be; a cut cell ends in "…".

    The widest columns are cut first, those named in ``keep`` only once the others are down to
    ``floor`` characters."""
    rows = table.astype(object).where(table.notna(), "").itertuples(index=False)
    cells = [[str(c) for c in table.columns]] + [[str(v) for v in row] for row in rows]
    widths = [max(len(row[j]) for row in cells) for j in range(len(table.columns))]
    while sum(widths) + 2 * (len(widths) - 1) > width:
        kept = [table.columns[j] in keep for j in range(len(widths))]
        rest = [j for j in range(len(widths)) if widths[j] > floor and not kept[j]]
        rest = rest or [j for j in range(len(widths)) if widths[j] > floor]
        if not rest:
            break
        j = max(rest, key=lambda k: widths[k])
        widths[j] -= 1

    def cut(text: str, w: int) -> str:
        return text if len(text) <= w else text[: w - 1] + "…"

    return "\n".join("  ".join(cut(c, w).ljust(w) for c, w in zip(row, widths)).rstrip() for row in cells)


def _check_page_path(out: Path, given: bool) -> None:
    """Refuse a page path that is not a regular file to replace (a link, FIFO, device, folder) or whose
    folder does not exist (``--out`` names a file; no folders are made for it)."""
    if out.is_symlink():
        raise CliError(f"--out {out} is a symbolic link; name a regular file (a link is not replaced)")
    if out.exists() and not out.is_file():
        kind = "a folder" if out.is_dir() else "not a regular file (a FIFO or a device)"
        raise CliError(f"--out {out} is {kind}; name a regular file")
    if given and not out.parent.is_dir():
        raise CliError(f"--out {out}: folder {out.parent} does not exist; create it first or name another file")


def cmd_compare(args) -> int:
    """Print the claims that differ between two runs (all with ``--all``) and write the comparison page."""
    import shutil
    import textwrap

    from paperrepro.present.tables import fmt

    root = _root(args.root)
    out = Path(args.out) if args.out else run_paths(args.a, root).report_folder / f"compare-{args.b}.html"
    _check_page_path(out, given=bool(args.out))
    table = compare_runs(root, args.a, args.b)
    runs = list(dict.fromkeys((args.a, args.b)))
    values = ["paper value", *runs]
    table[values] = table[values].map(fmt)  # 4 significant digits, as on the page
    shown = table
    if not args.all:  # a run compared with itself differs nowhere
        a, b = runs if len(runs) == 2 else runs * 2
        shown = table[(table[a] != table[b]) | (table[f"{a} verdict"] != table[f"{b} verdict"])]
    width = shutil.get_terminal_size().columns
    if len(shown):
        print(_fit_columns(shown, width, keep=("claim", *(f"{r} verdict" for r in runs))))
    if not args.all:
        print(f"{len(shown)} of {len(table)} claims differ in value or verdict (--all prints every claim)")
    print(textwrap.fill(VERDICT_NOTE, width))
    sys.stdout.flush()
    from paperrepro.present.compare import write_comparison

    try:
        write_comparison(run_paths(args.a, root).results, run_paths(args.b, root).results, out)
    except OutputError as exc:  # full disk, no permission: io's one line names the file
        raise CliError(str(exc)) from None
    except OSError as exc:  # a folder where the page should go, a path too long
        raise CliError(f"cannot write {out}: {exc.strerror or exc.__class__.__name__}") from None
    except (KeyError, ValueError) as exc:  # claims.csv of an older layout: the table above is all there is
        raise CliError(
            f"comparison page not written: a claims table lacks {exc} (rebuild the runs to write the page)"
        ) from None
    print(f"paperrepro: comparison page written to {out}", file=sys.stderr)
    return 0


def _parse_overrides(items: list[str]) -> dict:
    import yaml

    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise UsageError(f"override {item!r} is not KEY=VALUE")
        try:
            out[key] = yaml.safe_load(value) if value else value
        except yaml.YAMLError:  # as snakemake --config: what is not YAML is a string (the check judges it)
            out[key] = value
    return out


def cmd_check(args) -> int:
    """Validate config/config.yaml, ``--configfile`` files and KEY=VALUE overrides as the workflow does."""
    from paperrepro.config import ConfigError, check_config, check_run_paths, load_config_file, run_update

    root = _root(args.root)
    cfg = {}
    base = root / "config" / "config.yaml"  # outside a project: the packaged defaults
    try:
        for name in [base] * base.is_file() + list(args.configfile or []):
            cfg.update(load_config_file(name))
        cfg.update(_parse_overrides(args.overrides))
        checked = check_config(cfg)
        check_run_paths(checked, root)
        # as the workflow judges it: a run named explicitly (here or in a config file) is updated in place
        update = run_update(checked, root, explicit="run" in cfg)
    except ConfigError as err:
        raise CliError(f"invalid configuration: {err}") from None
    print(f"configuration valid; run name: {checked['run']}")
    if update:
        print(f"run '{checked['run']}' exists with other values and would be updated in place: {update}")
    return 0


def _plan_config(root: Path, run: str | None) -> dict:
    """The configuration a plan uses: the run's recorded one (``--run``), else ``config/config.yaml``."""
    import yaml

    from paperrepro.config import ConfigError, check_config

    if run is not None:
        path = run_paths(_check_run_name(run), root).results / "analyse" / "run_config.yaml"
        if not path.is_file():
            raise CliError(f"run {run!r} has no recorded configuration ({path}); build it with snakemake first")
    else:
        path = root / "config" / "config.yaml"
    cfg = yaml.safe_load(path.read_text(encoding="utf-8")) if path.is_file() else {}
    try:
        return check_config(dict(cfg or {}))
    except ConfigError as err:
        raise CliError(f"invalid configuration in {path}: {err}") from None


def _plan_prefix(out: str | None, root: Path, run: str) -> Path:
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


def _hold_plan_lock(prefix: Path):
    """One plan per output prefix at a time: a second one with the same prefix is refused, not interleaved."""
    from paperrepro.runlock import RunLocked, acquire_path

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
    import math

    from paperrepro.paths import symbolic_file

    target = (args.x, args.y, args.theta)
    seed = None if args.world is None else _world_seed(args.world)
    if not all(math.isfinite(v) for v in target):
        raise UsageError(f"target must be finite numbers X Y THETA (m, m, rad), got {target}")
    if not (math.isfinite(args.max_time) and args.max_time > 0):
        raise UsageError(f"--max-time must be a finite number of seconds > 0, got {args.max_time}")
    root = _root(args.root)
    from paperrepro.studies.planning import TOL_ANGLE, TOL_POSITION

    turn = math.remainder(args.theta, 2 * math.pi)
    if math.hypot(args.x, args.y) <= TOL_POSITION and abs(turn) <= TOL_ANGLE:
        raise UsageError(
            f"target ({args.x:g} m, {args.y:g} m, {args.theta:g} rad) is within the plan's tolerance "
            f"({TOL_POSITION:g} m, {TOL_ANGLE:g} rad) of the start at rest: nothing to plan"
        )
    cfg = _plan_config(root, args.run)
    prefix = _plan_prefix(args.out, root, args.run or cfg["run"])
    model_path = root / symbolic_file("upm_n2_model.py")
    if not model_path.is_file():
        raise CliError(
            f"no generated model at {model_path}; build it with: snakemake --cores 1 {symbolic_file('upm_n2_model.py')}"
        )
    from paperrepro.io import atomic_paths, verify
    from paperrepro.model.numeric import compile_model, load_numeric
    from paperrepro.present.turning_view import plot_plan
    from paperrepro.runlock import release
    from paperrepro.setup import x_gait_robot
    from paperrepro.studies.planning import PlanError, plan_motion, plan_table

    verify(model_path)  # the generated model its job wrote, not an edited or truncated one
    if seed is not None:
        robot = x_gait_robot(cfg)
        return _plan_world(compile_model(load_numeric(model_path), robot), robot, cfg, target, seed)
    lock = _hold_plan_lock(prefix)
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
    from paperrepro.studies.world import SEED_MAX

    if not text.isdigit() or int(text) > SEED_MAX:
        raise UsageError(f"--world: a world seed is an integer 0..{SEED_MAX}, got {text!r}")
    return int(text)


def _plan_world(model, robot, cfg: dict, target, seed: int) -> int:
    """``plan --world SEED``: the closed loop with estimation in one mismatched world, segment by segment."""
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


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (every argument with its help)."""
    parser = argparse.ArgumentParser(
        prog="paperrepro", description=__doc__.split("\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.epilog = "\n".join(__doc__.split("\n")[2:])
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    parser.add_argument(
        "--root", default=None, help="project folder holding results/ and report/ (default: current directory)"
    )
    # not required=True: argparse would report a missing COMMAND before naming an unknown flag
    sub = parser.add_subparsers(dest="cmd", metavar="COMMAND")
    v = sub.add_parser("view", help="print a run's report path and open it in the browser")
    v.add_argument("run", nargs="?", default="paper", help="run name, a folder under report/ (default: paper)")
    v.add_argument("--no-browser", action="store_true", help="only print the path")
    v.set_defaults(func=cmd_view)
    r = sub.add_parser("runs", help="list the runs under results/ with their parameters, claim counts and state")
    r.set_defaults(func=cmd_runs)
    c = sub.add_parser("compare", help="claims of two runs side by side")
    c.add_argument("a", metavar="RUN_A", help="first run name (a folder under results/)")
    c.add_argument("b", metavar="RUN_B", help="second run name (may be the same as RUN_A)")
    c.add_argument("--out", metavar="FILE", help="the page to write (default: report/RUN_A/compare-RUN_B.html)")
    c.add_argument("--all", action="store_true", help="print every claim, not only those that differ")
    c.set_defaults(func=cmd_compare)
    k = sub.add_parser("check", help="validate a configuration as the workflow does, without running anything")
    k.add_argument("overrides", nargs="*", metavar="KEY=VALUE", help="overrides, as for snakemake --config")
    k.add_argument("--configfile", action="append", metavar="FILE", help="YAML file merged over config/config.yaml")
    k.set_defaults(func=cmd_check)
    p = sub.add_parser(
        "plan", help="plan allowable segments from rest to a pose X Y THETA and verify them by simulation"
    )
    p.add_argument("x", type=float, metavar="X", help="target x of the centre of mass (m)")
    p.add_argument("y", type=float, metavar="Y", help="target y of the centre of mass (m)")
    p.add_argument("theta", type=float, metavar="THETA", help="target orientation theta (rad, taken modulo 2 pi)")
    p.add_argument("--run", default=None, help="take the robot (pads d1 = d2 = pad) and timing from this run's config")
    p.add_argument("--max-time", type=float, default=600.0, help="longest planned input (s, > 0, default 600)")
    p.add_argument(
        "--out",
        default=None,
        help="prefix of the written files PREFIX.csv, PREFIX_path.csv, PREFIX.png; a folder (ending in /) gets "
        "plan.* inside it (default: results/RUN/plans/plan)",
    )
    p.add_argument(
        "--world",
        metavar="SEED",
        help="run the closed loop (replanning with estimation) in the mismatched MuJoCo world of SEED instead",
    )
    p.set_defaults(func=cmd_plan)
    parser._subparsers_by_name = {"view": v, "runs": r, "compare": c, "check": k, "plan": p}
    return parser


def main(argv=None) -> int:
    """Entry point of the ``paperrepro`` console script."""
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:  # named by the command's own usage line when there is one
        where = parser._subparsers_by_name.get(args.cmd, parser)
        where.error(f"unrecognized arguments: {' '.join(extra)}")  # exits 2
    if args.cmd is None:
        parser.error("missing COMMAND: one of view, runs, compare, check, plan")
    try:
        return args.func(args)
    except CliError as err:
        print(f"paperrepro: {err}", file=sys.stderr)
        return err.status
    except DamagedFile as err:  # a result file that is not the one written: its line names the rebuild
        print(f"paperrepro: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # Ctrl-C: files are written atomically, so nothing half-written is left
        print(f"paperrepro: interrupted; nothing of `{args.cmd}` was written", file=sys.stderr)
        return 130  # 128 + SIGINT, the shell's convention
    except BrokenPipeError:  # `paperrepro compare a b | head`: the reader left, nothing more to say
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # so the interpreter's final flush does not raise again
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
