"""Command line of paperrepro: open a run's report, list the runs, compare two runs, check a configuration.

paperrepro view [RUN]        print the report's path and open it in the browser
paperrepro runs              the runs under results/ with their parameters and claim counts
paperrepro compare RUN RUN   the claims of two runs side by side, also written as a page
                             report/<RUN_A>/compare-<RUN_B>.html
paperrepro check [KEY=VALUE ...] [--configfile FILE]
                             validate a configuration as the workflow does, without Snakemake
paperrepro plan X Y THETA [--run RUN] [--max-time S] [--out PREFIX]
                             plan allowable segments from rest to the pose (m, m, rad), verify by simulation

exit status: 0 done; 1 the run, its report or claims do not exist (the runs are listed), the
configuration is invalid, or a file cannot be written; 2 a usage error (unknown flag or
command, missing or malformed argument)
"""

from __future__ import annotations

import argparse
import os
import sys
import webbrowser
from pathlib import Path
from typing import TYPE_CHECKING

from paperrepro.io import OutputError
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
        raise _unknown_run(root, run)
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
    """One row of :func:`run_table`; a damaged file marks the run damaged instead of stopping."""
    import pandas as pd

    from paperrepro.catalogue.claim_rules import verdicts  # the catalogue package: not on every command's start
    from paperrepro.config import ConfigError, recorded_config

    row = {"run": d.name, **{k: "" for k in VERDICTS}, "parameters": "", "state": "complete"}
    problems = []
    claims = d / "analyse" / "claims.csv"
    if claims.exists():
        try:
            verdict = verdicts(pd.read_csv(claims))
            for k in VERDICTS:
                row[k] = int((verdict == k).sum())
        except (KeyError, ValueError, pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError):
            problems.append("analyse/claims.csv unreadable")
    else:
        row["state"] = "incomplete"
    try:
        cfg = recorded_config(d)
    except ConfigError:
        cfg, _ = None, problems.append("analyse/run_config.yaml unreadable")
    if cfg is not None:
        diff = {k: cfg[k] for k in defaults if k in cfg and cfg[k] != defaults[k]}
        row["parameters"] = ", ".join(f"{k}={v}" for k, v in diff.items()) or "paper's"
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
    import pandas as pd

    from paperrepro.catalogue.claim_rules import verdicts  # the catalogue package: not on every command's start

    frames = []
    for run in dict.fromkeys((a, b)):
        path = run_paths(_check_run_name(run), root).file("analyse", "claims.csv")
        if not run_paths(run, root).results.is_dir():
            raise _unknown_run(root, run)
        if not path.exists():
            raise CliError(f"run '{run}' has no claims yet ({path}); build it with: {rebuild_command(root, run)}")
        try:
            c = pd.read_csv(path)
            c = c.assign(verdict=verdicts(c))[["claim_id", "paper_value", "reproduced_value", "verdict"]]
        except (KeyError, ValueError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
            raise CliError(
                f"{path} is damaged ({exc.__class__.__name__}); rebuild it with: {rebuild_command(root, run)}"
            ) from None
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


def cmd_compare(args) -> int:
    """Print the claims that differ between two runs (all with ``--all``) and write the comparison page."""
    import shutil
    import textwrap

    from paperrepro.present.tables import fmt

    root = _root(args.root)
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

    out = Path(args.out) if args.out else run_paths(args.a, root).report_folder / f"compare-{args.b}.html"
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
    from paperrepro.config import ConfigError, check_config, check_run_folder, load_config_file

    root = _root(args.root)
    cfg = {}
    base = root / "config" / "config.yaml"  # outside a project: the packaged defaults
    try:
        for name in [base] * base.is_file() + list(args.configfile or []):
            cfg.update(load_config_file(name))
        cfg.update(_parse_overrides(args.overrides))
        checked = check_config(cfg)
        check_run_folder(checked, root)
    except ConfigError as err:
        raise CliError(f"invalid configuration: {err}") from None
    print(f"configuration valid; run name: {checked['run']}")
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
    cfg = yaml.safe_load(path.read_text()) if path.is_file() else {}
    try:
        return check_config(dict(cfg or {}))
    except ConfigError as err:
        raise CliError(f"invalid configuration in {path}: {err}") from None


def cmd_plan(args) -> int:
    """Plan allowable segments from rest at the origin to ``X Y THETA`` and verify them by a fresh simulation."""
    import math

    from paperrepro.paths import symbolic_file

    target = (args.x, args.y, args.theta)
    if not all(math.isfinite(v) for v in target):
        raise CliError(f"target must be finite numbers X Y THETA (m, m, rad), got {target}")
    root = _root(args.root)
    cfg = _plan_config(root, args.run)
    model_path = root / symbolic_file("upm_n2_model.py")
    if not model_path.is_file():
        raise CliError(
            f"no generated model at {model_path}; build it with: snakemake --cores 1 {symbolic_file('upm_n2_model.py')}"
        )
    from paperrepro.model.numeric import compile_model, load_numeric
    from paperrepro.present.turning_view import plot_plan
    from paperrepro.setup import x_gait_robot
    from paperrepro.studies.planning import PlanError, plan_motion, plan_table

    robot = x_gait_robot(cfg)
    model = compile_model(load_numeric(model_path), robot)
    try:
        plan = plan_motion(model, robot, cfg, target, max_time=args.max_time)
    except PlanError as err:
        raise CliError(f"refused: {err}") from None
    seg = plan_table(plan)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    files = [out.parent / f"{out.name}{tail}" for tail in (".csv", "_path.csv", ".png")]  # PREFIX may hold dots
    seg.to_csv(files[0], index=False)
    plan.simulation.to_csv(files[1], index=False)
    plot_plan(plan.simulation, seg, robot, plan.target).savefig(files[2], dpi=120)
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
    p.add_argument("--max-time", type=float, default=600.0, help="longest planned input (s, default 600)")
    p.add_argument("--out", default="plan", help="prefix of the written files PREFIX.csv, PREFIX_path.csv, PREFIX.png")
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
        parser.error("missing COMMAND: one of view, runs, compare, check")
    try:
        return args.func(args)
    except CliError as err:
        print(f"paperrepro: {err}", file=sys.stderr)
        return err.status
    except BrokenPipeError:  # `paperrepro compare a b | head`: the reader left, nothing more to say
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # so the interpreter's final flush does not raise again
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
