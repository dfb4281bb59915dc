"""The claims catalogue (standard library only): every claim of the paper's Secs. 3-5 and figure
captions, and our own findings, with the inputs and configuration keys each one reads.

The checks themselves live in :mod:`paperrepro.studies.claims`, one small function per claim,
attached here with :func:`check` by their names (a check is named as its claim).  The workflow reads :data:`CLAIM_EXPERIMENTS` and
:data:`CLAIM_TABLES` at parse time for the inputs of rule ``compute_claims``.

Vocabulary
----------
``kind``
    ``paper``: a statement the paper makes; ``finding``: a check of our own (about our models or
    about which of the paper's expressions one of its numbers follows).
``measure``
    ``numeric``: the paper prints a number (``0.372``, ``= 0``), compared at its printed precision;
    ``qualitative``: a definite statement without a printed number (an equality of symbols, a sign,
    "larger", "no solution", "verified"), checked by a computation that can fail.
``depends``
    config keys whose paper values the claim's expected outcome assumes: a run that changes one of
    them shows the claim for comparison (status ``not_judged``) instead of judging it.  Statements
    that hold for any parameters (symmetries, the sign of Gamma_d, the structure of the inputs)
    depend on none and are judged in every run.
``rule``
    the tolerance rule applied by code, stated once in :data:`TOLERANCE_RULES`.
"""

from __future__ import annotations

from collections.abc import Callable

__all__ = [
    "ClaimSpec",
    "CLAIMS",
    "CHECKS",
    "PAPER",
    "TOLERANCE_RULES",
    "CLAIM_EXPERIMENTS",
    "CLAIM_TABLES",
    "check",
    "printed_tolerance",
    "rule_tolerance",
    "spec",
]

from .claim_rules import (
    DERIVATION,
    FINDING_KIND,
    NUMERIC,
    PAPER,
    PAPER_KIND,
    QUALITATIVE,
    ROBOT,
    TOLERANCE_RULES,
    XGAIT,
    YGAIT,
    ClaimSpec,
    claim,
    printed_tolerance,
    rule_tolerance,
)
from .claims_more import MORE_CLAIMS

# shorthand for the rows below
_P, _F, _N, _Q, _DER, _c = PAPER_KIND, FINDING_KIND, NUMERIC, QUALITATIVE, DERIVATION, claim

CLAIMS: tuple[ClaimSpec, ...] = (
    _c(
        "input_interfaces_smooth",
        "Sec. 3.1, Eq. 17, Fig. 2",
        _P,
        _Q,
        "symmetry",
        "derivatives up to second order vanish at the active/locked interfaces",
        (),
        (),
    ),
    _c(
        "gait_cyclic",
        "Sec. 3.1, Definition 3, Eq. 18",
        _P,
        _Q,
        "symmetry",
        "each subsegment and the entire input are cyclic",
        (),
        ("y_gait", "x_gait"),
    ),
    _c(
        "terms_shape_only",
        "Sec. 2.6, 4.2, Eq. 16",
        _P,
        _Q,
        "exact",
        "drift, push and cross terms depend on the base variable phi only",
        (),
        _DER,
    ),
    _c(
        "printed_terms_sec4_1",
        "Sec. 4.1",
        _P,
        _Q,
        "exact",
        "kinetic energy and pad velocities as printed",
        (),
        ("erratum",),
    ),
    _c(
        "printed_terms_eq22",
        "Sec. 4.2, Eq. 22",
        _P,
        _Q,
        "exact",
        "drift, push and cross terms as printed",
        (),
        ("erratum",),
    ),
    _c(
        "printed_terms_sec4_4_1",
        "Sec. 4.4.1",
        _P,
        _Q,
        "exact",
        "the y-gait pad conditions as printed",
        (),
        ("erratum",),
    ),
    _c("printed_terms_eq26", "Eq. 26", _P, _Q, "exact", "Gamma_d and Gamma_p as printed", (), ("erratum",)),
    _c(
        "printed_terms_a_d",
        "Sec. 4.5.2, A_D",
        _P,
        _Q,
        "exact",
        "the drift matrix for d1 = d2 as printed",
        (),
        ("erratum",),
    ),
    _c("prop1_x_even", "Prop. 1, Fig. 3", _P, _Q, "symmetry", "x(r_bar) = x(r)", (), ("symmetry",)),
    _c("prop1_y_odd", "Prop. 1, Fig. 3", _P, _Q, "symmetry", "y(r_bar) = -y(r)", (), ("symmetry",)),
    _c("prop1_theta_odd", "Prop. 1, Fig. 3", _P, _Q, "symmetry", "theta(r_bar) = -theta(r)", (), ("symmetry",)),
    _c(
        "table1_unique_choice",
        "Sec. 4.3, Table 1",
        _P,
        _Q,
        "exact",
        "only valid sign choice (+1, -1, -1)",
        (),
        ("symmetry",),
    ),
    _c("pads_y_gait", "Eq. 25", _P, _Q, "exact", "d1 = -d2 nulls the x, theta push and coupling terms", (), _DER),
    _c("pads_x_gait", "Eq. 29", _P, _Q, "exact", "d1 = d2 maximises the x push term", (), _DER),
    _c(
        "x_conditions_unsatisfiable",
        "Sec. 4.5",
        _P,
        _Q,
        "exact",
        "no pad placement nulls the y and theta push/coupling terms simultaneously",
        (),
        _DER,
    ),
    _c(
        "y_gait_net_x_theta",
        "Sec. 4.4, 4.4.4",
        _P,
        _N,
        "symmetry",
        "x Delta = theta Delta = 0 (x, theta stay 0)",
        (),
        ("y_gait",),
    ),
    _c("gamma_d_positive", "Sec. 4.4.2", _P, _Q, "exact", "Gamma_d > 0 for any input", (), _DER),
    _c(
        "locked_exponential_decay",
        "Sec. 4.4.2, 4.4.4",
        _P,
        _Q,
        "rate",
        "in locked sections y velocity decays exponentially with time constant 1/Gamma_d",
        (),
        _DER + ("y_gait",),
    ),
    _c(
        "fig4_example",
        "Sec. 4.4.2, Fig. 4",
        _P,
        _Q,
        "exact",
        "d/L = -1/3, nu/mu = 1/2: a phi_allowable < pi/2 bounds the input (Gamma_p changes sign)",
        (),
        _DER,
    ),
    _c(
        "push_one_signed_dL1",
        "Sec. 4.4.3, Fig. 4",
        _P,
        _Q,
        "exact",
        "for d/L = 1 (Eq. 21) |phi_1| <= pi/2 keeps Gamma_p one-signed, and the y-gait stays below pi/2",
        ROBOT + ("phi_to",),
        _DER + ("y_gait",),
    ),
    _c(
        "y_gait_time_constant",
        "Sec. 4.4.3",
        _P,
        _N,
        "bound",
        "largest time constant 1/Gamma_d over the y-gait's range is 2.0 s, hence T >= 10 s",
        ("mass", "mu", "nu", "phi_from", "phi_to"),
        _DER + ("y_gait",),
    ),
    _c(
        "y_gait_locked_sufficient",
        "Sec. 4.4.3",
        _P,
        _Q,
        "exact",
        "the 10 s locked sections satisfy T >= 5 tau_d",
        YGAIT,
        _DER + ("y_gait",),
    ),
    _c(
        "y_gait_push_sign",
        "Sec. 4.4.3",
        _P,
        _Q,
        "exact",
        "Gamma_d > 0 and Gamma_p one-signed along the y-gait",
        YGAIT,
        _DER + ("y_gait",),
    ),
    _c("y_gait_net_y", "Sec. 4.4.4, Fig. 5", _P, _N, "printed", "y Delta = 0.372", YGAIT, ("y_gait",)),
    _c("y_gait_first_half_larger", "Sec. 4.4.4, Fig. 6", _P, _Q, "exact", "y Delta_a > y Delta_b", YGAIT, ("y_gait",)),
    _c(
        "y_gait_drift_higher_second",
        "Sec. 4.4.4, Fig. 5",
        _P,
        _Q,
        "exact",
        "the drift term Gamma_d is higher in the second section",
        YGAIT,
        _DER + ("y_gait",),
    ),
    _c(
        "y_gait_rest_after_locked",
        "Sec. 4.4.4, Fig. 6",
        _P,
        _Q,
        "rest",
        "the robot reaches rest again at the end of each locked section (t15, t30)",
        YGAIT,
        ("y_gait",),
    ),
    _c(
        "fig7_y_cycles",
        "Sec. 4.4.4, Fig. 7",
        _P,
        _Q,
        "symmetry",
        "over several cycles the robot moves along y without motion along x and theta",
        (),
        ("y_gait_cycles",),
    ),
    _c(
        "drift_time_constants",
        "Sec. 4.5.2, Fig. 8",
        _P,
        _N,
        "printed",
        "averages of the drift terms over |phi| <= pi: x 3.91, y = theta 0.75",
        ROBOT,
        _DER,
    ),
    _c("drift_average_x", "Sec. 4.5.2", _P, _N, "printed", "x drift average 3.91", ROBOT, _DER),
    _c("drift_average_y", "Sec. 4.5.2", _P, _N, "printed", "y drift average 0.75", ROBOT, _DER),
    _c("drift_average_theta", "Sec. 4.5.2", _P, _N, "printed", "theta drift average 0.75", ROBOT, _DER),
    _c(
        "locked_duration",
        "Sec. 4.5.2",
        _P,
        _Q,
        "rest",
        "a 10 s locked section lets the robot come to rest (the x-gait)",
        XGAIT,
        ("x_gait",),
    ),
    _c(
        "x_gait_structure",
        "Sec. 4.5.3",
        _P,
        _Q,
        "exact",
        "Eq. 30 has 8 active and 8 locked sections and equal |phi| at its nonzero values",
        (),
        ("x_gait",),
    ),
    _c(
        "x_gait_theta_restored_60",
        "Sec. 4.5.4",
        _P,
        _Q,
        "cancellation",
        "theta Delta_a + theta Delta_b = 0 (orientation restored at 60 s)",
        XGAIT,
        ("x_gait",),
    ),
    _c(
        "x_gait_translated_at_60",
        "Sec. 4.5.4, Fig. 10",
        _P,
        _Q,
        "cancellation",
        "at 60 s straight, translated along x and y",
        XGAIT,
        ("x_gait",),
    ),
    _c(
        "x_gait_identity_x",
        "Sec. 4.5.4",
        _P,
        _Q,
        "cancellation",
        "x Delta_a + x Delta_b = x Delta_c + x Delta_d",
        XGAIT,
        ("x_gait",),
    ),
    _c(
        "x_gait_identity_y",
        "Sec. 4.5.4",
        _P,
        _Q,
        "cancellation",
        "y Delta_a + y Delta_b = -(y Delta_c + y Delta_d)",
        XGAIT,
        ("x_gait",),
    ),
    _c(
        "x_gait_identity_theta",
        "Sec. 4.5.4",
        _P,
        _Q,
        "cancellation",
        "theta Delta_c + theta Delta_d = 0",
        XGAIT,
        ("x_gait",),
    ),
    _c("x_gait_net_x", "Sec. 4.5.4", _P, _N, "printed", "x Delta = -0.452", XGAIT, ("x_gait",)),
    _c("x_gait_net_y", "Sec. 4.5.4", _P, _N, "cancellation", "y Delta = 0 (at rest)", XGAIT, ("x_gait",)),
    _c("x_gait_net_theta", "Sec. 4.5.4", _P, _N, "cancellation", "theta Delta = 0 (at rest)", XGAIT, ("x_gait",)),
    _c(
        "fig11_x_cycles",
        "Sec. 4.5.4, Fig. 11",
        _P,
        _Q,
        "direction",
        "over several cycles the overall motion is along x",
        XGAIT + ("cycles",),
        ("x_gait_cycles",),
    ),
    _c(
        "roller_y_gait_no_motion",
        "Sec. 4.6, Fig. 12a",
        _P,
        _Q,
        "no_motion",
        "roller racer: no net motion (y-gait)",
        (),
        ("y_gait", "roller_y_gait"),
    ),
    _c(
        "roller_x_gait_larger",
        "Sec. 4.6, Fig. 12b",
        _P,
        _Q,
        "exact",
        "roller racer: larger net motion than the viscous robot (x-gait)",
        (),
        ("x_gait", "roller_x_gait"),
    ),
    _c(
        "three_link_verified",
        "Sec. 5",
        _P,
        _Q,
        "exact",
        "the motion planning analysis is verified for three links (both interlink angles used)",
        (),
        ("three_link_summary",),
    ),
    _c(
        "webots_identical_motion",
        "Sec. 4.4.4, Fig. 7; Sec. 4.5.4, Fig. 11",
        _P,
        _Q,
        "engine",
        "an independent physics engine (the paper: WEBOTS, viscous interaction) running the gaits yields identical "
        "motion (here: MuJoCo against our integration of Eq. 16)",
        (),
        ("engine_check",),
    ),
    _c(
        "engine_agrees_y_gait",
        "Sec. 4.4.4, Fig. 7 (independent engine)",
        _F,
        _N,
        "engine",
        "MuJoCo and our integration of Eq. 16 end the y-gait in the same state (max |difference| of x, y, theta)",
        (),
        ("engine_check",),
    ),
    _c(
        "engine_agrees_x_gait",
        "Sec. 4.5.4, Fig. 11 (independent engine)",
        _F,
        _N,
        "engine",
        "MuJoCo and our integration of Eq. 16 end the x-gait in the same state (max |difference| of x, y, theta)",
        (),
        ("engine_check",),
    ),
    _c(
        "engine_converges",
        "Figs. 7 and 11 (independent engine)",
        _F,
        _Q,
        "exact",
        "the MuJoCo-derivation difference shrinks as MuJoCo's step halves (smallest observed order; RK4: 4)",
        (),
        ("engine_check",),
    ),
    _c(
        "roller_exact_y_gait_no_motion",
        "Sec. 4.6, Fig. 12a",
        _F,
        _Q,
        "integrator",
        "exact no-slip roller racer: no net motion for the y-gait",
        (),
        ("roller_exact_y_gait",),
    ),
    _c(
        "roller_penalty_is_roller_racer_x",
        "Sec. 4.6",
        _F,
        _N,
        "model_gap",
        "the penalty model (nu = 1e4) stands for the no-slip roller racer under the x-gait",
        (),
        ("roller_x_gait", "roller_exact_x_gait"),
    ),
    _c(
        "roller_x_gait_at_rest",
        "Sec. 4.6, Fig. 12b",
        _F,
        _N,
        "integrator",
        "the roller racer is at rest at the end of the x-gait",
        (),
        ("roller_exact_x_gait",),
    ),
    _c(
        "printed_y_gait_time_constant",
        "Sec. 4.4.3, Eq. 26",
        _F,
        _N,
        "printed",
        "the paper's 2.0 s follows its printed Gamma_d",
        ("mass", "mu", "nu", "phi_from", "phi_to"),
        _DER,
    ),
    _c(
        "printed_fig4_example",
        "Sec. 4.4.2, Fig. 4, Eq. 26",
        _F,
        _Q,
        "exact",
        "the Fig. 4 example's phi_allowable follows the printed Gamma_p",
        (),
        _DER,
    ),
    _c(
        "printed_y_gait_net_y",
        "Sec. 4.4.4, Eq. 26",
        _F,
        _N,
        "printed",
        "the paper's 0.372 follows its printed Gamma_d, Gamma_p",
        YGAIT,
        _DER,
    ),
    _c(
        "printed_drift_averages",
        "Sec. 4.5.2, A_D",
        _F,
        _N,
        "printed",
        "the paper's 3.91, 0.75, 0.75 follow its printed A_D",
        ROBOT,
        _DER,
    ),
    _c(
        "printed_drift_higher_second",
        "Sec. 4.4.4, Eq. 26",
        _F,
        _Q,
        "exact",
        "'drift higher in the second section' follows the printed Gamma_d",
        YGAIT,
        _DER + ("y_gait",),
    ),
)

CLAIMS += MORE_CLAIMS

_BY_ID = {c.claim_id: c for c in CLAIMS}
CHECKS: dict[str, Callable] = {}

CLAIM_EXPERIMENTS = (
    "y_gait",
    "x_gait",
    "y_gait_cycles",
    "x_gait_cycles",
    "roller_y_gait",
    "roller_x_gait",
    "roller_exact_y_gait",
    "roller_exact_x_gait",
    "turning_stroke",
)
"""Simulations (``simulate/<name>.csv``) rule ``compute_claims`` reads."""

CLAIM_TABLES = {
    "symmetry": "analyse/symmetry.csv",
    "sensitivity": "analyse/sensitivity.csv",
    "roller_summary": "analyse/roller_summary.csv",
    "three_link_summary": "analyse/three_link_summary.csv",
    "erratum": "derive/erratum.csv",
    "engine_check": "analyse/engine_check.csv",
    "theta_gait_summary": "analyse/theta_gait.csv",
    "roller_convergence": "analyse/roller_convergence.csv",
}
"""Other tables it reads (path in the run folder); none of them depends on ``claims.csv``."""


def spec(claim_id: str) -> ClaimSpec:
    """The catalogue entry of a claim (KeyError names the unknown id)."""
    try:
        return _BY_ID[claim_id]
    except KeyError:
        raise KeyError(f"claim {claim_id!r} is not in the catalogue") from None


def check(fn: Callable) -> Callable:
    """Decorator: attach ``fn`` as the check of the catalogued claim its name is (each claim has exactly one)."""
    claim_id = fn.__name__
    spec(claim_id)
    if claim_id in CHECKS and CHECKS[claim_id] is not fn:
        raise ValueError(f"claim {claim_id!r} already has a check ({CHECKS[claim_id].__module__})")
    CHECKS[claim_id] = fn
    return fn
