"""Checks of Sec. 4.6 (the roller racer, Fig. 12), Sec. 5 (three links) and of the independent engine
standing in for WEBOTS (Figs. 7 and 11)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from paperrepro.catalogue.claims import check, rule_tolerance
from paperrepro.studies.engine_check import engine_claims
from paperrepro.studies.quantities import net_motion

from .evidence import Outcome
from .judging import ROLLER, direction, exact, zero

__all__ = ["distance"]


def distance(df: pd.DataFrame) -> float:
    n = net_motion(df)
    return math.hypot(n["x"], n["y"])


@check
def roller_y_gait_no_motion(ev):
    scale = distance(ev.sims["y_gait"])
    tol = rule_tolerance("no_motion") * scale
    dist = distance(ev.sims["roller_y_gait"])
    return Outcome(0.0, dist, dist <= tol, tol, f"penalty model; viscous robot's distance {scale:.3f} m.")


def roller_moving(df: pd.DataFrame) -> float:
    """End speed (m/s) of a roller simulation; above the ``integrator`` rule it never came to rest."""
    return float(np.hypot(df.dx.iloc[-1], df.dy.iloc[-1]))


def _meaningful(out: Outcome, *sims: pd.DataFrame) -> Outcome:
    """``out`` marked not meaningful when a roller end position it compares is that of a roller still moving."""
    speeds = [roller_moving(s) for s in sims]
    if max(speeds) > rule_tolerance("integrator"):
        out.meaningful = False
        out.causes = (ROLLER,)
        out.interpretation = (
            f"not meaningful: the roller racer is still moving at the end ({max(speeds):.3g} m/s), so its end "
            f"position is not a net motion of the gait. {out.interpretation}"
        )
    return out


@check
def roller_x_gait_larger(ev):
    r, v = distance(ev.sims["roller_x_gait"]), distance(ev.sims["x_gait"])
    out = exact("larger", f"{r:.4g} m vs {v:.4g} m", r > v, "net distance at the gait's end.", (ROLLER,))
    return _meaningful(out, ev.sims["roller_x_gait"])


@check
def three_link_verified(ev):
    t = ev.tables["three_link_summary"]
    holds = t.holds.astype(str).eq("True")
    bad = "; ".join(t.quantity[~holds]) or "none"
    return exact("verified", f"{int(holds.sum())} of {len(t)} checks hold", bool(holds.all()), f"failing: {bad}.")


def _engine(ev) -> dict:
    """The engine claims of :func:`paperrepro.studies.engine_check.engine_claims`, by id."""
    rows = engine_claims(ev.tables["engine_check"], tolerance=rule_tolerance("engine"))
    return {r["claim_id"]: r for r in rows}


def _engine_agrees(ev, gait: str) -> Outcome:
    r = _engine(ev)[f"engine_agrees_{gait}"]
    return Outcome(0.0, r["value"], r["status"] == "reproduced", r["tolerance"], r["description"] + " (m, rad).")


@check
def engine_agrees_y_gait(ev):
    return _engine_agrees(ev, "y_gait")


@check
def engine_agrees_x_gait(ev):
    return _engine_agrees(ev, "x_gait")


@check
def engine_converges(ev):
    r = _engine(ev)["engine_converges"]
    return exact(
        "shrinks with the step",
        f"smallest observed order {r['value']:.2f}",
        r["status"] == "reproduced",
        r["description"] + ".",
    )


@check
def webots_identical_motion(ev):
    by = _engine(ev)
    agree = [by[f"engine_agrees_{g}"] for g in ("y_gait", "x_gait")]
    worst = max(r["value"] for r in agree)
    return Outcome(
        "identical motion",
        worst,
        all(r["status"] == "reproduced" for r in agree),
        rule_tolerance("engine"),
        "max |MuJoCo - ours| of the final x, y, theta over both gaits (m, rad); MuJoCo in place of WEBOTS "
        "(not on the package index), with the paper's viscous pad forces.",
    )


@check
def roller_exact_y_gait_no_motion(ev):
    return zero("integrator", distance(ev.sims["roller_exact_y_gait"]), "exact no-slip model, net distance (m).")


@check
def roller_penalty_is_roller_racer_x(ev):
    ex, pe = ev.sims["roller_exact_x_gait"], ev.sims["roller_x_gait"]
    gap = math.hypot(ex.x.iloc[-1] - pe.x.iloc[-1], ex.y.iloc[-1] - pe.y.iloc[-1])
    return _meaningful(zero("model_gap", gap, "end-position gap, penalty vs exact model (m).", (ROLLER,)), ex, pe)


@check
def roller_x_gait_at_rest(ev):
    ex = ev.sims["roller_exact_x_gait"]
    speed = float(np.hypot(ex.dx.iloc[-1], ex.dy.iloc[-1]))
    return zero("integrator", speed, "exact model end speed (m/s).", (ROLLER,))


@check
def roller_zero_phase_shift(ev):
    return zero(
        "integrator",
        distance(ev.sims["roller_exact_y_gait"]),
        "net distance (m) of the exact no-slip roller racer after the cyclic y-gait, the paper's case (Fig. 12(a)).",
        (ROLLER,),
    )


@check
def roller_x_gait_similar(ev):
    n, v = net_motion(ev.sims["roller_exact_x_gait"]), net_motion(ev.sims["x_gait"])
    out = direction(
        n["x"],
        n["y"],
        f"net x, y (m) of the exact roller racer under Eq. 30 (the viscous robot: {v['x']:+.4f}, {v['y']:+.4f}).",
        (ROLLER,),
    )
    return _meaningful(out, ev.sims["roller_exact_x_gait"])


@check
def roller_penalty_no_slip(ev):
    t = ev.tables["roller_convergence"]
    y = t[t.gait == "y_gait"].assign(nu=lambda d: d.nu.astype(float)).sort_values("nu")
    gaps = y.final_distance.astype(float).to_numpy()
    paper_nu = np.isclose(y.nu, float(ev.paper["roller_penalty_no_slip"]))
    at = float(y.final_distance[paper_nu].iloc[0]) if paper_nu.any() else float("nan")  # nan: not judged at 1e4
    tol = rule_tolerance("model_gap")
    shrinks = bool(np.all(np.diff(gaps) < 0))
    return Outcome(
        0.0,
        at,
        bool(shrinks and at <= tol),
        tol,
        "end distance (m) of the penalty model from the exact no-slip roller racer (which ends within 1e-9 m of its "
        "start) after the y-gait: "
        + ", ".join(f"nu = {n:.0e}: {g:.2e}" for n, g in zip(y.nu, gaps))
        + ("; it shrinks as nu grows" if shrinks else "; it does not shrink as nu grows")
        + " (analyse/roller_convergence.csv).",
    )
