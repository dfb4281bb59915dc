"""Figs. 7 and 11 from the MuJoCo runs: both drawing paths (issue 17)."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from paperrepro.dynamics import gaits
from paperrepro.dynamics.mujoco_engine import simulate_mujoco
from paperrepro.model.robot import Robot
from paperrepro.present import engine_frames
from paperrepro.present.engine_frames import (
    frame_times_x,
    frame_times_y,
    gl_backend,
    plot_engine_frames,
    render_rows,
)

ROBOT = Robot.two_link(d1=-1.0, d2=1.0)


@pytest.fixture(scope="module")
def runs():
    gait = gaits.y_gait(b=1.0, kappa=2.0, s=12.0, duration=4.0)
    return simulate_mujoco(ROBOT, gait, h=5e-3), simulate_mujoco(ROBOT, gaits.repeat(gait, 3), h=5e-3)


def needs_gl():
    if gl_backend() is None:
        pytest.skip(f"no MuJoCo GL backend works here (tried {', '.join(engine_frames.GL_BACKENDS)})")


def test_matplotlib_path_draws_every_frame_and_the_trace(runs):
    one, many = runs
    times = frame_times_y(1.0, 2.0)
    fig = plot_engine_frames(one, many, ROBOT, times, "y-gait", backend="matplotlib")
    assert isinstance(fig, Figure)
    assert fig.engine_backend == "matplotlib"
    assert len(fig.axes) == len(times) + 1
    frame = fig.axes[3]
    assert len(frame.lines) >= 2 + 3  # two links, joint, pads, CoM path, CoM marker
    trace = fig.axes[-1]
    assert np.allclose(trace.lines[0].get_ydata(), many.y)  # the trace is the multi-cycle MuJoCo CoM
    assert "3 consecutive cycles" in trace.get_title()


def test_auto_falls_back_to_matplotlib_without_gl(runs, monkeypatch):
    monkeypatch.setattr(engine_frames, "gl_backend", lambda: None)
    one, many = runs
    fig = plot_engine_frames(one, many, ROBOT, [0.0, 1.0], "y-gait", backend="auto", ncol=2)
    assert fig.engine_backend == "matplotlib"
    with pytest.raises(RuntimeError, match="no MuJoCo GL backend works here"):
        plot_engine_frames(one, many, ROBOT, [0.0, 1.0], "y-gait", backend="renderer")
    with pytest.raises(ValueError, match="backend must be"):
        plot_engine_frames(one, many, ROBOT, [0.0], "y-gait", backend="webots")


def test_renderer_path_puts_the_pads_where_mujoco_has_them(runs):
    """The top-down orthographic image maps linearly onto the plane: the pads' colour sits on their positions."""
    needs_gl()
    one, _ = runs
    rows = one.iloc[[0, 100]]
    centre, w, h = np.array([0.0, -0.5]), 5.0, 3.0
    images = render_rows(ROBOT, rows, centre, w, h, pixels=240)
    assert images.shape[0] == 2 and images.shape[3] == 3
    for img, (_, row) in zip(images, rows.iterrows()):
        px = img.astype(float)
        pad_like = (px[..., 0] > 200) & (np.abs(px[..., 1] - 153) < 40) & (px[..., 2] < 130)  # the pads' lit orange
        assert pad_like.sum() > 4
        ys, xs = np.nonzero(pad_like)
        world = np.column_stack(
            [centre[0] - w / 2 + (xs + 0.5) * w / img.shape[1], centre[1] + h / 2 - (ys + 0.5) * h / img.shape[0]]
        )
        pads = [
            (
                row[f"link{i}_x"] + d * np.cos(row[f"link{i}_angle"]),
                row[f"link{i}_y"] + d * np.sin(row[f"link{i}_angle"]),
            )
            for i, d in ((1, -1.0), (2, 1.0))
        ]
        nearest = np.min([np.hypot(*(world - p).T) for p in pads], axis=0)
        assert np.median(nearest) < 0.15  # pad squares are 0.16 m wide; a pixel is 0.0125 m


def test_renderer_path_is_chosen_automatically_when_gl_works(runs):
    needs_gl()
    one, many = runs
    times = frame_times_x(gaits.x_gait(b=1.0, kappa=2.0, s=12.0, period=4.0, duration=16.0).breaks)[:2]
    fig = plot_engine_frames(one, many, ROBOT, times, "frames", backend="auto", ncol=2)
    assert fig.engine_backend == f"mujoco-{gl_backend()}"
    image = fig.axes[0].images[0].get_array()
    assert image.std() > 0  # not a blank context
