"""Vocabulary of the claims catalogue (standard library only): the paper's printed values, the
tolerance rules stated once, and :class:`ClaimSpec` (see :mod:`paperrepro.catalogue.claims`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = [
    "ClaimSpec",
    "claim",
    "PAPER",
    "PAPER_KIND",
    "FINDING_KIND",
    "NUMERIC",
    "QUALITATIVE",
    "DERIVATION",
    "TOLERANCE_RULES",
    "ROBOT",
    "TABLE1_TERMS",
    "STEP",
    "XGAIT",
    "YGAIT",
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


ROBOT = ("mass", "inertia", "half_length", "mu", "nu", "pad")
STEP = ("sigmoid", "slope", "active_start", "active_end", "phi_from", "phi_to", "kappa")
XGAIT = ROBOT + STEP + ("x_period",)
YGAIT = ROBOT + STEP

# The paper's printed values as printed (text keeps the printed precision), compared against only.
PAPER = {
    "table1_choice": (1, -1, -1),
    "y_gait_net_y": "0.372",
    "x_gait_net_x": "-0.452",
    "x_gait_net_y": "0",
    "x_gait_net_theta": "0",
    "drift_averages": {"x": "3.91", "y": "0.75", "theta": "0.75"},
    "locked_duration": "10",
    "y_gait_tau_max": "2.0",
    "fig4_example": {"dL": -1.0 / 3.0, "ratio": 0.5},
    "roller_nu": "10000",
    # Table 1, as printed: per equation, the coefficient ratio of drift_x, drift_y, drift_theta, push_dphi1,
    # cross_dphi1_theta, the ratio of the variable each multiplies, their products, and the left-hand side
    "table1": {
        "x": {"coefficient": (1, -1, -1, -1, 0), "variable": (1, -1, -1, -1, 1), "product": (1, 1, 1, 1, 0), "lhs": 1},
        "y": {
            "coefficient": (-1, 1, 1, 1, 0),
            "variable": (1, -1, -1, -1, 1),
            "product": (-1, -1, -1, -1, 0),
            "lhs": -1,
        },
        "theta": {
            "coefficient": (-1, 1, 1, 1, -1),
            "variable": (1, -1, -1, -1, 1),
            "product": (-1, -1, -1, -1, -1),
            "lhs": -1,
        },
    },
}
TABLE1_TERMS = ("drift_x", "drift_y", "drift_theta", "push_dphi1", "cross_dphi1_theta")
"""The terms of Table 1's columns, in order (the cross term's variable ratio is that of theta_dot phi_dot)."""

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
    """One claim: where the paper makes it, what it is, what it reads, and (a ``paper`` claim) the paper's words.

    ``where`` names the section, equation or figure of ``quote``, a sentence (or the clause that makes the
    claim) copied verbatim from the paper's text, whitespace normalised only, its inline mathematics kept as
    printed (LaTeX source), long enough to be found there (a test searches ``paper.txt`` for each); findings
    have neither.
    """

    claim_id: str
    section: str
    kind: str
    measure: str
    rule: str
    description: str
    depends: tuple = ()
    reads: tuple = ()
    where: str = ""
    quote: str = ""


def claim(
    claim_id, *, section, kind, measure, rule, description, where="", quote="", depends=(), reads=()
) -> ClaimSpec:
    """A catalogue entry, every field but the id named (``depends``, ``reads``: any iterable of names)."""
    return ClaimSpec(claim_id, section, kind, measure, rule, description, tuple(depends), tuple(reads), where, quote)


PAPER_KIND, FINDING_KIND, NUMERIC, QUALITATIVE = "paper", "finding", "numeric", "qualitative"
"""The values of ``kind`` and ``measure``."""
DERIVATION = ("derivation",)
"""``reads`` of a claim that needs only the symbolic derivation."""
