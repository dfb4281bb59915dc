"""The independent divergences behind the failing claims (``causes.csv``), each found from the evidence.

A detector returns a cause only when the evidence shows it: an id, one sentence a reader of the
paper understands, its size, the evidence, and for the one we cannot explain the hypotheses tried
with what each gave (computed here, not typed in).  :mod:`.table` assigns every failing claim the
first of its candidate causes that a detector found; a cause listed explains at least one claim.
Symbols are written as in the result files (``mu``, ``Gamma_d``, ``s^2``); the report typesets them.
"""

from __future__ import annotations

import math

from paperrepro.catalogue.claims import PAPER, printed_tolerance, rule_tolerance, spec
from paperrepro.model.derivation import FIBER

from .judging import EQ17, GARBLED, LABELS, LOCK, ROLLER, SWAP, TURNS
from .sec1_6 import turning_text
from .sec2_3 import interface_jumps
from .sec4_4 import tau_max

__all__ = ["CAUSE_COLUMNS", "CAUSE_DETECTORS", "unexplained"]

CAUSE_COLUMNS = [
    "cause_id",
    "title",
    "description",
    "size",
    "lead_claim",
    "paper_value",
    "ours",
    "difference",
    "evidence",
    "hypotheses",
    "claims",
]


def _cause(cause_id, description, size, evidence, lead, paper="", ours="", difference="", hypotheses="") -> dict:
    return {
        "cause_id": cause_id,
        "description": description,
        "size": size,
        "lead_claim": lead,
        "paper_value": paper,
        "ours": ours,
        "difference": difference,
        "evidence": evidence,
        "hypotheses": hypotheses,
    }


def _pct(ours: float, paper: float) -> str:
    return f"{(ours - paper) / abs(paper):+.1%}"


def unexplained(claim_id: str, description: str) -> dict:
    """The row of a failing claim that no detector explains (none should remain; the report shows it)."""
    return {"title": f"unexplained: {description}"} | _cause(
        f"unexplained_{claim_id}",
        f"not explained: {description}",
        "",
        "claims.csv",
        claim_id,
        hypotheses="none tried",
    )


def _printed_swap(ev) -> dict | None:
    """The erratum shows the printed Eq. 26 with mu and nu swapped."""
    err = ev.tables.get("erratum")
    if err is None:
        return None
    bad = ~err.agrees.astype(str).eq("True") & err.note.fillna("").str.contains("mu and nu")
    rows = err[(err.location == "Eq. 26") & bad]
    if rows.empty:
        return None
    printed, derived = tau_max(ev, "printed"), tau_max(ev, "derived")
    changed = [k for k in spec("y_gait_time_constant").depends if k in ev.differing]
    if changed:  # the paper's 2.0 s is for its parameters: compare the two formulas at this run's instead
        paper_v, ours_v, diff = f"{printed:.4g} s (printed Eq. 26)", f"{derived:.4g} s", _pct(derived, printed)
    else:
        paper_v, ours_v = f"{PAPER['y_gait_tau_max']} s", f"{derived:.4g} s"
        diff = _pct(derived, float(PAPER["y_gait_tau_max"]))
    return {"title": "Eq. 26 printed with mu <-> nu swapped"} | _cause(
        SWAP,
        "Eq. 26 is printed with mu and nu swapped (Gamma_p also with s^2 and c^2 swapped), and the paper's "
        "numbers that use it follow the misprint: the 2.0 s time constant of Sec. 4.4.3 and Fig. 4's worked example",
        f"largest time constant 1/Gamma_d {printed:.3g} s printed, {derived:.4g} s derived ({_pct(derived, printed)})",
        "derive/erratum.csv rows location='Eq. 26', term=" + ", ".join(rows.term) + "; claims.csv printed_* rows",
        "printed_terms_eq26",
        paper_v,
        ours_v,
        diff,
    )


def _printed_garbled(ev) -> dict | None:
    """Printed expressions that no candidate correction (swaps, signs, pads) maps onto the derivation."""
    err = ev.tables.get("erratum")
    if err is None:
        return None
    rows = err[~err.agrees.astype(str).eq("True") & err.note.fillna("").str.contains("no single candidate")]
    if rows.empty:
        return None
    return {"title": "misprints beyond the mu <-> nu swap"} | _cause(
        GARBLED,
        "printed expressions of Secs. 4.1-4.5 differ from the derivation in ways no single correction or pair of "
        "them (mu <-> nu, s^2 <-> c^2, a sign, the pads, phi -> -phi) explains: misprints beyond the mu <-> nu swap",
        f"{len(rows)} of {len(err)} printed expressions",
        "derive/erratum.csv rows " + "; ".join(f"{a} {b}" for a, b in zip(rows.location, rows.term)),
        "printed_terms_eq22",
        f"{len(err)} formulas",
        f"{len(rows)} differ",
        f"{len(rows) / len(err):.0%} of them",
    )


def _eq17_reading(ev) -> dict | None:
    """The reading of the garbled Eq. 17 in force is not C^2 at the interfaces, where a quintic reading is."""
    from paperrepro.setup import y_gait_from

    sym = rule_tolerance("symmetry")
    jump = interface_jumps(y_gait_from(ev.cfg))
    if jump <= sym or interface_jumps(y_gait_from(ev.cfg | {"sigmoid": "quintic"})) > sym:
        return None
    return {"title": f"our '{ev.cfg['sigmoid']}' reading of the garbled Eq. 17"} | _cause(
        EQ17,
        f"Eq. 17 is garbled in print; the '{ev.cfg['sigmoid']}' reading we use jumps at the active/locked interfaces "
        "where the paper assumes zero derivatives (a quintic reading is smooth there but moves the robot less)",
        f"largest jump {jump:.1e} of phi, phi' (b-a), phi'' (b-a)^2, scaled by B - A",
        "config sigmoid/slope; claims.csv input_interfaces_smooth (computed from the gait)",
        "input_interfaces_smooth",
        "0",
        f"{jump:.1e}",
        f"{jump:.2%} of B - A",
    )


def _locking_too_short(ev) -> dict | None:
    """Ten seconds of locking do not bring the x-gait to rest: the slow mode of the coupled drift matrix.

    Found when the x-gait's y or theta at rest exceeds the cancellation tolerance and the locked
    sections are shorter than five time constants of the slowest eigenvalue of ``A_D`` at the shape
    the last locked section holds (the paper's own criterion, Sec. 4.4.2, with the coupled rate).
    """
    if "x_gait" not in ev.sims:
        return None
    tol, rest = rule_tolerance("cancellation"), ev.at_rest("x_gait")
    sm = ev.slow_mode
    tau = 1.0 / sm["rate"]
    if max(abs(rest["y"]), abs(rest["theta"])) <= tol or ev.locked >= 5 * tau:
        return None
    x = ev.sims["x_gait"]
    slowest_avg = min(float(v) for v in PAPER["drift_averages"].values())
    n = ev.locked / tau
    return {"title": f"{ev.locked:g} s of locking leave {abs(rest['y']):.2g} m in y"} | _cause(
        LOCK,
        f"the locked sections are too short for the robot to come to rest: the paper sizes them from the diagonal "
        f"drift terms (largest time constant 1/{slowest_avg:g} = {1 / slowest_avg:.2f} s), but the coupled drift "
        f"matrix A_D has a slow mode of {tau:.2f} s (rate {sm['rate']:.3f} 1/s); {ev.locked:g} s is {n:.1f} of "
        f"them, leaving exp(-{n:.1f}) = {math.exp(-n):.1%} of a section's velocity",
        f"{ev.locked:g} s of locking leaves {rest['y']:.2g} m in y and {rest['theta']:.2g} rad in theta after the "
        f"x-gait, at rest ({math.exp(-n):.1%} of the slow mode left per locked section)",
        f"states continued to rest with the shape locked ({rest['t_rest']:.0f} s more; at {float(x.t.iloc[-1]):g} s "
        f"the robot still moves: y {float(x.y.iloc[-1]):.2g} m, theta {float(x.theta.iloc[-1]):.2g} rad); "
        f"eigenvalues of A_D at the held shapes ("
        + ", ".join(f"{r:.3f} 1/s at phi = {ph:g}" for ph, r in sm["rates"].items())
        + "); "
        + _long_rest_text(ev),
        "locked_duration",
        f"{ev.locked:g} s suffice",
        f"5 tau = {5 * tau:.1f} s",
        f"{5 * tau / ev.locked - 1:+.0%}",
    )


def _long_rest_text(ev) -> str:
    sens = ev.tables.get("sensitivity")
    if sens is None:
        return "no sensitivity table"
    d = sens[(sens.factor == "locked_duration") & (sens.quantity == "x_gait_net_y")]
    if d.empty:
        return "no locked-duration rows"
    d = d.assign(value=d.value.astype(float)).sort_values("value")
    return "analyse/sensitivity.csv, y at the x-gait's end vs locked duration: " + ", ".join(
        f"{v:g} s {r:.1e}" for v, r in zip(d.value, d.result)
    )


def _labels_swapped(ev) -> dict | None:
    """The drift averages match the paper's only as a set: the printed labels are permuted."""
    paper, avg = PAPER["drift_averages"], ev.drift_avg
    tol = max(printed_tolerance(v) for v in paper.values())
    ours, theirs = sorted(abs(v) for v in avg.values()), sorted(float(v) for v in paper.values())
    same_set = all(abs(a - b) <= tol for a, b in zip(ours, theirs))
    direct = all(abs(abs(avg[k]) - float(paper[k])) <= tol for k in FIBER)
    if not same_set or direct:
        return None
    big = max(avg, key=lambda k: abs(avg[k]))
    return {"title": "the drift averages' labels are permuted"} | _cause(
        LABELS,
        f"the printed drift averages are ours with the labels swapped: {abs(avg[big]):.3f} is the {big} average, "
        "0.75 the other two (the paper labels 3.91 as x)",
        f"x: printed 3.91, ours {abs(avg['x']):.3f}; {big}: printed {paper[big]}, ours {abs(avg[big]):.3f}; as a set "
        f"they agree within {tol:g}",
        "analyse/sensitivity.csv rows factor='none (robot only)', quantity=drift_average_*; claims.csv "
        "drift_average_* (sorted values agree)",
        "drift_average_x",
        f"x: {paper['x']}",
        f"x: {abs(avg['x']):.3f}",
        _pct(abs(avg["x"]), float(paper["x"])),
    )


def _roller_keeps_energy(ev) -> dict | None:
    """The roller racer dissipates nothing along its wheels: no rest, end position ill-conditioned."""
    t = ev.tables.get("roller_summary")
    if t is None:
        return None
    x = t[(t.gait == "x_gait") & (t.model == "exact")]
    shift = t[(t.gait == "x_gait") & t.model.str.contains(r"s \+1%")].shift_from_baseline
    if x.empty or x.at_rest.astype(str).eq("True").all():
        return None
    v = float(x.end_speed.iloc[0])
    return {"title": "the roller racer keeps its energy: not driftless"} | _cause(
        ROLLER,
        "the roller racer is not driftless: with mass and no-slip wheels it keeps its kinetic energy while the shape "
        "is locked, so under the x-gait it never comes to rest and its end position is not a net motion of the gait",
        f"end speed {v:.3g} m/s after the x-gait; end position shifts by {float(shift.max()):.3g} m for s + 1 %",
        "analyse/roller_summary.csv rows gait=x_gait (at_rest, end_speed, shift_from_baseline)",
        "roller_driftless",
        "0 m/s",
        f"{v:.3g} m/s",
        "never at rest",
    )


def _theta_gait_text(ev) -> str:
    """The searched turn in place (finding ``theta_gait_turns``), when the run has it."""
    if "theta_gait_summary" not in ev.tables:
        return ""
    g = ev.tables["theta_gait_summary"].iloc[0]
    return (
        f"; and a gait of {int(g.segments)} allowable segments turns it in place by {g.theta:+.3f} rad, ending at "
        f"({g.x:+.1e}, {g.y:+.1e}) m (analyse/theta_gait.csv, finding theta_gait_turns)"
    )


def _robot_turns(ev) -> dict | None:
    """The robot's orientation changes under a y-gait stroke on the x-gait's pads."""
    if "turning_stroke" not in ev.sims:
        return None
    t = ev.turning_stroke
    if abs(t["theta"]) <= rule_tolerance("cancellation"):
        return None
    return {"title": "the robot can turn: the y-gait's input on pads d1 = d2"} | _cause(
        TURNS,
        "the robot can change its orientation: the y-gait's input turns it unless the pads sit at d1 = -d2 "
        "(Eq. 25), e.g. on the x-gait's pads d1 = d2",
        f"{t['theta']:+.3f} rad ({math.degrees(t['theta']):+.0f} degrees) per stroke, at rest",
        "simulate/turning_stroke.csv continued to rest with the shape locked: "
        + turning_text(ev)
        + _theta_gait_text(ev),
        "orientation_fixed",
        "theta Delta = 0 rad",
        f"{t['theta']:+.3f} rad",
        f"{math.degrees(t['theta']):+.0f} degrees",
    )


CAUSE_DETECTORS = (
    _printed_swap,
    _printed_garbled,
    _eq17_reading,
    _locking_too_short,
    _labels_swapped,
    _roller_keeps_energy,
    _robot_turns,
)
"""Every detector but the distances' (:func:`paperrepro.studies.claims.distances.distances_unexplained`)."""
