"""Gait optimisation: the optimum, re-simulated independently, meets its constraints and beats the paper's gait."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.studies.optimise import (
    BOUNDS,
    TOL_REST,
    TOL_THETA,
    TOL_Y,
    Design,
    comparison_table,
    design_robot,
    evaluate,
    evaluate_kernel,
    optimise_x_gait,
    paper_design,
    resimulate,
    result_table,
)


def test_fast_evaluation_agrees_with_reference_simulation(model2, paper_cfg):
    """The optimiser's final-state-only integration vs the dense reference simulation: 1e-6 in the net motion."""
    x = Design(0.8, 7.0, 3.0, 6.0, 0.5, 0.9)
    e = evaluate(model2, x, paper_cfg)
    df = resimulate(model2, x, paper_cfg)
    for q in ("x", "y", "theta", "dissipated"):
        assert_allclose(e[q], df[q].iloc[-1], atol=1e-6)


def test_snapped_design_is_a_whole_number_of_samples():
    x = Design(1.0, 5.0, 1.2345, 7.891, 1.0, 1.0)
    y = x.snapped(0.01)
    assert abs(y.duration / 0.01 - round(y.duration / 0.01)) < 1e-9
    assert abs(y.locked - x.locked) <= 0.01 / 16 + 1e-12


def test_unknown_objective_is_an_error(model2, paper_cfg):
    with pytest.raises(ValueError, match="objective must be one of"):
        optimise_x_gait(model2, paper_cfg, "distance")


@pytest.fixture(scope="module")
def time_optimum(der2, paper_cfg):
    """The optimum per unit time, on the model the pipeline optimises with (specialised to the
    links, pads free: 3x faster than the generic model); checked below on the generic one."""
    from paperrepro.model.numeric import compile_model

    model = compile_model(der2, design_robot(paper_design(paper_cfg), paper_cfg), free=("d1", "d2"))
    return optimise_x_gait(model, paper_cfg, "time")


def test_time_optimum_resimulated_meets_constraints_and_beats_paper(model2, paper_cfg, time_optimum):
    res = time_optimum
    assert res["feasible"], res["message"]
    df = resimulate(model2, res["design"], paper_cfg)  # independent integrator, dense output
    last = df.iloc[-1]
    assert abs(last.y) <= TOL_Y
    assert abs(last.theta) <= TOL_THETA
    assert np.sqrt(last.dx**2 + last.dy**2 + (paper_cfg["half_length"] * last.dtheta) ** 2) <= TOL_REST
    paper = resimulate(model2, paper_design(paper_cfg), paper_cfg)
    assert last.x / last.t < paper.x.iloc[-1] / paper.t.iloc[-1]  # further along -x per second
    # the design respects every bound and the logistic edge condition
    d = res["design"]
    assert 0.2 <= d.B <= 1.5 and 2 <= d.s <= 20 and 1 <= d.active <= 10 and 2 - 1e-9 <= d.locked <= 30
    assert abs(d.d1) <= paper_cfg["half_length"] and abs(d.d2) <= paper_cfg["half_length"]
    assert d.s * d.active / 2 >= 10 * (1 - 1e-9)


def test_comparison_table_improvement_is_relative_to_the_paper(model2, paper_cfg, time_optimum):
    row = result_table(time_optimum, "time").iloc[-1]
    sim = resimulate(model2, time_optimum["design"], paper_cfg)
    paper = resimulate(model2, paper_design(paper_cfg), paper_cfg)
    comp = comparison_table(paper, {"time": (row, sim)}, paper_cfg)
    assert_allclose(comp.time_improvement.iloc[0], 1.0)
    assert_allclose(comp.time_improvement.iloc[1], comp.per_time.iloc[1] / comp.per_time.iloc[0])
    for _, r in comp.iterrows():
        expected = abs(r.y) <= TOL_Y and abs(r.theta) <= TOL_THETA and r.end_speed <= TOL_REST
        assert r.meets_constraints == expected


def test_optimise_from_files_passes_the_iteration_budget(tmp_path, der2, paper_cfg, monkeypatch):
    """Config optimise_maxiter reaches SLSQP through optimise_from_files (default 40)."""
    from paperrepro.model.derivation import save_derivation
    from paperrepro.studies import optimise

    seen = []

    def fake(model, cfg, objective, maxiter=None):
        seen.append(maxiter)
        raise RuntimeError("stop after the call")

    save_derivation(der2, tmp_path / "upm.pkl")
    monkeypatch.setattr(optimise, "optimise_x_gait", fake)
    for kw in ({"maxiter": 3}, {}):
        with pytest.raises(RuntimeError, match="stop after the call"):
            optimise.optimise_from_files(tmp_path / "upm.pkl", paper_cfg, "time", **kw)
    assert seen == [3, 40]


# --- the optimiser's compiled fixed-step evaluation -------------------------------------------------------------

# Designs across the bounds: the paper's gait, near each optimum, and the fastest, slowest and stiffest corners.
KERNEL_DESIGNS = [
    Design(1.0, 5.0, 5.0, 10.0, 1.0, 1.0),
    Design(0.7256, 20.0, 1.0, 10.19, 0.62, 1.0),
    Design(0.578, 2.0, 10.0, 30.0, 0.683, 0.301),
    Design(1.5, 20.0, 1.0, 2.0, -1.0, -1.0),
    Design(1.5, 20.0, 10.0, 2.0, 1.0, -1.0),
    Design(0.2, 2.0, 10.0, 2.0, 1.0, 1.0),
    Design(0.8, 7.0, 3.0, 6.0, 0.5, 0.9),
]


@pytest.mark.parametrize("which", ["generated", "compiled"])
def test_kernel_evaluation_agrees_with_tight_lsoda(which, generated2, der2, paper_cfg):
    """The kernel vs LSODA at rtol 1e-12: 1e-8 m, rad, m/s in the motion and end speed, 1e-8 relative in the
    dissipated energy (measured: <= 2e-9 and 2e-10; the LSODA at rtol 1e-8 it replaces errs by up to 5e-8)."""
    from paperrepro.model.numeric import compile_model

    base = design_robot(paper_design(paper_cfg), paper_cfg)
    model = compile_model(generated2) if which == "generated" else compile_model(der2, base, free=("d1", "d2"))
    for x in KERNEL_DESIGNS:
        k = evaluate_kernel(model, x, paper_cfg)
        ref = evaluate(model, x, paper_cfg, rtol=1e-12, atol=1e-14)
        for q in ("x", "y", "theta", "end_speed"):
            assert_allclose(k[q], ref[q], rtol=0, atol=1e-8, err_msg=f"{q} of {x}")
        assert_allclose(k["dissipated"], ref["dissipated"], rtol=1e-8, err_msg=str(x))
        assert k["duration"] == x.duration


def test_numpy_twin_is_the_scalar_rhs_on_arrays(generated2, model2, paper_cfg):
    """The re-bound right-hand side equals the scalar one point by point (1e-13 relative): the same expressions."""
    from paperrepro.dynamics.body_frame import numpy_twin
    from paperrepro.model.numeric import compile_model

    params = design_robot(Design(0.8, 7.0, 3.0, 6.0, 0.5, -0.9), paper_cfg).values()
    rng = np.random.default_rng(0)
    pts = rng.uniform(-1.5, 1.5, size=(8, 6))  # theta, three velocities, phi, dphi (ddphi = 2 dphi)
    for model in (compile_model(generated2), model2):
        f, last = model.rhs_kernel(params)
        twin = numpy_twin(f)
        state = [np.zeros(8), np.zeros(8), pts[:, 0], pts[:, 1], pts[:, 2], pts[:, 3], np.zeros(8), np.zeros(8)]
        vec = twin(state, [pts[:, 4]], [pts[:, 5]], [2 * pts[:, 5]], last)
        for i, p in enumerate(pts):
            one = f([0.0, 0.0, p[0], p[1], p[2], p[3], 0.0, 0.0], [p[4]], [p[5]], [2 * p[5]], last)
            assert_allclose([np.broadcast_to(v, (8,))[i] for v in vec], one, rtol=1e-13, atol=1e-13)


def test_body_rows_reproduce_the_rhs_at_other_velocities(model2, paper_cfg):
    """D xi + F and the quadratic dissipation rate from the probes give the rhs at unprobed xi (1e-10 relative)."""
    from paperrepro.dynamics.kernels import body_rows

    robot = design_robot(Design(0.8, 7.0, 3.0, 6.0, 0.5, 0.9), paper_cfg)
    rows = body_rows(model2, robot)
    phi, dphi, ddphi = np.array([0.3, -0.8]), np.array([1.2, -0.4]), np.array([-2.0, 0.7])
    r = rows(phi, dphi, ddphi)
    assert r.shape == (2, 22)
    for k in range(2):
        for xi in ([0.2, -0.1, 0.05], [-1.1, 0.4, 0.9]):
            u, v, w = xi
            want = model2.rhs([0, 0, 0, u, v, w, 0, 0], [phi[k]], [dphi[k]], [ddphi[k]], robot.values())
            D, F, e = r[k, :9].reshape(3, 3), r[k, 9:12], r[k, 12:]
            assert_allclose(D @ xi + F, want[3:6], rtol=1e-10, atol=1e-12)
            mono = [1, u, v, w, u * u, v * v, w * w, u * v, u * w, v * w]
            assert_allclose(np.dot(mono, e), want[6], rtol=1e-10, atol=1e-12)


def test_body_rows_refuse_a_rhs_that_is_not_affine_in_the_velocities(paper_cfg):
    """A drag quadratic in the velocity cannot be tabulated as D xi + F: the check probe raises."""
    from paperrepro.dynamics.kernels import body_rows

    def quadratic(state, phi, dphi, ddphi, params):
        u = state[3]
        return [u, 0 * u, 0 * u, -u * abs(u) + math.sin(phi[0]), 0 * u, 0 * u, u * u, 0 * u]

    class Quadratic:
        @staticmethod
        def rhs_kernel(params):
            return quadratic, params

    for dissipation in (True, False):
        rows = body_rows(Quadratic(), design_robot(paper_design(paper_cfg), paper_cfg), dissipation=dissipation)
        with pytest.raises(ValueError, match="not affine"):
            rows(np.array([0.1, 0.2]), np.zeros(2), np.zeros(2))


def test_body_rows_without_the_dissipation_are_the_same_motion(model2, paper_cfg):
    """The planner's rows (five probes, no energy): the same D and F to the bit, zero dissipation columns."""
    from paperrepro.dynamics.kernels import body_rows

    robot = design_robot(Design(0.8, 7.0, 3.0, 6.0, 0.5, 0.9), paper_cfg)
    phi, dphi, ddphi = np.array([0.3, -0.8, 1.1]), np.array([1.2, -0.4, 0.0]), np.array([-2.0, 0.7, 0.3])
    full, motion = (
        body_rows(model2, robot)(phi, dphi, ddphi),
        body_rows(model2, robot, dissipation=False)(phi, dphi, ddphi),
    )
    np.testing.assert_array_equal(motion[:, :12], full[:, :12])  # the same expressions on the same probes
    np.testing.assert_array_equal(motion[:, 12:], 0.0)
    assert np.abs(full[:, 12:]).max() > 0


def test_final_state_kernel_against_a_closed_form():
    """Constant coefficients ``xi_dot = -a xi + F`` (no rotation), ``E_dot = c + q u^2``: the exact solution to
    1e-10 relative (fixed steps with h rho <= 0.5)."""
    from paperrepro.dynamics import gaits
    from paperrepro.dynamics.kernels import x_final_state

    a, F, c, q = 0.7, np.array([0.4, -0.3]), 0.2, 1.5
    coef = np.zeros(22)
    coef[[0, 4]] = -a
    coef[9:11] = F
    coef[12], coef[16] = c, q

    def rows(phi, dphi, ddphi):
        return np.broadcast_to(coef, np.shape(phi) + (22,))

    gait = gaits.x_gait(0.0, 1.0, 0.0, 0.5, 20.0, 3.0, 6.0, 24.0)  # sections active and locked
    T = gait.duration
    out = x_final_state(rows, gait)
    decay = 1 - np.exp(-a * T)
    xi = F / a * decay
    g = F / a * (T - decay / a)
    u0 = F[0] / a  # u = u0 (1 - e^{-at}): int u^2 = u0^2 (T - 2 decay / a + (1 - e^{-2aT}) / (2a))
    energy = c * T + q * u0**2 * (T - 2 * decay / a + (1 - np.exp(-2 * a * T)) / (2 * a))
    assert_allclose(out, [g[0], g[1], 0.0, xi[0], xi[1], 0.0, energy], rtol=1e-10, atol=1e-12)


def test_optimiser_method_is_checked(model2, paper_cfg):
    with pytest.raises(ValueError, match="method must be"):
        optimise_x_gait(model2, paper_cfg, "time", method="euler")


def test_search_history_is_the_lsoda_function_to_the_integrators_tolerance(der2, paper_cfg):
    """One SLSQP iteration with either integrator: the designs SLSQP asks for first (the start and its
    finite-difference neighbours) are the same, and there the kernel's values are LSODA's to 1e-7 (m, rad, m/s;
    relative in the energy).  Later iterates differ: LSODA's ~1e-8 noise is amplified by the 1e-4 difference
    steps (1e4 in the y constraint's gradient at the paper's gait), so only the optima compare."""
    from paperrepro.model.numeric import compile_model

    model = compile_model(der2, design_robot(paper_design(paper_cfg), paper_cfg), free=("d1", "d2"))
    fast = optimise_x_gait(model, paper_cfg, "time", maxiter=1, method="kernel")
    slow = optimise_x_gait(model, paper_cfg, "time", maxiter=1, method="lsoda")
    assert fast["start_evaluation"] == slow["start_evaluation"]  # the reported paper gait: LSODA either way
    first = 7  # the start and its six neighbours
    a, b = fast["history"].iloc[:first], slow["history"].iloc[:first]
    assert_allclose(a[list(BOUNDS)].to_numpy(), b[list(BOUNDS)].to_numpy(), rtol=0, atol=0)
    assert_allclose(a[["x", "y", "theta", "end_speed"]], b[["x", "y", "theta", "end_speed"]], rtol=0, atol=1e-7)
    assert_allclose(a.dissipated, b.dissipated, rtol=1e-7)


def test_search_falls_back_to_lsoda_without_numba(monkeypatch):
    from paperrepro.dynamics import kernels
    from paperrepro.studies.optimise import _search_integrator

    assert _search_integrator("lsoda") is evaluate
    assert _search_integrator("kernel") is evaluate_kernel
    monkeypatch.setattr(kernels, "HAVE_NUMBA", False)
    assert _search_integrator("auto") is evaluate
    monkeypatch.setattr(kernels, "HAVE_NUMBA", True)
    assert _search_integrator("auto") is evaluate_kernel
    assert _search_integrator("auto", lambda f: None) is evaluate_kernel

    def refused(f):
        raise ValueError("not affine")

    with pytest.warns(UserWarning, match="searching with LSODA"):
        assert _search_integrator("auto", refused) is evaluate
    assert _search_integrator("kernel", refused) is evaluate_kernel  # asked for: no trial, no fallback


def test_final_state_kernel_warm_up_leaves_a_usable_kernel():
    """The one-step warm-up compiles (or loads) the kernel; a zero-coefficient problem then stays at rest."""
    from paperrepro.dynamics import gaits
    from paperrepro.dynamics.kernels import warm_up_final_state, x_final_state

    warm_up_final_state()
    out = x_final_state(lambda phi, dphi, ddphi: np.zeros(np.shape(phi) + (22,)), gaits.x_gait())
    assert_allclose(out, np.zeros(7), rtol=0, atol=0)
