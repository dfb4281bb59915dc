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

from paperrepro.io import DamagedFile

from .arguments import CliError, UsageError, rebuild_command, version
from .check_command import cmd_check
from .plan_command import cmd_plan
from .run_commands import VERDICTS, cmd_compare, cmd_runs, cmd_view, compare_runs, run_table

__all__ = ["main", "build_parser", "run_table", "compare_runs", "rebuild_command", "VERDICTS", "CliError", "UsageError"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (every argument with its help)."""
    parser = argparse.ArgumentParser(
        prog="paperrepro", description=__doc__.split("\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.epilog = "\n".join(__doc__.split("\n")[2:])
    parser.add_argument("--version", action="version", version=f"%(prog)s {version()}")
    parser.add_argument(
        "--root", default=None, help="project folder holding results/ and report/ (default: current directory)"
    )
    # not required=True: argparse would report a missing COMMAND before naming an unknown flag
    sub = parser.add_subparsers(dest="cmd", metavar="COMMAND")
    view = sub.add_parser("view", help="print a run's report path and open it in the browser")
    view.add_argument("run", nargs="?", default="paper", help="run name, a folder under report/ (default: paper)")
    view.add_argument("--no-browser", action="store_true", help="only print the path")
    view.set_defaults(func=cmd_view)
    runs = sub.add_parser("runs", help="list the runs under results/ with their parameters, claim counts and state")
    runs.set_defaults(func=cmd_runs)
    compare = sub.add_parser("compare", help="claims of two runs side by side")
    compare.add_argument("a", metavar="RUN_A", help="first run name (a folder under results/)")
    compare.add_argument("b", metavar="RUN_B", help="second run name (may be the same as RUN_A)")
    compare.add_argument("--out", metavar="FILE", help="the page to write (default: report/RUN_A/compare-RUN_B.html)")
    compare.add_argument("--all", action="store_true", help="print every claim, not only those that differ")
    compare.set_defaults(func=cmd_compare)
    check = sub.add_parser("check", help="validate a configuration as the workflow does, without running anything")
    check.add_argument("overrides", nargs="*", metavar="KEY=VALUE", help="overrides, as for snakemake --config")
    check.add_argument("--configfile", action="append", metavar="FILE", help="YAML file merged over config/config.yaml")
    check.set_defaults(func=cmd_check)
    plan = sub.add_parser(
        "plan", help="plan allowable segments from rest to a pose X Y THETA and verify them by simulation"
    )
    plan.add_argument("x", type=float, metavar="X", help="target x of the centre of mass (m)")
    plan.add_argument("y", type=float, metavar="Y", help="target y of the centre of mass (m)")
    plan.add_argument("theta", type=float, metavar="THETA", help="target orientation theta (rad, taken modulo 2 pi)")
    plan.add_argument(
        "--run", default=None, help="take the robot (pads d1 = d2 = pad) and timing from this run's config"
    )
    plan.add_argument("--max-time", type=float, default=600.0, help="longest planned input (s, > 0, default 600)")
    plan.add_argument(
        "--out",
        default=None,
        help="prefix of the written files PREFIX.csv, PREFIX_path.csv, PREFIX.png; a folder (ending in /) gets "
        "plan.* inside it (default: results/RUN/plans/plan)",
    )
    plan.add_argument(
        "--world",
        metavar="SEED",
        help="run the closed loop (replanning with estimation) in the mismatched MuJoCo world of SEED instead",
    )
    plan.set_defaults(func=cmd_plan)
    parser.set_defaults(commands={"view": view, "runs": runs, "compare": compare, "check": check, "plan": plan})
    return parser


def main(argv=None) -> int:
    """Entry point of the ``paperrepro`` console script."""
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:  # named by the command's own usage line when there is one
        where = args.commands.get(args.cmd, parser)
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
