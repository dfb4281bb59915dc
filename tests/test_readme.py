"""The README's commands do what the README says of them (exit status, the files it names, no traceback).

`paperrepro` commands run on a project with two recorded runs; `snakemake` commands are dry
runs of a workflow copy (a real run of each is the tiny run of the e2e tests). Commands that
install, need a cluster plugin or take minutes (pip, pytest, profiles/slurm, benchmarks) are
not run here; nor is `paperrepro plan`, which needs a run's generated model (tests/test_planning.py
plans and verifies its targets on one).
"""

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from .conftest import ROOT, copy_workflow
from .test_cli import _run

SKIPPED = ("pip ", "pytest", "python benchmarks/", "snakemake --profile profiles/slurm", "paperrepro plan")


def readme_commands(prefix: str) -> list[tuple[str, str]]:
    """(command, comment) of every line of the README's bash blocks starting with ``prefix``."""
    text = (ROOT / "README.md").read_text()
    lines = [ln for block in re.findall(r"```bash\n(.*?)```", text, re.S) for ln in block.splitlines()]
    out = []
    for line in lines:
        command, _, comment = line.partition("#")
        command = command.strip()
        if command.startswith(prefix) and not command.startswith(SKIPPED):
            out.append((command, comment.strip()))
    return out


def test_the_readme_shows_commands_of_both_kinds():
    assert len(readme_commands("paperrepro ")) >= 5 and len(readme_commands("snakemake ")) >= 4


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("readme")
    _run(root, "paper")
    _run(root, "soft", {"mu": 0.3, "nu": 2.0})
    for run in ("paper", "soft"):
        (root / "report" / run).mkdir(parents=True)
        (root / "report" / run / "index.html").write_text("<!DOCTYPE html>")
    return root


@pytest.mark.parametrize("command, comment", readme_commands("paperrepro "))
def test_readme_paperrepro_command(two_runs, command, comment):
    exe = Path(sys.executable).with_name("paperrepro")
    env = os.environ | {"BROWSER": "true"}  # "opens it in the browser": a browser that exits at once
    proc = subprocess.run([exe, *shlex.split(command)[1:]], cwd=two_runs, capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout
    for named in re.findall(r"report/\S+\.html", comment):  # a file the comment says it prints or writes
        assert (two_runs / named).exists() or named in proc.stdout, (named, proc.stdout)
    if command.split()[1] == "compare":
        assert (two_runs / "report" / "paper" / "compare-soft.html").exists()


@pytest.fixture(scope="module")
def workflow_copy(tmp_path_factory):
    return copy_workflow(tmp_path_factory.mktemp("readme_wf"))


@pytest.mark.e2e
@pytest.mark.parametrize("command, comment", readme_commands("snakemake "))
def test_readme_snakemake_command_plans_what_it_says(workflow_copy, command, comment):
    args = shlex.split(command)[1:]
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", *args], cwd=workflow_copy, capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr + proc.stdout
    for folder in re.findall(r"results/[^\s,]+/", comment):  # "writes results/<run>/"
        assert folder in proc.stdout, (folder, proc.stdout[-1500:])
    assert not (workflow_copy / "results").exists() or not any((workflow_copy / "results").iterdir())
