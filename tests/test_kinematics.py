"""Kinematics: link angles invert Eq. (1); poses against an independent two-link construction (Eqs. 1-2)."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.model.kinematics import link_angles, pose
from paperrepro.model.robot import Robot

ROBOT = Robot((1.3, 0.7), (0.11, 0.05), (0.9, 1.2), (0.4, 0.8), (1.1, 1.7), (-0.3, 0.6))


@pytest.mark.parametrize("phi", [[0.3], [0.2, -0.5], [0.1, 0.4, -0.7]])
def test_link_angles_invert_eq1(phi):
    alpha = link_angles(0.8, phi)
    n = len(alpha)
    assert_allclose(alpha.mean(), 0.8, atol=1e-15)  # theta = mean of the link angles
    assert_allclose(np.diff(alpha) / n, phi, atol=1e-15)  # phi_j = (alpha_{j+1} - alpha_j)/n_L


def test_two_link_pose_against_joint_construction():
    """Centre of link 1 at c - M2/(M1+M2)(L1 e1 + L2 e2), as test_derivation's independent kinematics."""
    x, y, th, ph = 0.4, -1.1, 0.7, 0.35
    p = pose(x, y, th, [ph], ROBOT)
    e = np.array([[np.cos(th - ph), np.sin(th - ph)], [np.cos(th + ph), np.sin(th + ph)]])
    (M1, M2), (L1, L2), (d1, d2) = ROBOT.M, ROBOT.L, ROBOT.d
    p1 = np.array([x, y]) - M2 / (M1 + M2) * (L1 * e[0] + L2 * e[1])
    p2 = p1 + L1 * e[0] + L2 * e[1]
    assert_allclose(p.centres, [p1, p2], atol=1e-15)  # rounding only
    assert_allclose(p.pads, [p1 + d1 * e[0], p2 + d2 * e[1]], atol=1e-15)
    assert_allclose(p.joints, [p1 + L1 * e[0]], atol=1e-15)
    assert_allclose(p.ends[1, 0], p.joints[0], atol=1e-15)  # the joint is the back end of link 2


def test_three_link_centre_of_mass():
    robot = Robot((1.0, 2.0, 0.5), (0.1,) * 3, (1.0, 0.5, 0.8), (0.5,) * 3, (1.0,) * 3, (0.2, 0.0, -0.3))
    p = pose(1.0, 2.0, 0.3, [0.2, -0.4], robot)
    assert_allclose((np.array(robot.M)[:, None] * p.centres).sum(0) / sum(robot.M), [1.0, 2.0], atol=1e-15)
    assert_allclose(np.linalg.norm(p.ends[:, 1] - p.ends[:, 0], axis=1), 2 * np.array(robot.L), atol=1e-15)
