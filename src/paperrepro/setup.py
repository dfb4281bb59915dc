"""The one setup layer: validated configuration -> :class:`Robot`, :class:`Gait`, :class:`Integrator`.

Every experiment, study, benchmark and sweep builds its robot, its input and its integrator
here, so a config key reaches the integrator through exactly one adapter:

``mu`` (config) -> :func:`robot_from` -> ``Robot.mu`` (one value per link) -> ``Robot.values()``
(the order of :data:`PARAMETERS`) -> the compiled model.

The robot's parameter order is :data:`paperrepro.model.robot.PARAMETERS` (defined once there,
re-exported here); the config key of each is :data:`CONFIG_KEYS`.
"""

from __future__ import annotations

from paperrepro.catalogue.experiments import ROBOT_KEYS, SAMPLING_KEYS, STEP_KEYS
from paperrepro.dynamics import gaits
from paperrepro.dynamics.simulation import Integrator
from paperrepro.model.robot import PARAMETERS, Robot

__all__ = [
    "PARAMETERS",
    "CONFIG_KEYS",
    "ROBOT_KEYS",
    "STEP_KEYS",
    "SAMPLING_KEYS",
    "robot_from",
    "y_gait_robot",
    "x_gait_robot",
    "three_link_robot",
    "joint_amplitude",
    "three_link_y_gait",
    "integrator_from",
    "y_gait_from",
    "x_gait_from",
    "fig3_from",
]

CONFIG_KEYS = dict(zip(PARAMETERS, ROBOT_KEYS))
"""Robot parameter -> its config key: M mass, J inertia, L half_length, mu, nu, d pad (config/README.md)."""

THREE_LINK_PADS = (-1.0, 0.0, 1.0)
"""Pads of the three-link y-gait robot, in units of ``pad``."""


def robot_from(p: dict, pads: tuple, **override) -> Robot:
    """``len(pads)`` identical Eq. 21 links from configuration values.

    Parameters
    ----------
    p : dict
        Config values; ``mass`` (kg), ``inertia`` (kg m^2), ``half_length`` (m), and ``mu``, ``nu``
        (N s/m) unless given in ``override``.
    pads : tuple of float
        Signed pad position d_i of each link from its centre (m).
    **override
        Robot fields (``mu=0.0``, ``nu=1e4``, ...) that replace the config's value on every link.
    """
    n = len(pads)
    per_link = {name: p.get(key) for name, key in CONFIG_KEYS.items() if name != "d"} | override
    return Robot(**{name: (per_link[name],) * n for name in PARAMETERS if name != "d"}, d=tuple(pads))


def y_gait_robot(p: dict, **override) -> Robot:
    """Eq. 21 links with the y-gait pads ``d1 = -d, d2 = d`` (Eq. 25)."""
    return robot_from(p, (-p["pad"], p["pad"]), **override)


def x_gait_robot(p: dict, **override) -> Robot:
    """Eq. 21 links with the x-gait pads ``d1 = d2 = d`` (Eq. 29)."""
    return robot_from(p, (p["pad"], p["pad"]), **override)


def three_link_robot(p: dict, pads: tuple | None = None) -> Robot:
    """Three identical Eq. 21 links; pads ``pads`` in units of ``pad`` (default ``(-1, 0, 1)``)."""
    return robot_from(p, tuple(float(p["pad"] * v) for v in (THREE_LINK_PADS if pads is None else pads)))


def integrator_from(p: dict) -> Integrator:
    """The reference integrator (LSODA) at the config's ``rtol`` and ``atol``."""
    return Integrator(rtol=p["rtol"], atol=p["atol"])


def _step_args(p: dict) -> tuple:
    """``a, b, A, B, s`` of Eq. (17) from configuration values."""
    return p["active_start"], p["active_end"], p["phi_from"], p["phi_to"], p["slope"]


def y_gait_from(p: dict) -> gaits.Gait:
    """Eq. (27) from configuration values (period ``2 kappa``)."""
    return gaits.y_gait(*_step_args(p), p["kappa"], 2 * p["kappa"], p["sigmoid"])


def x_gait_from(p: dict) -> gaits.Gait:
    """Eq. (30) from configuration values (``4 x_period`` long)."""
    return gaits.x_gait(
        *_step_args(p),
        p["kappa"],
        p["x_period"],
        4 * p["x_period"],
        p["sigmoid"],
    )


def fig3_from(p: dict) -> gaits.Gait:
    """The Fig. 3 input ``f_{a,b,0,B,s}`` from configuration values."""
    return gaits.fig3_input(p["fig3_a"], p["fig3_b"], 0.0, p["fig3_B"], p["slope"], p["fig3_duration"], p["sigmoid"])


def joint_amplitude(B: float, n_links: int = 3) -> float:
    """Amplitude of each ``phi_j`` giving the joints the two-link gait's relative angle.

    Two links: the joint angle ``alpha_2 - alpha_1 = 2 phi``; ``n`` links:
    ``alpha_{j+1} - alpha_j = n phi_j`` (Eq. 1).  The three-link y-gait uses
    ``phi_j = 2 B / 3`` so each joint bends as far as the two-link y-gait's.
    """
    return 2.0 * B / n_links


def three_link_y_gait(p: dict) -> list[gaits.Gait]:
    """Two-input y-gait: ``phi1(t) = phi2(t) = F(t)`` of Eq. (27) with amplitude :func:`joint_amplitude`.

    Both joints follow the two-link y-gait's timing (``a, b, s, kappa``,
    period ``2 kappa``), so the robot folds into an arc and back.
    """
    amp = joint_amplitude(p["phi_to"]) - joint_amplitude(p["phi_from"])
    base = gaits.y_gait(
        p["active_start"],
        p["active_end"],
        joint_amplitude(p["phi_from"]),
        joint_amplitude(p["phi_from"]) + amp,
        p["slope"],
        p["kappa"],
        2 * p["kappa"],
        p["sigmoid"],
    )
    return [gaits.Gait(base.steps, base.duration, f"three_link_y_gait_phi{j}", base.offset) for j in (1, 2)]
