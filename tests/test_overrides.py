"""Parameter-override reruns and validated input, end to end (snakemake as a subprocess, marker e2e)."""

import os
import re
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest
import yaml

from .conftest import TINY, snakemake_cmd

pytestmark = pytest.mark.e2e


def sm(project, *args, config=None, check=True, quiet=True, env=None):
    cmd = snakemake_cmd(*args, config=config) if quiet else [sys.executable, "-m", "snakemake", *args, "--cores", "2"]
    if not quiet and config:
        cmd += ["--config"] + [f"{k}={v}" for k, v in config.items()]
    env = None if env is None else os.environ | env
    proc = subprocess.run(cmd, cwd=project, capture_output=True, text=True, env=env)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def job_stats(text: str) -> dict:
    """Rule -> job count from snakemake's 'Job stats' table of a dry run."""
    m = re.search(r"Job stats:\n(.*?)\n\n", text + "\n\n", re.S)
    assert m, text[-2000:]
    out = {}
    for line in m.group(1).splitlines()[2:]:
        parts = line.split()
        if len(parts) == 2 and parts[0] != "total":
            out[parts[0]] = int(parts[1])
    return out


@pytest.fixture(scope="module")
def project(tiny_project):
    return tiny_project


# An override run beside the tiny run, to its report, leaving the tiny run untouched:
# tests/test_inputs_property.py::test_accepted_override_runs_to_its_report_beside_the_tiny_run
# (its overrides drawn from the accepted inputs; the report's override list is unit-tested in
# tests/test_report.py).


def test_configfile_override(project, tmp_path):
    my = tmp_path / "my.yaml"
    my.write_text(yaml.safe_dump(TINY | {"run": "fromfile", "nu": 1.5}))
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--cores", "1", "--configfile", str(my)],
        cwd=project,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "results/fromfile/" in proc.stdout


def test_noop_rerun_does_nothing(project):
    proc = sm(project, config=TINY | {"run": "tiny"}, quiet=False)
    assert "Nothing to be done" in proc.stdout + proc.stderr


@pytest.mark.parametrize(
    "change, expected, absent",
    [
        (  # every input's slope (Fig. 3's too, so Prop. 1's numeric check): simulations, not the derivation
            {"slope": 14.0},
            {"simulate_y_gait", "simulate_fig3", "check_symmetry", "compute_claims", "build_report"}
            | {"study_roller", "plot_y_gait", "plot_inputs"},
            {"derive_equations", "tabulate_derivation", "tabulate_two_link"},
        ),
        (  # the budgets of the studies reach their rules (once dead keys: nothing read them)
            {"sensitivity_n": 3},
            {"study_sensitivity", "compute_claims", "build_report", "plot_studies"},
            {"simulate_y_gait", "optimise_gait", "study_roller", "plot_y_gait", "plot_x_gait"},
        ),
        (
            {"optimise_maxiter": 5},
            {"optimise_gait", "check_optimised_gaits", "build_report", "plot_studies"},
            {"simulate_x_gait", "study_sensitivity", "study_roller", "plot_x_gait"},
        ),
        (  # the penalty roller racer only: not the exact one, which has no friction coefficients
            {"roller_nu": 5000.0},
            {"simulate_roller", "study_roller", "compute_claims", "build_report", "plot_roller"},
            {"derive_equations", "check_symmetry", "simulate_roller_exact", "simulate_y_gait", "plot_y_gait"},
        ),
    ],
)
def test_parameter_change_reruns_exactly_its_rules(project, change, expected, absent):
    proc = sm(project, "-n", config=TINY | {"run": "tiny"} | change, quiet=False)
    planned = set(job_stats(proc.stdout))
    assert expected <= planned, sorted(planned)
    assert not (absent & planned), sorted(planned)


# The schema's and the cross-key rules' messages are unit-tested key by key in test_config.py;
# end to end, one case of each kind shows that the workflow stops on them before any rule.
@pytest.mark.parametrize(
    "over, message",
    [
        ({"mass": -1}, "config key 'mass' = -1.0 is out of range: must be a number >= 0.001"),
        ({"kappa": 0.5}, "Eq. 18 needs kappa > b"),
    ],
)
def test_bad_input_stops_before_any_rule(project, over, message):
    before = sorted(p.name for p in (project / "results").iterdir())
    reports = sorted(p.name for p in (project / "report").iterdir())
    proc = sm(project, config=TINY | {"run": "bad"} | over, check=False)
    assert proc.returncode != 0
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("paperrepro: invalid configuration:")]
    assert len(lines) == 1 and message in lines[0], proc.stderr[-1500:]
    assert sorted(p.name for p in (project / "results").iterdir()) == before
    assert sorted(p.name for p in (project / "report").iterdir()) == reports


@pytest.mark.slow  # runs jobs (simulations, the report) again: in CI (pytest -m slow)
def test_outputs_are_deterministic(project):
    """Re-running simulations gives the same bytes (fixed tolerances, no random state, fixed float format)."""
    files = ["simulate/y_gait.csv", "simulate/x_gait.csv", "simulate/roller_x_gait.csv"]
    base = project / "results" / "tiny"
    before = {f: (base / f).read_bytes() for f in files}
    targets = [f"results/tiny/{f}" for f in files]
    # targets first: --forcerun takes every word after it up to the next option
    sm(
        project,
        *targets,
        "--forcerun",
        "simulate_y_gait",
        "simulate_x_gait",
        "simulate_roller",
        config=TINY | {"run": "tiny"},
    )
    assert {f: (base / f).read_bytes() for f in files} == before


@pytest.mark.slow  # runs jobs (simulations, the report) again: in CI (pytest -m slow)
def test_killed_run_restarts_and_completes(project):
    cfg = TINY | {"run": "killed", "mu": 0.4}
    targets = [
        f"results/killed/simulate/{e}.csv"
        for e in ("y_gait", "x_gait", "x_gait_cycles", "y_gait_cycles", "roller_x_gait")
    ]
    proc = subprocess.Popen(
        snakemake_cmd(*targets, config=cfg),
        cwd=project,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    sims = project / "results" / "killed" / "simulate"
    deadline = time.time() + 60
    while time.time() < deadline and not (sims.exists() and any(sims.glob("*.csv"))):
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done_before = {p.name for p in sims.glob("*.csv")}
    assert len(done_before) < len(targets), "run finished before it could be killed"
    # Snakemake's lock outlives a SIGKILL: the restart is refused with the command that frees it
    refused = sm(project, *targets, config=cfg, check=False)
    assert refused.returncode != 0, refused.stderr[-2000:]
    assert "remove the lock with `snakemake --unlock`" in refused.stderr, refused.stderr[-2000:]
    sm(project, "--unlock", config=cfg)
    sm(project, *targets, config=cfg)  # restart: no --rerun-incomplete needed
    assert list((project / "results" / "killed").rglob("*.tmp")) == []  # the killed writers' temporaries
    expected_end = {"y_gait": 4.0, "x_gait": 16.0, "x_gait_cycles": 64.0, "y_gait_cycles": 16.0, "roller_x_gait": 16.0}
    for name, end in expected_end.items():
        df = pd.read_csv(sims / f"{name}.csv")
        assert len(df) == round(end / 0.01) + 1 and df.t.iloc[0] == 0 and abs(df.t.iloc[-1] - end) < 1e-9


@pytest.mark.slow  # runs jobs (simulations, the report) again: in CI (pytest -m slow)
def test_two_runs_at_once(project):
    """Two override runs started together both finish, and each holds the simulation of its own nu."""
    from numpy.testing import assert_allclose

    from paperrepro.config import check_config
    from paperrepro.studies.experiments import experiment_params, run_experiment

    runs = {k: TINY | {"run": f"par{k}", "nu": 1.0 + k} for k in (1, 2)}
    cmds = [snakemake_cmd(f"results/par{k}/simulate/y_gait.csv", config=cfg) for k, cfg in runs.items()]
    procs = [subprocess.Popen(c, cwd=project, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for c in cmds]
    outs = [p.communicate(timeout=600) for p in procs]
    for p, (_, err) in zip(procs, outs):
        assert p.returncode == 0, err[-2000:]
    derivation = str(project / "results" / "symbolic" / "upm_n2_model.py")
    finals = {}
    for k, cfg in runs.items():
        df = pd.read_csv(project / "results" / f"par{k}" / "simulate" / "y_gait.csv")
        ref = run_experiment("y_gait", experiment_params("y_gait", check_config(cfg)), derivation)
        # same code in-process: only the CSV's 12 significant digits differ
        assert_allclose(df[["x", "y", "theta"]].to_numpy(), ref[["x", "y", "theta"]].to_numpy(), rtol=1e-11, atol=1e-13)
        finals[k] = df.y.iloc[-1]
    assert abs(finals[1] - finals[2]) > 1e-3 * abs(finals[1])  # nu matters: the runs did not share a result


@pytest.mark.slow  # runs jobs (simulations, the report) again: in CI (pytest -m slow)
def test_ctrl_c_during_the_report_build_keeps_nothing_partial_and_the_rerun_completes(project):
    """SIGINT to the whole foreground group (what Ctrl-C sends) while build_report runs."""
    cfg = TINY | {"run": "tiny"}
    cmd = [*snakemake_cmd("--forcerun", "build_report", config=cfg)]
    cmd.remove("--quiet")
    cmd.remove("progress")  # the job's start line tells when to interrupt
    log = project / "ctrl_c.log"
    with open(log, "w") as out:
        proc = subprocess.Popen(
            cmd,
            cwd=project,
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),  # as a terminal's foreground job
        )
        deadline = time.time() + 120
        while time.time() < deadline and "rule build_report" not in log.read_text():
            time.sleep(0.05)
        time.sleep(1.0)
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(timeout=120)
    text = log.read_text()
    log.unlink()
    report = project / "report" / "tiny"
    if "paperrepro: interrupted in build_report" in text:  # the job was past its imports: our line alone
        assert "Traceback" not in text and proc.returncode != 0, text[-2000:]
    leftovers = [p for top in ("results", "report", "logs") for p in (project / top / "tiny").rglob("*.tmp")]
    sm(project, config=cfg)  # the same command again: rebuilds what was removed, no unlock needed
    assert (report / "index.html").read_text().startswith("<!DOCTYPE html>")
    assert leftovers == []
