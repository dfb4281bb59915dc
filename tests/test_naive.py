"""Independent check of the right-hand side: inertial Euler-Lagrange against the body-frame model (Eq. 16).

The two formulations share no code but the paper's kinematics (Eqs. 1-5). The energy balance of
test_simulation holds for any model consistent with its own Rayleigh function (mu and nu exchanged
included) and cannot see a force that does no work (a wrong cross term); this comparison sees both.
Each mutation of the generated model below must make the comparison fail, so the test is shown to be
able to.
"""

import dataclasses

import numpy as np
import pytest
import sympy as sp

from paperrepro.model.naive import inertial_lagrangian, naive_model
from paperrepro.model.numeric import CompiledModel
from paperrepro.model.robot import PARAMETERS

# The generated and the naive accelerations differ by rounding only: worst relative difference
# measured 4e-15 over these 40 points, so about 10x that.
RTOL = 5e-14
# Every mutation below moves the accelerations by O(1) of their size (measured 0.73 to 8.7):
# 1e-2 is far above rounding and far below every mutation.
MUTATION_FLOOR = 1e-2


@pytest.fixture(scope="module")
def naive_accel():
    """``f(state6, phi, dphi, ddphi, params) -> (x_dd, y_dd, theta_dd)`` from the inertial Lagrangian."""
    lag = inertial_lagrangian()
    A, b = sp.linear_eq_to_matrix(lag.equations, lag.ddq)  # fiber rows as A q_dd = b
    args = [*lag.q, *lag.dq, lag.phi, lag.dphi, lag.ddphi, *lag.params]
    fA = sp.lambdify(args, A, "numpy", cse=True)
    fb = sp.lambdify(args, b, "numpy", cse=True)

    def accel(state, phi, dphi, ddphi, params):
        vals = [*state[:6], phi, dphi, ddphi, *params]
        return np.linalg.solve(np.array(fA(*vals), float), np.array(fb(*vals), float).ravel())

    return accel


def _points(n=40, seed=11):
    """Random states, shapes and unequal per-link parameters (order of PARAMETERS)."""
    rng = np.random.default_rng(seed)
    ranges = {"M": (0.3, 3.0), "J": (0.02, 0.5), "L": (0.4, 2.0), "mu": (0.0, 3.0), "nu": (0.0, 3.0), "d": (-1.5, 1.5)}
    for _ in range(n):
        params = np.concatenate([rng.uniform(*ranges[key], size=2) for key in PARAMETERS])
        yield rng.normal(size=8), rng.uniform(-1.5, 1.5), rng.normal(), rng.normal(), params


def _discrepancy(rhs, naive_accel):
    """Worst relative difference of the three fiber accelerations over :func:`_points`."""
    worst = 0.0
    for state, phi, dphi, ddphi, params in _points():
        ours = np.asarray(rhs(state, [phi], [dphi], [ddphi], params.tolist()))[3:6]
        ref = naive_accel(state, phi, dphi, ddphi, params)
        worst = max(worst, np.max(np.abs(ours - ref)) / np.max(np.abs(ref)))
    return worst


def test_generated_rhs_equals_inertial_euler_lagrange(model2, naive_accel):
    assert _discrepancy(model2.rhs, naive_accel) <= RTOL


def _swap_mu_nu(model2, der2):
    n = 2
    i_mu, i_nu = PARAMETERS.index("mu") * n, PARAMETERS.index("nu") * n

    def rhs(state, phi, dphi, ddphi, p):
        q = list(p)
        q[i_mu : i_mu + n], q[i_nu : i_nu + n] = p[i_nu : i_nu + n], p[i_mu : i_mu + n]
        return model2.rhs(state, phi, dphi, ddphi, q)

    return rhs


def _without_cross_term(model2, der2):
    """The theta row without its theta_dot * phi_dot term (a term that does no net work)."""
    (key, coef), *_ = ((k, c) for k, c in der2.cross.items() if k[0] == 2 and "omega" in k)
    omega, dphi = der2.xi[2], der2.dphi[0]
    accel = der2.accel.copy()
    accel[2] = accel[2] - coef * omega * dphi
    return CompiledModel(dataclasses.replace(der2, accel=accel)).rhs


def _without_push(model2, der2):
    """The y row without its push term A_P dphi (Eq. 16)."""
    accel = der2.accel.copy()
    accel[1] = accel[1] - der2.push[1, 0] * der2.dphi[0]
    return CompiledModel(dataclasses.replace(der2, accel=accel)).rhs


def _pads_reflected(model2, der2):
    """Pads measured the other way along each link (d -> -d)."""
    i_d = PARAMETERS.index("d") * 2

    def rhs(state, phi, dphi, ddphi, p):
        q = list(p)
        q[i_d : i_d + 2] = [-v for v in p[i_d : i_d + 2]]
        return model2.rhs(state, phi, dphi, ddphi, q)

    return rhs


@pytest.mark.parametrize("mutate", [_swap_mu_nu, _without_cross_term, _without_push, _pads_reflected])
def test_comparison_fails_on_a_wrong_model(model2, der2, naive_accel, mutate):
    assert _discrepancy(mutate(model2, der2), naive_accel) > MUTATION_FLOOR


def test_naive_baseline_is_the_identical_link_case(model2):
    """The benchmarks' naive baseline (sympy.solve, identical links) gives the generated accelerations."""
    f = naive_model()
    rng = np.random.default_rng(5)
    M, J, L, mu, nu, d1, d2 = 1.2, 0.1, 0.8, 0.4, 1.3, -0.6, 0.9
    params = [M, M, J, J, L, L, mu, mu, nu, nu, d1, d2]
    for _ in range(5):
        state, phi, dphi, ddphi = rng.normal(size=8), *rng.normal(size=3)
        ref = model2.rhs(state, [phi], [dphi], [ddphi], params)[3:6]
        got = np.array(f(*state[:6], phi, dphi, ddphi, M, J, L, mu, nu, d1, d2), float)
        np.testing.assert_allclose(got, ref, rtol=RTOL, atol=1e-14)  # rounding only, as above
