"""Checks of what the introduction (Sec. 1) and the conclusions (Sec. 6) say the paper shows.

The introduction claims the robot moves along two perpendicular directions but "cannot change its
orientation"; the check for the latter runs one stroke of the y-gait's input on the x-gait's
pads (:attr:`Evidence.turning_stroke`) and continues it to rest.
"""

from __future__ import annotations

import numpy as np

from paperrepro.catalogue.claims import check, rule_tolerance
from paperrepro.dynamics.simulation import final_state
from paperrepro.setup import y_gait_from, y_gait_robot
from paperrepro.studies.turning import turns_in_place

from .evidence import Outcome
from .judging import LOCK, ROLLER, TURNS, direction, zero_at_rest

__all__ = ["turning_text"]


def turning_text(ev) -> str:
    """The turning stroke in words, with its numbers (evidence of ``orientation_fixed``)."""
    p, t = ev.cfg, ev.turning_stroke
    return (
        f"turning stroke: one stroke of the y-gait's input (Eq. 27, phi from {p['phi_from']:g} to {p['phi_to']:g} "
        f"and back to {p['phi_from']:g} rad, {p['active_end'] - p['active_start']:g} s active, {ev.locked:g} s locked) on the "
        f"x-gait's pads d1 = d2 = {p['pad']:g} m ends at rest turned by {t['theta']:+.3f} rad and displaced by "
        f"({t['x']:+.3f}, {t['y']:+.3f}) m"
    )


@check
def orientation_fixed(ev):
    t = ev.turning_stroke
    return zero_at_rest(t["theta"], t["theta_end"], t["t_rest"], turning_text(ev) + "; theta Delta in rad.", (TURNS,))


@check
def theta_gait_turns(ev):
    """The searched theta-gait (``analyse/theta_gait.csv``, :mod:`paperrepro.studies.turning`) at rest."""
    summary = ev.tables["theta_gait_summary"]
    tol = rule_tolerance("turn_in_place")
    ends = {row.engine: row for row in summary.itertuples()}
    ours = summary.iloc[0]
    holds = all(turns_in_place(r.x, r.y, r.theta) for r in ends.values())
    where = "; ".join(f"{e} ends at ({r.x:+.1e}, {r.y:+.1e}) m turned {r.theta:+.4f} rad" for e, r in ends.items())
    return Outcome(
        0.0,
        float(ours.theta),
        holds,
        tol,
        f"{int(ours.segments)} allowable segments (levels {ours.levels} rad) on pads d1 = {ours.d1:g} m, "
        f"d2 = {ours.d2:g} m, {ours.duration:g} s ({abs(ours.rate):.2e} rad/s): {where}.",
    )


def _both_gaits_directions(ev):
    """The y-gait's net ``x, y`` (m), the x-gait's state at rest, and each gait's ``direction`` outcome."""
    y = ev.sims["y_gait"]
    ny = {k: float(y[k].iloc[-1] - y[k].iloc[0]) for k in ("x", "y")}
    rx = ev.at_rest("x_gait")
    return ny, rx, direction(ny["y"], ny["x"], ""), direction(rx["x"], rx["y"], "")


@check
def two_directions(ev):
    ny, rx, along_y, along_x = _both_gaits_directions(ev)
    return Outcome(
        0.0,
        max(along_y.reproduced_value, along_x.reproduced_value),
        along_y.holds and along_x.holds,
        rule_tolerance("direction"),
        f"y-gait: along y {ny['y']:+.4f} m, off {ny['x']:.2g} m; x-gait at rest: along x {rx['x']:+.4f} m, off "
        f"{rx['y']:.2g} m; value: the larger off-axis fraction.",
        (LOCK, TURNS),
    )


@check
def roller_driftless(ev):
    r = ev.sims["roller_exact_x_gait"]
    held = np.abs(r.dphi.to_numpy()) <= 1e-12  # the shape held: the locked sections of the gait
    v = float(np.max(np.hypot(r.dx.to_numpy()[held], r.dy.to_numpy()[held]))) if held.any() else 0.0
    tol = rule_tolerance("integrator")
    return Outcome(
        0.0,
        v,
        v <= tol,
        tol,
        "largest speed (m/s) of the exact no-slip roller racer while the gait holds its shape: a driftless "
        "system does not move with its input at rest; the roller racer with mass keeps its momentum.",
        (ROLLER,),
    )


@check
def only_desired_direction(ev):
    """Sec. 6's summary of both gaits, judged as :func:`two_directions` and Fig. 11 are: by the ``direction`` rule."""
    y = ev.sims["y_gait"]
    ny, rx, along_y, along_x = _both_gaits_directions(ev)
    return Outcome(
        0.0,
        max(along_y.reproduced_value, along_x.reproduced_value),
        along_y.holds and along_x.holds,
        rule_tolerance("direction"),
        f"off-axis net motion as a fraction of the motion along the axis: y-gait {along_y.reproduced_value:.2%} "
        f"(x {ny['x']:.2g} m, theta {float(y.theta.iloc[-1]):.2g} rad), x-gait at rest {along_x.reproduced_value:.2%} "
        f"(y {rx['y']:+.3g} m, theta {rx['theta']:+.3g} rad); the same statement as two_directions and "
        "fig11_x_cycles, judged by the same rule.",
        (LOCK, TURNS),
    )


SLOWING = (1, 2, 4, 8, 16)
"""Factors by which :func:`drift_mechanism` slows the y-gait (every time of Eq. 27 stretched, the slope divided)."""


def slowed_net_y(ev, factors=SLOWING) -> list[float]:
    """Net y (m) of the y-gait (Eq. 27, pads d1 = -d2) with all its times stretched by each factor."""
    p = ev.cfg
    out = []
    for k in factors:
        q = p | {
            "active_start": p["active_start"] * k,
            "active_end": p["active_end"] * k,
            "kappa": p["kappa"] * k,
            "slope": p["slope"] / k,
        }
        out.append(float(final_state(ev.model, y_gait_from(q), y_gait_robot(q))[1]))
    return out


def drift_is_mechanism(net: list[float]) -> bool:
    """Net motion falls with every slowing and the slowest keeps below the ``drift_mechanism`` fraction of it."""
    a = np.abs(np.asarray(net, float))
    return bool(np.all(np.diff(a) < 0) and a[-1] <= rule_tolerance("drift_mechanism") * a[0])


@check
def drift_mechanism(ev):
    net = slowed_net_y(ev)
    ratio = abs(net[-1]) / abs(net[0]) if net[0] else float("nan")
    return Outcome(
        "net motion -> 0 as the gait slows",
        ratio,
        drift_is_mechanism(net),
        rule_tolerance("drift_mechanism"),
        "net y (m) of the y-gait slowed "
        + ", ".join(f"{k} times: {abs(v):.3f}" for k, v in zip(SLOWING, net))
        + f"; slowed {SLOWING[-1]} times it keeps {ratio:.1%} of it. A driftless system's net motion would not "
        "depend on the speed of the shape.",
    )
