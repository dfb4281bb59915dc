"""Roller racer: exact no-slip model invariants and the penalty model's convergence to it."""

import numpy as np
import pytest

from paperrepro.dynamics import gaits
from paperrepro.dynamics.roller import exact_roller, simulate_exact, trajectory_distance
from paperrepro.dynamics.simulation import STIFF, simulate
from paperrepro.model.robot import Robot


@pytest.fixture(scope="module")
def exact(der2):
    return exact_roller(der2)


@pytest.mark.parametrize("pads", [(-1.0, 1.0), (1.0, 1.0), (0.3, 0.8)])
def test_no_sideways_slip_along_exact_solution(exact, pads):
    robot = Robot.two_link(mu=0.0, nu=0.0, d1=pads[0], d2=pads[1])
    df = simulate_exact(exact, gaits.x_gait(kind="quintic"), robot)
    assert df.side_velocity.max() <= 1e-8
    assert np.hypot(df.dx, df.dy).max() > 1e-2  # it does move


def test_kinetic_energy_constant_while_locked(exact):
    robot = Robot.two_link(mu=0.0, nu=0.0, d1=1.0, d2=1.0)
    g = gaits.x_gait()
    df = simulate_exact(exact, g, robot)
    for a, b in [(5.0, 15.0), (35.0, 45.0), (65.0, 75.0)]:
        k = df[(df.t >= a + 0.5) & (df.t <= b)].kinetic.to_numpy()  # logistic tail has died out by a + 0.5 s
        assert k.mean() > 1e-3
        assert np.ptp(k) <= 1e-9 * k.mean()


def test_penalty_converges_to_exact_at_rate_one_over_nu(der2, model2, exact):
    """On a short horizon the penalty error is O(1/nu): the slip velocity is ~ force / nu.

    Uses the C^2 quintic step: the logistic reading's tiny jumps of phi at the step edges need an
    impulsive fiber motion on the no-slip model, which spoils the nu -> infinity limit after the first
    jump (reported in the roller-racer section).
    """
    g = gaits.Gait(gaits.gait_segment(0, 2, 0, 0.8, 6, 3, kind="quintic"), 5.0, "short")
    robot = Robot.two_link(mu=0.0, nu=0.0, d1=1.0, d2=1.0)
    ex = simulate_exact(exact, g, robot)
    err = {}
    for nu in (1e3, 1e4, 1e5):
        pen = simulate(model2, g, robot.replace(nu=nu), integrator=STIFF)
        err[nu] = trajectory_distance(pen, ex).max()
    rates = [np.log10(err[1e3] / err[1e4]), np.log10(err[1e4] / err[1e5])]
    assert all(0.8 < r < 1.2 for r in rates), (err, rates)


def test_exact_model_rejects_more_links():
    from types import SimpleNamespace

    from paperrepro.dynamics.roller import ExactRoller

    with pytest.raises(ValueError, match="two links"):
        ExactRoller(SimpleNamespace(m=2))
