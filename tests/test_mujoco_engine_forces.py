"""MuJoCo engine, pad forces (Sec. 2.3, Eqs. 3-5): the force and moment the engine applies at each pad.

The expected values are computed here with plain numpy from the pad geometry (link angles, centres and
pads from MuJoCo's generalised coordinates), independently of :mod:`paperrepro.dynamics.mujoco_engine`.
"""

import mujoco
import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics.mujoco_engine import MujocoRobot
from paperrepro.model.kinematics import pose

from .mujoco_cases import random_robot, random_state, rayleigh_matrix


def _pad_kinematics(qpos, qvel, L, d):
    """Link centres, unit vectors ``e`` (along) and ``n`` (normal), pads and pad velocities, from MuJoCo's q.

    Link 1's centre is ``qpos[0:2]`` and its angle ``qpos[2]``; ``alpha_{i+1} = alpha_i + beta_i``; the hinge
    between links ``i`` and ``i + 1`` is at ``c_i + L_i e_i = c_{i+1} - L_{i+1} e_{i+1}``; pad ``i`` at
    ``c_i + d_i e_i``.  Velocities: ``d/dt e_i = alpha_dot_i n_i``.
    """
    n = len(L)
    alpha = qpos[2] + np.concatenate([[0.0], np.cumsum(qpos[3 : 3 + n - 1])])
    dalpha = qvel[2] + np.concatenate([[0.0], np.cumsum(qvel[3 : 3 + n - 1])])
    e = np.column_stack([np.cos(alpha), np.sin(alpha)])
    nrm = np.column_stack([-np.sin(alpha), np.cos(alpha)])
    centre, dcentre = np.zeros((n, 2)), np.zeros((n, 2))
    centre[0], dcentre[0] = qpos[0:2], qvel[0:2]
    for i in range(n - 1):
        centre[i + 1] = centre[i] + L[i] * e[i] + L[i + 1] * e[i + 1]
        dcentre[i + 1] = dcentre[i] + L[i] * dalpha[i] * nrm[i] + L[i + 1] * dalpha[i + 1] * nrm[i + 1]
    pads = centre + d[:, None] * e
    dpads = dcentre + (d * dalpha)[:, None] * nrm
    return centre, e, nrm, pads, dpads


def _applied(eng, qpos, qvel):
    """``xfrc_applied`` after one forward pass of MuJoCo with the engine's control callback installed."""
    m, d = eng.model, eng.data
    d.qpos[:], d.qvel[:] = qpos, qvel
    d.xfrc_applied[:] = 0.0
    mujoco.set_mjcb_control(eng.control)
    try:
        mujoco.mj_forward(m, d)
    finally:
        mujoco.set_mjcb_control(None)
    return d.xfrc_applied.copy()


@pytest.mark.parametrize("n", [2, 3])
def test_applied_force_and_moment_at_each_pad(n):
    """At random states and pad velocities each link's body gets F = -(mu e e^T + nu n n^T) v and r x F.

    ``v`` the pad's velocity, ``r = d_i e_i`` the arm from the link's centre (its centre of mass) to the pad,
    so the moment is the force's about the centre: the force acts at the pad.  Tolerance 1e-12 relative to
    the largest force: both sides are a few dozen flops from the same state.
    """
    rng = np.random.default_rng(27 + n)
    for _ in range(3):
        robot = random_robot(rng, n)
        # strongly anisotropic pads: exchanging mu and nu, or e and n, changes every force
        robot = robot.replace(mu=rng.uniform(0.05, 0.3, n), nu=rng.uniform(2.0, 20.0, n))
        eng = MujocoRobot(robot)
        L, d, mu, nu = (np.asarray(getattr(robot, k), float) for k in ("L", "d", "mu", "nu"))
        for _ in range(5):
            qpos = np.concatenate([rng.normal(size=3), rng.uniform(-1.2, 1.2, n - 1)])
            qvel = rng.normal(scale=2.0, size=n + 2)
            xfrc = _applied(eng, qpos, qvel)
            centre, e, nrm, pads, v = _pad_kinematics(qpos, qvel, L, d)
            force = np.array(
                [-(mu[i] * np.outer(e[i], e[i]) + nu[i] * np.outer(nrm[i], nrm[i])) @ v[i] for i in range(n)]
            )
            arm = pads - centre
            moment = arm[:, 0] * force[:, 1] - arm[:, 1] * force[:, 0]
            scale = np.abs(force).max()
            got = xfrc[eng.bodies]
            assert_allclose(got[:, 0:2], force, rtol=1e-12, atol=1e-12 * scale)
            assert_allclose(got[:, 5], moment, rtol=1e-12, atol=1e-12 * scale * np.abs(arm).max())
            assert_allclose(got[:, 2:5], 0.0, atol=0)  # planar: no z force, no x/y moment
            # the bodies are where the geometry puts the links (so r is the arm the engine used)
            assert_allclose(eng.data.xipos[eng.bodies, :2], centre, rtol=0, atol=1e-12)


def test_mujoco_turns_the_applied_wrench_into_the_pad_force_s_generalised_force():
    """MuJoCo reads ``xfrc_applied`` as acting at the body's centre of mass: the same generalised force as F at the pad.

    Independent of the engine's arithmetic: ``mj_applyFT`` of F at the pad (our numpy geometry), no moment.
    """
    rng = np.random.default_rng(5)
    robot = random_robot(rng, 3)
    eng = MujocoRobot(robot)
    m, d = eng.model, eng.data
    L, dd = np.asarray(robot.L, float), np.asarray(robot.d, float)
    for _ in range(3):
        qpos = np.concatenate([rng.normal(size=3), rng.uniform(-1.2, 1.2, 2)])
        qvel = rng.normal(scale=2.0, size=5)
        xfrc = _applied(eng, qpos, qvel)
        _, _, _, pads, _ = _pad_kinematics(qpos, qvel, L, dd)
        want, got, one = np.zeros(m.nv), np.zeros(m.nv), np.zeros(m.nv)
        for i, b in enumerate(eng.bodies):
            one[:] = 0.0
            mujoco.mj_applyFT(m, d, np.array([*xfrc[b, :2], 0.0]), np.zeros(3), np.array([*pads[i], 0.0]), b, one)
            want += one
            one[:] = 0.0
            mujoco.mj_applyFT(m, d, xfrc[b, :3].copy(), xfrc[b, 3:].copy(), d.xipos[b].copy(), b, one)
            got += one
        assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.abs(want).max())


def test_pad_force_equals_our_rayleigh_force(der2):
    """MuJoCo's pad forces, projected on (x, y, theta, phi), equal -dP/dq_dot from the derivation (Eq. 5)."""
    rng = np.random.default_rng(7)
    damping = rayleigh_matrix(der2)
    for _ in range(5):
        robot = random_robot(rng)
        eng = MujocoRobot(robot)
        g, phi, dg, dphi = random_state(rng, 2)
        eng.set_state(*g, phi, *dg, dphi)
        force, vel, power = eng.pad_forces()
        c, s = np.cos(g[2]), np.sin(g[2])
        rot = np.array([[c, s], [-s, c]])  # Eq. 14: inertial -> body frame
        pads = eng.data.site_xpos[eng.sites, :2]
        arm = pads - g[:2]
        eps = 1e-6  # central difference of our kinematics: error ~eps^2
        dpads = (pose(*g, phi + eps, robot).pads - pose(*g, phi - eps, robot).pads) / (2 * eps)
        generalised = np.array(
            [*(rot @ force.sum(0)), np.sum(arm[:, 0] * force[:, 1] - arm[:, 1] * force[:, 0]), np.sum(force * dpads)]
        )
        xi = np.array([*(rot @ dg[:2]), dg[2]])
        expected = -np.asarray(damping(list(phi), robot.values()), float) @ np.concatenate([xi, dphi])
        assert_allclose(generalised, expected, rtol=1e-7, atol=1e-8)  # finite-difference error ~1e-10
        assert_allclose(power, -expected @ np.concatenate([xi, dphi]), rtol=1e-7)  # 2P = q_dot . D q_dot
