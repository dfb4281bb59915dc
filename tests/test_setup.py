"""The setup layer: config -> Robot, Gait, Integrator in one place."""

from dataclasses import fields

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro import setup
from paperrepro.catalogue import EXPERIMENTS, experiment_params
from paperrepro.model.robot import Robot
from paperrepro.studies.experiments import build_experiment

CFG = {"mass": 1.3, "inertia": 0.11, "half_length": 0.9, "mu": 0.4, "nu": 1.7, "pad": 0.6, "rtol": 1e-9, "atol": 1e-11}


def test_parameter_order_is_the_robots_fields():
    assert setup.PARAMETERS == tuple(f.name for f in fields(Robot)) == ("M", "J", "L", "mu", "nu", "d")
    assert tuple(setup.CONFIG_KEYS) == setup.PARAMETERS
    assert setup.CONFIG_KEYS == {
        "M": "mass",
        "J": "inertia",
        "L": "half_length",
        "mu": "mu",
        "nu": "nu",
        "d": "pad",
    }


def test_each_config_key_reaches_its_robot_field():
    robot = setup.robot_from(CFG, (0.1, 0.2, 0.3))
    for name, key in setup.CONFIG_KEYS.items():
        if name != "d":
            assert getattr(robot, name) == (CFG[key],) * 3, name
    assert robot.d == (0.1, 0.2, 0.3)
    # values() is the flat list the compiled model reads, link by link, in PARAMETERS order
    assert robot.values()[:3] == [1.3, 1.3, 1.3] and robot.values()[-3:] == [0.1, 0.2, 0.3]


def test_pads_of_each_gait():
    assert setup.y_gait_robot(CFG).d == (-0.6, 0.6)  # Eq. 25
    assert setup.x_gait_robot(CFG).d == (0.6, 0.6)  # Eq. 29
    assert_allclose(setup.three_link_robot(CFG).d, (-0.6, 0.0, 0.6), rtol=0, atol=0)
    assert_allclose(setup.three_link_robot(CFG, pads=(1, 1, -1)).d, (0.6, 0.6, -0.6), rtol=0, atol=0)


def test_override_replaces_every_link():
    robot = setup.x_gait_robot(CFG, mu=0.0, nu=1e4)
    assert robot.mu == (0.0, 0.0) and robot.nu == (1e4, 1e4) and robot.M == (1.3, 1.3)


def test_invalid_value_is_refused_by_the_robot():
    with pytest.raises(ValueError, match=r"Robot.M must be > 0"):
        setup.y_gait_robot(CFG | {"mass": -1.0})


def test_integrator_from_config():
    integ = setup.integrator_from(CFG)
    assert (integ.method, integ.rtol, integ.atol) == ("LSODA", 1e-9, 1e-11)


def test_gaits_follow_the_config(paper_cfg):
    y, x = setup.y_gait_from(paper_cfg), setup.x_gait_from(paper_cfg)
    assert y.duration == 2 * paper_cfg["kappa"] and x.duration == 4 * paper_cfg["x_period"]
    phi, _, _ = y(np.array([0.0, paper_cfg["active_end"] + 1.0]))
    assert_allclose(phi, [paper_cfg["phi_from"], paper_cfg["phi_to"]], atol=1e-6)  # logistic tail at s = 5: ~1e-6


SEARCHED = ("theta_gait", "mujoco_theta_gait")  # inputs found by studies.turning's search, not built from keys


@pytest.mark.parametrize("name", [n for n in EXPERIMENTS if n not in SEARCHED])
def test_every_experiment_builds_from_its_own_keys(name, paper_cfg):
    robot, gait, integrator = build_experiment(name, experiment_params(name, paper_cfg))
    assert robot.n_links == EXPERIMENTS[name].n_links
    assert (integrator is None) == (EXPERIMENTS[name].kind == "roller_exact")
    if EXPERIMENTS[name].kind == "roller":
        assert robot.nu == (paper_cfg["roller_nu"],) * 2


@pytest.mark.parametrize("name", SEARCHED)
def test_a_searched_input_is_not_built_from_keys_and_says_where_it_comes_from(name, paper_cfg):
    with pytest.raises(ValueError, match="found by a search.*studies.turning"):
        build_experiment(name, experiment_params(name, paper_cfg))
