"""The rows of ``causes.csv``: for each cause :mod:`.claims_csv` attributed rows to, what it is, in words and numbers.

Which rows a cause explains is decided by running its correction (:mod:`.corrections`); this module
only describes it: one sentence a reader of the paper understands, its size, the paper's value, ours,
their difference and the evidence, all computed from the run.  Symbols are written as in the result
files (``mu``, ``Gamma_d``, ``s^2``); the report typesets them.
"""

from __future__ import annotations

import math

from paperrepro.catalogue.claims import printed_tolerance, rule_tolerance
from paperrepro.model.robot import FIBER
from paperrepro.setup import y_gait_from

from .corrections import DENOMINATOR, FIG4_SIGN, erratum_fix, locked_for_rest
from .evidence import printed_drift
from .judging import EQ17, GARBLED, LABELS, LOCK, ROLLER, SWAP, TURNS
from .sec1_and_6 import turning_text
from .sec2_and_3 import interface_jumps
from .sec4_4 import fig4_example_boundaries, fig4_example_values

__all__ = ["CAUSE_COLUMNS", "DESCRIBERS", "unexplained"]

CAUSE_COLUMNS = [
    "cause_id",
    "kind",
    "title",
    "correction",
    "description",
    "size",
    "lead_claim",
    "paper_value",
    "ours",
    "difference",
    "evidence",
    "hypotheses",
    "claims",
    "n_rows",
    "n_sentences",
    "overlaps",
]
"""``kind``: ``correction`` (applying ``correction`` makes its rows hold), ``misprint`` (printed terms no
systematic correction explains, counted term by term) or ``unexplained`` (no correction tried makes the
row hold; ``hypotheses`` lists each tried with what it gave); ``overlaps``: causes whose correction
changes a row of this one, or whose rows this one's correction changes (empty: independent)."""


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


def unexplained(claim_id: str, description: str, tried: list[str]) -> dict:
    """The row of a failing claim that no correction tried makes hold, with what each gave."""
    return {"title": f"unexplained: {description}"} | _cause(
        f"unexplained_{claim_id}",
        f"unexplained: {description}; no correction tried makes it hold",
        "",
        "claims.csv",
        claim_id,
        hypotheses=" | ".join(tried) or "none tried",
    )


def _terms(ev, cause: str):
    err = ev.tables["erratum"]
    bad = err[~err.agrees.astype(str).eq("True")]
    return err, bad, bad[bad.note.fillna("").map(erratum_fix).eq(cause)]


def _by_location(rows, err) -> str:
    return "; ".join(
        f"{loc}: {int((rows.location == loc).sum())} of {int(((err.location == loc) & ~err.agrees.astype(str).eq('True')).sum())}"
        for loc in dict.fromkeys(rows.location)
    )


def _formula_cause(ev, cause: str, what: str, lead: str) -> dict:
    err, bad, rows = _terms(ev, cause)
    return _cause(
        cause,
        f"{what}: {len(rows)} of the {len(bad)} printed formulas that differ from the derivation agree with it after "
        f"this correction ({_by_location(rows, err)})",
        f"{len(rows)} of {len(bad)} differing printed formulas ({len(err)} compared)",
        "derive/erratum.csv rows " + "; ".join(f"{a} {b}" for a, b in zip(rows.location, rows.term)),
        lead,
        f"{len(bad)} formulas differ",
        f"{len(rows)} agree after it",
        f"{len(rows)} of {len(bad)}",
    )


def _swap(ev) -> dict:
    return {"title": "printed formulas with mu and nu swapped"} | _formula_cause(
        ev,
        SWAP,
        "the paper prints mu (along the link) where the derivation has nu (across it) and back",
        "printed_terms_eq26",
    )


def _denominator(ev) -> dict:
    return {"title": "sin^2 and cos^2 swapped in a printed denominator"} | _formula_cause(
        ev, DENOMINATOR, "the printed denominator has sin^2 where the derivation has cos^2", "printed_terms_sec4_4_1"
    )


def _garbled(ev) -> dict:
    err, bad, rows = _terms(ev, GARBLED)
    return {"title": f"{len(rows)} isolated misprints"} | _cause(
        GARBLED,
        "isolated misprints: printed terms that no systematic correction (mu <-> nu, s^2 <-> c^2, sin^2 <-> cos^2 in "
        "the denominator, a sign, the pads, phi -> -phi, or a pair of them) maps onto the derivation, counted term by "
        f"term ({_by_location(rows, err)})",
        f"{len(rows)} of {len(bad)} differing printed formulas",
        "derive/erratum.csv rows " + "; ".join(f"{a} {b}" for a, b in zip(rows.location, rows.term)),
        "printed_terms_eq22",
        f"{len(bad)} formulas differ",
        f"{len(rows)} misprints",
        f"{len(rows)} terms",
    )


def _fig4(ev) -> dict:
    derived, printed, flipped = fig4_example_boundaries(ev)
    ex = fig4_example_values(ev)
    return {"title": "Fig. 4's example needs the opposite sign of d"} | _cause(
        FIG4_SIGN,
        f"Fig. 4's worked example (d/L = {ex['dL']:.3g}, nu/mu = {ex['ratio']:g}) has a phi_allowable < pi/2 only with "
        f"the opposite sign of d (derived Gamma_p: {flipped:.4f} rad at d/L = {-ex['dL']:.3g}) or with the printed "
        f"Gamma_p of Eq. 26 ({printed:.4f} rad); the derived Gamma_p at d/L = {ex['dL']:.3g} does not change sign "
        "in (0, pi/2]",
        f"phi_allowable {flipped:.4f} rad with d -> -d; none as printed",
        "claims.csv fig4_example, printed_fig4_example (derived and printed Gamma_p of Eq. 26)",
        "fig4_example",
        "phi_allowable < pi/2",
        "none" if math.isnan(derived) else f"{derived:.4f} rad",
        f"{flipped:.4f} rad at d -> -d",
    )


def _eq17(ev) -> dict:
    jump = interface_jumps(y_gait_from(ev.cfg))
    quintic = interface_jumps(y_gait_from(ev.cfg | {"sigmoid": "quintic"}))
    return {"title": "the printed Eq. 17 is not smooth at the interfaces"} | _cause(
        EQ17,
        "Eq. 17 as printed (a logistic step, whichever way its garbled print is read) cannot have zero derivatives at "
        f"the active/locked interfaces, as Sec. 3.1 says; a quintic step has them ({quintic:.1e}) but moves the "
        "robot less",
        f"largest jump {jump:.1e} of phi, phi' (b - a), phi'' (b - a)^2, scaled by B - A",
        "config sigmoid/slope; claims.csv input_interfaces_smooth (computed from the gait)",
        "input_interfaces_smooth",
        "0",
        f"{jump:.1e}",
        f"{jump:.2%} of B - A",
    )


def _lock(ev) -> dict:
    tol, rest = rule_tolerance("cancellation"), ev.at_rest("x_gait")
    sm = ev.slow_mode
    tau = 1.0 / sm["slowest"]
    x = ev.sims["x_gait"]
    slowest_avg = min(float(v) for v in printed_drift(ev.paper).values())
    n = ev.locked / tau
    return {"title": f"{ev.locked:g} s of locking leave the x-gait moving"} | _cause(
        LOCK,
        f"the locked sections are too short for the robot to come to rest: the paper takes the largest time constant "
        f"from the averages of the diagonal drift terms (1/{slowest_avg:g} = {1 / slowest_avg:.2f} s), but the drift "
        f"matrix A_D couples x, y and theta, and its slowest mode over the gait's held shapes has a time constant of "
        f"{tau:.2f} s (rate {sm['slowest']:.4f} 1/s); {ev.locked:g} s is {n:.2f} of them, leaving exp(-{n:.2f}) = "
        f"{math.exp(-n):.1%} of a section's velocity",
        f"{ev.locked:g} s of locking leaves {rest['y']:.2g} m in y and {rest['theta']:.2g} rad in theta after the "
        f"x-gait, at rest (cancellation tolerance {tol:g}); the correction locks {locked_for_rest(ev):g} s",
        f"states continued to rest with the shape locked ({rest['t_rest']:.0f} s more; at {float(x.t.iloc[-1]):g} s "
        f"the robot still moves: y {float(x.y.iloc[-1]):.2g} m, theta {float(x.theta.iloc[-1]):.2g} rad); "
        f"slowest eigenvalue of A_D at the held shapes ("
        + ", ".join(f"{r:.4f} 1/s at phi = {ph:g}" for ph, r in sm["rates"].items())
        + "); "
        + _long_rest_text(ev),
        "locked_duration",
        f"{ev.locked:g} s suffice",
        f"5 tau_max = {5 * tau:.1f} s",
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


def _labels_swapped(ev) -> dict:
    """The drift averages match the paper's only as a set: the printed labels are permuted."""
    paper, avg = printed_drift(ev.paper), ev.drift_avg
    tol = max(printed_tolerance(v) for v in paper.values())
    big = max(avg, key=lambda k: abs(avg[k]))
    moved = [k for k in FIBER if abs(abs(avg[k]) - float(paper[k])) > tol]
    return {"title": "the drift averages' labels are permuted"} | _cause(
        LABELS,
        f"the printed drift averages are ours with the labels swapped: {abs(avg[big]):.3f} is the {big} average, "
        "0.75 the other two (the paper labels 3.91 as x)",
        f"x: printed 3.91, ours {abs(avg['x']):.3f}; {big}: printed {paper[big]}, ours {abs(avg[big]):.3f}; as a set "
        f"they agree within {tol:g}",
        "analyse/sensitivity.csv rows factor='none (robot only)', quantity=drift_average_*; claims.csv "
        "drift_average_* (sorted values agree)",
        "drift_average_x",
        ", ".join(f"{k} {paper[k]}" for k in FIBER),
        ", ".join(f"{k} {abs(avg[k]):.3f}" for k in FIBER),
        f"labels {' <-> '.join(moved)}",
    )


def _roller_keeps_energy(ev) -> dict:
    """The roller racer dissipates nothing along its wheels: no rest, end position ill-conditioned."""
    t = ev.tables["roller_summary"]
    x = t[(t.gait == "x_gait") & (t.model == "exact")]
    shift = t[(t.gait == "x_gait") & t.model.str.contains(r"s \+1%")].shift_from_baseline
    v = float(x.end_speed.iloc[0])
    return {"title": "the roller racer keeps its energy: not driftless"} | _cause(
        ROLLER,
        "the roller racer is not driftless: with mass and no-slip wheels it keeps its kinetic energy while the shape "
        "is locked, so under the x-gait it never comes to rest and its end position is not a net motion of the gait "
        "(the rows comparing end positions are not meaningful)",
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


def _robot_turns(ev) -> dict:
    """The robot's orientation changes under a y-gait stroke on the x-gait's pads."""
    t = ev.turning_stroke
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


DESCRIBERS = {
    SWAP: _swap,
    DENOMINATOR: _denominator,
    GARBLED: _garbled,
    FIG4_SIGN: _fig4,
    EQ17: _eq17,
    LOCK: _lock,
    LABELS: _labels_swapped,
    ROLLER: _roller_keeps_energy,
    TURNS: _robot_turns,
}
"""Cause id -> the function describing it (every cause of :data:`.corrections.CORRECTIONS`)."""
