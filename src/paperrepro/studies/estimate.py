"""Estimating the world's parameters from the segments' observed net motions (least squares, with a prior).

Each executed segment ``lo -> hi`` (rest to rest) is observed as the body-frame displacement between
the measured poses before and after it, ``g_obs = pose_{k-1}^-1 pose_k`` (SE(2)).  The estimate
``p`` -- every link's ``mu/nu`` ratio, pad position ``d``, ``nu``, mass ``M`` and inertia ``J``
(:data:`ESTIMATED`) -- minimises (:func:`scipy.optimize.least_squares`)

    sum_k |W (g(lo_k, hi_k; p) - g_obs_k)|^2 + |(p - p_0) / w|^2

over the last :data:`WINDOW` segments, where ``g(.; p)`` is the segment's motion on the planner's
model with the parameters ``p`` (:class:`paperrepro.studies.replan.SegmentModel`), ``W`` weights
each component by the standard deviation of a difference of two measurements (``sqrt(2)`` times the
sensor's), and the last term is a prior at the planner's values ``p_0`` with widths ``w`` (the world's
ranges), which keeps the problem well posed after one segment (three equations for ten unknowns) and
against noise.  The ratio and the pads are what the net motion depends on most; the inertial
parameters and the scale ``nu`` matter because a segment's 5 s stroke is not slow against the
relaxation time ``M / nu`` (Sec. 4.5.2).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from paperrepro.model.robot import Robot
from paperrepro.studies.replan import SegmentModel
from paperrepro.studies.segments import Timing, relative, wrap

__all__ = ["ESTIMATED", "WINDOW", "observed_motions", "estimate_robot", "with_estimate", "parameters_of"]

ESTIMATED = ("ratio", "d", "nu", "M", "J")  # per link, in this order: mu/nu, pad (m), nu (N s/m), M (kg), J (kg m^2)
WINDOW = 6  # most recent segments fitted (older ones add little once the estimate has settled)


def parameters_of(robot: Robot) -> np.ndarray:
    """``p`` of the module docstring: per link ``mu/nu``, ``d``, ``nu``, ``M``, ``J`` (:data:`ESTIMATED` order)."""
    ratio = np.asarray(robot.mu, dtype=float) / np.asarray(robot.nu, dtype=float)
    return np.concatenate([ratio, robot.d, robot.nu, robot.M, robot.J]).astype(float)


def with_estimate(robot: Robot, p) -> Robot:
    """``robot`` (its half-lengths) with the parameters ``p`` (:func:`parameters_of`)."""
    n = robot.n_links
    ratio, d, nu, M, J = (tuple(float(v) for v in p[k * n : (k + 1) * n]) for k in range(5))
    return Robot(M=M, J=J, L=robot.L, mu=tuple(r * v for r, v in zip(ratio, nu)), nu=nu, d=d)


def observed_motions(poses, levels) -> list:
    """``[(lo, hi, g_obs)]`` from the measured poses ``(n + 1, 3)`` at rest around the segments of ``levels``."""
    poses = np.asarray(poses, dtype=float)
    out = []
    for k, (lo, hi) in enumerate(zip(levels[:-1], levels[1:])):
        g = relative(poses[k], poses[k + 1])
        g[2] = float(wrap(g[2]))
        out.append((float(lo), float(hi), g))
    return out


def prior_widths(robot: Robot, cfg: dict) -> np.ndarray:
    """Widths ``w`` of the prior from the world's ranges (``robustness_*`` keys), in the order of :func:`parameters_of`."""
    p0 = parameters_of(robot)
    n = robot.n_links
    ratio_w = cfg["robustness_mu"] + cfg["robustness_nu"]  # mu/nu moves by about the sum of both relative ranges
    rel = np.repeat([ratio_w, 0.0, cfg["robustness_nu"], cfg["robustness_mass"], cfg["robustness_inertia"]], n)
    w = rel * np.abs(p0)
    w[n : 2 * n] = cfg["robustness_pad"]
    return np.maximum(w, 1e-6 * np.maximum(np.abs(p0), 1.0))


def estimate_robot(
    model, robot: Robot, timing: Timing, observed: list, noise: tuple, widths, start=None
) -> tuple[Robot, np.ndarray]:
    """The least-squares estimate of the module docstring.

    Parameters
    ----------
    model : CompiledModel or GeneratedModel
        The two-link Eq. 16 (the planner's).
    robot : Robot
        The planner's parameters (the prior's centre).
    timing : Timing
        Rest-to-rest segment timing (:func:`paperrepro.studies.replan.rest_timing`).
    observed : list
        :func:`observed_motions` (the last :data:`WINDOW` are fitted).
    noise : tuple
        Sensor standard deviations (m, rad).
    widths : array
        Prior widths (:func:`prior_widths`).
    start : array, optional
        Starting point (a previous estimate, then at most 4 evaluations: the estimate moves little from one
        segment to the next), default the prior's centre (at most 20).

    Returns
    -------
    (Robot, ndarray)
        The estimated robot and ``p`` (:func:`parameters_of`).
    """
    p0 = parameters_of(robot)
    w = np.asarray(widths, dtype=float)
    sd = np.maximum(np.sqrt(2.0) * np.array([noise[0], noise[0], noise[1]]), 1e-6)
    lo_b = np.maximum(p0 - 4 * w, 0.05 * np.abs(p0))
    lo_b[robot.n_links : 2 * robot.n_links] = (
        p0[robot.n_links : 2 * robot.n_links] - 4 * w[robot.n_links : 2 * robot.n_links]
    )
    hi_b = p0 + 4 * w
    fit = observed[-WINDOW:]
    obs_g = np.array([g for _, _, g in fit]).reshape(-1, 3)

    def residual(p):
        seg = SegmentModel(model, with_estimate(robot, p), timing)
        pred = np.array([seg.motion(lo, hi) for lo, hi, _ in fit]).reshape(-1, 3)
        diff = pred - obs_g
        diff[:, 2] = wrap(diff[:, 2])
        return np.concatenate([(diff / sd).ravel(), (p - p0) / w])

    x0 = p0 if start is None else np.clip(np.asarray(start, dtype=float), lo_b + 1e-9, hi_b - 1e-9)
    res = least_squares(
        residual, x0, bounds=(lo_b, hi_b), x_scale=w, diff_step=1e-6, max_nfev=20 if start is None else 4
    )
    return with_estimate(robot, res.x), res.x
