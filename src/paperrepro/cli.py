"""Command line: ``paperrepro view [RUN]``, ``paperrepro runs``, ``paperrepro compare A B``."""

from __future__ import annotations

import argparse
import sys
import webbrowser
from pathlib import Path

import pandas as pd

__all__ = ["main"]


def _root(path: str | None) -> Path:
    return Path(path or ".").resolve()


def _check_run_name(run: str) -> str:
    if not run or "/" in run or "\\" in run or ".." in run:
        raise SystemExit(f"paperrepro: invalid run name {run!r}: no path separators or '..'")
    return run


def cmd_view(args) -> int:
    """Print the report's path and open it in the default browser."""
    run = _check_run_name(args.run)
    path = _root(args.root) / "report" / run / "index.html"
    if not path.exists():
        build = "snakemake --cores 2 report" + ("" if run == "paper" else f" --config run={run}")
        print(
            f"paperrepro: no report for run '{run}' yet ({path} does not exist). Build it with:\n  {build}",
            file=sys.stderr,
        )
        return 1
    print(path)
    if not args.no_browser:
        webbrowser.open(path.as_uri())
    return 0


def run_table(root: Path) -> pd.DataFrame:
    """Runs under ``results/`` with their parameters (differences from the paper's) and claim counts."""
    from paperrepro.config import paper_defaults

    rows = []
    defaults = paper_defaults()
    for d in sorted((root / "results").glob("*/")):
        if d.name == "symbolic" or not d.is_dir():
            continue
        claims = d / "analyse" / "claims.csv"
        row = {"run": d.name, "reproduced": "", "not_reproduced": "", "qualitative": "", "parameters": ""}
        if claims.exists():
            c = pd.read_csv(claims)
            for k in ("reproduced", "not_reproduced", "qualitative"):
                row[k] = int((c.status == k).sum())
        used = d / "analyse" / "run_config.yaml"
        if used.exists():
            import yaml

            cfg = yaml.safe_load(used.read_text())
            diff = {k: cfg[k] for k in defaults if k in cfg and cfg[k] != defaults[k]}
            row["parameters"] = ", ".join(f"{k}={v}" for k, v in diff.items()) or "paper's"
        rows.append(row)
    return pd.DataFrame(rows, columns=["run", "reproduced", "not_reproduced", "qualitative", "parameters"])


def cmd_runs(args) -> int:
    table = run_table(_root(args.root))
    if table.empty:
        print("paperrepro: no runs under results/ yet; make one with: snakemake --cores 2", file=sys.stderr)
        return 1
    print(table.to_string(index=False))
    return 0


def compare_runs(root: Path, a: str, b: str) -> pd.DataFrame:
    """Claims of two runs side by side (value and status of each)."""
    frames = []
    for run in (a, b):
        path = root / "results" / _check_run_name(run) / "analyse" / "claims.csv"
        if not path.exists():
            raise SystemExit(f"paperrepro: run '{run}' has no claims yet ({path}); build it with snakemake first")
        c = pd.read_csv(path)[["claim_id", "paper_value", "reproduced_value", "status"]]
        frames.append(c.rename(columns={"reproduced_value": f"{run}", "status": f"{run} status"}))
    out = frames[0].merge(frames[1].drop(columns="paper_value"), on="claim_id", how="outer")
    return out


def cmd_compare(args) -> int:
    with pd.option_context("display.width", 200, "display.max_colwidth", 40):
        print(compare_runs(_root(args.root), args.a, args.b).to_string(index=False))
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="paperrepro", description=__doc__)
    parser.add_argument("--root", default=None, help="project folder (default: current directory)")
    sub = parser.add_subparsers(dest="cmd", required=True)
    v = sub.add_parser("view", help="print the report's path and open it in the browser")
    v.add_argument("run", nargs="?", default="paper")
    v.add_argument("--no-browser", action="store_true", help="only print the path")
    v.set_defaults(func=cmd_view)
    r = sub.add_parser("runs", help="list the runs under results/ with their parameters and claim counts")
    r.set_defaults(func=cmd_runs)
    c = sub.add_parser("compare", help="claims of two runs side by side")
    c.add_argument("a")
    c.add_argument("b")
    c.set_defaults(func=cmd_compare)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
