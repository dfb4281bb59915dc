"""Checks of Sec. 4.4, locomotion along y: Eq. 26, Fig. 4, the gait of Eq. 27 and its net motion (Figs. 5-7)."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from paperrepro.catalogue.claims import check, rule_tolerance
from paperrepro.setup import y_gait_from, y_gait_robot
from paperrepro.studies.quantities import (
    drift_along,
    exponential_rate,
    gamma_p_functions,
    locked_rest_ratios,
    locked_sections,
    net_motion,
    push_along,
    sign_boundary,
)

from .evidence import Outcome
from .judging import DISTANCES, SWAP, TURNS, bound, exact, printed, reading, zero

__all__ = ["tau_max", "drift_halves", "fig4_boundary", "fig4_example_boundaries", "fig4_example_values"]


@check
def y_gait_net_x_theta(ev):
    y = ev.sims["y_gait"]
    worst = max(float(np.max(np.abs(y.x))), float(np.max(np.abs(y.theta))))
    return zero("symmetry", worst, "max |x|, |theta| over the y-gait, pads d1 = -d, d2 = d", (TURNS,))


@check
def gamma_d_positive(ev):
    gd = ev.gammas["derived"][0](np.linspace(-np.pi, np.pi, 4097))
    low = min(ev.cfg["mu"], ev.cfg["nu"]) / ev.cfg["mass"]
    return exact(
        "Gamma_d > 0",
        f"min Gamma_d = {gd.min():.4g} 1/s over |phi| <= pi",
        gd.min() > 0,
        f"derived Gamma_d = (nu c^2 + mu s^2)/M >= min(mu, nu)/M = {low:.4g}.",
    )


@check
def locked_exponential_decay(ev):
    y, gd = ev.sims["y_gait"], ev.gammas["derived"][0]
    worst, parts = 0.0, []
    for a, b in locked_sections(y_gait_from(ev.cfg)):
        sel = y[(y.t > a + min(0.5, 0.1 * (b - a))) & (y.t <= b)]
        rate, want = exponential_rate(sel.t, sel.dy), float(gd(sel.phi.iloc[0]))
        worst = max(worst, abs(rate / want - 1) if math.isfinite(rate) else math.inf)
        parts.append(
            f"[{a:g}, {b:g}] s: fitted {rate:.5g}, Gamma_d {want:.5g}, printed {ev.gammas['printed'][0](sel.phi.iloc[0]):.4g}"
        )
    tol = rule_tolerance("rate")
    return Outcome(
        "rate = Gamma_d", worst, worst <= tol, tol, "relative error of the decay rate of y_dot; " + "; ".join(parts)
    )


def fig4_boundary(ev, dL: float, ratio: float, which: int) -> float:
    gp = gamma_p_functions(ev.der)[which]
    return sign_boundary(lambda ph: gp(ph, dL, ratio), np.pi / 2)


def fig4_example_boundaries(ev) -> tuple[float, float, float]:
    """Fig. 4's worked example (d/L = -1/3, nu/mu = 1/2): where Gamma_p changes sign in (0, pi/2] (rad, NaN
    where it does not), derived, printed, and derived with the pad's sign flipped (d/L = +1/3)."""
    ex = fig4_example_values(ev)
    derived, printed = (fig4_boundary(ev, ex["dL"], ex["ratio"], k) for k in (0, 1))
    return derived, printed, fig4_boundary(ev, -ex["dL"], ex["ratio"], 0)


def fig4_example_values(ev) -> dict[str, float]:
    """Fig. 4's worked example as numbers: ``dL`` (d/L) and ``ratio`` (nu/mu), printed as fractions (``"-1/3"``)."""
    return {k: float(Fraction(v)) for k, v in ev.paper["fig4_example"].items()}


@check
def fig4_example(ev):
    derived, printed, flipped = fig4_example_boundaries(ev)
    return exact(
        "phi_allowable < pi/2 exists",
        "no sign change in (0, pi/2]" if math.isnan(derived) else f"phi_allowable = {derived:.4f} rad",
        not math.isnan(derived),
        f"derived Gamma_p at d/L = -1/3, nu/mu = 1/2; the printed Gamma_p gives {printed:.4f} rad. The derived "
        f"Gamma_p has that boundary at d/L = +1/3 ({flipped:.4f} rad): "
        "with the opposite sign convention for d the example would hold.",
        (SWAP,),
    )


@check
def push_one_signed_dL1(ev):
    p = ev.cfg
    gp = ev.gammas["derived"][1]
    bound = sign_boundary(gp, np.pi)
    top = float(np.max(np.abs(ev.sims["y_gait"].phi)))
    step = np.pi / 20000
    ok = bound >= np.pi / 2 - step and top < bound
    return exact(
        "|phi_1| <= pi/2",
        f"first sign change of Gamma_p at {bound:.4f} rad; y-gait max |phi| = {top:.3g}",
        ok,
        f"derived Gamma_p at d/L = {p['pad'] / p['half_length']:g}, nu/mu = {p['nu'] / p['mu']:g}; the printed "
        f"Gamma_p changes sign at {sign_boundary(ev.gammas['printed'][1], np.pi):.4f} rad.",
    )


def tau_max(ev, which: str) -> float:
    lo, hi = sorted((ev.cfg["phi_from"], ev.cfg["phi_to"]))
    return float(1.0 / ev.gammas[which][0](np.linspace(lo, hi, 2001)).min())


@check
def y_gait_time_constant(ev):
    return bound(
        ev.paper["y_gait_time_constant"],
        tau_max(ev, "derived"),
        True,
        "max of 1/Gamma_d over the y-gait's range of phi, derived Gamma_d = (nu c^2 + mu s^2)/M; the paper prints "
        f"'Gamma_p <= 2.0' (read as tau_d <= 2 s since T >= 5 tau = 10 s). Printed Gamma_d gives "
        f"{tau_max(ev, 'printed'):.4g} s.",
        (SWAP,),
    )


@check
def y_gait_locked_sufficient(ev):
    need = 5 * tau_max(ev, "derived")
    return exact(
        f"T = {ev.locked:g} s >= 5 tau_d",
        f"5 tau_d = {need:.3f} s",
        ev.locked >= need,
        f"derived Gamma_d (printed: 5 tau_d = {5 * tau_max(ev, 'printed'):.3f} s).",
    )


@check
def y_gait_push_sign(ev):
    y = ev.sims["y_gait"]
    robot = y_gait_robot(ev.cfg)
    act = np.abs(y.dphi.to_numpy()) > 1e-6
    push = push_along(ev.model, robot, y.phi.to_numpy()[act])[:, 1, 0]
    gam = -drift_along(ev.model, robot, y.phi.to_numpy())[:, 1, 1]
    ok = (np.all(push < 0) or np.all(push > 0)) and gam.min() > 0
    return exact(
        "Gamma_p < 0, Gamma_d > 0",
        f"Gamma_p in [{push.min():.3f}, {push.max():.3f}], Gamma_d >= {gam.min():.3f}",
        ok,
        "along the active sections (|dphi| > 1e-6); the sign of Gamma_p depends on the unstated orientation "
        "convention, the one-sign property does not.",
    )


@check
def y_gait_net_y(ev):
    ny = net_motion(ev.sims["y_gait"])["y"]
    return printed(
        ev.paper["y_gait_net_y"],
        abs(ny),
        f"{reading(ev)}; our y is {ny:+.4f} (orientation of Fig. 1 unstated: magnitudes compared).",
        (DISTANCES,),
    )


@check
def y_gait_structure(ev):
    g = y_gait_from(ev.cfg)
    active = [b - a for a, b in g.active_intervals()]
    locked = [b - a for a, b in locked_sections(g)[:-1]]  # the last one runs to the gait's end
    paper = ev.paper["y_gait_structure"]  # s: the printed lengths of the active and the locked sections
    ok = (
        np.allclose(active, paper["active"], atol=1e-12)
        and np.allclose(locked, paper["locked"], atol=1e-12)
        and len(active) == 2
    )
    return exact(
        f"active {paper['active']:g} s, locked {paper['locked']:g} s",
        f"active {', '.join(f'{v:g}' for v in active)} s; locked {', '.join(f'{v:g}' for v in locked)} s",
        ok,
        "sections of the y-gait of Eq. 27 as built from the config (a, b, kappa).",
    )


@check
def y_gait_first_half_larger(ev):
    y, k = ev.sims["y_gait"], ev.cfg["kappa"]
    a, b = abs(net_motion(y, 0, k)["y"]), abs(net_motion(y, k, 2 * k)["y"])
    return exact("|yDa| > |yDb|", f"|yDa| = {a:.4f}, |yDb| = {b:.4f}", a > b, "halves split at t = kappa.")


def drift_halves(ev, which: str) -> tuple[float, float]:
    y, k = ev.sims["y_gait"], ev.cfg["kappa"]
    gd = ev.gammas[which][0]
    return float(np.mean(gd(y.phi[y.t < k]))), float(np.mean(gd(y.phi[y.t >= k])))


@check
def y_gait_drift_higher_second(ev):
    a, b = drift_halves(ev, "derived")
    return exact("higher in the 2nd", f"mean Gamma_d {a:.3f} (1st), {b:.3f} (2nd) 1/s", b > a, "derived Gamma_d.")


@check
def y_gait_rest_after_locked(ev):
    worst = float(locked_rest_ratios(ev.sims["y_gait"], locked_sections(y_gait_from(ev.cfg))).ratio.max())
    tol = rule_tolerance("rest")
    return Outcome("at rest", worst, worst <= tol, tol, "worst end/start speed ratio of the y-gait's locked sections.")


@check
def fig7_y_cycles(ev):
    c = ev.sims["y_gait_cycles"]
    worst = max(float(np.max(np.abs(c.x))), float(np.max(np.abs(c.theta))))
    moved = abs(net_motion(c)["y"])
    text = f"max |x|, |theta| over {ev.cfg.get('cycles', '?')} cycles; net y {moved:.4f} m"
    out = zero("symmetry", worst, text, (TURNS,))
    out.holds = out.holds and moved > rule_tolerance("cancellation")
    return out
