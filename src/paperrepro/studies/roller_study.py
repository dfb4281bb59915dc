"""The roller-racer comparison of Sec. 4.6 (Fig. 12): penalty model against the exact
no-slip model, and the penalty model's convergence in ``nu``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from paperrepro.dynamics.roller import (
    EXACT,
    agreement_time,
    exact_ends,
    exact_roller,
    simulate_exact,
    trajectory_distance,
)
from paperrepro.dynamics.simulation import STIFF, simulate_specialised
from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot


def convergence_study(
    der, gaits_: dict, robots: dict, nus=(1e2, 1e3, 1e4, 1e5), dt: float = 0.01, known: dict | None = None
):
    """Penalty model vs exact model for growing ``nu``.

    Parameters
    ----------
    der : UPMDerivation
    gaits_ : dict
        gait name -> Gait.
    robots : dict
        gait name -> Robot (its ``nu`` and ``mu`` are replaced).
    nus : sequence of float
        Penalty coefficients.
    known : dict, optional
        Runs already simulated with exactly these settings, reused instead of
        integrated again: ``(gait, "exact")`` and ``(gait, nu)`` -> DataFrame.

    Returns
    -------
    summary : pandas.DataFrame
        One row per gait and ``nu``: final distance, max distance, time of
        agreement to 1e-2, end speed.
    curves : pandas.DataFrame
        ``t``, then one column ``{gait}_nu{nu:g}`` of the distance per run.
    """
    exact = exact_roller(der)
    rows, curves = [], {}
    for gname, gait in gaits_.items():
        ex = known.get((gname, "exact")) if known else None
        if ex is None:
            ex = simulate_exact(exact, gait, robots[gname].replace(mu=0.0), name=f"roller_exact_{gname}", dt=dt)
        curves["t"] = ex.t.to_numpy() if "t" not in curves or len(ex) > len(curves["t"]) else curves["t"]
        for nu in nus:
            robot = robots[gname].replace(mu=0.0, nu=nu)
            pen = known.get((gname, nu)) if known else None
            if pen is None:
                pen = simulate_specialised(der, gait, robot, name=f"roller_{gname}_nu{nu:g}", dt=dt, integrator=STIFF)
            dist = trajectory_distance(pen, ex)
            curves[f"{gname}_nu{nu:g}"] = dist
            rows.append(
                {
                    "gait": gname,
                    "nu": nu,
                    "final_distance": float(dist[-1]),
                    "max_distance": float(dist.max()),
                    "agree_1e-2_until_s": agreement_time(ex.t.to_numpy(), dist),
                    "duration_s": float(ex.t.iloc[-1]),
                    "penalty_end_speed": float(np.hypot(pen.dx.iloc[-1], pen.dy.iloc[-1])),
                    "exact_end_speed": float(np.hypot(ex.dx.iloc[-1], ex.dy.iloc[-1])),
                }
            )
    n = max(len(v) for k, v in curves.items())
    curves = {k: np.pad(np.asarray(v, float), (0, n - len(v)), constant_values=np.nan) for k, v in curves.items()}
    return pd.DataFrame(rows), pd.DataFrame(curves)


def roller_study(der, cfg: dict, nus=(1e2, 1e3, 1e4, 1e5), baseline: dict | None = None):
    """Sec. 4.6 study: convergence in ``nu``, rest at the end, sensitivity of the end position.

    Parameters
    ----------
    der : UPMDerivation
    cfg : dict
        Validated configuration (robot, gait and roller keys).
    nus : sequence of float
        Penalty coefficients of the convergence study.
    baseline : dict, optional
        The experiments ``roller_{y,x}_gait`` and ``roller_exact_{y,x}_gait``
        (DataFrames) when already simulated: they are the study's baselines,
        reused rather than integrated again.

    Returns
    -------
    summary, convergence, curves : pandas.DataFrame
        ``summary``: one row per model variant and gait with the end position,
        end speed, whether it is at rest (speed < 1e-6 m/s) and the change of the
        end position against the baseline; ``convergence`` and ``curves`` from
        :func:`convergence_study`.
    """
    gaits_ = {"y_gait": y_gait_from(cfg), "x_gait": x_gait_from(cfg)}
    roller = dict(mu=cfg["roller_mu"], nu=cfg["roller_nu"])
    robots = {"y_gait": y_gait_robot(cfg, **roller), "x_gait": x_gait_robot(cfg, **roller)}
    perturbed = {
        "y_gait": y_gait_from(cfg | {"slope": cfg["slope"] * 1.01}),
        "x_gait": x_gait_from(cfg | {"slope": cfg["slope"] * 1.01}),
    }
    baseline = baseline or {}
    rows = []
    for g in gaits_:
        variants = _variants(der, cfg, g, gaits_[g], perturbed[g], robots[g], baseline)
        rows += _end_rows(g, variants, f"penalty nu={cfg['roller_nu']:g}")
    known = {}
    for g in gaits_:
        if f"roller_exact_{g}" in baseline:
            known[(g, "exact")] = baseline[f"roller_exact_{g}"]
        if f"roller_{g}" in baseline and cfg["roller_mu"] == 0.0:
            known[(g, float(cfg["roller_nu"]))] = baseline[f"roller_{g}"]
    conv, curves = convergence_study(der, gaits_, robots, nus=nus, dt=cfg["dt"], known=known)
    return pd.DataFrame(rows), conv, curves


def _variants(der, cfg: dict, g: str, gait, perturbed, robot, baseline: dict) -> dict:
    """Model variants of one gait: label -> callable returning its simulation (the baselines reused)."""
    dt, exact = cfg["dt"], exact_roller(der)
    pen, free = robot.replace(mu=cfg["roller_mu"], nu=cfg["roller_nu"]), robot.replace(mu=0.0)
    label = f"penalty nu={cfg['roller_nu']:g}"

    def penalty(gt, integrator=STIFF):
        return simulate_specialised(der, gt, pen, dt=dt, integrator=integrator, name=f"roller_{g}")

    def wheels(gt, **kw):  # only the end row is read (_end_rows): the same integration, not sampled
        return exact_ends(exact, gt, free, dt=dt, name=f"roller_exact_{g}", **kw)

    def reuse(name, run):
        return baseline[name] if name in baseline else run()

    return {
        label: lambda: reuse(f"roller_{g}", lambda: penalty(gait)),
        f"{label}, tolerances /10": lambda: penalty(gait, STIFF.tightened()),
        f"{label}, s +1%": lambda: penalty(perturbed),
        "exact": lambda: reuse(f"roller_exact_{g}", lambda: wheels(gait)),
        "exact, tolerances /10": lambda: wheels(gait, integrator=EXACT.tightened()),
        "exact, s +1%": lambda: wheels(perturbed),
    }


def _end_rows(g: str, variants: dict, penalty_label: str) -> list[dict]:
    """End position, speed, rest and shift from the baseline of each variant of gait ``g``."""
    base, rows = {}, []
    for label, fn in variants.items():
        end = fn().iloc[-1]
        speed = float(np.hypot(end.dx, end.dy) + abs(end.dtheta))
        kind = "exact" if label.startswith("exact") else "penalty"
        if label in ("exact", penalty_label):
            base[kind] = end
        ref = base[kind]
        rows.append(
            {
                "gait": g,
                "model": label,
                "x_end": float(end.x),
                "y_end": float(end.y),
                "theta_end": float(end.theta),
                "end_speed": speed,
                "at_rest": bool(speed < 1e-6),
                "shift_from_baseline": float(np.hypot(end.x - ref.x, end.y - ref.y)),
            }
        )
    return rows
