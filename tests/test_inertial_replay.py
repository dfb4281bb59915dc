"""The inertial replay against the body-frame kernel on a robot with every link's parameters its own."""

import numpy as np

from paperrepro.dynamics.inertial_replay import replay
from paperrepro.model.robot import Robot
from paperrepro.studies.replan import SegmentModel, rest_timing
from paperrepro.studies.segments import levels_gait, timing_from


def test_replay_matches_the_kernel_on_an_asymmetric_robot(generated2, paper_cfg):
    from paperrepro.model.numeric import compile_model

    robot = Robot(M=(1.05, 0.93), J=(0.08, 0.09), L=(1.0, 1.0), mu=(0.55, 0.42), nu=(1.1, 0.85), d=(0.97, 1.04))
    timing = rest_timing(timing_from(paper_cfg))
    levels = (0.0, 0.8, -0.5, 0.0)
    kernel = SegmentModel(compile_model(generated2, robot), robot, timing).ev.final(levels)[:3]
    np.testing.assert_allclose(replay(levels_gait(levels, timing), robot), kernel, atol=1e-6)
