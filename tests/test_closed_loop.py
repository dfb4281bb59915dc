"""Closed loops in small worlds: exact worlds are reached in the plan's segments, mismatched ones are corrected,
and a recorded world's input replays on the independent inertial model to the same end pose."""

import numpy as np
import pandas as pd
import pytest

from paperrepro.dynamics.inertial_replay import replay
from paperrepro.studies.closed_loop import closed_loop, miss, open_loop
from paperrepro.studies.robustness import record_rows, recorded_input
from paperrepro.studies.world import World, draw_world, robot_from_parameters, world_parameters

from .robustness_cases import LEVELS, make_planner, target_of


@pytest.fixture(scope="module")
def planner(generated2, paper_cfg):
    return make_planner(generated2, paper_cfg)


def test_the_models_own_world_is_reached_in_the_plans_segments(planner):
    model, robot, cfg, timing, seg = planner
    target = target_of(seg)
    res = closed_loop(World(robot, (0.0, 0.0), 0), model, robot, timing, target, LEVELS, 8, (1e-3, 2e-3))
    assert res.status == "reached" and res.segments == len(LEVELS) - 1
    d_pos, d_ang = miss(res.true[-1], target)
    assert d_pos < 1e-4 and d_ang < 1e-4  # MuJoCo vs the kernel: ~1e-7 per segment


def test_estimation_corrects_a_mismatched_world_that_open_loop_misses(planner):
    model, robot, cfg, timing, seg = planner
    target = target_of(seg)
    truth = draw_world(robot, cfg, 2)
    noise = (cfg["robustness_noise_position"], cfg["robustness_noise_angle"])
    opened = open_loop(World(truth, noise, 2), LEVELS, timing, 0.0)
    res = closed_loop(World(truth, noise, 2), model, robot, timing, target, LEVELS, 20, (5e-3, 1e-2), True, cfg)
    assert miss(opened.true[-1], target)[0] > 0.01  # the mismatch matters
    assert res.status == "reached"
    d_pos, d_ang = miss(res.true[-1], target)
    assert d_pos <= 0.01 and d_ang <= 0.02
    assert res.estimates[0][0] != res.estimates[0][0]  # NaN: the first plan is the planner's own
    assert np.isfinite(res.estimates[-1]).all()


def test_recorded_world_replays_on_the_inertial_model(planner):
    """The recorded rows alone (levels and times; the world's parameters) give the MuJoCo world's end pose."""
    model, robot, cfg, timing, seg = planner
    truth = draw_world(robot, cfg, 4)
    target = target_of(seg)
    res = closed_loop(World(truth, (1e-3, 2e-3), 4), model, robot, timing, target, LEVELS, 4, (1e-3, 2e-3))
    assert res.segments == 4
    _summary, rows = record_rows(4, 0, target, res)
    rows = pd.DataFrame(rows)
    world = robot_from_parameters(world_parameters(truth))
    end = replay(recorded_input(rows), world)
    last = rows.iloc[-1]
    np.testing.assert_allclose(end[:2], [last.x_true, last.y_true], atol=1e-3)
    assert abs(end[2] - last.theta_true) < 1e-3
