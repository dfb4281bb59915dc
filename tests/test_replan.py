"""Replanning from a pose at rest: composed rest-to-rest segments, warm-started refinement, refusals."""

import numpy as np
import pytest

from paperrepro.studies.planning import PlanError
from paperrepro.studies.replan import REFINE_TOL, refine_levels, replan
from paperrepro.studies.segments import compose

from .robustness_cases import LEVELS, make_planner, target_of


@pytest.fixture(scope="module")
def planner(generated2, paper_cfg):
    return make_planner(generated2, paper_cfg)


def test_composition_equals_the_whole_input_integrated(planner):
    """Segments end at rest, so the whole input's end is the SE(2) product of its segments' motions."""
    _model, _robot, _cfg, _timing, seg = planner
    whole = seg.ev.final(LEVELS)[:3]
    np.testing.assert_allclose(seg.end(LEVELS), whole, atol=1e-6)  # residual speed after the lock ~1e-6 m/s


def test_refine_reaches_a_moved_goal_from_a_warm_start(planner):
    *_, seg = planner
    goal = target_of(seg) + np.array([0.02, -0.015, 0.01])
    levels, resid = refine_levels(seg, LEVELS, goal)
    assert resid <= REFINE_TOL
    assert levels[0] == LEVELS[0] and levels[-1] == LEVELS[-1]
    np.testing.assert_allclose(seg.end(levels), goal, atol=1e-6)
    assert np.abs(np.subtract(levels, LEVELS)).max() < 0.2  # a small move of a warm start, not a new plan


def test_replan_from_a_measured_pose_reaches_the_target(planner):
    *_, seg = planner
    target = target_of(seg)
    pose = np.array([0.01, -0.02, 0.015])
    levels = replan(seg, pose, target, 0.0, LEVELS, n_max=10)
    np.testing.assert_allclose(compose(pose, seg.end(levels)), target, atol=1e-6)


def test_short_tail_is_refined_not_searched(planner):
    """Two free levels: the tail comes back (best effort) with its first and last level, no new plan."""
    *_, seg = planner
    tail = (0.6, -0.7, 0.4, 0.0)
    levels = replan(seg, np.zeros(3), np.array([0.3, 0.2, 0.1]), 0.6, tail, n_max=10)
    assert len(levels) == len(tail) and levels[0] == 0.6 and levels[-1] == 0.0


def test_out_of_reach_is_refused(planner):
    *_, seg = planner
    with pytest.raises(PlanError, match="out of reach"):
        replan(seg, np.zeros(3), np.array([80.0, 0.0, 0.0]), 0.0, None, n_max=10)
