"""The commands on finished runs: ``view`` (the report), ``runs`` (every run, its claims and state), ``compare``."""

from __future__ import annotations

import shutil
import sys
import textwrap
import webbrowser
from pathlib import Path
from typing import TYPE_CHECKING

from paperrepro.catalogue.claim_rules import verdicts
from paperrepro.config import ConfigError, paper_defaults, recorded_config
from paperrepro.io import DamagedFile, OutputError, read_csv, verify
from paperrepro.paths import run_names, run_paths

from .arguments import CliError, check_run_name, project_root, rebuild_command, unknown_run

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["VERDICTS", "VERDICT_NOTE", "cmd_view", "run_table", "cmd_runs", "compare_runs", "cmd_compare"]

VERDICTS = ("reproduced", "not_reproduced", "not_judged", "not_meaningful")
"""The verdict words of ``claims.csv``'s ``verdict`` column, in the order of the runs table's columns."""
VERDICT_NOTE = (
    "not_judged: the paper's number assumes parameters this run changed (shown for comparison); "
    "not_meaningful: a cause makes the measured value meaningless (a roller racer that never comes to rest)"
)


def cmd_view(args) -> int:
    """Print the report's path and open it in the default browser."""
    run = check_run_name(args.run)
    root = project_root(args.root)
    path = run_paths(run, root).report
    if not path.exists() and not run_paths(run, root).results.is_dir():
        raise CliError(f"{unknown_run(root, run)}; build it with: {rebuild_command(root, run)}")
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
    import pandas as pd  # ~0.3 s: only the commands that make a table

    defaults = paper_defaults()
    rows = [_run_row(run_paths(run, root).results, defaults) for run in run_names(root)]
    return pd.DataFrame(rows, columns=["run", *VERDICTS, "parameters", "state"])


def cmd_runs(args) -> int:
    """List the runs."""
    table = run_table(project_root(args.root))
    if table.empty:
        print("paperrepro: no runs under results/ yet; make one with: snakemake --cores 2", file=sys.stderr)
        return 1
    print(table.to_string(index=False))
    print(VERDICT_NOTE)
    return 0


def compare_runs(root: Path, a: str, b: str) -> pd.DataFrame:
    """Claims of two runs side by side (value and verdict of each); a run compared with itself gives one set."""
    frames = []
    for run in dict.fromkeys((a, b)):
        path = run_paths(check_run_name(run), root).file("analyse", "claims.csv")
        if not run_paths(run, root).results.is_dir():
            raise unknown_run(root, run)
        if not path.exists():
            raise CliError(f"run '{run}' has no claims yet ({path}); build it with: {rebuild_command(root, run)}")
        columns = ["claim_id", "paper_value", "reproduced_value", "status"]
        try:
            claims = read_csv(path, columns=columns, within=run_paths(run, root).results)
        except DamagedFile as exc:
            raise CliError(str(exc)) from None
        claims = claims.assign(verdict=verdicts(claims))[["claim_id", "paper_value", "reproduced_value", "verdict"]]
        frames.append(claims.rename(columns={"reproduced_value": run, "verdict": f"{run} verdict"}))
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
    from paperrepro.present.tables import fmt  # pandas and the report's tables (~0.3 s): only for compare

    root = project_root(args.root)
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
    from paperrepro.present.compare import write_comparison  # the page's template (with fmt's ~0.3 s)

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
