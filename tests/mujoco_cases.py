"""Shared cases of the MuJoCo engine's tests (tests/test_mujoco_engine_*.py): tiny gaits, random robots and states."""

from paperrepro.dynamics import gaits
from paperrepro.model.robot import Robot

# Tiny gaits (1 s active sections, 2 s locked): the paper's structure at a fraction of the cost.
TINY = dict(b=1.0, kappa=2.0, s=12.0)


def tiny_x_gait(kind="logistic"):
    return gaits.x_gait(period=4.0, duration=16.0, kind=kind, **TINY)


def random_robot(rng, n=2):
    return Robot(
        tuple(rng.uniform(0.5, 2.0, n)),
        tuple(rng.uniform(0.05, 0.3, n)),
        tuple(rng.uniform(0.5, 1.5, n)),
        tuple(rng.uniform(0.1, 2.0, n)),
        tuple(rng.uniform(0.1, 2.0, n)),
        tuple(rng.uniform(-1.5, 1.5, n)),
    )


def random_state(rng, n):
    return rng.normal(size=3), rng.uniform(-0.8, 0.8, n - 1), rng.normal(size=3), rng.normal(size=n - 1)


def rayleigh_matrix(der):
    """D~(phi, params) of Eq. (15): the generalised pad forces are -D~ (xi, phi_dot) in the body frame."""
    import sympy as sp

    return sp.lambdify([der.phi, der.param_symbols()], der.damping_matrix, "numpy")


class Wrapped:
    """An input that is only callable through ``at`` (no step table): the engine's generic path."""

    def __init__(self, gait):
        self.gait, self.duration = gait, gait.duration

    def at(self, t):
        return self.gait.at(t)
