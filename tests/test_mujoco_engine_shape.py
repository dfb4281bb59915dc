"""MuJoCo engine, shape input (:mod:`paperrepro.dynamics.mujoco_engine.shape`): Eq. 17's inputs compiled, the computed torque."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics import gaits
from paperrepro.dynamics.mujoco_engine import MujocoRobot, shape
from paperrepro.model.robot import Robot

from .mujoco_cases import Wrapped


@pytest.mark.parametrize("kind", ["logistic", "logistic_normalised", "quintic"])
def test_compiled_inputs_equal_the_gait(kind):
    """The engine's compiled step table gives n_L (phi, phi_dot, phi_ddot) exactly as Gait.at, at any time."""
    gait = gaits.x_gait(kind=kind, b=3.0, s=3.0)
    fast, generic = MujocoRobot(Robot.two_link(), [gait]), MujocoRobot(Robot.two_link(), [Wrapped(gait)])
    times = np.concatenate([np.random.default_rng(1).uniform(-1.0, 121.0, 300), gait.breaks])
    for t in times:
        want = 2.0 * np.array(gait.at(t))
        assert_allclose(fast.desired(t)[:, 0], want, rtol=1e-14, atol=1e-14)  # same formulas, compiled
        assert_allclose(generic.desired(t)[:, 0], want, rtol=0, atol=0)


def test_one_call_of_input_and_torque_equals_the_two_calls():
    """``track_kernel`` (the callback's one compiled call) = ``desired`` then ``torque_kernel``, to the bit.

    The torque also solves the computed-torque demand ``G tau = beta_ddot* - a_0`` (Gauss elimination).
    """
    rng = np.random.default_rng(3)
    inputs = [gaits.x_gait(b=3.0, s=3.0), gaits.y_gait(b=2.0, s=5.0)]
    eng = MujocoRobot(Robot.identical(3, d=[-1.0, 0.2, 1.0]), inputs)
    shape.compile_kernels()
    hinge_q, hinge_v = eng.hinge_q, eng.hinge_v
    for t in rng.uniform(-1.0, 50.0, 20):
        a0, qpos, qvel = rng.normal(size=5), rng.normal(size=5), rng.normal(size=5)
        g = rng.normal(size=(2, 2))
        gain = g @ g.T + 2.0 * np.eye(2)  # the hinge block of M^-1: symmetric positive definite
        window = (-1.0, 40.0)
        q1, tau1 = np.zeros(5), np.zeros(2)
        eng.set_active(inputs, window)
        want = eng.desired(t).copy()
        p1 = shape.torque_kernel(a0, gain, qpos, qvel, hinge_q, hinge_v, want, 400.0, 40.0, q1, tau1)
        q2, tau2, buf2 = np.zeros(5), np.zeros(2), np.zeros((3, 2))
        table = shape.step_table(inputs)
        args = (a0, gain, qpos, qvel, hinge_q, hinge_v, 400.0, 40.0, q2, tau2)
        p2 = shape.track_kernel(t, *window, *table, 3.0, buf2, *args)
        np.testing.assert_array_equal(buf2, want)
        np.testing.assert_array_equal(tau2, tau1)
        np.testing.assert_array_equal(q2, q1)
        assert p2 == p1
        demand = want[2] + 40.0 * (want[1] - qvel[hinge_v]) + 400.0 * (want[0] - qpos[hinge_q]) - a0[hinge_v]
        assert_allclose(gain @ tau2, demand, rtol=1e-12, atol=1e-12 * np.abs(demand).max())
        assert_allclose(p2, tau2 @ qvel[hinge_v], rtol=1e-14)
