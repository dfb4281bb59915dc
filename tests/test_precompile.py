"""compile_kernels fills numba's cache with every kernel the later jobs use."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from paperrepro.studies.precompile import KERNEL_COLUMNS, compile_kernels

from .conftest import TINY, copy_workflow, run_snakemake


@pytest.mark.slow  # compiles every kernel from an empty cache, in a process of its own
def test_an_empty_cache_gets_every_kernel_group(tmp_path):
    env = os.environ | {"NUMBA_CACHE_DIR": str(tmp_path)}
    code = "from paperrepro.studies.precompile import compile_kernels; print(len(compile_kernels()))"
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == "3"
    index = {p.name.split("-")[0] for p in tmp_path.rglob("*.nbi")}
    # the sweep's x-gait kernel, the optimiser's final-state kernel, the kernels of MuJoCo's control callback
    for kernel in ("compiled.x_kernel", "compiled.x_energy_kernel", "forces.pad_kernel", "shape.track_kernel"):
        assert kernel in index, sorted(index)


def test_the_table_has_a_row_per_group_with_its_cost():
    table = compile_kernels()  # the test session's cache is warm: this only loads
    assert list(table.columns) == KERNEL_COLUMNS
    assert len(table) == 3 and table.kernel.is_unique
    assert (table.cpu_s >= 0).all() and (table.wall_s >= 0).all()


def test_without_numba_there_is_nothing_to_compile(monkeypatch):
    monkeypatch.setitem(sys.modules, "numba", None)  # import numba -> ImportError
    table = compile_kernels()
    assert table.empty and list(table.columns) == KERNEL_COLUMNS


@pytest.fixture(scope="module")
def rule_graph(tmp_path_factory):
    """The workflow's rule graph (Snakemake's ``--rulegraph``): which rule's jobs read which rule's outputs."""
    import re

    root = copy_workflow(tmp_path_factory.mktemp("graph"))
    dot = run_snakemake(root, "--rulegraph", "--forceall", config=TINY | {"run": "graph"}).stdout
    names = dict(re.findall(r"^\s*(\d+)\[label = \"(\w+)\"", dot, re.M))
    return {(names[a], names[b]) for a, b in re.findall(r"^\s*(\d+) -> (\d+)", dot, re.M)}


@pytest.mark.parametrize("rule", ["simulate_mujoco", "check_engine", "optimise_gait", "sweep_chunk"])
def test_every_job_using_a_kernel_waits_for_the_compiled_table(rule_graph, rule):
    assert ("compile_kernels", rule) in rule_graph, sorted(rule_graph)
