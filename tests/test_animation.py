"""The gait animations: frames are the robot's poses, the SVG is small and self-contained."""

import json
import re

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from paperrepro.model.kinematics import pose
from paperrepro.model.robot import Robot
from paperrepro.present import animation


def _sim(duration=120.0, dt=0.01):
    t = np.arange(0, duration + dt / 2, dt)
    return pd.DataFrame(
        {"t": t, "x": 0.01 * t, "y": np.sin(t / 10), "theta": 0.2 * np.sin(t / 7), "phi": np.sin(t / 5)}
    )


def test_frames_are_the_robot_poses():
    df, robot = _sim(), Robot.two_link(d1=1.0, d2=1.0)
    frames = animation.robot_frames(df, robot, max_frames=300)
    assert len(frames["t"]) <= 300 and frames["t"][0] == 0 and frames["t"][-1] == pytest.approx(df.t.iloc[-1])
    k = len(frames["t"]) // 2
    row = df.iloc[int(np.argmin(np.abs(df.t - frames["t"][k])))]
    p = pose(row.x, row.y, row.theta, [row.phi], robot)
    assert_allclose(np.reshape(frames["chain"][k], (-1, 2)), np.vstack([p.ends[0, 0], p.ends[:, 1]]), atol=6e-4)
    assert_allclose(np.reshape(frames["pads"][k], (-1, 2)), p.pads, atol=6e-4)  # rounded to 1 mm
    # the chain is the links: consecutive points one link length (2 L) apart
    seg = np.diff(np.reshape(frames["chain"][k], (-1, 2)), axis=0)
    assert_allclose(np.hypot(*seg.T), 2 * np.asarray(robot.L), atol=2e-3)


def test_animation_html_is_small_and_offline():
    frames = animation.robot_frames(_sim(480.0), Robot.two_link(), max_frames=960)
    text = animation.animation_html(frames, "anim-x", "x-gait")
    assert len(text.encode()) < 1_000_000
    assert not re.search(r"https?://(?!www\.w3\.org/2000/svg)", text + animation.ANIMATION_SCRIPT)
    data = json.loads(re.search(r'<script type="application/json" class="anim-data">(.*?)</script>', text).group(1))
    assert len(data["t"]) == len(frames["t"]) and data["speed"] > 0
    assert f'max="{len(frames["t"]) - 1}"' in text


def test_no_samples_refused():
    with pytest.raises(ValueError, match="no samples"):
        animation.robot_frames(_sim().iloc[:0], Robot.two_link())
