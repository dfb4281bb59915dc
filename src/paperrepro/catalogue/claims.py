"""The claims catalogue (standard library only): every claim of the paper's Secs. 3-5 and figure
captions, and our own findings, with the inputs and configuration keys each one reads.

Each entry names its fields (:class:`~.claim_rules.ClaimSpec`): ``section``, ``kind``, ``measure``, ``rule``,
``description``, for a ``paper`` claim ``where`` and ``quote`` (the paper's words, verbatim), ``depends`` and
``reads``.  The checks themselves live in :mod:`paperrepro.studies.claims`, one small function per claim,
attached here with :func:`check` by their names (a check is named as its claim).  The workflow reads
:data:`CLAIM_EXPERIMENTS` and :data:`CLAIM_TABLES` at parse time for the inputs of rule ``compute_claims``.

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
    them shows the claim for comparison (verdict ``not_judged``) instead of judging it.  Statements
    that hold for any parameters (symmetries, the sign of Gamma_d, the structure of the inputs)
    depend on none and are judged in every run.
``rule``
    the tolerance rule applied by code, stated once in :data:`TOLERANCE_RULES`.
``where``, ``quote``
    the section, equation or figure, and the paper's sentence there that makes the claim (verbatim,
    whitespace normalised only, inline mathematics as printed); findings have neither.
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

# the paper's sentences that several claims quote
_FIG3 = (
    r"it is clear from Fig. 3 that $x(\phi_1) = x(\bar{\phi}_1)$ while $y(\phi_1) = -y(\bar{\phi}_1)$ and "
    r"$\theta(\phi_1) = -\theta(\bar{\phi}_1)$"
)
_DRIFT = (
    r"For the parameter set given in Eq. (21), the estimate of the time constants is given by "
    r"$x\bar{\gamma}_x = 3.91rd$, and $y\bar{\gamma}_y = \theta\bar{\gamma}_\theta = 0.75rd$."
)
_AT_60 = (
    r"Hence, at $t = 60$ s, the two-link system has a straight configuration, its orientation is restored to the "
    r"initial orientation, and it has translated along both the x and y direction."
)
_IDENT = "Since, we are starting from a straight configuration and from a similar orientation, we have the following:"
_XNET = (
    r"Hence, after completing the entire proposed gait in Eq. (30), we have ${}_x\Delta = -0.452$ while "
    r"${}_y\Delta = {}_\theta\Delta = 0$."
)
_HALVES = (
    r"This is due to the drift term, dotted line in Fig. 5, being higher in the second section, thus shortening "
    r"the motion along y , that is, $y\Delta_a > y\Delta_b$."
)

CLAIMS: tuple[ClaimSpec, ...] = (
    claim(
        "input_interfaces_smooth",
        section="Sec. 3.1, Eq. 17, Fig. 2",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="symmetry",
        description="derivatives up to second order vanish at the active/locked interfaces",
        where="Sec. 3.1, Eq. 17, Fig. 2",
        quote=(
            "At the interface between the active and locked segments, it is assumed that the time derivatives, up to "
            "second order, of all the base variable trajectories are zero."
        ),
    ),
    claim(
        "gait_cyclic",
        section="Sec. 3.1, Definition 3, Eq. 18",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="symmetry",
        description="each subsegment and the entire input are cyclic",
        where="Sec. 3.1, Eq. 18",
        quote="following conditions are deduced: each subsegment is cyclic, the entire input is cyclic",
        reads=("y_gait", "x_gait"),
    ),
    claim(
        "terms_shape_only",
        section="Sec. 2.6, 4.2, Eq. 16",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="drift, push and cross terms depend on the base variable phi only",
        where="Sec. 2.6, Eq. 16",
        quote=(
            "It is worth noting that in the above reduced equations of motion, the drift, push, and cross terms are only "
            "a function of the base variables"
        ),
        reads=DERIVATION,
    ),
    claim(
        "printed_terms_sec4_1",
        section="Sec. 4.1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="kinetic energy and pad velocities as printed",
        where="Sec. 4.1",
        quote=(
            "For evaluating the frictional forces, we start by computing the velocity components parallel and "
            "perpendicular to the links at the friction pads."
        ),
        reads=("erratum",),
    ),
    claim(
        "printed_terms_eq22",
        section="Sec. 4.2, Eq. 22",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="drift, push and cross terms as printed",
        where="Sec. 4.2, Eq. 22",
        quote=(
            r"Thus, solving for the accelerations, $\ddot{\xi}$, one can use Eq. (16) to evaluate the drift, push, and "
            "cross term to get"
        ),
        reads=("erratum",),
    ),
    claim(
        "printed_terms_sec4_4_1",
        section="Sec. 4.4.1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the y-gait pad conditions as printed",
        where="Sec. 4.4.1",
        quote="Utilizing the above conditions and equating the relevant terms to zero, we get",
        reads=("erratum",),
    ),
    claim(
        "printed_terms_eq26",
        section="Eq. 26",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="Gamma_d and Gamma_p as printed",
        where="Sec. 4.4.2, Eq. 26",
        quote=(
            "Having, identified the location of the friction pads that ensures no motion along x and θ , we focus our "
            "analysis on the y degree of freedom. Plugging the symmetric configuration parameters from Eq. (25) into the "
            "y equation of motion, we get"
        ),
        reads=("erratum",),
    ),
    claim(
        "printed_terms_a_d",
        section="Sec. 4.5.2, A_D",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the drift matrix for d1 = d2 as printed",
        where="Sec. 4.5.2, A_D",
        quote=(
            "For the condition given in Eq. (29), the drift terms are denoted by the diagonal terms of the following "
            "matrix:"
        ),
        reads=("erratum",),
    ),
    claim(
        "prop1_x_even",
        section="Prop. 1, Fig. 3",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="symmetry",
        description="x(r_bar) = x(r)",
        where="Sec. 4.3, Prop. 1, Fig. 3",
        quote=_FIG3,
        reads=("symmetry",),
    ),
    claim(
        "prop1_y_odd",
        section="Prop. 1, Fig. 3",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="symmetry",
        description="y(r_bar) = -y(r)",
        where="Sec. 4.3, Prop. 1, Fig. 3",
        quote=_FIG3,
        reads=("symmetry",),
    ),
    claim(
        "prop1_theta_odd",
        section="Prop. 1, Fig. 3",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="symmetry",
        description="theta(r_bar) = -theta(r)",
        where="Sec. 4.3, Prop. 1, Fig. 3",
        quote=_FIG3,
        reads=("symmetry",),
    ),
    claim(
        "table1_unique_choice",
        section="Sec. 4.3, Table 1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="only valid sign choice (+1, -1, -1)",
        where="Sec. 4.3, Table 1",
        quote=(
            r"Indeed we were able to verify that the *only* valid choice is $\hat{\gamma}_x = \hat{\xi}_x = 1$, "
            r"$\hat{\gamma}_y = \hat{\xi}_y = -1$, and $\hat{\gamma}_\theta = \hat{\xi}_\theta = -1$"
        ),
        reads=("symmetry",),
    ),
    claim(
        "pads_y_gait",
        section="Eq. 25",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="d1 = -d2 nulls the x, theta push and coupling terms",
        where="Sec. 4.4.1, Eq. 25",
        quote="The solution that ensures the first three conditions are satisfied is given by",
        reads=DERIVATION,
    ),
    claim(
        "pads_x_gait",
        section="Eq. 29",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="d1 = d2 maximises the x push term",
        where="Sec. 4.5.1, Eq. 29",
        quote=r"Inspecting the push term, $x\gamma_{\phi_1}$, in Sec. 4.2, it is maximized by setting",
        reads=DERIVATION,
    ),
    claim(
        "x_conditions_unsatisfiable",
        section="Sec. 4.5",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="no pad placement nulls the y and theta push/coupling terms simultaneously",
        where="Sec. 4.5",
        quote="Unfortunately, there exists no solution that will simultaneously satisfy the above conditions.",
        reads=DERIVATION,
    ),
    claim(
        "y_gait_net_x_theta",
        section="Sec. 4.4, 4.4.4",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="symmetry",
        description="x Delta = theta Delta = 0 (x, theta stay 0)",
        where="Sec. 4.4.4",
        quote=(
            r"In Secs. 4.4.1 and 4.4.2, we proved that the system does not translate along x nor does it rotate. Thus, "
            r"we have $x\Delta = \theta\Delta = 0$."
        ),
        reads=("y_gait",),
    ),
    claim(
        "gamma_d_positive",
        section="Sec. 4.4.2",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="Gamma_d > 0 for any input",
        where="Sec. 4.4.2",
        quote="Given that friction coefficients are positive, then the drift term, Γ_d , is positive for any input.",
        reads=DERIVATION,
    ),
    claim(
        "locked_exponential_decay",
        section="Sec. 4.4.2, 4.4.4",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="rate",
        description="in locked sections y velocity decays exponentially with time constant 1/Gamma_d",
        where="Sec. 4.4.2",
        quote=(
            "if the system has any initial velocity along y , this velocity will decay exponentially with a time "
            "constant equivalent to the reciprocal of the drift term"
        ),
        reads=DERIVATION + ("y_gait",),
    ),
    claim(
        "fig4_example",
        section="Sec. 4.4.2, Fig. 4",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="d/L = -1/3, nu/mu = 1/2: a phi_allowable < pi/2 bounds the input (Gamma_p changes sign)",
        where="Sec. 4.4.2, Fig. 4",
        quote=(
            r"For instance, if a robot's parameters are such that, $d/L = -1/3$ and the ratio of the coefficients of "
            r"friction is such that $\nu/\mu = 1/2$, then the maximum allowed value for the input angle is "
            r"$\phi(t) \leq \phi_{\text{allowable}}$, as depicted in Fig. 4."
        ),
        reads=DERIVATION,
    ),
    claim(
        "push_one_signed_dL1",
        section="Sec. 4.4.3, Fig. 4",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="for d/L = 1 (Eq. 21) |phi_1| <= pi/2 keeps Gamma_p one-signed, and the y-gait stays below pi/2",
        where="Sec. 4.4.3, Fig. 4",
        quote=r"that the input angle $|\phi_1| \leq \pi/2$ so that the push term maintains the same sign.",
        depends=ROBOT + ("phi_to",),
        reads=DERIVATION + ("y_gait",),
    ),
    claim(
        "y_gait_time_constant",
        section="Sec. 4.4.3",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="bound",
        description="largest time constant 1/Gamma_d over the y-gait's range is 2.0 s, hence T >= 10 s",
        where="Sec. 4.4.3",
        quote=(
            r"For the range of input, the maximum value for the drift term is $\Gamma_p \leq 2.0$; hence, for the "
            r"duration of the locked sections should be $T \geq 10.0$ s."
        ),
        depends=("mass", "mu", "nu", "phi_from", "phi_to"),
        reads=DERIVATION + ("y_gait",),
    ),
    claim(
        "y_gait_locked_sufficient",
        section="Sec. 4.4.3",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the 10 s locked sections satisfy T >= 5 tau_d",
        where="Sec. 4.4.3",
        quote="The proposed gait in Eq. (27) satisfies this condition since the length of the locked sections is 10 s.",
        depends=YGAIT,
        reads=DERIVATION + ("y_gait",),
    ),
    claim(
        "y_gait_push_sign",
        section="Sec. 4.4.3",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="Gamma_d > 0 and Gamma_p one-signed along the y-gait",
        where="Sec. 4.4.3",
        quote=(
            "one can verify that the drift term, Γ_d , is always positive while the push term, Γ_p , remains negative "
            "for the entire gait."
        ),
        depends=YGAIT,
        reads=DERIVATION + ("y_gait",),
    ),
    claim(
        "y_gait_net_y",
        section="Sec. 4.4.4, Fig. 5",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="printed",
        description="y Delta = 0.372",
        where="Sec. 4.4.4, Fig. 5",
        quote=(
            r"This difference is depicted by the dashed line in Fig. 5 where the net motion along the y direction at the "
            r"end of the gait is $y\Delta = 0.372$."
        ),
        depends=YGAIT,
        reads=("y_gait",),
    ),
    claim(
        "y_gait_first_half_larger",
        section="Sec. 4.4.4, Fig. 6",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="y Delta_a > y Delta_b",
        where="Sec. 4.4.4, Fig. 6",
        quote=_HALVES,
        depends=YGAIT,
        reads=("y_gait",),
    ),
    claim(
        "y_gait_drift_higher_second",
        section="Sec. 4.4.4, Fig. 5",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the drift term Gamma_d is higher in the second section",
        where="Sec. 4.4.4, Fig. 5",
        quote=_HALVES,
        depends=YGAIT,
        reads=DERIVATION + ("y_gait",),
    ),
    claim(
        "y_gait_rest_after_locked",
        section="Sec. 4.4.4, Fig. 6",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="rest",
        description="the robot reaches rest again at the end of each locked section (t15, t30)",
        where="Sec. 4.4.4, Fig. 6",
        quote="then drifts through the locked section till t_{15} , it reaches rest again but at the folded configuration",
        depends=YGAIT,
        reads=("y_gait",),
    ),
    claim(
        "fig7_y_cycles",
        section="Sec. 4.4.4, Fig. 7",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="symmetry",
        description="over several cycles the robot moves along y without motion along x and theta",
        where="Sec. 4.4.4, Fig. 7",
        quote=(
            "Note that as expected, the robot locomotes along the y direction without any motion along the other fiber "
            "variables, x and θ ."
        ),
        reads=("y_gait_cycles",),
    ),
    claim(
        "drift_time_constants",
        section="Sec. 4.5.2, Fig. 8",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="printed",
        description="averages of the drift terms over |phi| <= pi: x 3.91, y = theta 0.75",
        where="Sec. 4.5.2, Fig. 8",
        quote=_DRIFT,
        depends=ROBOT,
        reads=DERIVATION,
    ),
    claim(
        "drift_average_x",
        section="Sec. 4.5.2",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="printed",
        description="x drift average 3.91",
        where="Sec. 4.5.2",
        quote=_DRIFT,
        depends=ROBOT,
        reads=DERIVATION,
    ),
    claim(
        "drift_average_y",
        section="Sec. 4.5.2",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="printed",
        description="y drift average 0.75",
        where="Sec. 4.5.2",
        quote=_DRIFT,
        depends=ROBOT,
        reads=DERIVATION,
    ),
    claim(
        "drift_average_theta",
        section="Sec. 4.5.2",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="printed",
        description="theta drift average 0.75",
        where="Sec. 4.5.2",
        quote=_DRIFT,
        depends=ROBOT,
        reads=DERIVATION,
    ),
    claim(
        "locked_duration",
        section="Sec. 4.5.2",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="rest",
        description="a 10 s locked section lets the robot come to rest (the x-gait)",
        where="Sec. 4.5.2",
        quote="Thus, the locked portion of a proposed gait of a duration of 10 s should be adequate.",
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "x_gait_structure",
        section="Sec. 4.5.3",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="Eq. 30 has 8 active and 8 locked sections and equal |phi| at its nonzero values",
        where="Sec. 4.5.3, Eq. 30",
        quote="The proposed gait will have at least 16 sections, eight locked sections, and eight active sections.",
        reads=("x_gait",),
    ),
    claim(
        "x_gait_theta_restored_60",
        section="Sec. 4.5.4",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="cancellation",
        description="theta Delta_a + theta Delta_b = 0 (orientation restored at 60 s)",
        where="Sec. 4.5.4, Fig. 10",
        quote=_AT_60,
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "x_gait_translated_at_60",
        section="Sec. 4.5.4, Fig. 10",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="cancellation",
        description="at 60 s straight, translated along x and y",
        where="Sec. 4.5.4, Fig. 10",
        quote=_AT_60,
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "x_gait_identity_x",
        section="Sec. 4.5.4",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="cancellation",
        description="x Delta_a + x Delta_b = x Delta_c + x Delta_d",
        where="Sec. 4.5.4",
        quote=_IDENT,
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "x_gait_identity_y",
        section="Sec. 4.5.4",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="cancellation",
        description="y Delta_a + y Delta_b = -(y Delta_c + y Delta_d)",
        where="Sec. 4.5.4",
        quote=_IDENT,
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "x_gait_identity_theta",
        section="Sec. 4.5.4",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="cancellation",
        description="theta Delta_c + theta Delta_d = 0",
        where="Sec. 4.5.4",
        quote=_IDENT,
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "x_gait_net_x",
        section="Sec. 4.5.4",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="printed",
        description="x Delta = -0.452",
        where="Sec. 4.5.4, Fig. 9",
        quote=_XNET,
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "x_gait_net_y",
        section="Sec. 4.5.4",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="cancellation",
        description="y Delta = 0 (at rest)",
        where="Sec. 4.5.4, Fig. 9",
        quote=_XNET,
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "x_gait_net_theta",
        section="Sec. 4.5.4",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="cancellation",
        description="theta Delta = 0 (at rest)",
        where="Sec. 4.5.4, Fig. 9",
        quote=_XNET,
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "fig11_x_cycles",
        section="Sec. 4.5.4, Fig. 11",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="direction",
        description="over several cycles the overall motion is along x",
        where="Sec. 4.5.4, Fig. 11",
        quote=(
            "It is clear that the overall motion is along the x direction even though, as expected, there is "
            "intermediate motion along the other fiber variables, y and θ ."
        ),
        depends=XGAIT + ("cycles",),
        reads=("x_gait_cycles",),
    ),
    claim(
        "roller_y_gait_no_motion",
        section="Sec. 4.6, Fig. 12a",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="no_motion",
        description="roller racer: no net motion (y-gait)",
        where="Sec. 4.6, Fig. 12(a)",
        quote=(
            "the gait given in Eq. (27), which produced motion along the y direction when implemented on our system, "
            "produced *no* net motion when implemented on the roller racer."
        ),
        reads=("y_gait", "roller_y_gait"),
    ),
    claim(
        "roller_x_gait_larger",
        section="Sec. 4.6, Fig. 12b",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="roller racer: larger net motion than the viscous robot (x-gait)",
        where="Sec. 4.6, Fig. 12(b)",
        quote=(
            "the roller racer, as expected produces a larger net motion since it does not have any frictional, i.e., "
            "dissipative forces in the system."
        ),
        reads=("x_gait", "roller_x_gait"),
    ),
    claim(
        "three_link_verified",
        section="Sec. 5",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the motion planning analysis is verified for three links (both interlink angles used)",
        where="Sec. 5",
        quote=(
            "the authors have verified the above that the motion planning analysis presented in this paper is adequate "
            "for also planar systems with three links."
        ),
        reads=("three_link_summary",),
    ),
    claim(
        "webots_identical_motion",
        section="Sec. 4.4.4, Fig. 7; Sec. 4.5.4, Fig. 11",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="engine",
        description="an independent physics engine (the paper: WEBOTS, viscous interaction) running the gaits yields identical "
        "motion (here: MuJoCo against our integration of Eq. 16)",
        where="Sec. 4.4.4, Fig. 7",
        quote="Inputting the above gait into the system yields identical motion similar to the motion explained above.",
        reads=("engine_check",),
    ),
    claim(
        "engine_agrees_y_gait",
        section="Sec. 4.4.4, Fig. 7 (independent engine)",
        kind=FINDING_KIND,
        measure=NUMERIC,
        rule="engine",
        description="MuJoCo and our integration of Eq. 16 end the y-gait in the same state (max |difference| of x, y, theta)",
        reads=("engine_check",),
    ),
    claim(
        "engine_agrees_x_gait",
        section="Sec. 4.5.4, Fig. 11 (independent engine)",
        kind=FINDING_KIND,
        measure=NUMERIC,
        rule="engine",
        description="MuJoCo and our integration of Eq. 16 end the x-gait in the same state (max |difference| of x, y, theta)",
        reads=("engine_check",),
    ),
    claim(
        "engine_converges",
        section="Figs. 7 and 11 (independent engine)",
        kind=FINDING_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the MuJoCo-derivation difference shrinks as MuJoCo's step halves (smallest observed order; RK4: 4)",
        reads=("engine_check",),
    ),
    claim(
        "roller_exact_y_gait_no_motion",
        section="Sec. 4.6, Fig. 12a",
        kind=FINDING_KIND,
        measure=QUALITATIVE,
        rule="integrator",
        description="exact no-slip roller racer: no net motion for the y-gait",
        reads=("roller_exact_y_gait",),
    ),
    claim(
        "roller_penalty_is_roller_racer_x",
        section="Sec. 4.6",
        kind=FINDING_KIND,
        measure=NUMERIC,
        rule="model_gap",
        description="the penalty model (nu = 1e4) stands for the no-slip roller racer under the x-gait",
        reads=("roller_x_gait", "roller_exact_x_gait"),
    ),
    claim(
        "roller_x_gait_at_rest",
        section="Sec. 4.6, Fig. 12b",
        kind=FINDING_KIND,
        measure=NUMERIC,
        rule="integrator",
        description="the roller racer is at rest at the end of the x-gait",
        reads=("roller_exact_x_gait",),
    ),
    claim(
        "printed_y_gait_time_constant",
        section="Sec. 4.4.3, Eq. 26",
        kind=FINDING_KIND,
        measure=NUMERIC,
        rule="printed",
        description="the paper's 2.0 s follows its printed Gamma_d",
        depends=("mass", "mu", "nu", "phi_from", "phi_to"),
        reads=DERIVATION,
    ),
    claim(
        "printed_fig4_example",
        section="Sec. 4.4.2, Fig. 4, Eq. 26",
        kind=FINDING_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the Fig. 4 example's phi_allowable follows the printed Gamma_p",
        reads=DERIVATION,
    ),
    claim(
        "printed_y_gait_net_y",
        section="Sec. 4.4.4, Eq. 26",
        kind=FINDING_KIND,
        measure=NUMERIC,
        rule="printed",
        description="the paper's 0.372 follows its printed Gamma_d, Gamma_p",
        depends=YGAIT,
        reads=DERIVATION,
    ),
    claim(
        "printed_drift_averages",
        section="Sec. 4.5.2, A_D",
        kind=FINDING_KIND,
        measure=NUMERIC,
        rule="printed",
        description="the paper's 3.91, 0.75, 0.75 follow its printed A_D",
        depends=ROBOT,
        reads=DERIVATION,
    ),
    claim(
        "printed_drift_higher_second",
        section="Sec. 4.4.4, Eq. 26",
        kind=FINDING_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="'drift higher in the second section' follows the printed Gamma_d",
        depends=YGAIT,
        reads=DERIVATION + ("y_gait",),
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
