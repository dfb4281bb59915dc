"""Claims of the introduction, Sec. 2, Sec. 3 and the conclusions, and the rest of Secs. 4.4-4.6
(standard library only): the sentences a second reading of the paper found checkable, and the
checks that make drift as the mechanism, Table 1's entries, the pads' distances from the joint and
the no-slip penalty testable.
:mod:`paperrepro.catalogue.claims` appends them to :data:`~paperrepro.catalogue.claims.CLAIMS`.
"""

from __future__ import annotations

from .claim_rules import (
    DERIVATION,
    FINDING_KIND,
    NUMERIC,
    PAPER_KIND,
    QUALITATIVE,
    XGAIT,
    ClaimSpec,
    claim,
)

__all__ = ["MORE_CLAIMS"]

MORE_CLAIMS: tuple[ClaimSpec, ...] = (
    claim(
        "orientation_fixed",
        section="Sec. 1.2",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="cancellation",
        description="the robot cannot change its orientation",
        where="Sec. 1.2",
        quote=(
            "In fact, this system can locomote in the plane independently along two perpendicular directions provided "
            "that one designs the right input, or gait, and also specifies the location of the friction pads along the "
            "system's links; however, the system cannot change its orientation."
        ),
        reads=("turning_stroke",),
    ),
    claim(
        "theta_gait_turns",
        section="Sec. 1.2",
        kind=FINDING_KIND,
        measure=QUALITATIVE,
        rule="turn_in_place",
        description="a gait of the paper's allowable segments (Eqs. 17-18), found by search, turns the robot in place "
        "(evidence against orientation_fixed)",
        reads=("theta_gait_summary",),
    ),
    claim(
        "two_directions",
        section="Sec. 1.2",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="direction",
        description="the robot locomotes along two perpendicular directions (y-gait along y, x-gait along x)",
        where="Sec. 1.2",
        quote=(
            "In fact, this system can locomote in the plane independently along two perpendicular directions provided "
            "that one designs the right input, or gait"
        ),
        depends=XGAIT,
        reads=("y_gait", "x_gait"),
    ),
    claim(
        "roller_driftless",
        section="Sec. 1.1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="integrator",
        description="the roller racer is driftless: with the shape locked it does not move",
        where="Sec. 1.1",
        quote=(
            "Whereas the roller racer is a driftless mechanical system, a key ingredient for our proposed motion "
            "planning is the existence of drift in the dynamics of the system"
        ),
        reads=("roller_exact_x_gait",),
    ),
    claim(
        "lemma1_mass_nonsingular",
        section="Sec. 2.5, Lemma 1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="every top-left square submatrix of the mass matrix is nonsingular",
        where="Sec. 2.5, Lemma 1",
        quote="Any top left square submatrix of the mass matrix is nonsingular.",
        reads=DERIVATION,
    ),
    claim(
        "gait_mirrored",
        section="Sec. 3.1, Definition 3",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="symmetry",
        description="the active sections mirror each other about the middle of the middle locked section",
        where="Sec. 3.1, Definition 3",
        quote=(
            "Moreover, the graphs of the active sections are mirrored about a vertical line located at the midpoint of "
            "the middle locked section."
        ),
        reads=("y_gait",),
    ),
    claim(
        "y_gait_structure",
        section="Sec. 4.4.3, Eq. 27",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="active sections 5 s long, locked sections 10 s long",
        where="Sec. 4.4.3, Eq. 27",
        quote="Using Eq. (18), the active sections are 5 s long and the locked sections are 10 s long.",
        depends=("active_start", "active_end", "kappa"),
        reads=("y_gait",),
    ),
    claim(
        "max_time_constant_rest",
        section="Sec. 4.5.2",
        kind=PAPER_KIND,
        measure=NUMERIC,
        rule="design",
        description="the largest time constant of the drift terms (1/0.75 s) sizes the locked sections for rest",
        where="Sec. 4.5.2",
        quote=(
            "Since each of the degrees of freedom has its own time constant, we should take the maximum time constant "
            "for all degrees of freedom to ensure that the system has come to rest at the end of each locked section."
        ),
        depends=XGAIT,
        reads=DERIVATION,
    ),
    claim(
        "x_gait_rest_at_30",
        section="Sec. 4.5.4",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="rest",
        description="at 30 s the robot comes to rest",
        where="Sec. 4.5.4",
        quote="At the end of this portion of the gait, at 30 s, the system comes to rest.",
        depends=XGAIT,
        reads=("x_gait",),
    ),
    claim(
        "roller_zero_phase_shift",
        section="Sec. 4.6, Fig. 12(a)",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="integrator",
        description="the single-input roller racer has zero geometric phase shift for cyclic motion",
        where="Sec. 4.6, Fig. 12(a)",
        quote=(
            "this result is anticipated since the roller racer is a single-input system and thus produces zero "
            "“geometric phase-shift” for cyclic motion"
        ),
        reads=("roller_exact_y_gait",),
    ),
    claim(
        "roller_x_gait_similar",
        section="Sec. 4.6, Fig. 12(b)",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="direction",
        description="under the x-gait the roller racer behaves similarly: net motion along x",
        where="Sec. 4.6, Fig. 12(b)",
        quote=(
            "As for the gait given in Eq. (30) that produced a net motion along the x axis, when implemented on the "
            "roller racer, a similar behavior is seen in the simulation."
        ),
        reads=("x_gait", "roller_exact_x_gait"),
    ),
    claim(
        "only_desired_direction",
        section="Sec. 6",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="direction",
        description="net motion only along the desired direction (off-axis motion within the direction rule, as Fig. 11's)",
        where="Sec. 6",
        quote=(
            "The gaits were designed to exploit the drift in the system so that a net motion was produced only along "
            "the desired direction."
        ),
        depends=XGAIT,
        reads=("y_gait", "x_gait"),
    ),
    claim(
        "matrices_symmetric",
        section="Sec. 2.5, Eqs. 5-6",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the Rayleigh and mass matrices are symmetric",
        where="Sec. 2.5, Eqs. 5-6",
        quote=(
            r"Note that both the Rayleigh power function matrix, $\mathcal{D}(q)$, and the mass matrix, $\mathcal{M}(q)$, "
            "that were, respectively, defined in Eqs. (5) and (6) are symmetric matrices."
        ),
        reads=DERIVATION,
    ),
    claim(
        "drift_mechanism",
        section="Sec. 4.6; Secs. 1.1, 6",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="drift_mechanism",
        description="drift produces the net motion: the y-gait slowed 1, 2, 4, 8, 16 times moves less each time, towards 0",
        where="Sec. 4.6",
        quote=(
            "This is an important property of our proposed system, specifically how drift in the system produced nonzero "
            "net motion."
        ),
        reads=DERIVATION,
    ),
    claim(
        "table1_x_entries",
        section="Sec. 4.3, Table 1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="Table 1's printed entries of the x equation, one by one",
        where="Sec. 4.3, Table 1",
        quote="Table 1 The only valid choice for the two-link example",
        reads=("symmetry",),
    ),
    claim(
        "table1_y_entries",
        section="Sec. 4.3, Table 1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="Table 1's printed entries of the y equation, one by one",
        where="Sec. 4.3, Table 1",
        quote="Table 1 The only valid choice for the two-link example",
        reads=("symmetry",),
    ),
    claim(
        "table1_theta_entries",
        section="Sec. 4.3, Table 1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="Table 1's printed entries of the theta equation, one by one",
        where="Sec. 4.3, Table 1",
        quote="Table 1 The only valid choice for the two-link example",
        reads=("symmetry",),
    ),
    claim(
        "pads_equal_distance",
        section="Sec. 4.4.1, Eq. 25",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="d1 = -d2 puts the two pads at the same distance from the interlink joint",
        where="Sec. 4.4.1",
        quote=(
            "Referring to Fig. 1, this above configuration refers to symmetric robots, that is, the friction pads are "
            "located at the same distance away from the interlink joint."
        ),
    ),
    claim(
        "roller_penalty_no_slip",
        section="Sec. 4.6",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="model_gap",
        description="the penalty nu = 1e4, mu = 0 models the no-slip constraints: the gap to the exact roller racer shrinks as "
        "nu grows and is within the model_gap rule at nu = 1e4 (y-gait)",
        where="Sec. 4.6",
        quote=r"however, to model the nonholonomic constraints, we set $\nu = 10000$ and $\mu = 0$.",
        reads=("roller_convergence",),
    ),
    claim(
        "kinetic_energy_sec4_1",
        section="Sec. 4.1",
        kind=PAPER_KIND,
        measure=QUALITATIVE,
        rule="exact",
        description="the two-link kinetic energy as printed equals the derived one",
        where="Sec. 4.1",
        quote=(
            r"one can determine the kinetic energy as $\mathcal{L}(q, \dot{q}) = M(\dot{x}^2 + \dot{y}^2) + \left(J + "
            r"M(L \cos \phi_1)^2 \right) \dot{\theta}^2 + \left(J + M(L \sin \phi_1)^2 \right) \dot{\phi}_1^2$"
        ),
        reads=DERIVATION,
    ),
)
