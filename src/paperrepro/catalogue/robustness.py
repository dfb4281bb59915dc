"""Config keys of the robustness study (``snakemake --cores 2 robustness``); standard library only."""

from __future__ import annotations

import math

from .experiments import PLAN_EXAMPLE

__all__ = ["ROBUSTNESS_KEYS", "ROBUSTNESS_PLANNER", "ROBUSTNESS_TARGETS", "ROBUSTNESS_PARTS"]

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

ROBUSTNESS_TARGETS = (PLAN_EXAMPLE, (1.0, 0.0, 0.0), (0.5, -0.5, -math.pi / 2))
"""The study's targets (m, m, rad): the report's planned example, a straight move ahead, and the
first's mirror image (the planner's robot is symmetric under y -> -y, phi -> -phi; a mismatched world
is not). Rule study_robustness runs one job per target and part."""

ROBUSTNESS_PARTS = 2
"""Jobs per target of rule study_robustness: job ``part`` takes every ``ROBUSTNESS_PARTS``-th world."""
