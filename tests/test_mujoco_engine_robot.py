"""MuJoCo engine, robot (:mod:`paperrepro.dynamics.mujoco_engine.robot`): states in the paper's coordinates, shape tracking."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics import gaits
from paperrepro.dynamics.mujoco_engine import MujocoRobot, simulate_mujoco
from paperrepro.model.kinematics import link_angles, pose
from paperrepro.model.robot import Robot

from .mujoco_cases import TINY, Wrapped, random_robot, random_state, tiny_x_gait


@pytest.mark.parametrize("n", [2, 3])
def test_state_round_trip_and_link_poses_follow_our_conventions(n):
    """Eqs. 1-2: MuJoCo's bodies sit where our kinematics puts the links for the same (x, y, theta, phi)."""
    rng = np.random.default_rng(n)
    robot = random_robot(rng, n)
    eng = MujocoRobot(robot)
    for _ in range(4):
        g, phi, dg, dphi = random_state(rng, n)
        eng.set_state(*g, phi, *dg, dphi)
        st = eng.state()
        names = ["phi"] + [f"phi{j}" for j in range(2, n)]
        got = [st[k] for k in ("x", "y", "theta", *names, "dx", "dy", "dtheta")] + [st["d" + k] for k in names]
        assert_allclose(got, np.concatenate([g, phi, dg, dphi]), atol=1e-12)  # exact linear maps: round-off only
        ours = pose(*g, phi, robot)
        poses = eng.link_poses()
        assert_allclose(poses[:, :2], ours.centres, atol=1e-12)
        assert_allclose(poses[:, 2], link_angles(g[2], phi), atol=1e-12)
        assert_allclose(eng.data.site_xpos[eng.sites, :2], ours.pads, atol=1e-12)


@pytest.mark.parametrize("n", [2, 3])
def test_prescribed_angle_tracks_the_input(n):
    """Computed torque holds every phi_j on its input to 1e-7 rad (measured: 1e-9 at h = 2.5e-3 s)."""
    robot = Robot.identical(n, d=np.linspace(-1, 1, n))
    inputs = [gaits.y_gait(duration=4.0, **TINY).scaled(0.7 + 0.2 * j) for j in range(n - 1)]
    df = simulate_mujoco(robot, inputs, h=2.5e-3)
    assert df.tracking.max() < 1e-7
    want = np.column_stack([g(df.t.to_numpy())[0] for g in inputs])
    names = ["phi"] + [f"phi{j}" for j in range(2, n)]
    inside = ~np.isin(df.t.round(9), np.round(np.concatenate([g.breaks for g in inputs]), 9))
    assert_allclose(df.loc[inside, names].to_numpy(), want[inside], atol=1e-7)  # off the logistic's jumps


def test_fast_callback_gives_the_method_s_run_to_the_bit(monkeypatch):
    """``callback()``'s closure does what ``control`` does, in the same order: identical tables.

    The tiny x-gait's logistic steps jump at their breakpoints, so the piece switches and the shape jumps
    (``jump_shape``, which calls MuJoCo's forward pass with the callback installed) are exercised too.
    """
    # unequal links and pads: a mix-up of the links' arrays in the closure shows
    robot = random_robot(np.random.default_rng(7))
    eng = MujocoRobot(robot, [tiny_x_gait()])
    assert eng.callback() != eng.control  # project gaits under RK4: the closure
    fast = simulate_mujoco(robot, tiny_x_gait(), h=5e-3)
    monkeypatch.setattr(MujocoRobot, "callback", lambda self: self.control)
    method = simulate_mujoco(robot, tiny_x_gait(), h=5e-3)
    assert_allclose(fast.to_numpy(), method.to_numpy(), rtol=0, atol=0)


def test_fast_callback_hands_over_when_the_inputs_lose_their_step_table():
    """Inputs set later without a step table (or none) are followed by ``control``, never by a stale table."""
    robot = Robot.two_link()
    gait = gaits.y_gait(duration=4.0, **TINY)
    eng = MujocoRobot(robot, [gait])
    fast = eng.callback()
    eng.set_state(0.0, 0.0, 0.0, [gait.at(0.3)[0]])
    for inputs in ([Wrapped(gait.scaled(0.5))], None):  # another input: a stale table would give another torque
        eng.set_active(inputs)
        eng.data.time = 0.3
        fast(eng.model, eng.data)
        want = eng.data.qfrc_applied.copy(), eng.data.ctrl.copy()
        eng.data.qfrc_applied[:], eng.data.ctrl[:] = 0.0, 0.0
        eng.control(eng.model, eng.data)
        assert_allclose(eng.data.qfrc_applied, want[0], rtol=0, atol=0)
        assert_allclose(eng.data.ctrl, want[1], rtol=0, atol=0)
    assert eng.data.ctrl[0] == 0.0  # no inputs: no input work
