"""End-to-end: what reruns after a code change (workflow/rules/common.smk's `code` params), and what a
job does with a damaged input (paperrepro.io.job). Marker e2e."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from paperrepro.catalogue import FIGURES
from paperrepro.catalogue.figures import figure_sheets

from .conftest import ROOT, TINY, copy_workflow

pytestmark = pytest.mark.e2e

CONFIG = [f"{k}={v}" for k, v in (TINY | {"run": "tiny"}).items()]


def _snakemake(project, *args, check=True):
    env = os.environ | {"PYTHONPATH": str(project / "src")}  # the copy's own package, edited below
    cmd = [sys.executable, "-m", "snakemake", "--cores", "1", *args, "--config", *CONFIG]
    proc = subprocess.run(cmd, cwd=project, capture_output=True, text=True, env=env, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def _planned(project) -> set[str]:
    """The rules a dry run would run (``all`` left out)."""
    out = _snakemake(project, "-n").stdout
    return set(re.findall(r"^(?:local)?rule (\w+):", out, flags=re.M)) - {"all"}


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A workflow copy with its own package source, every job recorded as done (``--touch``) for a tiny run.

    Only the metadata matters for what a dry run plans; the outputs are empty files, except the run's
    recorded configuration, which the parse reads.
    """
    project = copy_workflow(tmp_path_factory.mktemp("rerun"))
    shutil.copytree(ROOT / "src", project / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    out = _snakemake(project, "-n").stdout
    files = set()
    for line in re.findall(r"^\s+(?:output|benchmark): (.*)$", out, flags=re.M):
        files.update(line.split(", "))
    record = "results/tiny/analyse/run_config.yaml"
    for name in files - {record}:
        (project / name).parent.mkdir(parents=True, exist_ok=True)
        (project / name).touch()
    _snakemake(project, record)
    _snakemake(project, "--touch", "--forceall")
    assert _planned(project) == set()
    return project


def _plot_jobs(module: str) -> set[str]:
    """The plot jobs of the sheets with a figure drawn by a function of ``module`` (from the catalogue)."""
    return {
        f"plot_{sheet}"
        for sheet, names in figure_sheets().items()
        if any(FIGURES[n].function.rpartition(".")[0] == module for n in names)
    }


SIMULATIONS = {"simulate_y_gait", "simulate_x_gait", "simulate_fig3", "sweep_chunk", "simulate_mujoco"}
SYMBOLIC = {"derive_equations", "tabulate_two_link", "tabulate_derivation"}


# a workflow copy recorded as done, then two dry runs per edit (about 30 s together): in CI (pytest -m slow)
@pytest.mark.slow
@pytest.mark.parametrize(
    "module, expect",
    [
        # the plotting room: exactly the sheets it draws, and the report
        (
            "src/paperrepro/present/figures.py",
            lambda jobs: jobs == _plot_jobs("paperrepro.present.figures") | {"build_report"},
        ),
        # the report's own module and its templates: the report alone
        ("src/paperrepro/present/report.py", lambda jobs: jobs == {"build_report"}),
        ("src/paperrepro/present/templates/report.html.j2", lambda jobs: jobs == {"build_report"}),
        # one study: it and what reads it, no simulation, no symbolic step
        (
            "src/paperrepro/studies/sensitivity.py",
            lambda jobs: {"study_sensitivity", "build_report"} <= jobs and not jobs & (SIMULATIONS | SYMBOLIC),
        ),
        # the kernels: every simulation using them and their consumers, not the derivation
        (
            "src/paperrepro/dynamics/kernels.py",
            lambda jobs: (
                {"compile_kernels", "sweep_chunk", "simulate_mujoco", "build_report"} <= jobs
                and not jobs & (SYMBOLIC | {"record_config", "record_environment"})
            ),
        ),
        # the derivation's code: the symbolic cache and everything made from it
        (
            "src/paperrepro/model/codegen.py",
            lambda jobs: (
                {"derive_equations", "simulate_y_gait", "build_report"} <= jobs and "record_config" not in jobs
            ),
        ),
        # the claims' data file: the jobs that read claims (the claims, the sensitivity study's printed
        # drift averages, the report) and what reads their outputs; no simulation, no other study
        (
            "src/paperrepro/catalogue/data/claims.toml",
            lambda jobs: (
                {"compute_claims", "build_report"} <= jobs
                and not jobs & (SIMULATIONS | SYMBOLIC | {"study_turning", "study_roller", "optimise_gait"})
            ),
        ),
        # a workflow script: its job and what reads its output
        (
            "workflow/scripts/study_sensitivity.py",
            lambda jobs: {"study_sensitivity", "build_report"} <= jobs and not jobs & SIMULATIONS,
        ),
    ],
)
def test_a_code_change_reruns_its_jobs_and_restoring_it_none(recorded, module, expect):
    path = recorded / module
    original = path.read_bytes()
    try:
        path.write_bytes(original + b"\n# a comment\n")
        jobs = _planned(recorded)
        assert jobs and expect(jobs), sorted(jobs)
    finally:
        path.write_bytes(original)
    assert _planned(recorded) == set()  # same content, newer mtime: nothing to do


@pytest.mark.slow  # shares the recorded copy of the code-change reruns
def test_a_module_no_job_imports_reruns_nothing(recorded):
    path = recorded / "src" / "paperrepro" / "present" / "browser_check.py"  # a developer tool, no rule's
    original = path.read_bytes()
    try:
        path.write_bytes(original + b"\n# a comment\n")
        assert _planned(recorded) == set()
    finally:
        path.write_bytes(original)


def _damaged_job(tiny_project, tmp_path, damage: str, target: str):
    """In a copy of the tiny run, damage one file and build ``target`` from it: the job's output."""
    project = tmp_path / "copy"
    shutil.copytree(tiny_project, project, symlinks=True)
    path = project / damage
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 3])  # cut to a third, as a full disk or an editor might
    before = (project / target).read_bytes()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    cmd = [sys.executable, "-m", "snakemake", "--cores", "1", target, "--config", *CONFIG]
    proc = subprocess.run(cmd, cwd=project, capture_output=True, text=True, env=env, timeout=600)
    return proc, project, before


@pytest.mark.parametrize(
    "damage, target",
    [
        ("results/tiny/simulate/mujoco_y_gait_cycles.csv", "results/tiny/figures/fig07.png"),  # a figure
        ("results/tiny/simulate/y_gait.csv", "results/tiny/analyse/sensitivity.csv"),  # a study
        ("results/tiny/analyse/claims.csv", "report/tiny/index.html"),  # the report
    ],
    ids=["figure", "study", "report"],
)
def test_a_damaged_input_is_refused_in_one_line(tiny_project, tmp_path, damage, target):
    proc, project, before = _damaged_job(tiny_project, tmp_path, damage, target)
    ours = [line for line in (proc.stdout + proc.stderr).splitlines() if line.startswith("paperrepro: ")]
    assert proc.returncode != 0
    assert ours and f"{Path(damage).name}: damaged" in ours[0] and "rebuild it with: snakemake" in ours[0], ours
    assert "Traceback" not in proc.stdout + proc.stderr
    target_path = project / target
    assert not target_path.exists() or target_path.read_bytes() == before  # nothing drawn from it
