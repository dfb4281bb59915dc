"""The one setup layer: validated configuration -> :class:`Robot`, :class:`Gait`, integrator.

Every experiment, study, benchmark and sweep builds its robot and its input here, so a
config key reaches the integrator through exactly one adapter.
"""

from __future__ import annotations

from paperrepro.dynamics import gaits
from paperrepro.model.robot import Robot

ROBOT_KEYS = ("mass", "inertia", "half_length", "mu", "nu", "pad")


STEP_KEYS = ("sigmoid", "slope", "active_start", "active_end", "phi_from", "phi_to", "kappa")


SAMPLING_KEYS = ("dt", "rtol", "atol")


def y_gait_from(p: dict) -> gaits.Gait:
    """Eq. (27) from configuration values."""
    return gaits.y_gait(
        p["active_start"],
        p["active_end"],
        p["phi_from"],
        p["phi_to"],
        p["slope"],
        p["kappa"],
        2 * p["kappa"],
        p["sigmoid"],
    )


def x_gait_from(p: dict) -> gaits.Gait:
    """Eq. (30) from configuration values."""
    return gaits.x_gait(
        p["active_start"],
        p["active_end"],
        p["phi_from"],
        p["phi_to"],
        p["slope"],
        p["kappa"],
        p["x_period"],
        4 * p["x_period"],
        p["sigmoid"],
    )


def fig3_from(p: dict) -> gaits.Gait:
    """The Fig. 3 input from configuration values."""
    return gaits.fig3_input(p["fig3_a"], p["fig3_b"], 0.0, p["fig3_B"], p["slope"], p["fig3_duration"], p["sigmoid"])


def y_gait_robot(p: dict, **kw) -> Robot:
    """Eq. 21 links with the y-gait pads ``d1 = -d, d2 = d`` (Eq. 25)."""
    vals = dict(
        M=p["mass"], J=p["inertia"], L=p["half_length"], mu=p.get("mu"), nu=p.get("nu"), d1=-p["pad"], d2=p["pad"]
    )
    vals.update(kw)
    return Robot.two_link(**vals)


def x_gait_robot(p: dict, **kw) -> Robot:
    """Eq. 21 links with the x-gait pads ``d1 = d2 = d`` (Eq. 29)."""
    vals = dict(
        M=p["mass"], J=p["inertia"], L=p["half_length"], mu=p.get("mu"), nu=p.get("nu"), d1=p["pad"], d2=p["pad"]
    )
    vals.update(kw)
    return Robot.two_link(**vals)
