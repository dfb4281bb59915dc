"""The robot drawn in the plane by structure: one pose per time, the path, the net shift."""

import pandas as pd
from numpy.testing import assert_allclose

from paperrepro.model.robot import Robot
from paperrepro.present import robot_plots

from .plot_cases import synthetic_simulation


def test_snapshots_draw_every_pose():
    df = synthetic_simulation()
    robot = Robot.two_link()
    fig = robot_plots.plot_snapshots(df, [0.0, 10.0, 30.0], robot, "test")
    ax = fig.axes[0]
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    # CoM path + per pose: 2 links, joints, pads, com marker
    assert len(ax.get_lines()) == 1 + 3 * 5
    assert_allclose(ax.get_lines()[0].get_xdata(), df.x)


def test_frames_and_cycles():
    df = synthetic_simulation()
    cyc = pd.concat([df, df.assign(t=df.t + 30, y=df.y + df.y.iloc[-1])], ignore_index=True)
    fig = robot_plots.plot_frames_and_trace(df, cyc, Robot.two_link(), [0, 5, 10, 15, 20], "grid")
    frames, path, over_time = fig.axes[:5], fig.axes[5], fig.axes[6]
    assert len(fig.axes) == 7
    # common axes for every frame, labelled at the edges
    assert len({ax.get_xlim() for ax in frames}) == 1 and frames[0].get_ylabel() == "y (m)"
    # one coloured path per cycle (2 here), each ending where its cycle ends
    cycle_lines = [ln for ln in path.get_lines() if ln.get_label().startswith("cycle")]
    assert [ln.get_label() for ln in cycle_lines] == ["cycle 1", "cycle 2"]
    assert_allclose(cycle_lines[1].get_ydata()[-1], cyc.y.iloc[-1])
    assert_allclose(over_time.get_lines()[1].get_ydata(), cyc.y)


def test_frames_mark_the_net_shift():
    df = synthetic_simulation()
    fig = robot_plots.plot_frames_and_trace(df, None, Robot.two_link(), [0, 10, 20, 30], "grid")
    shift = fig.axes[-1]
    assert len(fig.axes) == 5 and all(ax.get_xlabel() == "x (m)" for ax in fig.axes[-2:])
    dx = df.x.iloc[-1] - df.x.iloc[0]
    assert f"x\u0394 = {dx:+.3f} m" in shift.get_title()
    arrow = [c for c in shift.get_children() if type(c).__name__ == "Annotation"][0]
    assert_allclose(arrow.xy, (df.x.iloc[-1], df.y.iloc[-1]))
