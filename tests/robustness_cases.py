"""Shared small cases of the robustness tests: the planner's model and a reachable four-segment target."""

import numpy as np

LEVELS = (0.0, 0.6, -0.7, 0.4, 0.0)  # rad: four segments, three free levels
RANGES = {
    "robustness_mu": 0.2,
    "robustness_nu": 0.2,
    "robustness_pad": 0.05,
    "robustness_mass": 0.1,
    "robustness_inertia": 0.1,
    "robustness_noise_position": 1e-3,
    "robustness_noise_angle": 2e-3,
}


def make_planner(generated2, paper_cfg):
    """``(model, robot, cfg, rest timing, SegmentModel)`` of the planner (x-gait pads); each test module's ``planner``."""
    from paperrepro.model.numeric import compile_model
    from paperrepro.setup import x_gait_robot
    from paperrepro.studies.replan import SegmentModel, rest_timing
    from paperrepro.studies.segments import timing_from

    robot = x_gait_robot(paper_cfg)
    model = compile_model(generated2, robot)
    cfg = dict(paper_cfg) | RANGES
    timing = rest_timing(timing_from(cfg))
    return model, robot, cfg, timing, SegmentModel(model, robot, timing)


def target_of(seg) -> np.ndarray:
    """The pose :data:`LEVELS` reach on ``seg``'s model."""
    return seg.end(LEVELS)
