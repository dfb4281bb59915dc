"""Rendering data and the offscreen renderer of the engine's frames (Figs. 7 and 11).

:func:`render_mjcf` is the engine's model with a floor and an orthographic top camera; :func:`render`
draws a job's poses with MuJoCo's own OpenGL calls.  A broken GL driver may crash or hang the process
that uses it, so :func:`render` runs in a process of its own, started by
:mod:`paperrepro.present.engine_frames` with ``subprocess``::

    python -m paperrepro.dynamics.mujoco_engine.frames JOB.json FRAMES.npy {egl|osmesa}

A job is a JSON object: ``xml`` (:func:`render_mjcf`), ``qpos`` (one MuJoCo ``qpos`` per frame),
``centre`` (m), ``z`` (camera height, m), ``height_m`` (view height, m), ``width``, ``height`` (pixels).
This module imports only numpy and mujoco, so the renderer's process starts in well under a second.
"""

from __future__ import annotations

import json
import os
import sys

import numpy as np

from .model import build_mjcf, link_parameters

__all__ = ["GL_BACKENDS", "render_mjcf", "render", "main"]

GL_BACKENDS = ("egl", "osmesa")
"""MuJoCo's headless GL backends, in the order they are tried (``MUJOCO_GL``)."""


def render_mjcf(robot, width: int, height: int) -> str:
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


def render(job: dict, gl: str) -> np.ndarray:
    """Render the job's poses with MuJoCo through GL backend ``gl`` (``"egl"`` or ``"osmesa"``).

    The backend's context is made explicitly (``mujoco.egl`` / ``mujoco.osmesa``) and the frames drawn
    with ``mjv_updateScene``, ``mjr_render`` and ``mjr_readPixels``, so ``MUJOCO_GL`` needs no value
    before this process imported ``mujoco``.

    Returns
    -------
    ndarray, shape (len(job["qpos"]), height, width, 3), uint8
        Top row first.
    """
    if gl not in GL_BACKENDS:
        raise ValueError(f"GL backend must be one of {GL_BACKENDS}, got {gl!r}")
    os.environ["MUJOCO_GL"] = os.environ["PYOPENGL_PLATFORM"] = gl
    import importlib

    import mujoco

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


def main(argv=None) -> int:
    """Entry point: ``JOB.json FRAMES.npy GL`` -> the frames of :func:`render` saved with ``numpy.save``."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 3:
        print(
            "usage: python -m paperrepro.dynamics.mujoco_engine.frames JOB.json FRAMES.npy {egl|osmesa}",
            file=sys.stderr,
        )
        return 2
    job_path, out_path, gl = args
    with open(job_path) as f:
        job = json.load(f)
    np.save(out_path, render(job, gl))
    return 0


if __name__ == "__main__":
    sys.exit(main())
