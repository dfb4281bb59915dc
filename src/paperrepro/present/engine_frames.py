"""Figs. 7 and 11 from the MuJoCo runs, as the paper's came from Webots.

Captions (Sec. 4.4.4 and 4.5.4): the top grid of frames shows the sequence of shape changes over one
cycle of the gait; the bottom image is the trace of the centre of mass after several cycles.

Each frame is either rendered by MuJoCo's offscreen renderer (top-down orthographic camera, so the
image maps linearly onto world coordinates and the centre-of-mass path can be drawn over it), or drawn
with matplotlib from MuJoCo's body poses (the ``link{i}_x, link{i}_y, link{i}_angle`` columns of
:func:`paperrepro.dynamics.mujoco_engine.simulate_mujoco`).  ``backend="auto"`` renders with the first
GL backend that works here (EGL, then OSMesa) and draws if none does.

Rendering happens in a process of its own, because a broken GL driver may crash or hang the process
that uses it: :func:`_run_child` starts ``python -m paperrepro.dynamics.mujoco_engine.frames`` with
``subprocess`` (a fresh interpreter importing only numpy and mujoco, ~0.3 s before its first frame) and
reads the frames back from a ``.npy`` file; a crash, an error or a hang (killed after a timeout) ends only
that process.  A backend that failed is not tried again in the same process.
"""

from __future__ import annotations

import functools
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from ..dynamics.mujoco_engine.frames import GL_BACKENDS, render_mjcf  # noqa: E402
from ..dynamics.mujoco_engine.model import link_parameters  # noqa: E402

__all__ = ["GL_BACKENDS", "gl_backend", "render_rows", "plot_engine_frames", "frame_times_y", "frame_times_x"]

_LEARNT: dict[str, bool] = {}
"""Backend -> whether it rendered in this process (a backend that failed once is not tried again)."""

_RENDERER = ("-m", "paperrepro.dynamics.mujoco_engine.frames")
"""Interpreter arguments of the renderer's process, before ``JOB.json FRAMES.npy GL``."""


def _run_child(job: dict, gl: str, timeout: float = 300.0) -> np.ndarray:
    """Render a job with backend ``gl`` in a process of its own (see the module notes).

    The child gets this process's ``sys.path`` (the same package, installed or not) and ``MUJOCO_GL`` /
    ``PYOPENGL_PLATFORM`` set to ``gl`` before it imports anything.

    Raises
    ------
    RuntimeError
        If the child hung (killed after ``timeout`` s), failed or died of a signal; with the end of its
        error output.
    """
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "job.json", Path(tmp) / "frames.npy"
        src.write_text(json.dumps(job))
        env = dict(os.environ, MUJOCO_GL=gl, PYOPENGL_PLATFORM=gl, PYTHONPATH=os.pathsep.join(sys.path))
        try:
            proc = subprocess.run(
                [sys.executable, *_RENDERER, str(src), str(dst), gl],
                env=env,
                capture_output=True,
                text=True,
                timeout=timeout,
            )
        except subprocess.TimeoutExpired as exc:  # subprocess.run has killed the child
            raise RuntimeError(f"MuJoCo renderer ({gl}) failed (timed out after {timeout:g} s)") from exc
        code = proc.returncode
        if code != 0 or not dst.exists():
            how = f"exit code {code}" if code >= 0 else f"signal {-code}"
            raise RuntimeError(f"MuJoCo renderer ({gl}) failed ({how}): {proc.stderr.strip()[-500:]}")
        return np.load(dst)


def _render_any(job: dict, gls=None) -> tuple[np.ndarray, str]:
    """Render with the first backend of ``gls`` (default :data:`GL_BACKENDS`) giving no blank frame.

    Raises
    ------
    RuntimeError
        If none does; the message names every backend tried and why it failed.
    """
    why = []
    for gl in gls or GL_BACKENDS:
        if _LEARNT.get(gl) is False:
            why.append(f"{gl}: failed before")
            continue
        try:
            images = _run_child(job, gl)
        except (RuntimeError, subprocess.TimeoutExpired, OSError) as exc:
            images, reason = None, str(exc)
        else:  # a blank frame means a context without a scene
            reason = (
                "" if images.shape[1:3] == (job["height"], job["width"]) and images.std((1, 2, 3)).all() else "blank"
            )
        _LEARNT[gl] = not reason
        if not reason:
            return images, gl
        why.append(f"{gl}: {reason}")
    raise RuntimeError(f"no MuJoCo GL backend works here (tried {', '.join(gls or GL_BACKENDS)}): {'; '.join(why)}")


class _Probe:
    """A two-link stand-in robot for probing the renderer (any object with per-link M, J, L, mu, nu, d)."""

    M = J = L = (1.0, 1.0)
    mu = nu = (0.5, 1.0)
    d = (-1.0, 1.0)


@functools.cache
def gl_backend() -> str | None:
    """The first of :data:`GL_BACKENDS` with which MuJoCo renders here, or ``None`` (probed once per process).

    :func:`plot_engine_frames` does not need it: it renders its frames with the first backend that works.
    """
    job = dict(
        xml=render_mjcf(_Probe(), 32, 32),
        qpos=[[0.0, 0.0, 0.0, 0.5]],
        centre=[0.0, 0.0],
        z=8.0,
        height_m=5.0,
        width=32,
        height=32,
    )
    try:
        return _render_any(job)[1]
    except RuntimeError:
        return None


def _qpos(row: pd.Series, n: int) -> list[float]:
    """MuJoCo ``qpos`` of a sampled row: link-1 centre and angle, then ``beta_j = alpha_{j+1} - alpha_j``."""
    ang = [float(row[f"link{i}_angle"]) for i in range(1, n + 1)]
    return [float(row.link1_x), float(row.link1_y), ang[0]] + list(np.diff(ang))


def _render_job(robot, rows: pd.DataFrame, centre, width_m: float, height_m: float, pixels: int) -> dict:
    n = link_parameters(robot)["M"].size
    height = int(pixels)
    width = max(1, int(round(pixels * width_m / height_m)))
    span = float(np.sum(link_parameters(robot)["L"]))
    return dict(
        xml=render_mjcf(robot, width, height),
        qpos=[_qpos(r, n) for _, r in rows.iterrows()],
        centre=[float(c) for c in centre],
        z=4 * span,
        height_m=float(height_m),
        width=width,
        height=height,
    )


def render_rows(
    robot, rows: pd.DataFrame, centre, width_m: float, height_m: float, pixels: int = 260, gl: str | None = None
) -> np.ndarray:
    """Render each row's pose top-down with MuJoCo; the view is ``width_m x height_m`` around ``centre``.

    Parameters
    ----------
    gl : str, optional
        The GL backend; default: the first of :data:`GL_BACKENDS` that renders.

    Returns
    -------
    ndarray, shape (len(rows), H, W, 3)
        RGB images; pixel ``(0, 0)`` is the top-left corner ``(centre_x - width_m/2, centre_y + height_m/2)``.

    Raises
    ------
    RuntimeError
        If no GL backend works (``gl=None``) or rendering with ``gl`` fails.
    """
    job = _render_job(robot, rows, centre, width_m, height_m, pixels)
    return _render_any(job, (gl,) if gl else None)[0]


def frame_times_y(b: float, kappa: float) -> list[float]:
    """Fig. 7 frames over one y-gait cycle (Eq. 27): start, mid and end of each active and locked section."""
    return [0.0, b / 2, b, (b + kappa) / 2, kappa, kappa + b / 2, kappa + b, 2 * kappa]


def frame_times_x(breaks) -> list[float]:
    """Fig. 11 frames over one x-gait cycle (Eq. 30): every other breakpoint (start of each section)."""
    return [float(t) for t in list(breaks)[::2]]


def _rows_at(df: pd.DataFrame, times) -> pd.DataFrame:
    idx = [int(np.argmin(np.abs(df.t.to_numpy() - t))) for t in times]
    return df.iloc[idx]


def _link_points(row: pd.Series, p: dict):
    """Back/front ends (n, 2, 2) and pads (n, 2) of a row from its MuJoCo body poses."""
    n = p["M"].size
    c = np.array([[row[f"link{i}_x"], row[f"link{i}_y"]] for i in range(1, n + 1)])
    a = np.array([row[f"link{i}_angle"] for i in range(1, n + 1)])
    e = np.stack([np.cos(a), np.sin(a)], axis=1)
    ends = np.stack([c - p["L"][:, None] * e, c + p["L"][:, None] * e], axis=1)
    return ends, c + p["d"][:, None] * e


def _draw_links(ax, row: pd.Series, p: dict) -> None:
    ends, pads = _link_points(row, p)
    for seg in ends:
        ax.plot(seg[:, 0], seg[:, 1], "-", color="#3366cc", lw=2.5, solid_capstyle="round")
    ax.plot(ends[1:, 0, 0], ends[1:, 0, 1], "o", color="k", ms=3)
    ax.plot(pads[:, 0], pads[:, 1], "s", color="#d95319", ms=5)


def _view(rows: pd.DataFrame, p: dict, margin: float = 0.25):
    """Common window (centre, width, height in m) holding every frame's links and pads."""
    pts = np.concatenate(
        [np.concatenate([e.reshape(-1, 2), pd_]) for e, pd_ in (_link_points(r, p) for _, r in rows.iterrows())]
    )
    lo, hi = pts.min(0) - margin, pts.max(0) + margin
    return (lo + hi) / 2, *(hi - lo)


def _frames(backend: str, robot, rows: pd.DataFrame, centre, w: float, h: float):
    """The frames' images and GL backend, or ``(None, None)`` to draw them (``backend`` as in plot_engine_frames)."""
    if backend == "matplotlib":
        return None, None
    try:
        return _render_any(_render_job(robot, rows, centre, w, h, 260))
    except RuntimeError as exc:
        if backend == "renderer":
            raise RuntimeError(f"backend='renderer' but {exc}") from exc
        return None, None


def plot_engine_frames(
    cycle: pd.DataFrame,
    cycles: pd.DataFrame,
    robot,
    frame_times,
    title: str,
    backend: str = "auto",
    ncol: int | None = None,
) -> Figure:
    """Figs. 7 and 11 from MuJoCo: frames over one cycle (CoM path so far in grey), then the CoM over many.

    Parameters
    ----------
    cycle : DataFrame
        MuJoCo run of one gait cycle (:func:`paperrepro.dynamics.mujoco_engine.simulate_mujoco`).
    cycles : DataFrame
        MuJoCo run of several consecutive cycles (``paperrepro.gaits.repeat``).
    robot : Robot
        The robot of both runs.
    frame_times : sequence of float
        Times (s) of the frames.
    title : str
    backend : str
        ``"auto"`` (render if a GL backend works, else draw), ``"renderer"`` or ``"matplotlib"``.
    ncol : int, optional
        Frames per row; default 4, or 3 when that fills the rows (Fig. 11's nine frames).

    Returns
    -------
    Figure
        With attribute ``engine_backend``: ``"mujoco-egl"``, ``"mujoco-osmesa"`` or ``"matplotlib"``.
    """
    p = link_parameters(robot)
    if backend not in ("auto", "renderer", "matplotlib"):
        raise ValueError(f"backend must be 'auto', 'renderer' or 'matplotlib', got {backend!r}")
    rows = _rows_at(cycle, frame_times)
    ncol = ncol or (3 if len(rows) % 4 and not len(rows) % 3 else 4)
    centre, w, h = _view(rows, p)
    images, gl = _frames(backend, robot, rows, centre, w, h)
    nrow = int(np.ceil(len(rows) / ncol))
    fig = plt.figure(figsize=(10, 2.3 * nrow + 3.2))
    gs = fig.add_gridspec(nrow + 1, ncol, height_ratios=[1] * nrow + [1.4])
    box = [centre[0] - w / 2, centre[0] + w / 2, centre[1] - h / 2, centre[1] + h / 2]
    for k, (t, (_, row)) in enumerate(zip(frame_times, rows.iterrows())):
        ax = fig.add_subplot(gs[k // ncol, k % ncol])
        if images is not None:
            ax.imshow(images[k], extent=box, origin="upper", interpolation="bilinear")
        else:
            _draw_links(ax, row, p)
        upto = cycle[cycle.t <= t + 1e-9]
        ax.plot(upto.x, upto.y, "-", color="0.45", lw=1)
        ax.plot([row.x], [row.y], "+", color="k", ms=6)
        ax.set_xlim(box[0], box[1])
        ax.set_ylim(box[2], box[3])
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:g} s", fontsize=8)
        ax.tick_params(labelsize=7)
    ax = fig.add_subplot(gs[nrow, :])
    ax.plot(cycles.x, cycles.y, "-", lw=1.5, label="centre of mass")
    period = float(cycle.t.iloc[-1])
    ends = cycles[np.isclose(np.mod(cycles.t + 1e-9, period), 0, atol=1e-6)]
    ax.plot(ends.x, ends.y, "o", ms=5, label="end of each cycle")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    n_cyc = int(round(float(cycles.t.iloc[-1]) / period))
    ax.set_title(f"centre of mass over {n_cyc} consecutive cycles (MuJoCo)", fontsize=10)
    ax.legend(loc="best", fontsize=8)
    how = f"rendered by MuJoCo ({gl})" if gl else "drawn from MuJoCo body poses"
    fig.suptitle(f"{title}\nMuJoCo run; frames {how}; grey: centre-of-mass path, squares: pads")
    fig.tight_layout()
    # tight_layout leaves a placeholder layout engine, for which savefig draws the figure twice (a dry run
    # first); the layout is final here, so the figure needs none: one draw, the same image
    fig.set_layout_engine(None)
    fig.engine_backend = f"mujoco-{gl}" if gl else "matplotlib"
    return fig
