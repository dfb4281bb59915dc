"""Job start-up cost: the modules a workflow script imports do not pull heavy packages it never uses .

Every Snakemake job is a fresh Python process, so an unused import is paid by every job of its rule
(sympy ~0.4 s CPU, numba ~0.3 s, scipy.integrate ~0.5 s, pandas ~0.4 s).  Each case imports what one
script imports, in a clean interpreter, and checks which heavy packages got loaded.
"""

import json
import subprocess
import sys

import pytest

CASES = {
    # simulate_<batch> / simulate_mujoco: sympy and scipy come with the derivation and the solver,
    # numba with the first MuJoCo model
    "paperrepro.studies.experiments": ("sympy", "scipy", "numba", "mujoco"),
    # engine-frame figures use the MJCF builder only
    "paperrepro.dynamics.mujoco_engine": ("numba", "mujoco", "sympy"),
    # the engine-frame renderer's own process (python -m ...mujoco_engine.frames): numpy and mujoco only
    "paperrepro.dynamics.mujoco_engine.frames": ("pandas", "numba", "matplotlib", "sympy", "scipy"),
    # check_symmetry reads simulation tables only
    "paperrepro.studies.symmetry": ("sympy", "scipy"),
    # plot jobs: the derivation is loaded by the few figures that need it
    "paperrepro.present.figures": ("sympy", "scipy", "numba"),
    "paperrepro.studies.quantities": ("sympy",),
    # record_config writes YAML only
    "paperrepro.io": ("pandas", "numpy"),
    # derive_equations: sympy, and the erratum's printed expressions without its pandas table
    "paperrepro.model.codegen": ("pandas", "scipy", "numba"),
    # build_report reads the typeset MathML and the claims' headline (paper run: no figure drawn)
    "paperrepro.present.report": ("sympy", "matplotlib", "scipy", "numba"),
    "paperrepro.studies.claims": ("sympy", "matplotlib", "numba"),
}


def _loaded(module: str, packages) -> list:
    code = f"import json, sys, {module}; print(json.dumps([p for p in {list(packages)!r} if p in sys.modules]))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


@pytest.mark.parametrize("module", sorted(CASES))
def test_no_heavy_import(module):
    assert _loaded(module, CASES[module]) == []


def test_check_detects_an_import():
    # the check itself can fail: the derivation does import sympy
    assert _loaded("paperrepro.model.derivation", ("sympy",)) == ["sympy"]


def test_figure_three_link_robot_is_the_setup_one():
    from paperrepro import setup
    from paperrepro.studies import three_link

    assert three_link.three_link_robot is setup.three_link_robot
