"""Findings: which of the paper's expressions (printed or derived) each of its numbers follows."""

from __future__ import annotations

import math

from paperrepro.catalogue.claims import check, printed_tolerance
from paperrepro.model.robot import FIBER
from paperrepro.setup import y_gait_from
from paperrepro.studies.quantities import printed_drift_averages as drift_averages_printed
from paperrepro.studies.quantities import y_equation_net

from .evidence import Outcome, printed_drift
from .judging import exact
from .sec4_4 import drift_halves, fig4_example_boundaries, tau_max

__all__: list[str] = []


def _follows(paper: str, printed: float, derived: float, unit: str) -> Outcome:
    tol = printed_tolerance(paper)
    p_ok, d_ok = abs(printed - float(paper)) <= tol, abs(derived - float(paper)) <= tol
    which = {
        (True, False): "the printed expression",
        (False, True): "the derived expression",
        (True, True): "both expressions",
    }.get((p_ok, d_ok))
    if which is None:
        near = "printed" if abs(printed - float(paper)) < abs(derived - float(paper)) else "derived"
        which = f"neither expression at the printed precision; the {near} one is closer"
    return Outcome(
        float(paper),
        float(printed),
        p_ok,
        tol,
        f"printed expression gives {printed:.4g} {unit}, derived {derived:.4g} {unit}: the paper's number follows "
        f"{which}. Reproduced means: the printed expression gives it.",
    )


@check
def printed_y_gait_time_constant(ev):
    return _follows(ev.paper["y_gait_time_constant"], tau_max(ev, "printed"), tau_max(ev, "derived"), "s")


@check
def printed_fig4_example(ev):
    derived, printed, flipped = fig4_example_boundaries(ev)
    return exact(
        "phi_allowable < pi/2 exists",
        f"printed: {printed:.4f} rad; derived: " + ("none" if math.isnan(derived) else f"{derived:.4f} rad"),
        not math.isnan(printed),
        "the example's boundary exists with the printed Gamma_p (acos(sqrt(2/3)) = 0.6155 rad) and not with the "
        "derived one: the example follows the printed (misprinted) Gamma_p, or the derived one with d -> -d "
        f"({flipped:.4f} rad).",
    )


@check
def printed_y_gait_net_y(ev):
    g = y_gait_from(ev.cfg)
    printed, derived = (abs(y_equation_net(g, *ev.gammas[k])) for k in ("printed", "derived"))
    return _follows(ev.paper["y_gait_net_y"], printed, derived, "m")


@check
def printed_drift_averages(ev):
    paper, pr = printed_drift(ev.paper), drift_averages_printed(ev.cfg)
    direct = all(abs(abs(pr[k]) - float(paper[k])) <= printed_tolerance(paper[k]) for k in FIBER)
    return exact(
        ", ".join(f"{k}: {v}" for k, v in paper.items()),
        "printed A_D: " + ", ".join(f"{k}: {abs(v):.3f}" for k, v in pr.items()),
        direct,
        "derived: " + ", ".join(f"{k}: {abs(v):.3f}" for k, v in ev.drift_avg.items()) + ". The paper's set of values "
        "is the derived one with x and theta labels swapped, not the printed A_D's.",
    )


@check
def printed_drift_higher_second(ev):
    a, b = drift_halves(ev, "printed")
    return exact(
        "higher in the 2nd",
        f"printed Gamma_d: {a:.3f} (1st), {b:.3f} (2nd) 1/s",
        b > a,
        "the statement follows the derived Gamma_d.",
    )
