"""Compile the package's numba kernels once, before the jobs that use them.

numba compiles a kernel on its first call and writes it to its cache (``cache=True``; beside
the sources in ``__pycache__``, or under ``NUMBA_CACHE_DIR``); every later process loads it in a
fraction of a second.  On a fresh clone the cache is empty, and without this step the jobs that
use the same kernels (the two MuJoCo runs and the engine check, the two optimisations, the
x-gait sweep chunks) would each compile them at the same time: 3-4 s of CPU per job, the same
work two or three times over.  Rule ``compile_kernels`` runs this first; those jobs wait for its
table and load the kernels.  With a warm cache it only loads them (well under a second).

Nothing depends on the table's numbers: a job whose kernel is not in the cache (a cleared cache,
another ``NUMBA_CACHE_DIR``) compiles it itself, on first call (numba's own behaviour).
"""

from __future__ import annotations

import time

import pandas as pd

from paperrepro.config import paper_defaults
from paperrepro.dynamics import kernels
from paperrepro.dynamics.mujoco_engine import simulate_mujoco
from paperrepro.studies.experiments import build_experiment, experiment_params

__all__ = ["compile_kernels", "KERNEL_COLUMNS"]

KERNEL_COLUMNS = ["kernel", "used_by", "cpu_s", "wall_s"]


def _mujoco_control() -> None:
    """Two samples of the MuJoCo y-gait at the paper's values: compiles the kernels its control callback calls.

    The schema's defaults are the paper's values and valid by construction (tests/test_config.py checks
    them), so they are not checked again here: that would import jsonschema (~0.15 s CPU) on the
    critical path only to compile kernels whose types do not depend on the values.
    """
    p = experiment_params("mujoco_y_gait", paper_defaults())
    robot, gait, settings = build_experiment("mujoco_y_gait", p)
    simulate_mujoco(robot, gait, t_end=2 * p["dt"], dt=p["dt"], name="compile_kernels", settings=settings)


def compile_kernels() -> pd.DataFrame:
    """Compile (or load from numba's cache) every numba kernel of the package, one after another.

    Returns
    -------
    pandas.DataFrame
        One row per kernel group, columns :data:`KERNEL_COLUMNS`: ``cpu_s`` and ``wall_s`` (s) of
        compiling or loading it in this process.  Empty without numba (the package then runs its
        pure-Python paths).
    """
    try:
        import numba  # noqa: F401
    except ImportError:
        return pd.DataFrame(columns=KERNEL_COLUMNS)
    groups = (
        ("x-gait sweep (fixed-step DOP853)", "sweep_chunk", kernels.warm_up),
        ("x-gait final state and energy", "optimise_gait", kernels.warm_up_final_state),
        ("MuJoCo control callback's kernels", "simulate_mujoco, check_engine", _mujoco_control),
    )
    rows = []
    for name, users, build in groups:
        cpu, wall = time.process_time(), time.perf_counter()
        build()
        rows.append(
            {"kernel": name, "used_by": users, "cpu_s": time.process_time() - cpu, "wall_s": time.perf_counter() - wall}
        )
    return pd.DataFrame(rows, columns=KERNEL_COLUMNS)
