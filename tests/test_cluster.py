"""Scale-out: the sweep's chunk jobs submitted through snakemake-executor-plugin-cluster-generic
(each job a local background process, profiles/cluster-local) equal the single-machine run."""

import subprocess
import sys

import pytest

from .conftest import TINY

pytestmark = [pytest.mark.e2e, pytest.mark.slow]  # a sweep through the cluster executor: in CI (pytest -m slow)

# the tiny run's 3 x 2 grid in 3 chunks (the tiny run made it in 2 on one machine)
SWEEP = {"sweep_chunks": 3}


def test_cluster_generic_sweep_equals_local(tiny_project):
    pytest.importorskip("snakemake_executor_plugin_cluster_generic")
    cfg = TINY | SWEEP
    target = "results/{run}/sweep/y_gait.csv"
    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        target.format(run="cluster"),
        "--profile",
        "profiles/cluster-local",
        "--config",
    ] + [f"{k}={v}" for k, v in (cfg | {"run": "cluster"}).items()]
    proc = subprocess.run(cmd, cwd=tiny_project, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-3000:]
    submitted = (tiny_project / ".snakemake" / "cluster-local-submitted.txt").read_text().splitlines()
    assert len(submitted) >= 4  # 3 chunk jobs + the merge, each through the submit command
    a = (tiny_project / target.format(run="cluster")).read_bytes()
    b = (tiny_project / target.format(run="tiny")).read_bytes()
    assert a == b and len(a.splitlines()) == 1 + 3 * 2  # other chunks, other executor: the same bytes
