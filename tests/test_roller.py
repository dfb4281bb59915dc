"""Roller racer: the exact no-slip model against an independent formulation, invariants, penalty convergence.

The null-space form of :mod:`paperrepro.dynamics.roller` satisfies the constraints by construction,
so slip-free motion and (for a locked shape) constant kinetic energy hold whatever its equation for
``s_dot``; only a second formulation checks that equation. Here: Lagrange multipliers for the
constraint forces on the inertial Lagrangian of :mod:`paperrepro.model.naive`.
"""

import copy

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from paperrepro.dynamics import gaits
from paperrepro.dynamics.roller import exact_roller, simulate_exact, trajectory_distance
from paperrepro.dynamics.simulation import STIFF, SimulationError, simulate
from paperrepro.model.naive import inertial_lagrangian
from paperrepro.model.robot import Robot

# Short quintic gait (C^2, no impulsive motion at the step edges) and an unequal-link robot
SHORT = gaits.Gait(gaits.gait_segment(0, 2, 0, 0.8, 6, 3, kind="quintic"), 5.0, "short")
UNEQUAL = Robot((1.3, 0.7), (0.11, 0.05), (0.9, 1.2), (0.0, 0.0), (0.0, 0.0), (1.0, 1.0))
# Both integrations run at rtol 1e-11: the trajectories agree to 1.3e-10 m (measured, worst of
# three pad cases, the multipliers' constraint drift included), so about 10x that.
AGREE = 1e-9


@pytest.fixture(scope="module")
def exact(der2):
    return exact_roller(der2)


@pytest.fixture(scope="module")
def multiplier_accel():
    """``q_dd(y, phi, dphi, ddphi, params)``: Euler-Lagrange with constraint forces ``C^T lambda``.

    ``A q_dd = b + C^T lambda`` (fiber rows of Eq. 9, no friction) together with the time
    derivative of the constraints ``v_perp_i = C_i q_dot + c_i phi_dot = 0`` (Eq. 4),
    ``C q_dd + g = 0``, solved for ``q_dd`` and ``lambda`` at every call.
    """
    lag = inertial_lagrangian()
    A, b = sp.linear_eq_to_matrix(lag.equations, lag.ddq)  # fiber rows as A q_dd = b
    C = sp.Matrix([[sp.diff(v, dq) for dq in lag.dq] for v in lag.side_velocity])
    coords, rates = [*lag.q, lag.phi, lag.dphi], [*lag.dq, lag.dphi, lag.ddphi]
    g = sp.Matrix([sum(sp.diff(v, x) * r for x, r in zip(coords, rates)) for v in lag.side_velocity])
    f = sp.lambdify([*lag.q, *lag.dq, lag.phi, lag.dphi, lag.ddphi, *lag.params], [A, b, C, g], "numpy", cse=True)

    def accel(y, phi, dphi, ddphi, params):
        A_, b_, C_, g_ = (np.array(v, float) for v in f(*y, phi, dphi, ddphi, *params))
        kkt = np.block([[A_, -C_.T], [C_, np.zeros((2, 2))]])
        return np.linalg.solve(kkt, np.concatenate([b_.ravel(), -g_.ravel()]))[:3]

    return accel


def _simulate_multipliers(accel, gait, robot, t_out):
    """``(x, y, theta)`` at ``t_out`` from rest, segment by segment between the gait's breakpoints."""
    params = robot.values()

    def fun(t, y):
        p, dp, ddp = gait.at(t)
        return np.concatenate([y[3:], accel(y, p, dp, ddp, params)])

    y, out, filled = np.zeros(6), np.empty((len(t_out), 3)), np.zeros(len(t_out), dtype=bool)
    for t0, t1 in zip(gait.breaks[:-1], gait.breaks[1:]):
        sol = solve_ivp(fun, (t0, t1), y, method="DOP853", rtol=1e-11, atol=1e-13, dense_output=True)
        sel = (t_out >= t0 - 1e-12) & (t_out <= t1 + 1e-12) & ~filled
        out[sel], filled, y = sol.sol(t_out[sel])[:3].T, filled | sel, sol.y[:, -1]
    return out


def _distance(df, ref):
    return float(np.max(np.hypot(df.x - ref[:, 0], df.y - ref[:, 1]) + np.abs(df.theta - ref[:, 2])))


@pytest.fixture(scope="module")
def multiplier_runs(multiplier_accel):
    """The independent trajectories for three pad cases (symmetric, identical, general)."""
    t_out = np.round(np.arange(501) * 0.01, 10)
    pads = [(1.0, 1.0), (-1.0, 1.0), (0.3, 0.8)]
    return {p: _simulate_multipliers(multiplier_accel, SHORT, UNEQUAL.replace(d=p), t_out) for p in pads}


@pytest.mark.parametrize("pads", [(1.0, 1.0), (-1.0, 1.0), (0.3, 0.8)])
def test_exact_model_equals_lagrange_multipliers(exact, multiplier_runs, pads):
    df = simulate_exact(exact, SHORT, UNEQUAL.replace(d=pads))
    assert np.abs(multiplier_runs[pads]).max() > 0.1  # it moves
    assert _distance(df, multiplier_runs[pads]) <= AGREE


def _ds_zero(ds):
    return lambda *a: 0.0


def _ds_half(ds):
    return lambda *a: 0.5 * ds(*a)


@pytest.mark.parametrize("pads", [(1.0, 1.0), (-1.0, 1.0)])
@pytest.mark.parametrize("mutate", [_ds_zero, _ds_half])
def test_comparison_fails_on_a_wrong_fiber_equation(exact, multiplier_runs, mutate, pads):
    """With ``s_dot`` replaced by 0 or halved the trajectories part by > 0.1 m (measured 0.46 to 11)."""
    wrong = copy.copy(exact)
    wrong._ds = mutate(exact._ds)
    df = simulate_exact(wrong, SHORT, UNEQUAL.replace(d=pads))
    assert _distance(df, multiplier_runs[pads]) > 0.1


@pytest.mark.parametrize("pads", [(-1.0, 1.0), (1.0, 1.0), (0.3, 0.8)])
def test_no_sideways_slip_along_exact_solution(exact, pads):
    """Holds by construction of the null space; guards the evaluation of v_perp and of the velocities."""
    robot = Robot.two_link(mu=0.0, nu=0.0, d1=pads[0], d2=pads[1])
    df = simulate_exact(exact, gaits.x_gait(kind="quintic"), robot)
    assert df.side_velocity.max() <= 3e-14  # constraints hold to rounding: measured 2.5e-15 m/s
    assert np.hypot(df.dx, df.dy).max() > 1e-2  # it does move


def test_kinetic_energy_constant_while_locked(exact):
    """No friction, locked shape: T constant (holds for ds = 0 too; the multiplier test carries s_dot)."""
    robot = Robot.two_link(mu=0.0, nu=0.0, d1=1.0, d2=1.0)
    g = gaits.x_gait()
    df = simulate_exact(exact, g, robot)
    for a, b in [(5.0, 15.0), (35.0, 45.0), (65.0, 75.0)]:
        k = df[(df.t >= a + 0.5) & (df.t <= b)].kinetic.to_numpy()  # logistic tail has died out by a + 0.5 s
        assert k.mean() > 1e-3
        assert np.ptp(k) <= 1e-14 * k.mean()  # measured exactly 0: a locked shape gives s_dot = 0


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


class _BrokenGait(gaits.Gait):
    def at(self, t):
        return (float("nan"), 0.0, 0.0) if t > 1.0 else (0.1 * t, 0.1, 0.0)


def test_failure_says_why_and_when(exact):
    g = _BrokenGait((gaits.sigmoid_step(0, 2, 0, 0.5),), 3.0, "broken")
    with pytest.raises(
        SimulationError, match=r"simulation 'broken_roller' failed at t = \d+\.\d+ s \(of 3.0 s\): "
    ) as err:
        simulate_exact(exact, g, UNEQUAL, name="broken_roller")
    assert "successfully" not in str(err.value)
    assert any(why in str(err.value) for why in ("non-finite state", "integration step failed"))
