"""Fixed-step kernels: accuracy against the project's reference integrators, independence of the batch, fallback."""

import numpy as np
import pytest

from paperrepro.dynamics import gaits, kernels
from paperrepro.dynamics.batch import BatchModel, batch_net_motion
from paperrepro.dynamics.simulation import simulate
from paperrepro.model.robot import Robot

# corners of the d/L x nu/mu design space (the stiffest and the softest members) and interior points
POINTS = [(-2.0, 0.1), (-2.0, 10.0), (2.0, 0.1), (2.0, 10.0), (0.5, 1.0)]


@pytest.fixture(scope="module")
def bm(der2):
    return BatchModel(der2)


def _robots(pads: str):
    d = np.array([p[0] for p in POINTS])
    nu = 0.5 * np.array([p[1] for p in POINTS])
    return (
        d,
        nu,
        {
            "M": (1.0, 1.0),
            "J": (1 / 12, 1 / 12),
            "L": (1.0, 1.0),
            "mu": (0.5, 0.5),
            "nu": (nu, nu),
            "d": (-d, d) if pads == "y" else (d, d),
        },
    )


@pytest.mark.parametrize("kind", ["logistic", "quintic"])
def test_x_kernel_matches_reference(model2, bm, kind):
    """Net motion of the x-gait to 1e-7 against LSODA at 1e-10 (measured <= 1e-8 over the paper's grid)."""
    g = gaits.x_gait(kind=kind)
    d, nu, robots = _robots("x")
    out = batch_net_motion(bm, g, robots, method="kernel")
    for i in range(len(POINTS)):
        ref = simulate(model2, g, Robot.two_link(nu=nu[i], d1=d[i], d2=d[i])).iloc[-1]
        np.testing.assert_allclose(out[:, i], [ref.x, ref.y, ref.theta], atol=1e-7)


@pytest.mark.parametrize("kind", ["logistic", "quintic"])
def test_y_reduction_matches_reference(model2, bm, kind):
    """The y-gait's linear reduction (numpy fixed steps, closed-form locked sections) to 1e-7 (measured ~1e-8)."""
    g = gaits.y_gait(kind=kind)
    d, nu, robots = _robots("y")
    out = batch_net_motion(bm, g, robots, symmetric_pads=True, method="kernel")
    for i in range(len(POINTS)):
        ref = simulate(model2, g, Robot.two_link(nu=nu[i], d1=-d[i], d2=d[i])).iloc[-1]
        np.testing.assert_allclose(out[:, i], [ref.x, ref.y, ref.theta], atol=1e-7)


def test_a_point_alone_equals_the_point_in_a_batch(bm):
    """Members are integrated independently (own step counts): alone or in a batch, the same to rounding."""
    g = gaits.x_gait()
    d, nu, robots = _robots("x")
    batch = batch_net_motion(bm, g, robots, method="kernel")
    for i in (1, 4):
        one = {
            k: tuple(np.atleast_1d(np.broadcast_to(v, (len(POINTS),))[i]) for v in vals) for k, vals in robots.items()
        }
        np.testing.assert_allclose(batch_net_motion(bm, g, one, method="kernel")[:, 0], batch[:, i], atol=1e-12)


def test_weights_reconstruct_the_monomials(bm):
    """A sweep at fixed mu spans 4 monomial directions (1, nu, nu d, nu d^2); mono = basis @ w to rounding."""
    from paperrepro.dynamics.batch import param_arrays

    _, _, robots = _robots("x")
    mono = bm.monomials([np.broadcast_to(p, (len(POINTS),)) for p in param_arrays(robots)])
    basis, w = kernels.weights(mono)
    assert basis.shape[1] == 4
    np.testing.assert_allclose(basis @ w, mono, rtol=0, atol=1e-13 * np.abs(mono).max())


def test_without_numba_the_adaptive_integrator_is_used(bm, monkeypatch):
    g = gaits.x_gait()
    _, _, robots = _robots("x")
    monkeypatch.setattr(kernels, "HAVE_NUMBA", False)
    auto = batch_net_motion(bm, g, robots, rtol=1e-8, atol=1e-10)
    np.testing.assert_array_equal(auto, batch_net_motion(bm, g, robots, rtol=1e-8, atol=1e-10, method="adaptive"))


def test_tableau_is_scipys_dop853_without_importing_scipy_integrate():
    """The order-8 tableau's constants are scipy's DOP853 (its public class attributes) to the bit, and reading
    them needs no scipy.integrate start-up."""
    import subprocess
    import sys

    from scipy.integrate import DOP853

    from paperrepro.dynamics.kernels import tableau

    A, b, c = tableau()
    np.testing.assert_array_equal(A, DOP853.A)
    np.testing.assert_array_equal(b, DOP853.B)
    np.testing.assert_array_equal(c, DOP853.C)
    np.testing.assert_allclose(A.sum(axis=1), c, atol=1e-15)  # row sums are the nodes: a consistent Runge-Kutta tableau
    np.testing.assert_allclose(b.sum(), 1.0, rtol=1e-15)  # the weights of a consistent method sum to one
    code = "import sys; from paperrepro.dynamics.kernels import tableau; tableau(); print('scipy.integrate' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "False"
