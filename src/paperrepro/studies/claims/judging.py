"""The judging rule of each kind of claim, written once and applied by every check.

========================  ==========================================================================
kind of sentence          how it is judged
========================  ==========================================================================
a printed number          at its printed precision (half a unit of the last digit), with its
                          relative difference (:func:`printed`)
a bound                   as a bound: ours on the stated side of the printed number (:func:`bound`)
a zero, a cancellation    at rest (the state continued with the shape locked, :mod:`.at_rest`), with
                          the residual as its size (:func:`zero_at_rest`; :func:`zero` for a
                          quantity that is not a position, e.g. a symmetry residual)
a design argument         in the limit the paper argues: its own criterion applied with our
                          number (:func:`design`)
motion along an axis      off-axis displacement within the ``direction`` rule (:func:`direction`)
a qualitative sentence    a computed check that can fail: holds or not (:func:`exact`)
========================  ==========================================================================

Tolerances come from :data:`paperrepro.catalogue.claims.TOLERANCE_RULES`.  Which cause explains a
failing row is decided by running the corrections (:mod:`.corrections`, :func:`.claims_csv.attribute`);
a check names a cause itself only when it marks its value not meaningful (a roller racer still
moving) or points at the unexplained distances (:mod:`.distances`).
"""

from __future__ import annotations

import math

from paperrepro.catalogue.claims import printed_tolerance, rule_tolerance

from .evidence import Outcome

__all__ = [
    "SWAP",
    "GARBLED",
    "EQ17",
    "LOCK",
    "DISTANCES",
    "LABELS",
    "ROLLER",
    "TURNS",
    "printed",
    "bound",
    "zero",
    "zero_at_rest",
    "design",
    "direction",
    "exact",
    "rel_difference",
    "reading",
]

SWAP, GARBLED, EQ17, LOCK, DISTANCES, LABELS, ROLLER, TURNS = (
    "printed_mu_nu_swap",
    "printed_terms_garbled",
    "eq17_reading",
    "locking_too_short",
    "distances_unexplained",
    "drift_labels_swapped",
    "roller_keeps_energy",
    "robot_turns",
)


def rel_difference(ours: float, paper: float) -> float:
    """``(ours - paper) / |paper|`` (nan for a printed zero)."""
    return (ours - paper) / abs(paper) if paper else math.nan


def _pct(ours: float, paper: float) -> str:
    r = rel_difference(ours, paper)
    return "" if math.isnan(r) else f" ({r:+.1%} from the paper's {paper:g})"


def printed(paper: str, value: float, interp: str, causes=()) -> Outcome:
    """A printed number, judged at half a unit of its last printed digit; the interpretation gives the difference."""
    tol = printed_tolerance(paper)
    p = float(paper)
    return Outcome(
        p, float(value), abs(value - p) <= tol, tol, f"ours {value:.4g}{_pct(value, p)}; {interp}", tuple(causes)
    )


def bound(paper: str, value: float, upper: bool, interp: str, causes=()) -> Outcome:
    """A bound the paper states (``value <= paper`` when ``upper``), judged as a bound."""
    p = float(paper)
    holds = value <= p if upper else value >= p
    side = "<=" if upper else ">="
    text = f"bound {side} {paper}: ours {value:.4g}{_pct(value, p)}; {interp}"
    return Outcome(p, float(value), bool(holds), "bound", text, tuple(causes))


def zero(rule: str, value: float, interp: str, causes=(), paper=0.0) -> Outcome:
    """A quantity the paper says vanishes (a residual, a distance), judged by ``rule``."""
    tol = rule_tolerance(rule)
    return Outcome(paper, float(value), abs(value) <= tol, tol, interp, tuple(causes))


def zero_at_rest(value: float, in_flight: float, t_rest: float, interp: str, causes=()) -> Outcome:
    """A zero or cancellation of positions the paper argues at rest, judged on the states continued to rest.

    ``value`` is the residual at rest (its size when it fails), ``in_flight`` the same residual
    from the last samples, ``t_rest`` the seconds of continued locking it took.
    """
    tol = rule_tolerance("cancellation")
    margin = tol - abs(value)
    side = "within" if margin >= 0 else "beyond"
    text = (
        f"at rest (shape locked {t_rest:.1f} s more, velocities below {rule_tolerance('at_rest'):g}): {value:.3g}, "
        f"{side} the {tol:g} tolerance by {abs(margin):.2g} ({abs(value) / tol:.0%} of it); at the last sample, "
        f"still moving: {in_flight:.3g}. {interp}"
    )
    return Outcome(0.0, float(value), abs(value) <= tol, tol, text, tuple(causes))


def design(paper: float, ours: float, locked: float, interp: str, causes=()) -> Outcome:
    """A design argument about rates (1/s): the locked duration must cover five time constants (Sec. 4.4.2).

    ``paper`` is the slowest rate the paper's argument uses, ``ours`` the slowest rate of the
    system; it holds when ``locked >= 5 / ours``, the paper's own criterion with our rate.
    """
    need = 5.0 / ours
    text = (
        f"slowest rate {ours:.4g} 1/s{_pct(ours, paper)}: time constant {1 / ours:.3g} s (paper {1 / paper:.3g} s); "
        f"five of them take {need:.3g} s against {locked:g} s of locking, which leaves exp(-{locked * ours:.2f}) = "
        f"{math.exp(-locked * ours):.1%} of a section's velocity. {interp}"
    )
    return Outcome(float(paper), float(ours), locked >= need, "design", text, tuple(causes))


def direction(along: float, off: float, interp: str, causes=()) -> Outcome:
    """Net motion along an axis: ``|off| / |along|`` within the ``direction`` rule, and some motion along it."""
    tol = rule_tolerance("direction")
    ratio = abs(off) / abs(along) if along else math.inf
    holds = ratio <= tol and abs(along) > rule_tolerance("cancellation")
    text = f"along {along:+.4g}, off the axis {off:.3g} ({ratio:.1%} of it). {interp}"
    return Outcome(0.0, ratio, bool(holds), tol, text, tuple(causes))


def exact(paper: str, ours: str, holds: bool, interp: str, causes=()) -> Outcome:
    """A symbolic, sign or count statement: holds or not, no tolerance."""
    return Outcome(paper, ours, bool(holds), "exact", interp, tuple(causes))


def reading(ev) -> str:
    """The reading of the garbled Eq. 17 in force."""
    return f"Eq. 17 read as '{ev.cfg['sigmoid']}' with s = {ev.cfg['slope']:g} 1/s"
