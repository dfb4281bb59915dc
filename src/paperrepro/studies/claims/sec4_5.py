"""Checks of Sec. 4.5, locomotion along x: the drift terms and time constants (Sec. 4.5.2, Fig. 8), the gait
of Eq. 30 and the cancellations of Sec. 4.5.4 (Figs. 9-11), judged at rest."""

from __future__ import annotations

import numpy as np

from paperrepro.catalogue.claims import check, printed_tolerance, rule_tolerance
from paperrepro.model.robot import FIBER
from paperrepro.setup import x_gait_from
from paperrepro.studies.quantities import locked_rest_ratios, locked_sections, net_motion

from .evidence import Outcome, printed_drift
from .judging import DISTANCES, LABELS, LOCK, design, direction, exact, printed, reading, zero_at_rest

__all__ = ["runs"]


@check
def drift_time_constants(ev):
    paper, avg = printed_drift(ev.paper), ev.drift_avg
    ok = all(abs(abs(avg[k]) - float(paper[k])) <= printed_tolerance(paper[k]) for k in FIBER)
    return exact(
        ", ".join(f"{k}: {v}" for k, v in paper.items()),
        ", ".join(f"{k}: {abs(v):.3f}" for k, v in avg.items()),
        ok,
        "pads d1 = d2 = d; magnitudes of the diagonal drift terms, periodic trapezoid rule.",
        (LABELS,),
    )


def _drift_average(ev, k: str) -> Outcome:
    return printed(ev.paper[f"drift_average_{k}"], abs(ev.drift_avg[k]), "magnitude, the paper's label.", (LABELS,))


@check
def drift_average_x(ev):
    return _drift_average(ev, "x")


@check
def drift_average_y(ev):
    return _drift_average(ev, "y")


@check
def drift_average_theta(ev):
    return _drift_average(ev, "theta")


@check
def locked_duration(ev):
    lr = locked_rest_ratios(ev.sims["x_gait"], locked_sections(x_gait_from(ev.cfg)))
    worst, tol = float(lr.ratio.max()), rule_tolerance("rest")
    return Outcome(
        f"at rest after {ev.paper['locked_duration']} s",
        worst,
        worst <= tol,
        tol,
        f"worst end/start speed ratio over the x-gait's {len(lr)} locked sections of {ev.locked:g} s (Sec. 4.5.2 "
        "sizes them for the x-gait; the y-gait's are judged by y_gait_rest_after_locked).",
        (LOCK,),
    )


# --- x-gait (Secs. 4.5.3-4.5.4) ----------------------------------------------------------------------


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges ``[i, j)`` of the runs of True in ``mask``."""
    edges = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    return list(zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]))


@check
def x_gait_structure(ev):
    x = ev.sims["x_gait"]
    moving = np.abs(x.dphi.to_numpy()) > 1e-6
    active, locked = runs(moving), [r for r in runs(~moving) if r[0] > 0]
    held = [float(x.phi.iloc[(i + j) // 2]) for i, j in locked]
    nonzero = [abs(v) for v in held if abs(v) > 1e-6]
    paper = ev.paper["x_gait_structure"]  # the printed numbers of active and locked sections
    ok = len(active) == paper["active"] and len(locked) == paper["locked"] and bool(nonzero) and np.ptp(nonzero) <= 1e-6
    return exact(
        f"{paper['active']} active, {paper['locked']} locked, equal |phi|",
        f"{len(active)} active, {len(locked)} locked, held phi {', '.join(f'{v:.3g}' for v in held)}",
        ok,
        "sections of the simulated x-gait (|dphi| > 1e-6 active); held phi at each locked section's midpoint.",
    )


@check
def max_time_constant_rest(ev):
    paper = min(float(v) for v in printed_drift(ev.paper).values())
    sm = ev.slow_mode
    rates = ", ".join(f"{r:.4g} 1/s at phi = {ph:g}" for ph, r in sm["rates"].items())
    return design(
        paper,
        sm["slowest"],
        ev.locked,
        f"The instruction, take the largest time constant, is right; the faulty step is taking it from the averages "
        f"of the diagonal drift terms (smallest {paper:g} 1/s): the drift matrix A_D couples x, y and theta, and its "
        f"slowest eigenvalue at the held shapes is {rates}.",
        (LOCK,),
    )


@check
def x_gait_rest_at_30(ev):
    P = ev.cfg["x_period"]
    sections = [s for s in locked_sections(x_gait_from(ev.cfg)) if abs(s[1] - P) < 1e-9]
    ratio = float(locked_rest_ratios(ev.sims["x_gait"], sections).ratio.max())
    tol = rule_tolerance("rest")
    return Outcome(
        "at rest",
        ratio,
        ratio <= tol,
        tol,
        f"end/start speed ratio of the locked section ending at {P:g} s (rest: below exp(-5) = {tol:.2g}).",
        (LOCK,),
    )


def _at_60(ev, rest: bool) -> dict:
    a, b, _, _ = ev.x_segments_at_rest() if rest else ev.x_segments()
    return {k: a[k] + b[k] for k in FIBER}


@check
def x_gait_theta_restored_60(ev):
    P = ev.cfg["x_period"]
    return zero_at_rest(
        _at_60(ev, True)["theta"],
        _at_60(ev, False)["theta"],
        ev.at_rest("x_gait", 2 * P)["t_rest"],
        f"theta Delta_a + theta Delta_b (rad); {reading(ev)}.",
        (LOCK,),
    )


@check
def x_gait_translated_at_60(ev):
    ab = _at_60(ev, True)
    x, P = ev.sims["x_gait"], ev.cfg["x_period"]
    straight = abs(float(x.phi.iloc[int(np.argmin(np.abs(x.t - 2 * P)))]))
    tol = rule_tolerance("cancellation")
    ok = abs(ab["x"]) > tol and abs(ab["y"]) > tol and straight <= 1e-9
    return exact(
        "x, y != 0, phi = 0",
        f"x {ab['x']:.4f}, y {ab['y']:.4f}, phi {straight:.1e}",
        ok,
        "net motion over [0, 2P] at rest; nonzero = beyond the cancellation tolerance.",
    )


def _identity(ev, residual, what: str) -> Outcome:
    P = ev.cfg["x_period"]
    t_rest = max(ev.at_rest("x_gait", k * P)["t_rest"] for k in range(1, 5))
    return zero_at_rest(
        residual(*ev.x_segments_at_rest()),
        residual(*ev.x_segments()),
        t_rest,
        f"residual of {what}, each section between states at rest (longest continuation given).",
        (LOCK,),
    )


@check
def x_gait_identity_x(ev):
    return _identity(ev, lambda a, b, c, d: a["x"] + b["x"] - c["x"] - d["x"], "x Da + x Db = x Dc + x Dd")


@check
def x_gait_identity_y(ev):
    return _identity(ev, lambda a, b, c, d: a["y"] + b["y"] + c["y"] + d["y"], "y Da + y Db = -(y Dc + y Dd)")


@check
def x_gait_identity_theta(ev):
    return _identity(ev, lambda a, b, c, d: c["theta"] + d["theta"], "theta Dc + theta Dd = 0")


@check
def x_gait_net_x(ev):
    rest = ev.at_rest("x_gait")["x"]
    return printed(
        ev.paper["x_gait_net_x"],
        net_motion(ev.sims["x_gait"])["x"],
        f"at the gait's end (120 s), as printed; at rest {rest:.4f}. {reading(ev)}.",
        (DISTANCES,),
    )


def _net_at_rest(ev, k: str) -> Outcome:
    r = ev.at_rest("x_gait")
    unit = "rad" if k == "theta" else "m"
    return zero_at_rest(
        r[k], net_motion(ev.sims["x_gait"])[k], r["t_rest"], f"net {k} ({unit}); {reading(ev)}.", (LOCK,)
    )


@check
def x_gait_net_y(ev):
    return _net_at_rest(ev, "y")


@check
def x_gait_net_theta(ev):
    return _net_at_rest(ev, "theta")


@check
def fig11_x_cycles(ev):
    n = net_motion(ev.sims["x_gait_cycles"])
    return direction(
        n["x"],
        n["y"],
        f"net x and y (m) after {ev.cfg.get('cycles', '?')} cycles of Eq. 30; theta {n['theta']:+.3g} rad. The "
        "paper's sentence allows intermediate motion in y and theta.",
        (LOCK,),
    )
