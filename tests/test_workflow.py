"""End-to-end: snakemake on a tiny config in a temporary directory (marker e2e)."""

import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pandas as pd
import pytest
import yaml

from paperrepro.config import check_config

from .conftest import ROOT, copy_workflow, run_snakemake

pytestmark = pytest.mark.e2e


@pytest.fixture(scope="module")
def project(tiny_project):
    return tiny_project


@pytest.fixture(scope="module")
def tiny_run(tiny_project):
    return tiny_project / "results" / "tiny"


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    """A copy of the workflow with no outputs (for dry runs)."""
    return copy_workflow(tmp_path_factory.mktemp("fresh"))


def run(project, *args, config=None, check=True):
    return run_snakemake(project, *args, config=config, check=check)


def test_tiny_run_makes_the_contract_files(tiny_run):
    terms = pd.read_csv(tiny_run / "derive" / "reduced_terms.csv")
    assert list(terms.columns) == ["n_links", "pads", "equation", "term", "expression"]
    err = pd.read_csv(tiny_run / "derive" / "erratum.csv")
    assert list(err.columns) == ["location", "term", "printed", "derived", "agrees", "note"]
    for exp, end in [
        ("fig3_forward", 2.0),
        ("fig3_reverse", 2.0),
        ("y_gait", 4.0),
        ("x_gait", 16.0),
        ("roller_y_gait", 4.0),
        ("roller_x_gait", 16.0),
    ]:
        df = pd.read_csv(tiny_run / "simulate" / f"{exp}.csv")
        assert {"t", "x", "y", "theta", "phi"} <= set(df.columns)
        assert df.t.iloc[0] == 0.0 and abs(df.t.iloc[-1] - end) < 1e-9
        assert len(df) == round(end / 0.01) + 1
    assert (tiny_run.parent / "symbolic" / "upm_n2.pkl").exists()


def test_tiny_run_analysis_figures_report(tiny_run):
    from paperrepro.studies.claims import CLAIM_COLUMNS

    claims = pd.read_csv(tiny_run / "analyse" / "claims.csv")
    assert list(claims.columns) == CLAIM_COLUMNS
    design_ids = {
        "prop1_x_even",
        "prop1_y_odd",
        "prop1_theta_odd",
        "table1_unique_choice",
        "pads_y_gait",
        "pads_x_gait",
        "y_gait_net_y",
        "y_gait_net_x_theta",
        "drift_time_constants",
        "locked_duration",
        "x_gait_net_x",
        "x_gait_net_y",
        "x_gait_net_theta",
        "roller_y_gait_no_motion",
        "roller_x_gait_larger",
    }
    assert design_ids <= set(claims.claim_id)
    assert set(claims.status) <= {"reproduced", "not_reproduced", "qualitative"}  # the output contract's words
    assert set(claims.verdict) <= {"reproduced", "not_reproduced", "not_judged", "not_meaningful"}
    # tiny gaits change the paper's parameters: their paper values are not judged
    assert tuple(claims.set_index("claim_id").loc["y_gait_net_y", ["status", "verdict"]]) == (
        "qualitative",
        "not_judged",
    )
    sym = pd.read_csv(tiny_run / "analyse" / "symmetry.csv")
    assert {"symbolic", "numeric"} == set(sym.kind)
    for n in ("02", "03", "04", "05", "06", "07", "08", "09", "10", "11"):
        assert (tiny_run / "figures" / f"fig{n}.png").stat().st_size > 1000
    html = (tiny_run.parents[1] / "report" / "tiny" / "index.html").read_text()
    assert "claims reproduced" in html and html.count("data:image/png;base64,") >= 10
    from paperrepro import lockcheck

    # the run's record of its interpreter against the lock reaches the provenance, as this process sees it
    assert lockcheck.summary(lockcheck.environment_rows(ROOT / lockcheck.LOCK_FILE)) in html
    assert "requirements.lock (" in html or "differs from requirements.lock" in html


def test_bad_config_fails_before_any_rule(project):
    proc = run(project, config={"mu": -1, "run": "bad"}, check=False)
    assert proc.returncode != 0
    assert "config key 'mu' = -1.0 is out of range: must be a number >= 0" in proc.stderr
    assert not (project / "results" / "bad").exists()


def dry_run(project, *args):
    cmd = [sys.executable, "-m", "snakemake", "-n", "--cores", "1", *args]
    return subprocess.run(cmd, cwd=project, capture_output=True, text=True)


def test_readable_overrides_name_the_run(fresh):
    """DESIGN.md section 3's keys parse on the current Snakemake and name the run."""
    proc = dry_run(fresh, "--config", "mass=2", "pad=0.5", "slope=4", "inertia=0.1", "half_length=1.5")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "results/mass-2_inertia-0.1_half_length-1.5_pad-0.5_slope-4/" in proc.stdout
    assert not (fresh / "results" / "mass-2_inertia-0.1_half_length-1.5_pad-0.5_slope-4").exists()


def test_one_letter_key_on_the_command_line_is_refused_by_snakemake(fresh):
    """Snakemake >= 8.17 refuses one-letter --config keys before reading the workflow (snakemake#3015)."""
    proc = dry_run(fresh, "--config", "M=2")
    out = proc.stdout + proc.stderr  # snakemake 9.27 prints its refusal on stdout
    assert proc.returncode != 0
    assert "Config entry must start with a valid identifier" in out
    assert len(out.splitlines()) < 20, out
    assert not (fresh / "results" / "M-2").exists()


def test_one_letter_key_in_a_configfile_names_the_new_key(fresh, tmp_path):
    old = tmp_path / "old.yaml"
    old.write_text("M: 2\n")
    proc = dry_run(fresh, "--configfile", str(old))
    assert proc.returncode != 0
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("paperrepro: invalid configuration:")]
    assert len(lines) == 1 and "config key 'M' was renamed to 'mass'" in lines[0], proc.stderr[-1500:]
    assert "Traceback" not in proc.stderr


def test_report_zip_offline(project):
    """snakemake --report on a finished run: every figure in the zip, no docutils warnings."""
    from paperrepro.catalogue import FIGURES

    from .conftest import TINY

    zip_path = project / "report.zip"
    cmd = [sys.executable, "-m", "snakemake", "--report", str(zip_path), "--config"]
    cmd += [f"{k}={v}" for k, v in (TINY | {"run": "tiny"}).items()]
    env = {k: v for k, v in os.environ.items() if not k.lower().endswith("_proxy")}
    env |= {"http_proxy": "http://127.0.0.1:9", "https_proxy": "http://127.0.0.1:9"}  # offline
    proc = subprocess.run(cmd, cwd=project, capture_output=True, text=True, env=env, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    names = zipfile.ZipFile(zip_path).namelist()
    for name in FIGURES:
        assert any(n.endswith(f"/{name}.png") for n in names), name
    warnings = [ln for ln in proc.stderr.splitlines() if re.search(r"\((WARNING|ERROR|SEVERE)/\d\)", ln)]
    assert not warnings, "\n".join(warnings)


def test_an_interpreter_path_with_a_space_is_refused_before_planning(fresh, tmp_path):
    """Snakemake starts script jobs with the interpreter's path unquoted (snakemake#2645)."""
    spaced = tmp_path / "my venv"
    spaced.symlink_to(sys.prefix, target_is_directory=True)  # the same environment, reached through a space
    python = spaced / "bin" / Path(sys.executable).name
    proc = subprocess.run([python, "-m", "snakemake", "-n", "--cores", "1"], cwd=fresh, capture_output=True, text=True)
    assert proc.returncode == 1
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("paperrepro:")]
    assert len(lines) == 1 and "contains a space" in lines[0] and "snakemake#2645" in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr and "Job stats" not in proc.stdout + proc.stderr


def test_a_run_built_with_other_values_is_refused_before_the_job_table(fresh):
    """An automatically named run whose record differs (edited by hand): one line, before any plan is printed."""
    record = fresh / "results" / "mu-0.3" / "analyse" / "run_config.yaml"
    record.parent.mkdir(parents=True)
    record.write_text(yaml.safe_dump(check_config({"mu": 0.3}) | {"nu": 2.5}, sort_keys=False))
    try:
        proc = dry_run(fresh, "--config", "mu=0.3")
    finally:
        shutil.rmtree(fresh / "results" / "mu-0.3")
    assert proc.returncode == 1
    out = proc.stdout + proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("paperrepro:")]
    assert len(lines) == 1 and "run 'mu-0.3' was built with other parameters" in lines[0], out[-1500:]
    assert "nu: recorded 2.5, requested 1" in lines[0] and "Job stats" not in out and "Traceback" not in out


def test_an_explicitly_named_run_with_other_values_is_updated_in_place(fresh):
    """run=NAME (not paper) built with other values: the plan says so and reruns what the change reaches."""
    record = fresh / "results" / "soft" / "analyse" / "run_config.yaml"
    record.parent.mkdir(parents=True)
    record.write_text(yaml.safe_dump(check_config({"run": "soft", "mu": 0.3}), sort_keys=False))
    try:
        proc = dry_run(fresh, "--config", "run=soft", "mu=0.4")
        recorded = sorted(p.name for p in record.parent.iterdir())  # a dry run records nothing
    finally:
        shutil.rmtree(fresh / "results" / "soft")
    assert proc.returncode == 0, proc.stderr[-1500:]
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("paperrepro:")]
    assert len(lines) == 1 and "is updated in place (mu: recorded 0.3, requested 0.4)" in lines[0], proc.stderr
    assert "run_config_history.yaml" in lines[0] and recorded == ["run_config.yaml"]
    # which jobs such an update reruns: test_overrides.py::test_parameter_change_reruns_exactly_its_rules
