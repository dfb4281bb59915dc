"""Mismatched worlds: parameters within their ranges and reproducible from the seed, seeds checked, the sensor's noise."""

import numpy as np
import pytest

from paperrepro.setup import x_gait_robot
from paperrepro.studies.world import World, check_seed, draw_world, world_parameters

from .robustness_cases import RANGES


def test_draw_world_stays_within_ranges_and_repeats(paper_cfg):
    robot = x_gait_robot(paper_cfg)
    cfg = dict(paper_cfg) | RANGES
    seen = set()
    for seed in range(40):
        w = draw_world(robot, cfg, seed)
        for key, rel in (("mu", 0.2), ("nu", 0.2), ("M", 0.1), ("J", 0.1)):
            ratio = np.asarray(getattr(w, key)) / np.asarray(getattr(robot, key))
            assert np.all(np.abs(ratio - 1) <= rel + 1e-12), key
        assert np.all(np.abs(np.asarray(w.d) - robot.d) <= 0.05 + 1e-12)
        assert w.L == robot.L
        assert w == draw_world(robot, cfg, seed)  # the seed alone fixes the world
        seen.add(tuple(world_parameters(w).values()))
    assert len(seen) == 40


def test_zero_ranges_give_the_planners_robot(paper_cfg):
    robot = x_gait_robot(paper_cfg)
    cfg = dict(paper_cfg) | {k: 0.0 for k in RANGES}
    assert draw_world(robot, cfg, 7) == robot


@pytest.mark.parametrize("bad", [-1, 2**32, 1.5, True, "3"])
def test_bad_seeds_are_refused(bad):
    with pytest.raises(ValueError, match="world seed must be an integer"):
        check_seed(bad)


def test_measurement_noise_has_the_stated_spread(paper_cfg):
    world = World(x_gait_robot(paper_cfg), (1e-3, 2e-3), 5)
    m = np.array([world.measure() for _ in range(4000)])
    np.testing.assert_allclose(m.std(axis=0), [1e-3, 1e-3, 2e-3], rtol=0.08)  # 4000 draws: sd within ~3 %
    np.testing.assert_allclose(m.mean(axis=0), 0.0, atol=2e-4)
