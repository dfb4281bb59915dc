"""Vocabulary of the claims catalogue (standard library only): the tolerance rules stated once, the verdicts,
the values of ``kind`` and ``measure``, and :class:`ClaimSpec`, one entry of the catalogue (loaded by
:mod:`paperrepro.catalogue.claims` from ``catalogue/data/claims.toml``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

__all__ = [
    "ClaimSpec",
    "PAPER_KIND",
    "FINDING_KIND",
    "NUMERIC",
    "QUALITATIVE",
    "KINDS",
    "MEASURES",
    "TOLERANCE_RULES",
    "TABLE1_TERMS",
    "printed_tolerance",
    "rule_tolerance",
    "VERDICTS",
    "STATUS_OF_VERDICT",
    "verdicts",
]

VERDICTS = ("reproduced", "not_reproduced", "not_judged", "not_meaningful")
"""A row's verdict (``claims.csv`` column ``verdict``): ``not_judged``, the paper's value assumes parameters the
run changed (shown for comparison); ``not_meaningful``, a cause makes the measured value meaningless."""

STATUS_OF_VERDICT = {
    "reproduced": "reproduced",
    "not_reproduced": "not_reproduced",
    "not_judged": "qualitative",
    "not_meaningful": "qualitative",
}
"""Verdict -> ``status``, the output contract's column (``qualitative``: not judged)."""


def verdicts(claims):
    """The ``verdict`` column of a ``claims.csv`` table; from ``status`` for a table written without it.

    ``status`` ``qualitative`` reads as ``not_judged``; the other values are verdicts already.
    """
    if "verdict" in claims.columns:
        return claims["verdict"]
    return claims["status"].replace({"qualitative": "not_judged"})


TABLE1_TERMS = ("drift_x", "drift_y", "drift_theta", "push_dphi1", "cross_dphi1_theta")
"""The terms of Table 1's columns, in the order of the printed entries' tuples (the cross term's variable ratio is
that of theta_dot phi_dot); the entries themselves are the ``value`` of claims ``table1_<eq>_entries``."""

# One statement per tolerance rule; numbers where the rule has one (None: taken from the print).
TOLERANCE_RULES = {
    "printed": (None, "half a unit of the last printed digit of the paper's number"),
    "cancellation": (
        5e-4,
        "a zero (or an identity) the paper argues exactly: judged at the precision of its printed "
        "results, half a unit of the third decimal (x Delta = -0.452)",
    ),
    "symmetry": (1e-9, "integrator error: the property is exact (a symmetry or an exact zero of the forcing)"),
    "rate": (1e-4, "relative error of a fitted exponential rate: integrator error over a locked section"),
    "exact": (0.0, "exact: symbolic (sympy) or a count/sign, no tolerance"),
    "rest": (math.exp(-5), "at rest: speed below exp(-5) of its value at the section start (Sec. 4.4.2, 5 tau)"),
    "no_motion": (0.01, "no net motion: below 1 % of the viscous robot's net distance under the same gait"),
    "model_gap": (1e-2, "two models of one system agree: end positions within 1e-2 m"),
    "integrator": (1e-6, "integrator level of the roller models: a distance (m) or speed (m/s) below 1e-6"),
    "at_rest": (
        1e-9,
        "at rest: a state is continued with the shape locked until every velocity (m/s, rad/s) is below 1e-9; "
        "what is left to drift is then below 1e-9 / 0.36 = 3e-9 m at the slowest rate of the drift matrix",
    ),
    "direction": (
        0.05,
        "motion along an axis: the net displacement off that axis is below 5 % of the displacement along it "
        "(within 2.9 degrees of the axis)",
    ),
    "drift_mechanism": (
        0.25,
        "drift is the mechanism: the net motion falls with every slowing of the gait, and slowed 16 times it keeps "
        "below a quarter of it (a driftless, kinematic motion would keep all of it: net motion depends on the path "
        "of the shape, not on its speed)",
    ),
    "turn_in_place": (
        1e-3,
        "a turn in place: ends at rest within 1e-3 m of its start in x and y, turned by at least 0.1 rad, in our "
        "integration and in MuJoCo's",
    ),
    "bound": (None, "a bound the paper states: holds when ours lies on the stated side of the printed number"),
    "design": (
        None,
        "a design argument in the limit the paper argues: the paper's own criterion (rest after five time "
        "constants, Sec. 4.4.2) applied with our time constant",
    ),
    "engine": (
        1e-6,
        "two engines, one model: final x, y (m) and theta (rad) of MuJoCo at its fine step within 1e-6 of our "
        "integration (2.5e-6 of the gaits' ~0.4 m net motion; MuJoCo's own RK4 error is ~2e-7 at 5e-3 s)",
    ),
}


def rule_tolerance(rule: str) -> float:
    """The number of a tolerance rule (:data:`TOLERANCE_RULES`)."""
    tol = TOLERANCE_RULES[rule][0]
    if tol is None:
        raise ValueError(f"rule {rule!r} takes its tolerance from the printed number: use printed_tolerance")
    return tol


def printed_tolerance(text: str) -> float:
    """Half a unit of the last printed digit: ``"0.372" -> 5e-4``, ``"2.0" -> 0.05``, ``"10" -> 0.5``."""
    digits = text.strip().lstrip("+-")
    decimals = len(digits.split(".")[1]) if "." in digits else 0
    return 0.5 * 10.0**-decimals


@dataclass(frozen=True)
class ClaimSpec:
    """One claim of the catalogue (``catalogue/data/claims.toml``), its fields as named there (``id`` is ``claim_id``).

    ``where`` names the section, equation or figure of ``quote``, a sentence (or the clause that makes the
    claim) copied verbatim from the paper's text, whitespace normalised only, its inline mathematics kept as
    printed (LaTeX source), long enough to be found there (a test searches ``paper.txt`` for each); findings
    have neither.  ``value`` is the paper's printed value as printed (``"0.372"``) or the printed data a
    check compares with (Table 1's entries), None where the claim states none; ``check`` the name of its
    check function; ``perturbation`` the named change of its inputs that flips its verdict; ``group`` the
    number of the paper's section it is listed under.
    """

    claim_id: str
    section: str
    kind: str
    measure: str
    tolerance: str
    description: str
    depends: tuple = ()
    reads: tuple = ()
    where: str = ""
    quote: str = ""
    value: object = field(default=None, compare=False)
    check: str = ""
    perturbation: str = ""
    group: str = ""


PAPER_KIND, FINDING_KIND, NUMERIC, QUALITATIVE = "paper", "finding", "numeric", "qualitative"
"""The values of ``kind`` and ``measure``."""
KINDS, MEASURES = (PAPER_KIND, FINDING_KIND), (NUMERIC, QUALITATIVE)
