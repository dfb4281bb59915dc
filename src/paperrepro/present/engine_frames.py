"""Figs. 7 and 11 from the MuJoCo runs, as the paper's came from Webots.

Captions (Sec. 4.4.4 and 4.5.4): the top grid of frames shows the sequence of shape changes over one
cycle of the gait; the bottom image is the trace of the centre of mass after several cycles.

Each frame is either rendered by MuJoCo's offscreen renderer (top-down orthographic camera, so the
image maps linearly onto world coordinates and the centre-of-mass path can be drawn over it), or drawn
with matplotlib from MuJoCo's body poses (the ``link{i}_x, link{i}_y, link{i}_angle`` columns of
:func:`paperrepro.dynamics.mujoco_engine.simulate_mujoco`).  ``backend="auto"`` renders with the first
GL backend that works here (EGL, then OSMesa) and draws if none does.

Rendering happens in a child process, because a broken GL driver may crash or hang the process that
uses it: the child is forked from the figure's own process (its imports done, so it pays only the GL
context and the frames, ~0.3 s of CPU for Fig. 11), or, where this process has PyOpenGL loaded already
for another platform (:func:`_can_fork`), a fresh interpreter.  A backend that failed is not tried again in the
same process.
"""

from __future__ import annotations

import faulthandler
import functools
import json
import mmap
import os
import select
import signal
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from ..dynamics.mujoco_engine import build_mjcf, link_parameters  # noqa: E402

__all__ = ["GL_BACKENDS", "gl_backend", "render_rows", "plot_engine_frames", "frame_times_y", "frame_times_x"]

GL_BACKENDS = ("egl", "osmesa")

_LEARNT: dict[str, bool] = {}
"""Backend -> whether it rendered in this process (a backend that failed once is not tried again)."""

# A fresh interpreter rendering one job (JSON file argv[1] -> .npy stack argv[2]), when forking cannot be used.
_CHILD = r"""
import json, sys
import numpy as np
from paperrepro.present.engine_frames import _render
np.save(sys.argv[2], _render(json.load(open(sys.argv[1])), sys.argv[3]))
"""


def _render(job: dict, gl: str) -> np.ndarray:
    """Render the job's poses with MuJoCo through GL backend ``gl``; runs in a child process only.

    MuJoCo's own :class:`mujoco.Renderer` takes the GL backend fixed when ``mujoco`` was first imported
    (``MUJOCO_GL``; a job may have imported it with none set), so the child makes the backend's context
    itself and renders with the same calls (``mjv_updateScene``, ``mjr_render``, ``mjr_readPixels``).

    Returns
    -------
    ndarray, shape (len(job["qpos"]), height, width, 3), uint8
        Top row first.
    """
    import importlib

    import mujoco

    os.environ["MUJOCO_GL"] = os.environ["PYOPENGL_PLATFORM"] = gl
    context = importlib.import_module(f"mujoco.{gl}").GLContext
    m = mujoco.MjModel.from_xml_string(job["xml"])
    d = mujoco.MjData(m)
    height, width = job["height"], job["width"]
    cam = mujoco.MjvCamera()
    cam.type, cam.fixedcamid = mujoco.mjtCamera.mjCAMERA_FIXED, m.camera("top").id
    m.cam_fovy[cam.fixedcamid] = job["height_m"]
    m.cam_pos[cam.fixedcamid] = [job["centre"][0], job["centre"][1], job["z"]]
    gl_context = context(width, height)
    gl_context.make_current()
    scene, option = mujoco.MjvScene(m, maxgeom=1000), mujoco.MjvOption()
    mjr = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_150.value)
    mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, mjr)
    rect = mujoco.MjrRect(0, 0, width, height)
    out = np.empty((len(job["qpos"]), height, width, 3), np.uint8)
    for k, q in enumerate(job["qpos"]):
        d.qpos[:] = q
        mujoco.mj_forward(m, d)
        mujoco.mjv_updateScene(m, d, option, None, cam, mujoco.mjtCatBit.mjCAT_ALL.value, scene)
        mujoco.mjr_render(rect, scene, mjr)
        mujoco.mjr_readPixels(out[k], None, rect, mjr)
    return out[:, ::-1].copy()  # OpenGL's rows run bottom-up


def _fork_render(job: dict, gl: str, timeout: float) -> np.ndarray:
    """:func:`_render` in a forked child (no interpreter start-up, imports done): pixels via shared memory.

    The child's standard streams go to a pipe, read for the error message; a crash or a hang (killed
    after ``timeout`` s) in the driver ends only the child.
    """
    shape = (len(job["qpos"]), job["height"], job["width"], 3)
    with mmap.mmap(-1, int(np.prod(shape))) as buf:  # shared with the child (MAP_SHARED)
        r, w = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: never returns
            code = 1
            try:
                os.close(r)
                os.dup2(w, 1)
                os.dup2(w, 2)
                if faulthandler.is_enabled():  # a crash's Python traceback goes into the message too
                    faulthandler.enable(file=2)
                np.frombuffer(buf, np.uint8).reshape(shape)[:] = _render(job, gl)
                code = 0
            except BaseException:
                with os.fdopen(2, "w", closefd=False) as err:
                    traceback.print_exc(file=err)
            finally:
                os._exit(code)
        os.close(w)
        _wait_child(pid, r, timeout, gl)
        return np.frombuffer(buf, np.uint8).reshape(shape).copy()


def _wait_child(pid: int, r: int, timeout: float, gl: str) -> None:
    """Read the child's output from ``r`` until it closes, and reap it; kill it after ``timeout`` s.

    Raises
    ------
    RuntimeError
        If the child hung, failed or died of a signal; with the end of its output.
    """
    message, deadline, hung = b"", time.monotonic() + timeout, False
    poller = select.poll()
    poller.register(r, select.POLLIN)
    try:
        while True:
            if not poller.poll(max(0, int(1000 * (deadline - time.monotonic())))):
                os.kill(pid, signal.SIGKILL)
                hung = True
                break
            chunk = os.read(r, 65536)
            if not chunk:
                break
            message = (message + chunk)[-4000:]
    finally:
        os.close(r)
    code = os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
    if hung or code != 0:
        how = f"timed out after {timeout:g} s" if hung else f"exit code {code}" if code > 0 else f"signal {-code}"
        raise RuntimeError(f"MuJoCo renderer ({gl}) failed ({how}): {message.decode(errors='replace').strip()[-500:]}")


def _spawn_render(job: dict, gl: str, timeout: float) -> np.ndarray:
    """:func:`_render` in a fresh interpreter (used when this process cannot fork a renderer)."""
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "job.json", Path(tmp) / "frames.npy"
        src.write_text(json.dumps(job))
        env = dict(os.environ, MUJOCO_GL=gl, PYOPENGL_PLATFORM=gl, PYTHONPATH=os.pathsep.join(sys.path))
        proc = subprocess.run(
            [sys.executable, "-c", _CHILD, str(src), str(dst), gl],
            env=env,
            capture_output=True,
            text=True,
            timeout=timeout,
        )
        if proc.returncode != 0 or not dst.exists():
            raise RuntimeError(f"MuJoCo renderer ({gl}) failed: {proc.stderr.strip()[-500:]}")
        return np.load(dst)


def _can_fork(gl: str) -> bool:
    """Whether a child forked from this process can render with ``gl``.

    PyOpenGL fixes its platform (``PYOPENGL_PLATFORM``) when first imported: once loaded here (for
    instance by ``import mujoco`` with ``MUJOCO_GL=egl`` set), a forked child can use that platform only.
    """
    if not hasattr(os, "fork"):
        return False
    return "OpenGL" not in sys.modules or os.environ.get("PYOPENGL_PLATFORM", "").strip().lower() == gl


def _run_child(job: dict, gl: str, timeout: float = 300.0) -> np.ndarray:
    """Render a job with backend ``gl`` in a child process: forked if this process can, else a fresh one."""
    if _can_fork(gl):
        return _fork_render(job, gl, timeout)
    return _spawn_render(job, gl, timeout)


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


def _mjcf(robot, width: int, height: int) -> str:
    """The engine's model plus a light floor and an orthographic top camera (``fovy`` = view height, m).

    The offscreen buffer is the image's size (``width x height`` pixels).  The light casts no shadow: it
    shines straight down, as the camera looks, so every shadow lies under the body casting it, and the
    shadow map (4096 x 4096 texels, re-drawn per frame) was 80 % of the rendering time; only the
    antialiased edges of the links change, by a few grey levels.
    """
    xml = build_mjcf(robot).replace('offwidth="640" offheight="480"', f'offwidth="{width}" offheight="{height}"')
    xml = xml.replace('directional="true"/>', 'directional="true" castshadow="false"/>')
    span = float(np.sum(link_parameters(robot)["L"]))
    floor = (
        f'<geom type="plane" size="{50 * span!r} {50 * span!r} 0.1" pos="0 0 {-0.2 * span!r}" '
        'rgba="0.96 0.96 0.94 1" contype="0" conaffinity="0"/>'
    )
    cam = f'<camera name="top" pos="0 0 {4 * span!r}" xyaxes="1 0 0 0 1 0" projection="orthographic" fovy="1"/>'
    start = xml.index('<camera name="top"')
    end = xml.index("/>", start) + 2
    return xml[:start] + floor + cam + xml[end:]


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
        xml=_mjcf(_Probe(), 32, 32),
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
        xml=_mjcf(robot, width, height),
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
