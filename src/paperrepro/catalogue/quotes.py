"""Where the paper makes each claim, in its own words (standard library only).

:data:`QUOTES` maps a claim id of :data:`paperrepro.catalogue.claims.CLAIMS` to ``(where, quote)``:
``where`` names the section, equation or figure; ``quote`` is a sentence (or the clause that
makes the claim) copied verbatim from the paper's text, whitespace normalised only, long enough
to be found there (a test searches ``paper.txt`` for each).  Every ``paper`` claim has one;
findings (checks of our own) have none.  The paper's inline mathematics is kept as printed
(LaTeX source of the text), so that the quote can be found.
"""

from __future__ import annotations

import re

__all__ = ["QUOTES", "normalise", "quote_of"]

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

QUOTES: dict[str, tuple[str, str]] = {
    # Sec. 1
    "orientation_fixed": (
        "Sec. 1.2",
        "In fact, this system can locomote in the plane independently along two perpendicular directions provided "
        "that one designs the right input, or gait, and also specifies the location of the friction pads along the "
        "system's links; however, the system cannot change its orientation.",
    ),
    "two_directions": (
        "Sec. 1.2",
        "In fact, this system can locomote in the plane independently along two perpendicular directions provided "
        "that one designs the right input, or gait",
    ),
    "roller_driftless": (
        "Sec. 1.1",
        "Whereas the roller racer is a driftless mechanical system, a key ingredient for our proposed motion "
        "planning is the existence of drift in the dynamics of the system",
    ),
    # Sec. 2
    "matrices_symmetric": (
        "Sec. 2.5, Eqs. 5-6",
        r"Note that both the Rayleigh power function matrix, $\mathcal{D}(q)$, and the mass matrix, $\mathcal{M}(q)$, "
        "that were, respectively, defined in Eqs. (5) and (6) are symmetric matrices.",
    ),
    "kinetic_energy_sec4_1": (
        "Sec. 4.1",
        r"one can determine the kinetic energy as $\mathcal{L}(q, \dot{q}) = M(\dot{x}^2 + \dot{y}^2) + \left(J + "
        r"M(L \cos \phi_1)^2 \right) \dot{\theta}^2 + \left(J + M(L \sin \phi_1)^2 \right) \dot{\phi}_1^2$",
    ),
    "lemma1_mass_nonsingular": (
        "Sec. 2.5, Lemma 1",
        "Any top left square submatrix of the mass matrix is nonsingular.",
    ),
    "terms_shape_only": (
        "Sec. 2.6, Eq. 16",
        "It is worth noting that in the above reduced equations of motion, the drift, push, and cross terms are only "
        "a function of the base variables",
    ),
    # Sec. 3
    "input_interfaces_smooth": (
        "Sec. 3.1, Eq. 17, Fig. 2",
        "At the interface between the active and locked segments, it is assumed that the time derivatives, up to "
        "second order, of all the base variable trajectories are zero.",
    ),
    "gait_mirrored": (
        "Sec. 3.1, Definition 3",
        "Moreover, the graphs of the active sections are mirrored about a vertical line located at the midpoint of "
        "the middle locked section.",
    ),
    "gait_cyclic": (
        "Sec. 3.1, Eq. 18",
        "following conditions are deduced: each subsegment is cyclic, the entire input is cyclic",
    ),
    # Secs. 4.1-4.3
    "printed_terms_sec4_1": (
        "Sec. 4.1",
        "For evaluating the frictional forces, we start by computing the velocity components parallel and "
        "perpendicular to the links at the friction pads.",
    ),
    "printed_terms_eq22": (
        "Sec. 4.2, Eq. 22",
        r"Thus, solving for the accelerations, $\ddot{\xi}$, one can use Eq. (16) to evaluate the drift, push, and "
        "cross term to get",
    ),
    "prop1_x_even": ("Sec. 4.3, Prop. 1, Fig. 3", _FIG3),
    "prop1_y_odd": ("Sec. 4.3, Prop. 1, Fig. 3", _FIG3),
    "prop1_theta_odd": ("Sec. 4.3, Prop. 1, Fig. 3", _FIG3),
    "table1_unique_choice": (
        "Sec. 4.3, Table 1",
        r"Indeed we were able to verify that the *only* valid choice is $\hat{\gamma}_x = \hat{\xi}_x = 1$, "
        r"$\hat{\gamma}_y = \hat{\xi}_y = -1$, and $\hat{\gamma}_\theta = \hat{\xi}_\theta = -1$",
    ),
    # Sec. 4.4
    "y_gait_net_x_theta": (
        "Sec. 4.4.4",
        r"In Secs. 4.4.1 and 4.4.2, we proved that the system does not translate along x nor does it rotate. Thus, "
        r"we have $x\Delta = \theta\Delta = 0$.",
    ),
    "printed_terms_sec4_4_1": (
        "Sec. 4.4.1",
        "Utilizing the above conditions and equating the relevant terms to zero, we get",
    ),
    "pads_y_gait": (
        "Sec. 4.4.1, Eq. 25",
        "The solution that ensures the first three conditions are satisfied is given by",
    ),
    "printed_terms_eq26": (
        "Sec. 4.4.2, Eq. 26",
        "Having, identified the location of the friction pads that ensures no motion along x and θ , we focus our "
        "analysis on the y degree of freedom. Plugging the symmetric configuration parameters from Eq. (25) into the "
        "y equation of motion, we get",
    ),
    "gamma_d_positive": (
        "Sec. 4.4.2",
        "Given that friction coefficients are positive, then the drift term, Γ_d , is positive for any input.",
    ),
    "locked_exponential_decay": (
        "Sec. 4.4.2",
        "if the system has any initial velocity along y , this velocity will decay exponentially with a time "
        "constant equivalent to the reciprocal of the drift term",
    ),
    "fig4_example": (
        "Sec. 4.4.2, Fig. 4",
        r"For instance, if a robot's parameters are such that, $d/L = -1/3$ and the ratio of the coefficients of "
        r"friction is such that $\nu/\mu = 1/2$, then the maximum allowed value for the input angle is "
        r"$\phi(t) \leq \phi_{\text{allowable}}$, as depicted in Fig. 4.",
    ),
    "push_one_signed_dL1": (
        "Sec. 4.4.3, Fig. 4",
        r"that the input angle $|\phi_1| \leq \pi/2$ so that the push term maintains the same sign.",
    ),
    "y_gait_structure": (
        "Sec. 4.4.3, Eq. 27",
        "Using Eq. (18), the active sections are 5 s long and the locked sections are 10 s long.",
    ),
    "y_gait_time_constant": (
        "Sec. 4.4.3",
        r"For the range of input, the maximum value for the drift term is $\Gamma_p \leq 2.0$; hence, for the "
        r"duration of the locked sections should be $T \geq 10.0$ s.",
    ),
    "y_gait_locked_sufficient": (
        "Sec. 4.4.3",
        "The proposed gait in Eq. (27) satisfies this condition since the length of the locked sections is 10 s.",
    ),
    "y_gait_push_sign": (
        "Sec. 4.4.3",
        "one can verify that the drift term, Γ_d , is always positive while the push term, Γ_p , remains negative "
        "for the entire gait.",
    ),
    "y_gait_net_y": (
        "Sec. 4.4.4, Fig. 5",
        r"This difference is depicted by the dashed line in Fig. 5 where the net motion along the y direction at the "
        r"end of the gait is $y\Delta = 0.372$.",
    ),
    "y_gait_rest_after_locked": (
        "Sec. 4.4.4, Fig. 6",
        "then drifts through the locked section till t_{15} , it reaches rest again but at the folded configuration",
    ),
    "y_gait_first_half_larger": ("Sec. 4.4.4, Fig. 6", _HALVES),
    "y_gait_drift_higher_second": ("Sec. 4.4.4, Fig. 5", _HALVES),
    "webots_identical_motion": (
        "Sec. 4.4.4, Fig. 7",
        "Inputting the above gait into the system yields identical motion similar to the motion explained above.",
    ),
    "fig7_y_cycles": (
        "Sec. 4.4.4, Fig. 7",
        "Note that as expected, the robot locomotes along the y direction without any motion along the other fiber "
        "variables, x and θ .",
    ),
    # Sec. 4.5
    "x_conditions_unsatisfiable": (
        "Sec. 4.5",
        "Unfortunately, there exists no solution that will simultaneously satisfy the above conditions.",
    ),
    "pads_x_gait": (
        "Sec. 4.5.1, Eq. 29",
        r"Inspecting the push term, $x\gamma_{\phi_1}$, in Sec. 4.2, it is maximized by setting",
    ),
    "max_time_constant_rest": (
        "Sec. 4.5.2",
        "Since each of the degrees of freedom has its own time constant, we should take the maximum time constant "
        "for all degrees of freedom to ensure that the system has come to rest at the end of each locked section.",
    ),
    "printed_terms_a_d": (
        "Sec. 4.5.2, A_D",
        "For the condition given in Eq. (29), the drift terms are denoted by the diagonal terms of the following "
        "matrix:",
    ),
    "drift_time_constants": ("Sec. 4.5.2, Fig. 8", _DRIFT),
    "drift_average_x": ("Sec. 4.5.2", _DRIFT),
    "drift_average_y": ("Sec. 4.5.2", _DRIFT),
    "drift_average_theta": ("Sec. 4.5.2", _DRIFT),
    "locked_duration": (
        "Sec. 4.5.2",
        "Thus, the locked portion of a proposed gait of a duration of 10 s should be adequate.",
    ),
    "x_gait_structure": (
        "Sec. 4.5.3, Eq. 30",
        "The proposed gait will have at least 16 sections, eight locked sections, and eight active sections.",
    ),
    "x_gait_rest_at_30": (
        "Sec. 4.5.4",
        "At the end of this portion of the gait, at 30 s, the system comes to rest.",
    ),
    "x_gait_theta_restored_60": ("Sec. 4.5.4, Fig. 10", _AT_60),
    "x_gait_translated_at_60": ("Sec. 4.5.4, Fig. 10", _AT_60),
    "x_gait_identity_x": ("Sec. 4.5.4", _IDENT),
    "x_gait_identity_y": ("Sec. 4.5.4", _IDENT),
    "x_gait_identity_theta": ("Sec. 4.5.4", _IDENT),
    "x_gait_net_x": ("Sec. 4.5.4, Fig. 9", _XNET),
    "x_gait_net_y": ("Sec. 4.5.4, Fig. 9", _XNET),
    "x_gait_net_theta": ("Sec. 4.5.4, Fig. 9", _XNET),
    "fig11_x_cycles": (
        "Sec. 4.5.4, Fig. 11",
        "It is clear that the overall motion is along the x direction even though, as expected, there is "
        "intermediate motion along the other fiber variables, y and θ .",
    ),
    # Sec. 4.6
    "roller_y_gait_no_motion": (
        "Sec. 4.6, Fig. 12(a)",
        "the gait given in Eq. (27), which produced motion along the y direction when implemented on our system, "
        "produced *no* net motion when implemented on the roller racer.",
    ),
    "roller_zero_phase_shift": (
        "Sec. 4.6, Fig. 12(a)",
        "this result is anticipated since the roller racer is a single-input system and thus produces zero "
        "“geometric phase-shift” for cyclic motion",
    ),
    "roller_x_gait_similar": (
        "Sec. 4.6, Fig. 12(b)",
        "As for the gait given in Eq. (30) that produced a net motion along the x axis, when implemented on the "
        "roller racer, a similar behavior is seen in the simulation.",
    ),
    "roller_x_gait_larger": (
        "Sec. 4.6, Fig. 12(b)",
        "the roller racer, as expected produces a larger net motion since it does not have any frictional, i.e., "
        "dissipative forces in the system.",
    ),
    # Secs. 5-6
    "three_link_verified": (
        "Sec. 5",
        "the authors have verified the above that the motion planning analysis presented in this paper is adequate "
        "for also planar systems with three links.",
    ),
    "only_desired_direction": (
        "Sec. 6",
        "The gaits were designed to exploit the drift in the system so that a net motion was produced only along "
        "the desired direction.",
    ),
    "drift_mechanism": (
        "Sec. 4.6",
        "This is an important property of our proposed system, specifically how drift in the system produced nonzero "
        "net motion.",
    ),
    "table1_x_entries": ("Sec. 4.3, Table 1", "Table 1 The only valid choice for the two-link example"),
    "table1_y_entries": ("Sec. 4.3, Table 1", "Table 1 The only valid choice for the two-link example"),
    "table1_theta_entries": ("Sec. 4.3, Table 1", "Table 1 The only valid choice for the two-link example"),
    "pads_equal_distance": (
        "Sec. 4.4.1",
        "Referring to Fig. 1, this above configuration refers to symmetric robots, that is, the friction pads are "
        "located at the same distance away from the interlink joint.",
    ),
    "roller_penalty_no_slip": (
        "Sec. 4.6",
        r"however, to model the nonholonomic constraints, we set $\nu = 10000$ and $\mu = 0$.",
    ),
}


def normalise(text: str) -> str:
    """Whitespace collapsed to single spaces (the only change a quote may make to the paper's text)."""
    return re.sub(r"\s+", " ", str(text)).strip()


def quote_of(claim_id: str) -> tuple[str, str]:
    """``(where, quote)`` of a claim, ``("", "")`` for a finding."""
    return QUOTES.get(claim_id, ("", ""))
