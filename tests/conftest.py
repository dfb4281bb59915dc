"""Shared fixtures: the two-link derivation and its compiled model (derived once per session)."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# the claims tests import helpers from their shared fixture module before naming it in pytest_plugins
pytest.register_assert_rewrite("tests.claims_base")


E2E_TIMEOUT = 1200
"""Seconds an e2e test may take (pytest-timeout): the first one also builds the session's tiny run,
a whole reproduce on a tiny config. A unit test gets pyproject's ``timeout``."""


@pytest.hookimpl(tryfirst=True)  # before pytest's own -m selection, which reads the marks added here
def pytest_collection_modifyitems(config, items):
    """The tests using the session's tiny run are ``slow`` and, with pytest-xdist (``-n``), on one worker.

    They share :func:`tiny_project`, a whole reproduce on a tiny config (about 40 s on 2 cores): that
    makes them slow end-to-end runs, which CI runs (``pytest -m slow``) and the README's quick
    ``pytest`` leaves out. Grouped (``--dist=loadgroup``), the run is made once per pytest run, and the
    group, the largest work unit, starts first. The other e2e tests (dry runs on a workflow copy) are
    spread over the workers like unit tests.
    """
    for item in items:
        if "tiny_project" in item.fixturenames:
            item.add_marker(pytest.mark.slow)
            item.add_marker(pytest.mark.xdist_group("tiny_run"))
        if item.get_closest_marker("e2e") and not item.get_closest_marker("timeout"):
            item.add_marker(pytest.mark.timeout(E2E_TIMEOUT))


@pytest.fixture(scope="session", autouse=True)
def compiled_kernels(tmp_path_factory):
    """numba's cache filled once per pytest run: the first process compiles every kernel, the others load them.

    With pytest-xdist every worker is a process of its own; without this the workers whose tests use a
    kernel would each compile it from an empty cache at the same time (seconds of CPU each, the same
    work twice).  A lock in the run's shared temporary folder orders them: the first compiles (rule
    compile_kernels' :func:`paperrepro.studies.precompile.compile_kernels`), the later ones load the cache.
    """
    import fcntl

    from paperrepro.studies.precompile import compile_kernels

    with open(tmp_path_factory.getbasetemp().parent / "numba-kernels.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        compile_kernels()


@pytest.fixture(scope="session")
def der2():
    from paperrepro.model.derivation import derive_upm

    return derive_upm(2)


@pytest.fixture(scope="session")
def model2(der2):
    from paperrepro.model.numeric import compile_model

    return compile_model(der2)


@pytest.fixture(scope="session")
def paper_cfg():
    from paperrepro.config import check_config

    return check_config({})


# Tiny config for end-to-end runs: every stage small. Gaits with 1 s active sections and 2 s shifts
# (the paper's structure), a 3 x 2 sweep, 2-point sensitivity grids and a 3-iteration optimiser budget.
TINY = {
    "active_end": 1.0,
    "kappa": 2.0,
    "x_period": 4.0,
    "slope": 12.0,
    "fig3_a": 0.1,
    "fig3_b": 1.0,
    "fig3_duration": 2.0,
    "sweep_n_dL": 3,
    "sweep_n_ratio": 2,
    "sensitivity_n": 2,
    "optimise_maxiter": 3,
}


def snakemake_cmd(*args, config=None):
    import sys

    cmd = [sys.executable, "-m", "snakemake", *args, "--cores", "2", "--quiet", "progress"]
    if config:
        cmd += ["--config"] + [f"{k}={v}" for k, v in config.items()]
    return cmd


def run_snakemake(project, *args, config=None, check=True, env=None):
    import os
    import subprocess

    env = None if env is None else os.environ | env
    proc = subprocess.run(snakemake_cmd(*args, config=config), cwd=project, capture_output=True, text=True, env=env)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


def copy_workflow(dest: Path) -> Path:
    """Copy the workflow (Snakefile, rules, config, profiles, the lock; no outputs) into ``dest``."""
    import shutil

    for name in ("Snakefile", "workflow", "config", "profiles", "requirements.lock"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / name)
    return dest


@pytest.fixture(scope="session")
def tiny_project(tmp_path_factory):
    """A copy of the workflow (not its outputs) in a temporary folder, with one tiny run 'tiny' made."""
    root = copy_workflow(tmp_path_factory.mktemp("proj"))
    run_snakemake(root, "reproduce", config=TINY | {"run": "tiny"})
    return root


@pytest.fixture(scope="session")
def der3():
    """Three identical links, general pads (the pipeline's three-link derivation)."""
    from paperrepro.model.derivation import derive_upm

    return derive_upm(3, identical=True)


@pytest.fixture(scope="session")
def model3(der3):
    from paperrepro.model.numeric import compile_model

    return compile_model(der3)


@pytest.fixture(scope="session")
def generated2(der2, tmp_path_factory):
    """The two-link model as the pipeline generates it (rule derive_equations), loaded without sympy."""
    from paperrepro.model.codegen import model_source
    from paperrepro.model.numeric import load_model

    path = tmp_path_factory.mktemp("generated") / "upm_n2_model.py"
    path.write_text(model_source(der2))
    return load_model(path)
