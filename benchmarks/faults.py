"""Faults a user meets before any job runs, tried one by one on a copy of the workflow.

    python benchmarks/faults.py            # prints one row per case: exit status, lines, traceback, seconds
    python benchmarks/faults.py --csv F    # also writes the table as CSV

Every case is a dry run or a ``paperrepro`` command in a temporary copy of the workflow
(nothing is built, nothing is written here). The expected behaviour of each case is one
``paperrepro:`` line without a traceback and a non-zero exit status; the two cases where
Snakemake fails before it reads the workflow (``M=2`` and a missing ``--configfile`` with a
traceback; a list-shaped or ``!!python`` file with its two-line WorkflowError) are marked
``upstream``. A case may also name the exit status it must end with and a text its last
``paperrepro:`` line (or its output) must hold. Faults during a run (a full disk, a damaged numba
cache, Ctrl-C, a damaged input, a job outliving a killed Snakemake) are tested in tests/test_io.py,
tests/test_numba_cache.py, tests/test_overrides.py, tests/test_rerun.py and tests/test_runlock.py.
"""

from __future__ import annotations

import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
PAPERREPRO = Path(sys.executable).with_name("paperrepro")
IMMUTABLE: list[Path] = []
"""Folders a case made immutable (``chattr +i``), made mutable again when the cases end."""


def _snakemake(*args: str, python: str | Path = sys.executable) -> list:
    return [str(python), "-m", "snakemake", "-n", "--cores", "1", *args]


def _cases(work: Path, tmp: Path) -> list[tuple[str, list, str]]:
    """(name, command, expectation) of every case; files the cases need are written under ``tmp``."""
    files = {
        "duplicate.yaml": "mu: 0.3\nmu: 0.4\n",
        "alias_bomb.yaml": "a: &a [x, x, x, x, x, x, x, x, x]\n"
        + "".join(f"{c}: &{c} [{', '.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
        + "mu: *i\n",
        "one_letter.yaml": "M: 2\n",
        "list.yaml": "- mu\n- 0.3\n",
        "python_tag.yaml": "mu: !!python/object/apply:os.getpid []\n",
    }
    for name, text in files.items():
        (tmp / name).write_text(text)
    spaced = tmp / "a venv"
    spaced.symlink_to(sys.prefix, target_is_directory=True)
    record = work / "results" / "mu-0.3" / "analyse" / "run_config.yaml"
    record.parent.mkdir(parents=True)
    sys.path.insert(0, str(ROOT / "src"))
    from paperrepro.config import check_config

    record.write_text(yaml.safe_dump(check_config({"mu": 0.3}) | {"nu": 2.5}, sort_keys=False))
    for run, cfg in (("mu-0.4", {"mu": 0.4}), ("tiny", {"run": "tiny", "slope": 12.0}), ("paper", {})):
        folder = work / "results" / run / "analyse"
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "run_config.yaml").write_text(yaml.safe_dump(check_config(cfg), sort_keys=False))
    import pandas as pd

    from paperrepro.io import write_csv

    claims = {"claim_id": ["c0"], "paper_value": [1.0], "reproduced_value": [1.0], "status": ["reproduced"]}
    write_csv(pd.DataFrame(claims), work / "results" / "paper" / "analyse" / "claims.csv")
    (tmp / "tiny.yaml").write_text("run: tiny\nslope: 12.0\n")
    (tmp / "zero.yaml").symlink_to("/dev/zero")
    os.mkfifo(tmp / "fifo.yaml")
    (tmp / "page_target.html").write_text("keep me")
    (tmp / "page_link.html").symlink_to(tmp / "page_target.html")
    os.mkfifo(tmp / "page_fifo.html")
    immutable = work / "results" / "imm" / "figures"
    immutable.mkdir(parents=True)
    if shutil.which("chattr") and subprocess.run(["chattr", "+i", immutable], capture_output=True).returncode == 0:
        IMMUTABLE.append(immutable)  # made mutable again by run_cases, so the copy can be removed
    one_line = "one line"
    c_locale = {"LC_ALL": "C", "LANG": "C", "PYTHONUTF8": "0"}
    compare = [PAPERREPRO, "compare", "paper", "paper", "--out"]
    extra = [
        # (name, command, expectation, exit status it must end with, text its message holds, environment)
        (
            "check --configfile -> /dev/zero",
            [PAPERREPRO, "check", "--configfile", tmp / "zero.yaml"],
            one_line,
            1,
            "a device",
        ),
        ("check --configfile FIFO", [PAPERREPRO, "check", "--configfile", tmp / "fifo.yaml"], one_line, 1, "a FIFO"),
        (
            "check --configfile tiny.yaml run=tiny slope=13",
            [PAPERREPRO, "check", "--configfile", tmp / "tiny.yaml", "run=tiny", "slope=13"],
            "accepted",
            0,
            "updated in place",
        ),
        (
            "check run=mu-0.4 nu=2 (automatic run)",
            [PAPERREPRO, "check", "run=mu-0.4", "nu=2"],
            one_line,
            1,
            "automatic name",
        ),
        (
            "--config run=mu-0.4 nu=2 (automatic run)",
            _snakemake("--config", "run=mu-0.4", "nu=2"),
            one_line,
            1,
            "automatic name",
        ),
        ("check pad=-0.0 (the run of pad=0)", [PAPERREPRO, "check", "pad=-0.0"], "accepted", 0, "run name: pad-0\n"),
        ("compare --out symlink", [*compare, tmp / "page_link.html"], one_line, 1, "symbolic link"),
        ("compare --out FIFO", [*compare, tmp / "page_fifo.html"], one_line, 1, "not a regular file"),
        ("compare --out /dev/full", [*compare, "/dev/full"], one_line, 1, "not a regular file"),
        ("compare --out missing folder", [*compare, tmp / "nowhere" / "x.html"], one_line, 1, "does not exist"),
        ("plan --max-time nan", [PAPERREPRO, "plan", "0", "0", "0.3", "--max-time", "nan"], one_line, 2, "--max-time"),
        ("plan --max-time inf", [PAPERREPRO, "plan", "0", "0", "0.3", "--max-time", "inf"], one_line, 2, "--max-time"),
        ("plan --max-time 0", [PAPERREPRO, "plan", "0", "0", "0.3", "--max-time", "0"], one_line, 2, "--max-time"),
        ("plan 0.001 0 0 (within tolerance)", [PAPERREPRO, "plan", "0.001", "0", "0"], one_line, 2, "tolerance"),
        ("plan nan 0 0", [PAPERREPRO, "plan", "nan", "0", "0"], one_line, 2, "finite"),
        ("plan --out ''", [PAPERREPRO, "plan", "0", "0", "0.3", "--out", ""], one_line, 2, "--out"),
        ("LC_ALL=C check mu=0.35", [PAPERREPRO, "check", "mu=0.35"], "accepted", 0, "run name: mu-0.35", c_locale),
        ("LC_ALL=C snakemake -n", _snakemake(), "accepted", 0, "", c_locale),
        ("paperrepro (no command)", [PAPERREPRO], "usage, exit 2", 2, "plan"),
        *(
            [
                (
                    "immutable results/imm/figures (a real start)",
                    [
                        sys.executable,
                        "-m",
                        "snakemake",
                        "--cores",
                        "1",
                        "--config",
                        "run=imm",
                        "--",
                        "results/imm/analyse/run_config.yaml",
                    ],
                    one_line,
                    1,
                    "immutable",
                )
            ]
            if IMMUTABLE
            else []
        ),
        (
            "paperrepro view soft (not built)",
            [PAPERREPRO, "view", "soft", "--no-browser"],
            one_line,
            1,
            "build it with",
        ),
    ]
    return extra + [
        ("--config M=2 (old one-letter key)", _snakemake("--config", "M=2"), "upstream"),
        ("--config mu=abc", _snakemake("--config", "mu=abc"), one_line),
        ("--config mu=-1", _snakemake("--config", "mu=-1"), one_line),
        ("--config kappa=0.5 (kappa <= b)", _snakemake("--config", "kappa=0.5"), one_line),
        ("--config bogus=1 (unknown key)", _snakemake("--config", "bogus=1"), one_line),
        ("--config run=../x", _snakemake("--config", "run=../x"), one_line),
        ("--config sweep_n_dL=100000", _snakemake("--config", "sweep_n_dL=100000"), one_line),
        ("--configfile missing.yaml", _snakemake("--configfile", str(tmp / "missing.yaml")), "upstream"),
        *(
            (f"--configfile {name}", _snakemake("--configfile", str(tmp / name)), one_line)
            for name in ("duplicate.yaml", "alias_bomb.yaml", "one_letter.yaml")
        ),
        # Snakemake's own loader refuses these before the workflow is read: its WorkflowError, two lines
        *(
            (f"--configfile {n}", _snakemake("--configfile", str(tmp / n)), "upstream")
            for n in ("list.yaml", "python_tag.yaml")
        ),
        ("interpreter path with a space", _snakemake(python=spaced / "bin" / Path(sys.executable).name), one_line),
        ("automatic run name, record differs", _snakemake("--config", "mu=0.3"), one_line),
        ("paperrepro --bogus", [PAPERREPRO, "--bogus"], "usage, exit 2"),
        ("paperrepro view --bogus", [PAPERREPRO, "view", "--bogus"], "usage, exit 2"),
        ("paperrepro compare paper", [PAPERREPRO, "compare", "paper"], "usage, exit 2"),
        ("paperrepro check mu", [PAPERREPRO, "check", "mu"], "usage, exit 2"),
        ("paperrepro view nothere", [PAPERREPRO, "view", "nothere", "--no-browser"], one_line),
        ("paperrepro compare nothere paper", [PAPERREPRO, "compare", "nothere", "paper"], one_line),
        ("paperrepro check M=2", [PAPERREPRO, "check", "M=2"], one_line),
    ]


def run_cases() -> list[dict]:
    """Run every case in a fresh copy of the workflow; one row per case."""
    rows = []
    with tempfile.TemporaryDirectory(prefix="paperrepro-faults-") as tmp:
        tmp = Path(tmp)
        work = tmp / "project"
        work.mkdir()
        for name in ("Snakefile", "workflow", "config", "profiles"):
            src = ROOT / name
            (shutil.copytree if src.is_dir() else shutil.copy)(src, work / name)
        try:
            cases = _cases(work, tmp)
            rows = [_run_case(work, *case) for case in cases]
        finally:
            for folder in IMMUTABLE:
                subprocess.run(["chattr", "-i", folder], capture_output=True)
            IMMUTABLE.clear()
    return rows


def _run_case(work: Path, name: str, cmd: list, expected: str, *want) -> dict:
    """Run one case in ``work``: its row of the table."""
    status, text, env = (list(want) + [None, None, None])[:3]
    start = time.perf_counter()
    proc = subprocess.run(
        [str(c) for c in cmd],
        cwd=work,
        capture_output=True,
        text=True,
        timeout=300,
        env=None if env is None else os.environ | env,
    )
    out = proc.stdout + proc.stderr
    ours = [ln for ln in proc.stderr.splitlines() if ln.startswith("paperrepro")]
    return {
        "case": name,
        "expected": expected,
        "exit": proc.returncode,
        "traceback": "Traceback" in out,
        "paperrepro_lines": len(ours),
        "seconds": round(time.perf_counter() - start, 1),
        "message": (ours[-1] if ours else out.strip().splitlines()[-1] if out.strip() else "")[:160],
        "as_documented": (status is None or proc.returncode == status) and (text is None or text in out),
    }


def failures(rows: list[dict]) -> list[dict]:
    """The rows that do not end as their case says: a traceback, a wrong exit status or message."""
    bad = []
    for r in rows:
        if r["expected"] == "upstream":
            continue
        if r["traceback"] or not r["as_documented"]:
            bad.append(r)
        elif r["expected"] not in ("accepted",) and r["exit"] == 0:
            bad.append(r)
        elif r["expected"] == one_line_expected and r["paperrepro_lines"] != 1:
            bad.append(r)
    return bad


one_line_expected = "one line"


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", metavar="FILE", help="also write the table as CSV")
    args = ap.parse_args()
    rows = run_cases()
    for row in rows:
        print(
            f"{row['case']:<40} exit {row['exit']}  tb {'yes' if row['traceback'] else 'no ':<3} {row['seconds']:>5} s  {row['message']}"
        )
    if args.csv:
        with open(args.csv, "w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    bad = failures(rows)
    for row in bad:
        print(f"NOT AS DOCUMENTED: {row['case']}: exit {row['exit']}, {row['message']}")
    sys.exit(1 if bad else 0)
