"""The least-squares estimate: noise-free motions of a mismatched robot are predicted far better than by the planner."""

import numpy as np
import pytest

from paperrepro.studies.estimate import estimate_robot, parameters_of, prior_widths, with_estimate
from paperrepro.studies.replan import SegmentModel
from paperrepro.studies.world import draw_world

from .robustness_cases import make_planner


@pytest.fixture(scope="module")
def planner(generated2, paper_cfg):
    return make_planner(generated2, paper_cfg)


def test_parameters_round_trip(planner):
    _model, robot, cfg, *_ = planner
    world = draw_world(robot, cfg, 3)
    back = with_estimate(robot, parameters_of(world))
    for key in ("M", "J", "L", "mu", "nu", "d"):
        np.testing.assert_allclose(getattr(back, key), getattr(world, key), rtol=1e-12)


def test_estimate_predicts_unseen_segments(planner):
    model, robot, cfg, timing, seg = planner
    truth = SegmentModel(model, draw_world(robot, cfg, 1), timing)
    seen = [(0.0, 1.0), (1.0, -1.0), (-1.0, 0.4), (0.4, -0.6), (-0.6, 1.2), (1.2, 0.0)]
    unseen = [(0.0, -0.8), (-0.8, 0.9), (0.3, -1.1)]
    obs = [(lo, hi, truth.motion(lo, hi)) for lo, hi in seen]
    est, _p = estimate_robot(model, robot, timing, obs, (1e-4, 2e-4), prior_widths(robot, cfg))
    fit = SegmentModel(model, est, timing)
    err_fit = max(np.abs(fit.motion(*k) - truth.motion(*k)).max() for k in unseen)
    err_planner = max(np.abs(seg.motion(*k) - truth.motion(*k)).max() for k in unseen)
    assert err_fit < 0.1 * err_planner  # measured: the planner's own parameters err by centimetres
    assert err_fit < 5e-3
