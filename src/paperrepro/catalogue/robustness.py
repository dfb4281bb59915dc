"""Config keys of the robustness study (``snakemake --cores 2 robustness``); standard library only."""

from __future__ import annotations

__all__ = ["ROBUSTNESS_KEYS", "ROBUSTNESS_PLANNER"]

ROBUSTNESS_KEYS = (
    "robustness_seed",
    "robustness_worlds",
    "robustness_worlds_other",
    "robustness_mu",
    "robustness_nu",
    "robustness_pad",
    "robustness_mass",
    "robustness_inertia",
    "robustness_noise_position",
    "robustness_noise_angle",
    "robustness_budget",
    "robustness_tol_position",
    "robustness_tol_angle",
)
"""The mismatched worlds (seed, count, relative ranges of mu, nu, mass, inertia; pad range in m), the
pose measurement's noise (m, rad), the closed loop's segment budget and its tolerance (m, rad)."""

ROBUSTNESS_PLANNER = "theta_gait"
"""The experiment whose keys give the planner's robot and timing (the planner's segments are the
theta-gait's: pads d1 = d2 = pad, the same active, locked and settling times)."""
