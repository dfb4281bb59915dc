"""MuJoCo engine, model (:mod:`paperrepro.dynamics.mujoco_engine.model`): the MJCF and the settings."""

import mujoco
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics.mujoco_engine import EngineSettings, build_mjcf
from paperrepro.model.robot import Robot


def test_settings_are_checked():
    with pytest.raises(ValueError, match="formulation must be one of"):
        EngineSettings(formulation="euler")
    with pytest.raises(ValueError, match="step h must be > 0 s"):
        EngineSettings(h=0.0)


def test_model_has_the_robot_s_masses_and_inertias():
    """The MJCF sets Eq. 21's masses and z-inertias explicitly (not from the drawing geoms)."""
    robot = Robot((1.0, 2.0), (0.1, 0.2), (1.0, 0.5), (0.5, 0.5), (1.0, 1.0), (0.3, -0.2))
    m = mujoco.MjModel.from_xml_string(build_mjcf(robot))
    assert_allclose(m.body_mass[1:], robot.M)
    assert_allclose(m.body_inertia[1:, 2], robot.J)
    assert_allclose(m.opt.gravity, 0.0)


def test_the_model_skips_only_stages_it_has_nothing_for():
    """Contacts, constraints, springs and dampers are off; the model has no joint limit, damping or stiffness."""
    m = mujoco.MjModel.from_xml_string(build_mjcf(Robot.two_link(d1=-1.0, d2=1.0)))
    off = mujoco.mjtDisableBit
    for flag in (off.mjDSBL_CONTACT, off.mjDSBL_CONSTRAINT, off.mjDSBL_SPRING, off.mjDSBL_DAMPER):
        assert m.opt.disableflags & flag, flag
    assert not m.jnt_limited.any() and m.neq == 0
    assert_allclose(m.dof_damping, 0.0)
    assert_allclose(m.jnt_stiffness, 0.0)
    assert_allclose(m.dof_frictionloss, 0.0)
