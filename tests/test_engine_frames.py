"""Figs. 7 and 11 from the MuJoCo runs: both drawing paths."""

import json
import time

import numpy as np
import pytest
from matplotlib.figure import Figure

from paperrepro.dynamics import gaits
from paperrepro.dynamics.mujoco_engine import simulate_mujoco
from paperrepro.dynamics.mujoco_engine.frames import render_mjcf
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
    assert fig.get_layout_engine() is None  # laid out already: savefig draws it once, not after a dry run
    assert len(fig.axes) == len(times) + 1
    frame = fig.axes[3]
    assert len(frame.lines) >= 2 + 3  # two links, joint, pads, CoM path, CoM marker
    trace = fig.axes[-1]
    assert np.allclose(trace.lines[0].get_ydata(), many.y)  # the trace is the multi-cycle MuJoCo CoM
    assert "3 consecutive cycles" in trace.get_title()


def _no_gl(job, gl, timeout=300.0):
    raise RuntimeError(f"MuJoCo renderer ({gl}) failed: no driver (test)")


def test_auto_falls_back_to_matplotlib_without_gl(runs, monkeypatch):
    monkeypatch.setattr(engine_frames, "_LEARNT", {})
    monkeypatch.setattr(engine_frames, "_run_child", _no_gl)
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


PROBE_JOB = dict(
    xml=render_mjcf(engine_frames._Probe(), 32, 24),
    qpos=[[0.0, 0.0, 0.0, 0.5], [0.0, 0.0, 0.3, -0.5]],
    centre=[0.0, 0.0],
    z=8.0,
    height_m=5.0,
    width=32,
    height=24,
)


def _renderer(monkeypatch, code):
    """Make the renderer's process run ``code`` (argv: JOB.json FRAMES.npy GL) instead of the real renderer."""
    monkeypatch.setattr(engine_frames, "_RENDERER", ("-c", code))


@pytest.mark.parametrize(
    "code, timeout, message",
    [
        ("import os; os.abort()", 30.0, r"\(signal 6\)"),
        ("import time; time.sleep(30)", 0.5, r"timed out after 0.5 s"),
        ("1 / 0", 30.0, r"(?s)exit code 1\).*ZeroDivisionError"),
    ],
    ids=["crash", "hang", "error"],
)
def test_a_failing_renderer_ends_only_its_process(monkeypatch, code, timeout, message):
    """A driver that crashes, hangs or raises ends the renderer's process; this one gets a RuntimeError."""
    _renderer(monkeypatch, code)
    start = time.monotonic()
    with pytest.raises(RuntimeError, match=message):
        engine_frames._run_child(PROBE_JOB, "egl", timeout)
    assert time.monotonic() - start < 20.0


def test_the_renderer_process_gets_the_job_and_the_backend(monkeypatch, tmp_path):
    """The job goes to the child as JSON, the backend as its argument and MUJOCO_GL; the frames come back."""
    seen = tmp_path / "seen.json"
    _renderer(
        monkeypatch,
        "import json, os, sys; import numpy as np; job = json.load(open(sys.argv[1])); "
        f"json.dump([job, sys.argv[3], os.environ['MUJOCO_GL']], open({str(seen)!r}, 'w')); "
        "np.save(sys.argv[2], np.full((2, 24, 32, 3), 7, np.uint8))",
    )
    frames = engine_frames._run_child(PROBE_JOB, "osmesa", 60.0)
    np.testing.assert_array_equal(frames, np.full((2, 24, 32, 3), 7, np.uint8))
    assert json.loads(seen.read_text()) == [PROBE_JOB, "osmesa", "osmesa"]


def test_the_first_backend_giving_frames_is_used_and_a_failed_one_is_not_retried(monkeypatch):
    """Fallback order EGL -> OSMesa; a blank frame counts as a failure (a context without a scene)."""
    frames = np.zeros((2, 24, 32, 3), np.uint8)
    frames[:, 5:9, 3:20] = 200
    calls = []

    def run_child(job, gl, timeout=300.0):
        calls.append(gl)
        if gl == "egl":
            raise RuntimeError("no EGL device (test)")
        return frames

    monkeypatch.setattr(engine_frames, "_LEARNT", {})
    monkeypatch.setattr(engine_frames, "_run_child", run_child)
    images, gl = engine_frames._render_any(PROBE_JOB)
    assert gl == "osmesa"
    np.testing.assert_array_equal(images, frames)
    assert engine_frames._LEARNT == {"egl": False, "osmesa": True}
    assert engine_frames._render_any(PROBE_JOB)[1] == "osmesa"
    assert calls == ["egl", "osmesa", "osmesa"]  # egl, failed once, is not started again
    monkeypatch.setattr(engine_frames, "_LEARNT", {})
    monkeypatch.setattr(engine_frames, "_run_child", lambda job, gl, timeout=300.0: np.zeros((2, 24, 32, 3), np.uint8))
    with pytest.raises(RuntimeError, match=r"egl: blank; osmesa: blank"):
        engine_frames._render_any(PROBE_JOB)


def test_the_real_renderer_draws_the_probe():
    """``python -m paperrepro.dynamics.mujoco_engine.frames`` renders non-blank frames of the job's size."""
    needs_gl()
    frames = engine_frames._run_child(PROBE_JOB, gl_backend(), 120.0)
    assert frames.shape == (2, 24, 32, 3) and frames.dtype == np.uint8
    assert frames.std(axis=(1, 2, 3)).all()
    assert not np.array_equal(frames[0], frames[1])  # the two poses differ
