"""A world that is not the model: MuJoCo's robot with parameters drawn around the planner's, and a noisy pose sensor.

:func:`draw_world` draws, from a seed, every link's ``mu`` and ``nu`` within ``+-robustness_mu`` and
``+-robustness_nu`` (relative), its pad position ``d`` within ``+-robustness_pad`` m, its mass ``M`` and
inertia ``J`` within ``+-robustness_mass`` and ``+-robustness_inertia`` (relative), all uniform and
independent; the sensor adds Gaussian noise of standard deviation ``robustness_noise_position`` m to
``x`` and ``y`` and ``robustness_noise_angle`` rad to ``theta``.

:class:`World` executes inputs in MuJoCo (:func:`paperrepro.dynamics.mujoco_engine.simulate_mujoco`,
RK4 at :data:`WORLD_STEP`) and keeps the true pose.  A segment that starts and ends at rest moves the
robot by the same body-frame motion wherever it starts (the engine's forces do not depend on the pose),
so :meth:`World.segment` runs it from rest at the origin and composes its motion with the true pose.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from paperrepro.dynamics import gaits
from paperrepro.dynamics.mujoco_engine import EngineSettings, simulate_mujoco
from paperrepro.model.robot import PARAMETERS, Robot
from paperrepro.studies.segments import Timing, compose, levels_gait

__all__ = ["WORLD_STEP", "SEED_MAX", "check_seed", "draw_world", "World", "world_parameters", "robot_from_parameters"]

WORLD_STEP = 0.01  # s: MuJoCo RK4 step of the worlds; one segment's motion differs from h = 1e-3 s by ~1e-7 m
SEED_MAX = 2**32 - 1  # largest seed (numpy's SeedSequence takes any non-negative integer; we keep it to 32 bits)


def check_seed(seed) -> int:
    """``seed`` as an int in ``0 .. SEED_MAX``; ``ValueError`` otherwise (bools, floats with a fraction, negatives)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise ValueError(f"a world seed must be an integer 0..{SEED_MAX}, got {seed!r}")
    if not 0 <= int(seed) <= SEED_MAX:
        raise ValueError(f"a world seed must be an integer 0..{SEED_MAX}, got {seed}")
    return int(seed)


def draw_world(robot: Robot, cfg: dict, seed: int) -> Robot:
    """The world's robot: the planner's ``robot`` with every link's parameters drawn around it (module docstring).

    Parameters
    ----------
    robot : Robot
        The planner's parameters.
    cfg : dict
        ``robustness_mu``, ``robustness_nu``, ``robustness_mass``, ``robustness_inertia`` (relative
        half-widths) and ``robustness_pad`` (m).
    seed : int
        The world's seed (:func:`check_seed`).
    """
    rng = np.random.default_rng([check_seed(seed), 0])
    n = robot.n_links

    def rel(values, width):
        return tuple(float(v) * (1.0 + width * u) for v, u in zip(values, rng.uniform(-1.0, 1.0, n)))

    mu = rel(robot.mu, cfg["robustness_mu"])
    nu = rel(robot.nu, cfg["robustness_nu"])
    d = tuple(float(v) + cfg["robustness_pad"] * u for v, u in zip(robot.d, rng.uniform(-1.0, 1.0, n)))
    M = rel(robot.M, cfg["robustness_mass"])
    J = rel(robot.J, cfg["robustness_inertia"])
    return Robot(M=M, J=J, L=robot.L, mu=mu, nu=nu, d=d)


def world_parameters(robot: Robot) -> dict:
    """``{M1, M2, J1, ..., d2}``: the robot's per-link parameters as flat columns (order of :data:`PARAMETERS`)."""
    return {f"{key}{i + 1}": float(v) for key in PARAMETERS for i, v in enumerate(getattr(robot, key))}


def robot_from_parameters(row) -> Robot:
    """The robot of a :func:`world_parameters` record (a dict or a table row with columns ``M1, M2, ..., d2``)."""
    n = sum(1 for key in row.keys() if str(key).startswith("M") and str(key)[1:].isdigit())
    return Robot(**{key: tuple(float(row[f"{key}{i + 1}"]) for i in range(n)) for key in PARAMETERS})


def _divides(step: float, total: float) -> bool:
    """``step`` a whole number of world steps that divides ``total`` (s)."""
    k, m = step / WORLD_STEP, total / step
    return abs(k - round(k)) < 1e-9 and abs(m - round(m)) < 1e-9


@dataclass
class World:
    """A mismatched world: the robot ``robot`` in MuJoCo, its true pose, and a pose sensor seeded by ``seed``.

    Attributes
    ----------
    robot : Robot
        The world's parameters (:func:`draw_world`).
    noise : tuple
        Standard deviations of the pose measurement (m, rad).
    seed : int
        Seeds the measurement noise (a stream apart from the parameters').
    pose : ndarray
        The true pose ``(x, y, theta)`` at rest (m, m, rad).
    """

    robot: Robot
    noise: tuple
    seed: int
    pose: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self):
        self._rng = np.random.default_rng([check_seed(self.seed), 1])
        self.pose = np.asarray(self.pose, dtype=float)

    def _run(self, gait: gaits.Gait, every: float | None = None) -> np.ndarray:
        """Poses ``(x, y, theta)`` of ``gait`` from rest at the origin in MuJoCo: the end, or every ``every`` s (rows)."""
        dt, samples = (WORLD_STEP, "ends") if every is None else (every, "all")
        df = simulate_mujoco(self.robot, gait, dt=dt, settings=EngineSettings(h=WORLD_STEP), samples=samples)
        return df[["x", "y", "theta"]].to_numpy(dtype=float)

    def segment(self, lo: float, hi: float, timing: Timing) -> np.ndarray:
        """Execute the segment ``lo -> hi`` (rest to rest, ``timing``) from the true pose; returns the new true pose."""
        self.pose = compose(self.pose, self._run(levels_gait([lo, hi], timing))[-1])
        return self.pose.copy()

    def play(self, levels, timing: Timing) -> np.ndarray:
        """Execute the whole input :func:`levels_gait` of ``levels`` as one run from the true pose.

        Returns the true poses ``(n + 1, 3)`` at the start, at the end of each segment's period (the robot
        still drifting, Sec. 4.5.2) and, last, at rest after the settling lock.
        """
        gait = levels_gait(levels, timing)
        rows = self._run(gait, every=timing.period) if _divides(timing.period, gait.duration) else None
        n = len(levels) - 1
        path = rows[: n + 1] if rows is not None else np.full((n + 1, 3), np.nan)
        end = self._run(gait)[-1] if rows is None else rows[-1]
        start = self.pose.copy()
        self.pose = compose(start, end)
        path = np.vstack([compose(start, path[:n]), self.pose])
        return path

    def measure(self) -> np.ndarray:
        """The true pose plus Gaussian noise ``(noise[0], noise[0], noise[1])``."""
        sd = np.array([self.noise[0], self.noise[0], self.noise[1]])
        return self.pose + sd * self._rng.standard_normal(3)
