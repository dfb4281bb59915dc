"""Benchmarks: our engine against a naive and a fair per-point baseline, measured in one run.

Baselines
---------
naive
    What a first attempt looks like: the Lagrangian of the full system in
    inertial coordinates ``(x, y, theta, phi)``, Euler-Lagrange equations, the
    three fiber accelerations from ``sympy.solve``, ``lambdify`` without common
    subexpression elimination, ``solve_ivp`` RK45 with ``rtol = 1e-8``, one
    parameter set at a time.
fair
    The best per-point code a careful user would write: our cse'd generated
    right-hand side on Python floats with the parameters as arguments (so one
    compile serves a whole sweep), ``solve_ivp`` LSODA (``rtol = 1e-10``,
    ``atol = 1e-12``), one parameter set at a time.

Ours: one simulation is :func:`paperrepro.dynamics.simulation.simulate` with the model
specialised to the robot (as every pipeline job does), ODEPACK's LSODA
through ``odeint``, only the active gait step evaluated; sweeps are the
batched integrator of :mod:`paperrepro.dynamics.batch`.

Loops over 1024 points are timed on a subset and scaled linearly (stated in
``notes``). Accuracy is the largest deviation of the net motion from our
reference integrator.
"""

from __future__ import annotations

import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from paperrepro.model.naive import naive_model
from paperrepro.model.robot import Robot

BENCH_COLUMNS = ["case", "ours_s", "baseline_s", "speedup", "n", "accuracy", "notes"]


def _naive_sim(f, gait, robot: Robot):
    M, J, L, mu, nu = robot.M[0], robot.J[0], robot.L[0], robot.mu[0], robot.nu[0]
    d1, d2 = robot.d

    def rhs(t, s):
        phi, dphi, ddphi = gait(np.array(t))
        ax, ay, at = f(*s, float(phi), float(dphi), float(ddphi), M, J, L, mu, nu, d1, d2)
        return [s[3], s[4], s[5], ax, ay, at]

    sol = solve_ivp(rhs, (0, gait.duration), np.zeros(6), method="RK45", rtol=1e-8, atol=1e-10)
    return sol.y[:3, -1]


def _fair_sim(model, gait, robot: Robot):
    params = robot.values()

    def rhs(t, s):
        p, dp, ddp = gait.at(t)
        return model._rhs(s.tolist(), [p], [dp], [ddp], params)

    out = np.zeros(8)
    for t0, t1 in zip(gait.breaks[:-1], gait.breaks[1:]):
        sol = solve_ivp(rhs, (t0, t1), out, method="LSODA", rtol=1e-10, atol=1e-12)
        out = sol.y[:, -1]
    return out[:3]


def _timed(fn, *args, repeat: int = 1):
    best = np.inf
    val = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        val = fn(*args)
        best = min(best, time.perf_counter() - t0)
    return best, val


def _workflow_times(root: Path) -> tuple[float, float, float]:
    """Cold reproduce and no-op rerun of a fresh copy of the workflow; peak RSS (MiB) of its jobs."""
    tmp = Path(tempfile.mkdtemp(prefix="paperrepro-bench-"))
    try:
        for name in ("Snakefile", "workflow", "config", "profiles"):
            src = root / name
            (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp / name)
        cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "--quiet", "progress"]
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=tmp, check=True, capture_output=True)
        cold = time.perf_counter() - t0
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=tmp, check=True, capture_output=True)
        noop = time.perf_counter() - t0
        peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
        return cold, noop, peak
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def run_benchmarks(
    der, cfg: dict, root: str | Path, naive_points: int = 2, fair_points: int = 16, workflow: bool = True
) -> pd.DataFrame:
    """Measure every case of the benchmark table (see module docstring).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`BENCH_COLUMNS`, one row per case and baseline.
    """
    from paperrepro.dynamics.simulation import simulate
    from paperrepro.model.numeric import compile_model
    from paperrepro.setup import robot_from, x_gait_from, x_gait_robot, y_gait_from, y_gait_robot
    from paperrepro.studies.sweeps import batch_model, sweep_chunk, sweep_grid

    rows = []
    model = compile_model(der)
    t0 = time.perf_counter()
    naive = naive_model()
    naive_derive = time.perf_counter() - t0
    for name, gait, robot in (
        ("y_gait", y_gait_from(cfg), y_gait_robot(cfg)),
        ("x_gait", x_gait_from(cfg), x_gait_robot(cfg)),
    ):
        t0 = time.perf_counter()
        engine = compile_model(der, robot)  # the pipeline's engine: specialised to the experiment's robot
        compile_s = time.perf_counter() - t0
        ours_s, df = _timed(simulate, engine, gait, robot, repeat=3)
        ref = df[["x", "y", "theta"]].iloc[-1].to_numpy()
        nv_s, nv = _timed(_naive_sim, naive, gait, robot)
        fr_s, fr = _timed(_fair_sim, model, gait, robot, repeat=2)
        rows.append(
            {
                "case": f"one {name} simulation",
                "ours_s": ours_s,
                "baseline_s": nv_s,
                "speedup": nv_s / ours_s,
                "n": 1,
                "accuracy": float(np.max(np.abs(nv - ref))),
                "notes": f"vs naive (sympy.solve, lambdify no cse, RK45 rtol 1e-8; its derivation {naive_derive:.1f} s not counted)",
            }
        )
        rows.append(
            {
                "case": f"one {name} simulation",
                "ours_s": ours_s,
                "baseline_s": fr_s,
                "speedup": fr_s / ours_s,
                "n": 1,
                "accuracy": float(np.max(np.abs(fr - ref))),
                "notes": "vs fair (cse'd generated RHS on floats with the parameters as arguments, solve_ivp "
                f"LSODA rtol 1e-10); ours specialises the RHS to the robot (compile {compile_s:.2f} s, "
                "not counted, like the fair RHS's)",
            }
        )
    grid_cfg = cfg | {"sweep_chunks": 1}
    grid = sweep_grid(grid_cfg)
    n = len(grid)
    rng = np.random.default_rng(0)
    for name in ("y_gait", "x_gait"):
        gait = y_gait_from(cfg) if name == "y_gait" else x_gait_from(cfg)
        batch_model(der, grid_cfg)  # compile outside the timing (sweep_chunk reuses it), like the per-point model
        ours_s, res = _timed(sweep_chunk, der, grid_cfg, name, 0)
        corners = [0, int(cfg["sweep_n_ratio"]) - 1, n - int(cfg["sweep_n_ratio"]), n - 1]
        sample = list(dict.fromkeys(corners + list(rng.choice(n, size=max(fair_points - 4, 0), replace=False))))
        errs = []

        def robot_of(i, name=name):
            g = grid.iloc[i]
            d1 = -g.d if name == "y_gait" else g.d
            return robot_from(cfg, (d1, g.d), mu=g.mu, nu=g.nu)

        t0 = time.perf_counter()
        for i in sample:
            fr = _fair_sim(model, gait, robot_of(i))
            errs.append(np.max(np.abs(fr - res[["x", "y", "theta"]].iloc[i].to_numpy())))
        fair_s = (time.perf_counter() - t0) / len(sample) * n
        t0 = time.perf_counter()
        for i in sample[:naive_points]:
            _naive_sim(naive, gait, robot_of(i))
        naive_s = (time.perf_counter() - t0) / naive_points * n
        rows.append(
            {
                "case": f"{n}-point {name} sweep",
                "ours_s": ours_s,
                "baseline_s": naive_s,
                "speedup": naive_s / ours_s,
                "n": n,
                "accuracy": float("nan"),
                "notes": f"vs naive loop, timed on {naive_points} points (incl. corners) and scaled to {n}",
            }
        )
        rows.append(
            {
                "case": f"{n}-point {name} sweep",
                "ours_s": ours_s,
                "baseline_s": fair_s,
                "speedup": fair_s / ours_s,
                "n": n,
                "accuracy": float(max(errs)),
                "notes": f"vs fair loop, timed on {len(sample)} points (4 corners + random) and scaled; "
                "accuracy = max |net motion - fair loop| on those points",
            }
        )
    if workflow:
        cold, noop, peak = _workflow_times(Path(root))
        rows.append(
            {
                "case": "cold full reproduce",
                "ours_s": cold,
                "baseline_s": float("nan"),
                "speedup": float("nan"),
                "n": 1,
                "accuracy": float("nan"),
                "notes": "fresh copy, after install, every figure and the report; target <= 60 s",
            }
        )
        rows.append(
            {
                "case": "no-op rerun",
                "ours_s": noop,
                "baseline_s": float("nan"),
                "speedup": float("nan"),
                "n": 1,
                "accuracy": float("nan"),
                "notes": "target <= 5 s",
            }
        )
        rows.append(
            {
                "case": "peak memory (MiB)",
                "ours_s": peak,
                "baseline_s": float("nan"),
                "speedup": float("nan"),
                "n": 1,
                "accuracy": float("nan"),
                "notes": "max RSS of any workflow job (the value is MiB, not s); target <= 2048",
            }
        )
    rows.append(
        {
            "case": "peak memory of the benchmark process (MiB)",
            "ours_s": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
            "baseline_s": float("nan"),
            "speedup": float("nan"),
            "n": 1,
            "accuracy": float("nan"),
            "notes": "value is MiB",
        }
    )
    return pd.DataFrame(rows, columns=BENCH_COLUMNS)
