"""MuJoCo engine, frames (:mod:`paperrepro.dynamics.mujoco_engine.frames`): the renderer's model and entry point."""

import subprocess
import sys

import mujoco
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics.mujoco_engine import build_mjcf
from paperrepro.dynamics.mujoco_engine.frames import main, render, render_mjcf
from paperrepro.model.robot import Robot


def test_the_rendering_model_is_the_engine_s_plus_a_floor_and_an_orthographic_top_camera():
    robot = Robot.two_link(d1=-1.0, d2=1.0)
    m = mujoco.MjModel.from_xml_string(render_mjcf(robot, 64, 48))
    engine = mujoco.MjModel.from_xml_string(build_mjcf(robot))
    assert_allclose(m.body_mass, engine.body_mass)
    assert_allclose(m.site_pos, engine.site_pos)
    assert (m.vis.global_.offwidth, m.vis.global_.offheight) == (64, 48)
    cam = m.camera("top")
    assert m.cam_projection[cam.id] == mujoco.mjtProjection.mjPROJ_ORTHOGRAPHIC
    assert_allclose(m.cam_pos[cam.id], [0.0, 0.0, 8.0])  # 4 x the robot's span, looking down
    assert mujoco.mjtGeom(m.geom_type[0]) == mujoco.mjtGeom.mjGEOM_PLANE
    assert not m.light_castshadow.any()


def test_the_entry_point_checks_its_arguments_and_backend(capsys):
    assert main([]) == 2
    assert "usage: python -m paperrepro.dynamics.mujoco_engine.frames" in capsys.readouterr().err
    with pytest.raises(ValueError, match="GL backend must be one of"):
        render({}, "glfw")


def test_the_entry_point_runs_as_a_module():
    done = subprocess.run(
        [sys.executable, "-m", "paperrepro.dynamics.mujoco_engine.frames"], capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 2 and "usage:" in done.stderr
