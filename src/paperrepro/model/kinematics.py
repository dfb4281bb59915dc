"""Numeric kinematics of an n_L-link robot: where links, joints and pads are.

Same conventions as :mod:`paperrepro.model.derivation` (Eqs. 1-2): ``(x, y)`` is the
centre of mass, ``theta`` the mean absolute angle, joints join the front of
link ``i`` to the back of link ``i + 1``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from paperrepro.model.robot import Robot

__all__ = ["Pose", "link_angles", "pose"]


def link_angles(theta: float, phi) -> np.ndarray:
    """Absolute link angles ``alpha_i`` (rad) from ``theta`` and ``phi_j`` (inverse of Eq. 1).

    ``phi_j = (alpha_{j+1} - alpha_j)/n_L`` and ``theta = mean(alpha)``.
    """
    phi = np.atleast_1d(np.asarray(phi, dtype=float))
    n = phi.size + 1
    rel = np.concatenate([[0.0], np.cumsum(n * phi)])  # alpha_i - alpha_1
    return theta + rel - rel.mean()


@dataclass(frozen=True)
class Pose:
    """Positions (m) of one robot configuration.

    Attributes
    ----------
    ends : ndarray, shape (n, 2, 2)
        Back and front end of every link.
    centres : ndarray, shape (n, 2)
    joints : ndarray, shape (n - 1, 2)
    pads : ndarray, shape (n, 2)
    com : ndarray, shape (2,)
    """

    ends: np.ndarray
    centres: np.ndarray
    joints: np.ndarray
    pads: np.ndarray
    com: np.ndarray


def pose(x: float, y: float, theta: float, phi, robot: Robot) -> Pose:
    """Link, joint and pad positions for the configuration ``(x, y, theta, phi)``."""
    alpha = link_angles(theta, phi)
    e = np.stack([np.cos(alpha), np.sin(alpha)], axis=1)
    L = np.asarray(robot.L)
    M = np.asarray(robot.M)
    centres = np.zeros((len(alpha), 2))
    for i in range(1, len(alpha)):
        centres[i] = centres[i - 1] + L[i - 1] * e[i - 1] + L[i] * e[i]
    com = (M[:, None] * centres).sum(0) / M.sum()
    centres = centres - com + np.array([x, y])
    ends = np.stack([centres - L[:, None] * e, centres + L[:, None] * e], axis=1)
    joints = ends[:-1, 1]
    pads = centres + np.asarray(robot.d)[:, None] * e
    return Pose(ends, centres, joints, pads, np.array([x, y], dtype=float))
