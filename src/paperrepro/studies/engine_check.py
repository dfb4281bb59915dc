"""Independent-engine check: our integration of Eq. (16) against MuJoCo's own dynamics.

For each gait the state of our simulation (LSODA on the derived equations) is compared with the MuJoCo
run (:mod:`paperrepro.dynamics.mujoco_engine`) at two RK4 steps.  The derivation is right if the
difference is small *and* shrinks with the step at about RK4's order 4 (MuJoCo's own error); a
mistake in the derivation would leave a difference that does not shrink.

Table columns (:func:`engine_check`)
------------------------------------
``gait``             experiment name (``y_gait``, ``x_gait``, ...)
``t``                time of the comparison (s): the gait's end unless given
``quantity``         ``x``, ``y`` (m), ``theta`` (rad), ``work``, ``dissipated`` (J)
``ours``             our simulation's value
``mujoco_coarse``    MuJoCo's value with step ``h_coarse``
``mujoco_fine``      MuJoCo's value with step ``h_fine``
``h_coarse``, ``h_fine``   the two RK4 steps (s)
``diff_coarse``, ``diff_fine``   ``mujoco - ours`` at each step
``order``            observed order ``log(|diff_coarse| / |diff_fine|) / log(h_coarse / h_fine)``; empty when
                     ``|diff_fine|`` is below ``floor`` (our own integration's tolerance, where the
                     difference no longer measures MuJoCo's error)
``runtime_coarse_s``, ``runtime_fine_s``   wall time of each MuJoCo run (s)
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .. import setup
from ..dynamics.mujoco_engine import EngineSettings, simulate_mujoco
from ..dynamics.simulation import Integrator, simulate_specialised

__all__ = [
    "QUANTITIES",
    "COLUMNS",
    "STEPS",
    "TOLERANCE",
    "FLOOR",
    "REFERENCE_RTOL",
    "cases_from",
    "our_runs",
    "mujoco_runs",
    "engine_check",
    "engine_claims",
    "check_engine",
]

QUANTITIES = ("x", "y", "theta", "work", "dissipated")
STEPS = (2e-3, 1e-3)
"""RK4 steps (s) of the two MuJoCo runs per gait."""
TOLERANCE = 1e-6
"""Agreement tolerance (m, rad) on the fine-step final x, y, theta: 2.5e-6 of the gaits' ~0.4 m net motion;
the measured differences are ~1e-9 (x-gait) and below (y-gait), so a real derivation error of that size
would show."""
FLOOR = 1e-11
"""Differences below this do not measure MuJoCo's error (they are at the reference's own error): no order."""
REFERENCE_RTOL = 1e-12
"""LSODA tolerance of our reference runs (:func:`our_runs`).  At the pipeline's rtol = 1e-10 our y-gait's final
y is 1.05e-10 off the converged value, which is larger than MuJoCo's own error at h = 1e-3 s, so the
observed order would measure our integrator instead of MuJoCo's."""
COLUMNS = [
    "gait",
    "t",
    "quantity",
    "ours",
    "mujoco_coarse",
    "mujoco_fine",
    "h_coarse",
    "h_fine",
    "diff_coarse",
    "diff_fine",
    "order",
    "runtime_coarse_s",
    "runtime_fine_s",
]


def cases_from(cfg: dict) -> dict:
    """The checked gaits from the run's configuration: ``{"y_gait": (robot, gait), "x_gait": (robot, gait)}``.

    Same robots and inputs as the experiments ``y_gait`` (pads ``d1 = -d, d2 = d``, Eq. 27) and ``x_gait``
    (pads ``d1 = d2 = d``, Eq. 30), built by :mod:`paperrepro.setup`.
    """
    return {
        "y_gait": (setup.y_gait_robot(cfg), setup.y_gait_from(cfg)),
        "x_gait": (setup.x_gait_robot(cfg), setup.x_gait_from(cfg)),
    }


def our_runs(der, cases: dict, dt: float = 0.01, rtol: float = REFERENCE_RTOL) -> dict:
    """Our integration of Eq. (16) for every case, at the reference tolerance (``atol = rtol / 100``).

    Parameters
    ----------
    der : UPMDerivation
        The derivation (two or three links, matching the cases' robots).
    cases : dict
        ``gait name -> (robot, inputs)``.

    Returns
    -------
    dict
        ``gait name -> simulation table`` (:func:`paperrepro.dynamics.simulation.simulate`).
    """
    integ = Integrator(rtol=rtol, atol=rtol / 100)
    return {
        name: simulate_specialised(der, inputs, robot, name=name, dt=dt, integrator=integ)
        for name, (robot, inputs) in cases.items()
    }


def mujoco_runs(
    cases: dict,
    steps=STEPS,
    dt: float = 0.01,
    t_end: dict | None = None,
    settings: EngineSettings | None = None,
    samples: str = "all",
) -> dict:
    """MuJoCo runs of every case at each step.

    Parameters
    ----------
    cases : dict
        ``gait name -> (robot, inputs)`` (inputs: a Gait or a list of Gaits).
    steps : sequence of float
        RK4 steps ``h`` (s), coarse first.
    dt : float
        Sampling interval (s).
    t_end : dict, optional
        ``gait name -> end time`` (s) for runs shorter than the gait.
    settings : EngineSettings, optional
        Gains and formulation (its ``h`` is replaced by each step); default :class:`EngineSettings`.
    samples : str
        ``"all"`` rows every ``dt``, or ``"ends"``: ``t = 0`` and the end only (:func:`simulate_mujoco`).

    Returns
    -------
    dict
        ``gait name -> {h: DataFrame}`` (tables of :func:`simulate_mujoco`).
    """
    t_end = t_end or {}
    settings = settings or EngineSettings()
    out = {}
    for name, (robot, inputs) in cases.items():
        out[name] = {}
        for h in steps:
            st = EngineSettings(h=h, kp=settings.kp, kd=settings.kd, formulation=settings.formulation)
            out[name][h] = simulate_mujoco(
                robot, inputs, t_end=t_end.get(name), dt=dt, name=f"mujoco_{name}", settings=st, samples=samples
            )
    return out


def _row_at(df: pd.DataFrame, t: float) -> pd.Series:
    i = int(np.argmin(np.abs(df.t.to_numpy() - t)))
    if abs(df.t.iloc[i] - t) > 1e-6:
        raise ValueError(f"no sample at t = {t} s (nearest {df.t.iloc[i]} s)")
    return df.iloc[i]


def engine_check(ours: dict, runs: dict, times: dict | None = None, floor: float = FLOOR) -> pd.DataFrame:
    """Compare our simulations with the MuJoCo runs at two steps (columns: module notes).

    Parameters
    ----------
    ours : dict
        ``gait name -> our simulation table`` (columns ``t, x, y, theta, work, dissipated``).
    runs : dict
        ``gait name -> {h: MuJoCo table}`` with exactly two steps (:func:`mujoco_runs`).
    times : dict, optional
        ``gait name -> comparison time`` (s); default each MuJoCo run's last sample.
    floor : float
        Differences below it get no order.
    """
    times = times or {}
    rows = []
    for name, by_h in runs.items():
        if len(by_h) != 2:
            raise ValueError(f"{name}: need MuJoCo runs at exactly two steps, got {sorted(by_h)}")
        h_c, h_f = sorted(by_h, reverse=True)
        t = float(times.get(name, by_h[h_f].t.iloc[-1]))
        ref, coarse, fine = (_row_at(df, t) for df in (ours[name], by_h[h_c], by_h[h_f]))
        for q in QUANTITIES:
            dc, df_ = coarse[q] - ref[q], fine[q] - ref[q]
            order = np.log(abs(dc) / abs(df_)) / np.log(h_c / h_f) if abs(df_) > floor else np.nan
            rows.append(
                dict(
                    gait=name,
                    t=t,
                    quantity=q,
                    ours=ref[q],
                    mujoco_coarse=coarse[q],
                    mujoco_fine=fine[q],
                    h_coarse=h_c,
                    h_fine=h_f,
                    diff_coarse=dc,
                    diff_fine=df_,
                    order=order,
                    runtime_coarse_s=by_h[h_c].attrs.get("runtime_s", np.nan),
                    runtime_fine_s=by_h[h_f].attrs.get("runtime_s", np.nan),
                )
            )
    return pd.DataFrame(rows, columns=COLUMNS)


def engine_claims(table: pd.DataFrame, tolerance: float = TOLERANCE, gaits=("y_gait", "x_gait")) -> list[dict]:
    """Finding claims: the engine agrees with the derivation within ``tolerance``, and converges.

    Returns
    -------
    list of dict
        Keys ``claim_id, description, value, tolerance, status`` (``reproduced`` / ``not_reproduced``).
        ``engine_agrees_<gait>``: value = max over ``x, y, theta`` of ``|diff_fine|`` (m, rad).
        ``engine_converges``: value = the smallest observed order over the gaits' ``x, y, theta`` rows that
        have one; reproduced when every difference shrinks with the step (order > 0).
    """
    pose = table[table.quantity.isin(("x", "y", "theta"))]
    claims = []
    for gait in gaits:
        rows = pose[pose.gait == gait]
        if rows.empty:
            continue
        worst = float(rows.diff_fine.abs().max())
        h = float(rows.h_fine.iloc[0])
        claims.append(
            dict(
                claim_id=f"engine_agrees_{gait}",
                description=f"MuJoCo (RK4, h = {h:g} s) and our integration of the derived equations end the {gait} "
                f"in the same state: max |difference| of x, y, theta at t = {rows.t.iloc[0]:g} s",
                value=worst,
                tolerance=tolerance,
                status="reproduced" if worst <= tolerance else "not_reproduced",
            )
        )
    rows = pose[pose.gait.isin(gaits)]
    orders = rows.order.dropna()
    shrinks = bool((rows.diff_fine.abs() <= rows.diff_coarse.abs() + FLOOR).all())
    if not rows.empty:
        claims.append(
            dict(
                claim_id="engine_converges",
                description="the engine-derivation difference shrinks with MuJoCo's step (smallest observed order; "
                "RK4 is order 4)",
                value=float(orders.min()) if len(orders) else np.nan,
                tolerance=0.0,
                status="reproduced" if shrinks else "not_reproduced",
            )
        )
    return claims


def check_engine(der, cfg: dict, fine: dict) -> pd.DataFrame:
    """The pipeline's engine check: our reference runs vs MuJoCo at ``2 mujoco_step`` and ``mujoco_step``.

    Parameters
    ----------
    der : UPMDerivation
        The two-link derivation (Eq. 16).
    cfg : dict
        Validated configuration (robot, input, ``dt``, ``mujoco_step``).
    fine : dict
        ``gait name -> MuJoCo table of one cycle at step mujoco_step`` (the simulated ``mujoco_<gait>.csv``,
        not rerun here).

    Returns
    -------
    pandas.DataFrame
        :func:`engine_check` of our runs (LSODA, :data:`REFERENCE_RTOL`) against a fresh one-cycle MuJoCo run at
        ``2 mujoco_step`` (coarse; its end state only is recorded) and the given tables (fine).
    """
    cases = {name: case for name, case in cases_from(cfg).items() if name in fine}
    h = float(cfg["mujoco_step"])
    ours = our_runs(der, cases, dt=cfg["dt"])
    coarse = mujoco_runs(cases, steps=(2 * h,), dt=cfg["dt"], samples="ends")  # only the end is compared
    runs = {name: {2 * h: coarse[name][2 * h], h: fine[name]} for name in cases}
    return engine_check(ours, runs)
