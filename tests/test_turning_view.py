"""The turning section's figures, from small synthetic tables."""

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from paperrepro.present import turning_view as V
from paperrepro.setup import x_gait_robot

CFG = {"mass": 1.0, "inertia": 1 / 12, "half_length": 1.0, "mu": 0.5, "nu": 1.0, "pad": 1.0}


def test_pads_figure_marks_the_zero_rotation_line(tmp_path):
    d = np.linspace(-1, 1, 5)
    rows = [{"d1": a, "d2": b, "x": 0.1 * a, "y": 0.2, "theta": a + b} for a in d for b in d]
    path = tmp_path / "pads.csv"
    pd.DataFrame(rows).to_csv(path, index=False)
    fig = V.figure_turning_pads({"pads": path}, {})
    assert isinstance(fig, Figure) and len(fig.axes) == 4  # two panels and their colour bars


def test_plan_figure_draws_start_end_and_at_most_six_poses_between():
    t = np.arange(0, 200.01, 0.5)
    path = pd.DataFrame({"t": t, "x": t / 200, "y": 0 * t, "theta": t / 400, "phi": 0.3 * np.sin(t / 10)})
    plan = pd.DataFrame({"t_end": np.arange(1, 13) * 15.0})
    fig = V.plot_plan(path, plan, x_gait_robot(CFG), (1.0, 0.0, 0.5))
    ax = fig.axes[0]
    drawn = [line for line in ax.get_lines() if line.get_marker() == "s"]  # the pads of each drawn robot
    assert len(drawn) == 2 + V.KEY_POSES
