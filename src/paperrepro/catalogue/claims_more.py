"""Claims of the introduction, Sec. 2, Sec. 3 and the conclusions, and the rest of Secs. 4.4-4.6
(standard library only): the sentences a second reading of the paper found checkable (issue 23).
:mod:`paperrepro.catalogue.claims` appends them to :data:`~paperrepro.catalogue.claims.CLAIMS`.
"""

from __future__ import annotations

from .claim_rules import (
    DERIVATION,
    NUMERIC,
    PAPER_KIND,
    QUALITATIVE,
    XGAIT,
    ClaimSpec,
    claim,
)

# shorthand for the rows below
_P, _N, _Q, _DER, _c = PAPER_KIND, NUMERIC, QUALITATIVE, DERIVATION, claim

__all__ = ["MORE_CLAIMS"]

MORE_CLAIMS: tuple[ClaimSpec, ...] = (
    _c(
        "orientation_fixed",
        "Sec. 1.2",
        _P,
        _Q,
        "cancellation",
        "the robot cannot change its orientation",
        (),
        ("turning_stroke",),
    ),
    _c(
        "two_directions",
        "Sec. 1.2",
        _P,
        _Q,
        "direction",
        "the robot locomotes along two perpendicular directions (y-gait along y, x-gait along x)",
        XGAIT,
        ("y_gait", "x_gait"),
    ),
    _c(
        "roller_driftless",
        "Sec. 1.1",
        _P,
        _Q,
        "integrator",
        "the roller racer is driftless: with the shape locked it does not move",
        (),
        ("roller_exact_x_gait",),
    ),
    _c(
        "lemma1_mass_nonsingular",
        "Sec. 2.5, Lemma 1",
        _P,
        _Q,
        "exact",
        "every top-left square submatrix of the mass matrix is nonsingular",
        (),
        _DER,
    ),
    _c(
        "gait_mirrored",
        "Sec. 3.1, Definition 3",
        _P,
        _Q,
        "symmetry",
        "the active sections mirror each other about the middle of the middle locked section",
        (),
        ("y_gait",),
    ),
    _c(
        "y_gait_structure",
        "Sec. 4.4.3, Eq. 27",
        _P,
        _Q,
        "exact",
        "active sections 5 s long, locked sections 10 s long",
        ("active_start", "active_end", "kappa"),
        ("y_gait",),
    ),
    _c(
        "max_time_constant_rest",
        "Sec. 4.5.2",
        _P,
        _N,
        "design",
        "the largest time constant of the drift terms (1/0.75 s) sizes the locked sections for rest",
        XGAIT,
        _DER,
    ),
    _c(
        "x_gait_rest_at_30",
        "Sec. 4.5.4",
        _P,
        _Q,
        "rest",
        "at 30 s the robot comes to rest",
        XGAIT,
        ("x_gait",),
    ),
    _c(
        "roller_zero_phase_shift",
        "Sec. 4.6, Fig. 12(a)",
        _P,
        _Q,
        "integrator",
        "the single-input roller racer has zero geometric phase shift for cyclic motion",
        (),
        ("roller_exact_y_gait",),
    ),
    _c(
        "roller_x_gait_similar",
        "Sec. 4.6, Fig. 12(b)",
        _P,
        _Q,
        "direction",
        "under the x-gait the roller racer behaves similarly: net motion along x",
        (),
        ("x_gait", "roller_exact_x_gait"),
    ),
    _c(
        "only_desired_direction",
        "Sec. 6",
        _P,
        _Q,
        "cancellation",
        "net motion only along the desired direction (the other fiber variables back to 0 at rest)",
        XGAIT,
        ("y_gait", "x_gait"),
    ),
    _c(
        "matrices_symmetric",
        "Sec. 2.5, Eqs. 5-6",
        _P,
        _Q,
        "exact",
        "the Rayleigh and mass matrices are symmetric",
        (),
        _DER,
    ),
    _c(
        "kinetic_energy_sec4_1",
        "Sec. 4.1",
        _P,
        _Q,
        "exact",
        "the two-link kinetic energy as printed equals the derived one",
        (),
        _DER,
    ),
)
