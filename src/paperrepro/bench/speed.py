"""Benchmarks: our engine against a careful and a naive per-point baseline, measured in one run.

Baselines
---------
careful (the fair one)
    The best per-point code a user would write without paperrepro
    (``benchmarks/careful_loop.py``, loaded from the project root): one
    hand-fused scalar right-hand side in body-frame coordinates on Python floats
    with ``math.sin/cos``, no arrays or lists built per call, generated once from
    sympy independently of our derivation; ``solve_ivp`` LSODA, ``rtol = 1e-8``,
    ``atol = 1e-10``, section by section between the gait's breakpoints; one
    parameter set at a time.
naive
    What a first attempt looks like: the Lagrangian of the full system in
    inertial coordinates ``(x, y, theta, phi)``, Euler-Lagrange equations, the
    three fiber accelerations from ``sympy.solve``, ``lambdify`` without common
    subexpression elimination, ``solve_ivp`` RK45 with ``rtol = 1e-8``, one
    parameter set at a time.

Ours: sweeps and single net motions are :func:`paperrepro.dynamics.batch.batch_net_motion`
with the numba kernels of :mod:`paperrepro.dynamics.kernels` (compiled before the timing,
like the baselines' generated code; the start-up is measured in its own row); one
trajectory is :func:`paperrepro.dynamics.simulation.simulate` (LSODA, every 0.01 s).

Loops over a sweep are timed on 16 points spread over the grid (its 4 corners and 12
random) and scaled linearly (stated in ``notes``).  ``accuracy`` is the largest deviation
of our net motion from the tight reference (the careful right-hand side with DOP853,
``rtol = 1e-11``) on those points; ``baseline_accuracy`` the same for the baseline.

The sweep's scaling with its size is :mod:`paperrepro.bench.scaling`; both tables are drawn by
:mod:`paperrepro.present.bench_plots`.
"""

from __future__ import annotations

import importlib.util
import os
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

from paperrepro.bench.cold_pairs import export_commit
from paperrepro.catalogue.experiments import PLAN_EXAMPLE
from paperrepro.dynamics import kernels
from paperrepro.dynamics.batch import batch_net_motion
from paperrepro.dynamics.simulation import simulate
from paperrepro.io import job_times
from paperrepro.model.naive import naive_model
from paperrepro.model.numeric import compile_model
from paperrepro.model.robot import Robot
from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot
from paperrepro.studies.planning import plan_motion
from paperrepro.studies.sweeps import batch_model, sweep_chunk, sweep_grid

__all__ = ["run_benchmarks", "planning_row", "target_notes", "BENCH_COLUMNS", "TARGETS"]

BENCH_COLUMNS = ["case", "ours_s", "baseline_s", "speedup", "n", "accuracy", "notes", "baseline_accuracy"]
TARGETS = {"x_gait sweep": 60.0, "y_gait sweep": 200.0, "x_gait single": 10.0}  # speedups vs the careful loop


def _naive_sim(f, gait, robot: Robot):
    M, J, L, mu, nu = robot.M[0], robot.J[0], robot.L[0], robot.mu[0], robot.nu[0]
    d1, d2 = robot.d

    def rhs(t, s):
        phi, dphi, ddphi = gait(np.array(t))
        ax, ay, at = f(*s, float(phi), float(dphi), float(ddphi), M, J, L, mu, nu, d1, d2)
        return [s[3], s[4], s[5], ax, ay, at]

    sol = solve_ivp(rhs, (0, gait.duration), np.zeros(6), method="RK45", rtol=1e-8, atol=1e-10)
    return sol.y[:3, -1]


def _timed(fn, *args, repeat: int = 1):
    best = np.inf
    val = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        val = fn(*args)
        best = min(best, time.perf_counter() - t0)
    return best, val


def _copy_workflow(src_root: Path, work: Path) -> None:
    """The files a reproduce needs (Snakefile, workflow/, config/, profiles/, the lock its environment is
    recorded against) copied into ``work``, as a fresh clone has them."""
    work.mkdir(parents=True)
    for name in ("Snakefile", "workflow", "config", "profiles", "requirements.lock"):
        src = src_root / name
        if src.exists():
            (shutil.copytree if src.is_dir() else shutil.copy)(src, work / name)


def _workflow_times(root: Path, baseline_ref: str | None = None) -> dict:
    """Cold reproduces and a no-op rerun of fresh copies of the workflow; peak RSS (MiB) of their jobs.

    ``fresh``: as on a fresh clone after install: a numba cache of its own, empty (every kernel is
    compiled, by ``compile_kernels``).  ``compiled``: a second copy of the workflow with that cache kept, i.e.
    every later reproduce on the machine.  ``noop``: the second copy run again.  With ``baseline_ref``
    (a commit of the repository at ``root``), ``baseline_fresh`` is the cold reproduce of that commit, timed
    in the same window: its tree is exported with ``git archive`` and its package put first on
    ``PYTHONPATH``, with a numba cache of its own.
    """
    tmp = Path(tempfile.mkdtemp(prefix="paperrepro-bench-"))
    try:
        cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "--quiet", "progress"]
        out = {}
        cases = [("fresh", root, "fresh"), ("compiled", root, "again"), ("noop", root, "again")]
        if baseline_ref:
            base = tmp / "baseline-src"
            export_commit(root, baseline_ref, base)
            cases.insert(0, ("baseline_fresh", base, "baseline"))
        for case, src_root, folder in cases:
            work = tmp / folder
            env = os.environ | {"NUMBA_CACHE_DIR": str(tmp / f"numba-cache-{src_root.name}")}
            if src_root != root:
                env["PYTHONPATH"] = os.pathsep.join([str(src_root / "src"), env.get("PYTHONPATH", "")])
            if not work.exists():
                _copy_workflow(src_root, work)
            t0 = time.perf_counter()
            subprocess.run(cmd, cwd=work, check=True, capture_output=True, env=env)
            out[case] = time.perf_counter() - t0
        # every job is a child of Snakemake's, so its benchmark file has its peak RSS (MB)
        bench_files = [*tmp.glob("fresh/logs/**/*.tsv"), *tmp.glob("again/logs/**/*.tsv")]
        peaks = job_times(bench_files)["max RSS (MB)"].tolist()
        out["peak"] = max(
            [p for p in peaks if p == p] + [resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024]
        )
        return out
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _careful_module(root: Path):
    """``benchmarks/careful_loop.py`` of the project (a script beside the package, not part of it)."""
    path = Path(root) / "benchmarks" / "careful_loop.py"
    spec = importlib.util.spec_from_file_location("paperrepro_careful_loop", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _row(case, ours, base, n, acc, notes, base_acc=float("nan")) -> dict:
    return {
        "case": case,
        "ours_s": ours,
        "baseline_s": base,
        "speedup": base / ours if ours > 0 else float("nan"),
        "n": n,
        "accuracy": acc,
        "notes": notes,
        "baseline_accuracy": base_acc,
    }


def _robots(cfg: dict, gait_name: str, mu, nu, d) -> dict:
    """Batch parameter dict of :func:`batch_net_motion` for identical links and the gait's pads."""
    link = lambda v: (np.atleast_1d(np.asarray(v, float)),) * 2  # noqa: E731  identical links
    pads = (-np.atleast_1d(d), np.atleast_1d(d)) if gait_name == "y_gait" else (np.atleast_1d(d),) * 2
    return {
        "M": link(cfg["mass"]),
        "J": link(cfg["inertia"]),
        "L": link(cfg["half_length"]),
        "mu": link(mu),
        "nu": link(nu),
        "d": pads,
    }


def _kernel_startup() -> tuple[float, float]:
    """Seconds for a new process to import numba and get the x-gait kernel: empty cache (compile), warm cache."""
    code = (
        "import time; t = time.perf_counter(); from paperrepro.dynamics import kernels; kernels.warm_up(); "
        "print(time.perf_counter() - t)"
    )
    with tempfile.TemporaryDirectory(prefix="paperrepro-numba-") as tmp:
        env = os.environ | {"NUMBA_CACHE_DIR": tmp}
        times = [
            float(
                subprocess.run(
                    [sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True
                ).stdout.split()[-1]
            )
            for _ in range(2)
        ]
    return times[0], times[1]


def _single_rows(der, cfg: dict, careful, naive, naive_derive: float) -> list[dict]:
    """One simulation per gait: ours vs naive (trajectory) and ours (net motion kernel) vs the careful loop."""
    rows = []
    rhs = careful.careful_rhs(cfg["mass"], cfg["inertia"], cfg["half_length"])
    bm = batch_model(der, cfg)
    for name, gait, robot in (
        ("y_gait", y_gait_from(cfg), y_gait_robot(cfg)),
        ("x_gait", x_gait_from(cfg), x_gait_robot(cfg)),
    ):
        t0 = time.perf_counter()
        engine = compile_model(der, robot)  # the pipeline's engine: specialised to the experiment's robot
        compile_s = time.perf_counter() - t0
        ours_s, df = _timed(simulate, engine, gait, robot, repeat=3)
        sections = careful.gait_sections(gait)
        pads = (robot.mu[0], robot.nu[0], robot.d[0], robot.d[1])
        ref = careful.reference_net_motion(rhs, sections, *pads)
        traj = df[["x", "y", "theta"]].iloc[-1].to_numpy()
        nv_s, nv = _timed(_naive_sim, naive, gait, robot)
        rows.append(
            _row(
                f"one {name} simulation",
                ours_s,
                nv_s,
                1,
                float(np.max(np.abs(traj - ref))),
                "ours: trajectory every 0.01 s (LSODA 1e-10, specialised RHS, compile "
                f"{compile_s:.2f} s not counted) vs naive (sympy.solve, lambdify no cse, RK45 rtol 1e-8; "
                f"its derivation {naive_derive:.1f} s not counted)",
                float(np.max(np.abs(nv - ref))),
            )
        )
        one = _robots(cfg, name, robot.mu[0], robot.nu[0], robot.d[1])
        args = (bm, gait, one, 1e-10, 1e-12, name == "y_gait", "kernel")
        batch_net_motion(*args)
        k_s, k = _timed(batch_net_motion, *args, repeat=5)
        c_s, c = _timed(careful.careful_net_motion, rhs, sections, *pads, repeat=5)
        rows.append(
            _row(
                f"one {name} net motion",
                k_s,
                c_s,
                1,
                float(np.max(np.abs(k[:, 0] - ref))),
                "ours: fixed-step kernel, one point (start-up row below) vs careful loop (fused body-frame "
                "RHS, LSODA 1e-8)",
                float(np.max(np.abs(c - ref))),
            )
        )
    return rows


def _sample(n: int, n_ratio: int, k: int, seed: int = 0) -> list[int]:
    """``k`` grid points: the 4 corners of the (d/L, nu/mu) grid and ``k - 4`` random ones."""
    corners = [0, n_ratio - 1, n - n_ratio, n - 1]
    rest = [i for i in np.random.default_rng(seed).permutation(n) if i not in corners]
    return corners + [int(i) for i in rest[: max(k - 4, 0)]]


def _sweep_rows(der, cfg: dict, careful, naive, naive_points: int, careful_points: int) -> list[dict]:
    """The sweep over the configured grid, one chunk: ours (kernel, adaptive) vs careful and naive loops."""
    rows = []
    grid_cfg = cfg | {"sweep_chunks": 1}
    grid = sweep_grid(grid_cfg)
    n = len(grid)
    rhs = careful.careful_rhs(cfg["mass"], cfg["inertia"], cfg["half_length"])
    sample = _sample(n, int(cfg["sweep_n_ratio"]), careful_points)
    batch_model(der, grid_cfg)  # compiled outside the timing, like the loops' generated code
    for name in ("y_gait", "x_gait"):
        sections = careful.gait_sections((y_gait_from if name == "y_gait" else x_gait_from)(cfg))
        sweep_chunk(der, grid_cfg, name, 0, method="kernel")  # warm
        ours_s, res = _timed(sweep_chunk, der, grid_cfg, name, 0, "kernel", repeat=3)
        ad_s, ad = _timed(sweep_chunk, der, grid_cfg, name, 0, "adaptive")
        pts = [(g.mu, g.nu, -g.d if name == "y_gait" else g.d, g.d) for g in grid.iloc[sample].itertuples()]
        refs = np.array([careful.reference_net_motion(rhs, sections, *p) for p in pts])
        t0 = time.perf_counter()
        loop = np.array([careful.careful_net_motion(rhs, sections, *p) for p in pts])
        careful_s = (time.perf_counter() - t0) / len(pts) * n
        t0 = time.perf_counter()
        for i in sample[:naive_points]:
            g = grid.iloc[i]
            _naive_sim(
                naive,
                (y_gait_from if name == "y_gait" else x_gait_from)(cfg),
                Robot.two_link(
                    M=cfg["mass"],
                    J=cfg["inertia"],
                    L=cfg["half_length"],
                    mu=g.mu,
                    nu=g.nu,
                    d1=-g.d if name == "y_gait" else g.d,
                    d2=g.d,
                ),
            )
        naive_s = (time.perf_counter() - t0) / naive_points * n
        err = lambda df, refs=refs: float(np.max(np.abs(df[["x", "y", "theta"]].to_numpy()[sample] - refs)))  # noqa: E731
        loop_err = float(np.max(np.abs(loop - refs)))
        case = f"{n}-point {name} sweep"
        rows.append(
            _row(
                case,
                ours_s,
                careful_s,
                n,
                err(res),
                f"vs careful loop, timed on {len(pts)} points "
                f"(4 corners + random) and scaled to {n}; ours: numba kernel, one chunk",
                loop_err,
            )
        )
        rows.append(
            _row(
                case,
                ours_s,
                naive_s,
                n,
                err(res),
                f"vs naive loop, timed on {naive_points} points (incl. corners) and scaled to {n}",
            )
        )
        rows.append(
            _row(
                f"{case} (adaptive numpy, no numba)",
                ad_s,
                careful_s,
                n,
                err(ad),
                "ours without numba: batched Dormand-Prince 5(4), sweep_rtol, vs careful loop",
                loop_err,
            )
        )
    return rows


def run_benchmarks(
    der,
    cfg: dict,
    root: str | Path,
    naive_points: int = 2,
    careful_points: int = 16,
    workflow: bool = True,
    baseline_ref: str | None = None,
) -> pd.DataFrame:
    """Measure every case of the benchmark table (see module docstring).

    Parameters
    ----------
    baseline_ref : str, optional
        A commit of the repository at ``root``: its cold reproduce is timed in the same window and
        becomes the ``baseline_s`` of the row "cold full reproduce" (e.g. the commit before a change
        of the workflow's plumbing).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`BENCH_COLUMNS`, one row per case and baseline.
    """
    careful = _careful_module(Path(root))
    cold, warm = _kernel_startup()
    kernels.warm_up()
    t0 = time.perf_counter()
    naive = naive_model()
    naive_derive = time.perf_counter() - t0
    rows = _single_rows(der, cfg, careful, naive, naive_derive)
    rows += _sweep_rows(der, cfg, careful, naive, naive_points, careful_points)
    rows.append(planning_row(der, cfg))
    nan = float("nan")
    rows.append(
        _row(
            "numba kernel start-up (new process)",
            warm,
            cold,
            1,
            nan,
            "ours_s: import numba and load the cached x-gait kernel (every sweep job pays it); baseline_s: "
            "the same with an empty cache (compile once per machine)",
        )
    )
    if workflow:
        wf = _workflow_times(Path(root), baseline_ref)
        rows.append(
            _row(
                "cold full reproduce",
                wf["fresh"],
                wf.get("baseline_fresh", nan),
                1,
                nan,
                "as from a fresh clone after install: fresh copy, empty numba cache (kernels compiled); every "
                "figure and the report; target <= 40 s"
                + (f"; baseline_s: commit {baseline_ref} timed the same way, just before" if baseline_ref else ""),
            )
        )
        rows.append(
            _row(
                "cold full reproduce, kernels compiled",
                wf["compiled"],
                nan,
                1,
                nan,
                "another fresh copy with the numba cache of the run before (every later reproduce on the machine)",
            )
        )
        rows.append(_row("no-op rerun", wf["noop"], nan, 1, nan, "target <= 2 s"))
        rows.append(
            _row(
                "peak memory (MiB)",
                wf["peak"],
                nan,
                1,
                nan,
                "max RSS of any workflow job (the value is MiB, not s); target <= 2048",
            )
        )
    rows.append(
        _row(
            "peak memory of the benchmark process (MiB)",
            resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
            nan,
            1,
            nan,
            "value is MiB",
        )
    )
    return pd.DataFrame(rows, columns=BENCH_COLUMNS)


def planning_row(der, cfg: dict) -> dict:
    """``paperrepro plan 0.5 0.5 pi/2`` in this process: the planning's wall time (target <= 20 s on 2 cores).

    The time counts the stroke primitives, the search and the refinement (numba kernel already compiled, as
    for the other rows); the LSODA verification is stated in ``notes``; ``accuracy`` is the largest error of
    the verified pose (m or rad).
    """
    robot = x_gait_robot(cfg)
    plan = plan_motion(compile_model(der, robot), robot, cfg, PLAN_EXAMPLE)
    return _row(
        "plan to (0.5 m, 0.5 m, pi/2)",
        plan.planning_s,
        float("nan"),
        1,
        max(plan.error),
        f"primitives, search and refinement; {plan.n_segments} segments, {plan.duration:g} s of input; "
        f"verification by LSODA {plan.verify_s:.2f} s more; target <= 20 s on 2 cores",
    )


def target_notes(table: pd.DataFrame) -> list[str]:
    """Closing notes: each speed target of :data:`TARGETS` against the careful loop, met or not, with the numbers."""
    out = []
    for key, want in TARGETS.items():
        gait, kind = key.split()
        pat = f"-point {gait} sweep" if kind == "sweep" else f"one {gait} net motion"
        rows = table[table.case.str.endswith(pat) & table.notes.str.contains("careful")]
        if rows.empty:
            continue
        r = rows.iloc[0]
        ok = r.speedup >= want and r.accuracy <= 1e-6
        out.append(
            f"{'met' if ok else 'NOT met'}: {r.case} {r.speedup:.0f}x the careful loop (target {want:.0f}x; "
            f"ours {r.ours_s:.4f} s vs {r.baseline_s:.3f} s), accuracy {r.accuracy:.1e} (target 1e-6)"
        )
    return out
