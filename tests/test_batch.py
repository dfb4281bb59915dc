"""Batched integrator: agrees with the reference integrator, exact structure checks, sweep chunks."""

import numpy as np
import pytest

from paperrepro.dynamics import gaits
from paperrepro.dynamics.batch import BatchModel, batch_net_motion, dp54
from paperrepro.dynamics.simulation import simulate
from paperrepro.model.robot import Robot
from paperrepro.studies.sweeps import merge_chunks, sweep_chunk, sweep_grid


@pytest.fixture(scope="module")
def bm(der2):
    return BatchModel(der2)


def test_dp54_exponential():
    y, n = dp54(lambda t, y: -2.0 * y, 0.0, 3.0, np.ones((1, 4)), 1e-10, 1e-12)
    np.testing.assert_allclose(y, np.exp(-6.0), rtol=1e-8)
    assert n > 0


def test_symmetric_pads_decouple_symbolically(bm):
    assert bm.symmetric_pads_decouple


# corners of the d/L x nu/mu design space and an interior point
POINTS = [(-2.0, 0.1), (-2.0, 10.0), (2.0, 0.1), (2.0, 10.0), (0.5, 1.0)]


@pytest.mark.parametrize("method", ["kernel", "adaptive"])
@pytest.mark.parametrize("kind", ["logistic", "quintic"])
def test_y_gait_batch_matches_reference(model2, bm, kind, method):
    g = gaits.y_gait(kind=kind)
    d = np.array([p[0] for p in POINTS])
    nu = 0.5 * np.array([p[1] for p in POINTS])
    robots = {"M": (1.0, 1.0), "J": (1 / 12, 1 / 12), "L": (1.0, 1.0), "mu": (0.5, 0.5), "nu": (nu, nu), "d": (-d, d)}
    out = batch_net_motion(bm, g, robots, rtol=1e-9, atol=1e-11, symmetric_pads=True, method=method)
    for i in range(len(POINTS)):
        ref = simulate(model2, g, Robot.two_link(nu=nu[i], d1=-d[i], d2=d[i])).iloc[-1]
        np.testing.assert_allclose(out[:, i], [ref.x, ref.y, ref.theta], atol=1e-6)


@pytest.mark.parametrize("method", ["kernel", "adaptive"])
def test_x_gait_batch_matches_reference(model2, bm, method):
    g = gaits.x_gait()
    d = np.array([p[0] for p in POINTS])
    nu = 0.5 * np.array([p[1] for p in POINTS])
    robots = {"M": (1.0, 1.0), "J": (1 / 12, 1 / 12), "L": (1.0, 1.0), "mu": (0.5, 0.5), "nu": (nu, nu), "d": (d, d)}
    out = batch_net_motion(bm, g, robots, rtol=1e-8, atol=1e-10, method=method)
    for i in range(len(POINTS)):
        ref = simulate(model2, g, Robot.two_link(nu=nu[i], d1=d[i], d2=d[i])).iloc[-1]
        np.testing.assert_allclose(out[:, i], [ref.x, ref.y, ref.theta], atol=1e-6)


def test_unknown_method_refused(bm):
    robots = {
        "M": (1.0, 1.0),
        "J": (1 / 12, 1 / 12),
        "L": (1.0, 1.0),
        "mu": (0.5, 0.5),
        "nu": (1.0, 1.0),
        "d": (np.array([0.3]), np.array([0.3])),
    }
    with pytest.raises(ValueError, match="method must be auto, kernel or adaptive"):
        batch_net_motion(bm, gaits.x_gait(), robots, method="rk4")


def test_symmetric_reduction_refuses_asymmetric_pads(bm):
    robots = {
        "M": (1.0, 1.0),
        "J": (1 / 12, 1 / 12),
        "L": (1.0, 1.0),
        "mu": (0.5, 0.5),
        "nu": (1.0, 1.0),
        "d": (np.array([0.3]), np.array([0.5])),
    }
    with pytest.raises(ValueError, match="d1 = -d2"):
        batch_net_motion(bm, gaits.y_gait(), robots, symmetric_pads=True)


def test_refuses_other_links(bm):
    """The factored coefficients hold for the links they were built for only."""
    robots = {
        "M": (1.0, 1.0),
        "J": (0.1, 0.1),
        "L": (1.0, 1.0),
        "mu": (0.5, 0.5),
        "nu": (1.0, 1.0),
        "d": (np.array([0.3]), np.array([0.3])),
    }
    with pytest.raises(ValueError, match=r"batch model built for J = \(0.0833"):
        batch_net_motion(bm, gaits.x_gait(), robots)


def test_factored_coefficients_equal_the_derived_ones(der2):
    """C(phi) @ m(mu, nu, d) reproduces Eq. 16's drift, push and cross terms (to 1e-13) for other links too."""
    import sympy as sp

    links = Robot((1.3, 0.7), (0.11, 0.05), (0.9, 1.2), (0, 0), (0, 0), (0, 0))
    bm = BatchModel(der2, links)
    rng = np.random.default_rng(1)
    n = 7
    mu, nu = rng.uniform(0.05, 5, (2, n)), rng.uniform(0.05, 5, (2, n))
    d = rng.uniform(-2, 2, (2, n))
    P = [np.full(n, v) for v in links.values()[:6]] + [mu[0], mu[1], nu[0], nu[1], d[0], d[1]]
    mono = bm.monomials(P)
    exprs = (
        list(der2.drift)
        + list(der2.push)
        + [der2.cross[(2, "dphi1", "omega")], der2.cross.get((2, "dphi1", "dphi1"), 0)]
    )
    direct = sp.lambdify([der2.phi[0], der2.param_symbols()], exprs, modules="numpy")
    for phi in (-1.2, 0.0, 0.4, 2.9):
        AD, AP, cw, cpp = bm.coefficients(phi, mono)
        want = [np.broadcast_to(np.asarray(v, float), (n,)) for v in direct(phi, P)]
        got = list(AD.reshape(9, n)) + list(AP.reshape(6, n)) + [cw, cpp]
        np.testing.assert_allclose(np.array(got), np.array(want), rtol=1e-12, atol=1e-13)


def test_chunks_partition_the_grid(der2, paper_cfg):
    cfg = paper_cfg | {"sweep_n_dL": 3, "sweep_n_ratio": 2, "sweep_chunks": 4, "kappa": 6.0, "x_period": 12.0}
    grid = sweep_grid(cfg)
    assert len(grid) == 6 and set(grid.chunk) <= {0, 1, 2, 3}
    parts = [sweep_chunk(der2, cfg, "y_gait", k) for k in range(4)]
    merged = merge_chunks(parts)
    assert merged.point.tolist() == list(range(6))
    # one chunk for everything gives the same numbers (chunking is only a split of the work)
    whole = sweep_chunk(der2, cfg | {"sweep_chunks": 1}, "y_gait", 0)
    np.testing.assert_allclose(merged.y, whole.y, atol=1e-7)
