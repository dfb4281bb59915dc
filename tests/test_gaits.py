"""Eq. (17), (18), Definition 4 and the paper's gaits: values, derivatives, structure."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp
from scipy.special import expit

from paperrepro.dynamics import gaits


@pytest.mark.parametrize("kind", gaits.SIGMOIDS)
def test_step_derivatives_match_finite_differences(kind):
    st = gaits.sigmoid_step(1.0, 6.0, 0.2, 1.3, s=3.0, kind=kind)
    t = np.linspace(1.05, 5.95, 200)
    h = 1e-5
    f, df, ddf = st(t)
    fp, fm = st(t + h)[0], st(t - h)[0]
    # central differences, O(h^2) truncation and O(eps/h) rounding: measured 8.1e-11 and 1.9e-10
    assert_allclose(df, (fp - fm) / (2 * h), atol=1e-9)
    dfp, dfm = st(t + h)[1], st(t - h)[1]
    assert_allclose(ddf, (dfp - dfm) / (2 * h), atol=2e-9)


@pytest.mark.parametrize("kind", gaits.SIGMOIDS)
def test_step_limits_and_monotone(kind):
    st = gaits.sigmoid_step(0.0, 5.0, 0.0, 1.0, s=5.0, kind=kind)
    f, df, _ = st(np.array([-1.0, 0.0, 5.0, 7.0]))
    assert_allclose(f, [0.0, 0.0, 1.0, 1.0])
    assert_allclose(df, 0.0)
    inside = st(np.linspace(0.01, 4.99, 500))[1]
    assert np.all(inside > 0)


def test_quintic_is_c2_at_both_ends():
    st = gaits.sigmoid_step(0.0, 5.0, 0.0, 1.0, kind="quintic")
    eps = 1e-7
    for t in (eps, 5 - eps):
        f, df, ddf = st(np.array([t]))
        # exact values there: 30 u^2/h = 2.4e-15 and 60 u/h^2 = 4.8e-8 (u = eps/h), vanishing with eps
        assert abs(df[0]) < 3e-15 and abs(ddf[0]) < 5e-8


def test_logistic_jump_is_the_documented_size():
    # s (b - a)/2 = 12.5 -> f(a+) - A = (B - A)/(1 + e^12.5)
    st = gaits.sigmoid_step(0.0, 5.0, 0.0, 1.0, s=5.0, kind="logistic")
    jump = st(np.array([1e-12]))[0][0]
    assert_allclose(jump, 1 / (1 + np.exp(12.5)), rtol=1e-10)  # measured 8.5e-12 (the 1e-12 s offset)
    normalised = gaits.sigmoid_step(0.0, 5.0, 0.0, 1.0, s=5.0, kind="logistic_normalised")
    assert abs(normalised(np.array([1e-12]))[0][0]) < 1e-15  # measured 3e-17: continuous


@pytest.mark.parametrize("kind", gaits.SIGMOIDS)
def test_scalar_path_equals_vectorised(kind):
    g = gaits.x_gait(kind=kind)
    t = np.linspace(0, 120, 997)
    vec = np.array(g(t))
    scal = np.array([g.at(tt) for tt in t]).T
    assert_allclose(scal, vec, atol=3e-14)  # math.tanh vs np.tanh rounding: measured 2.8e-15


def test_eq18_segment_is_cyclic_and_piecewise():
    g = gaits.y_gait()
    phi, dphi, _ = g(np.array([0.0, 5.0, 10.0, 15.0, 20.0, 30.0]))
    # breakpoints and locked sections: the pieces' constants exactly (measured 0)
    assert_allclose(phi, [0, 1, 1, 1, 0, 0], atol=1e-15)
    assert_allclose(dphi, 0.0, atol=1e-15)
    assert_allclose(g.breaks, [0, 5, 15, 20, 30])


def test_x_gait_sign_sequence_and_mirror():
    g = gaits.x_gait()
    mids = np.array([10.0, 40.0, 70.0, 100.0])  # locked sections of the four segments
    assert_allclose(g(mids)[0], [1, -1, -1, 1], atol=1e-15)  # locked: exact (measured 0)
    assert_allclose(g(np.array([0.0, 30.0, 60.0, 90.0, 120.0]))[0], 0.0, atol=1e-15)


def test_reverse_is_definition_4():
    g = gaits.fig3_input()
    r = gaits.reverse(g)
    t = np.linspace(0, 15, 301)
    for a, b in zip(g(t), r(t)):
        assert_allclose(b, -a, atol=0)
    assert r.duration == g.duration


def test_bad_parameters_raise():
    with pytest.raises(ValueError, match="a < b"):
        gaits.sigmoid_step(5.0, 5.0, 0, 1)
    with pytest.raises(ValueError, match="kappa > b"):
        gaits.gait_segment(0, 5, 0, 1, 5, 5)
    with pytest.raises(ValueError, match="s must be > 0"):
        gaits.sigmoid_step(0, 5, 0, 1, s=0.0)
    with pytest.raises(ValueError, match="sigmoid must be one of"):
        gaits.sigmoid_step(0, 5, 0, 1, kind="tanh")
    with pytest.raises(ValueError, match="period >= kappa"):
        gaits.x_gait(period=10.0)


def _y_gait_by_expit(p):
    """Eq. (27) in the project's reading of Eq. (17), built apart from :mod:`paperrepro.dynamics.gaits`.

    ``f(t) = A + (B - A) expit(s (t - (a + b)/2))`` on ``a < t < b``, ``A`` at and before ``a``, ``B``
    at and after ``b`` (config/README.md, "Interpretations"); ``phi = f(t) - f(t - kappa)`` (Eq. 18).
    Derivatives in closed form: ``expit' = s e (1 - e)``, ``expit'' = s^2 e (1 - e)(1 - 2e)``.
    """
    a, b, A, B, s, kappa = (p[k] for k in ("active_start", "active_end", "phi_from", "phi_to", "slope", "kappa"))

    def f(tau):
        tau = np.asarray(tau, float)
        e = expit(s * (tau - 0.5 * (a + b)))
        inside = (tau > a) & (tau < b)
        val = np.where(inside, A + (B - A) * e, np.where(tau <= a, A, B))
        d1 = np.where(inside, (B - A) * s * e * (1 - e), 0.0)
        d2 = np.where(inside, (B - A) * s**2 * e * (1 - e) * (1 - 2 * e), 0.0)
        return np.array([val, d1, d2])

    return lambda t: f(t) - f(np.asarray(t, float) - kappa), (a, b, kappa, kappa + b, 2 * kappa)


def test_y_gait_input_equals_an_independent_build(paper_cfg):
    """phi, phi-dot, phi-ddot of Eq. (27) from expit agree with the package's, both evaluation paths, to 1e-9.

    Measured worst 5.6e-15 (rounding: expit vs tanh). The expit build's own derivatives are checked by
    central differences at h = 1e-6 s, divided by the step as rounded, ``(t + h) - (t - h)`` (truncation
    h^2 / 6 times the third derivative ~ 1e-11; rounding a few ulps of values up to s (B - A)/4 = 1.25
    over 2h ~ 1e-9; measured 1.3e-10 for phi-dot, 6.4e-10 for phi-ddot), so a wrong closed form shows too.
    """
    from paperrepro.setup import y_gait_from
    from paperrepro.studies.experiments import experiment_params

    p = experiment_params("y_gait", paper_cfg)
    ref, breaks = _y_gait_by_expit(p)
    gait = y_gait_from(p)
    t = np.unique(np.concatenate([np.linspace(0.0, 2 * p["kappa"], 6001), np.array(breaks) + 1e-9]))
    want = ref(t)
    assert_allclose(np.array(gait(t)), want, rtol=0, atol=1e-9)
    assert_allclose(np.array([gait.at(x) for x in t]).T, want, rtol=0, atol=1e-9)
    h, inner = 1e-6, t[np.all(np.abs(t[:, None] - np.array(breaks)[None]) > 1e-3, axis=1)]
    up, down = ref(inner + h), ref(inner - h)
    step = (inner + h) - (inner - h)  # not 2h: t + h is rounded to the ulp of t (3.6e-15 at t = 17 s)
    assert_allclose(ref(inner)[1:], (up[:2] - down[:2]) / step, rtol=0, atol=2e-9)


def test_y_gait_end_state_from_the_independent_input_and_model(model2, paper_cfg):
    """The expit input driving the inertial Euler-Lagrange equations (model/naive.py) ends the y-gait
    where the package's input driving the generated Eq. (16) does, to 1e-8 (x, y, theta and rates).

    DOP853 at rtol 1e-12 between the input's breakpoints against the package's LSODA at rtol 1e-10:
    measured worst 1.1e-11 m (in y, which ends at -0.380 m). The logistic slope halved in the scalar
    path the integrator evaluates (``Step.at``) moves the end state by 0.21; halved in the vectorised
    path only, the end state is unchanged and the input test above fails instead.
    """
    from paperrepro.dynamics.simulation import final_state
    from paperrepro.model.naive import inertial_lagrangian
    from paperrepro.studies.experiments import build_experiment, experiment_params

    p = experiment_params("y_gait", paper_cfg)
    robot, gait, integ = build_experiment("y_gait", p)
    ours = final_state(model2, gait, robot, integrator=integ)[:6]

    lag = inertial_lagrangian()
    A, b = sp.linear_eq_to_matrix(lag.equations, lag.ddq)  # the fiber rows as A q_dd = b
    args = [*lag.q, *lag.dq, lag.phi, lag.dphi, lag.ddphi, *lag.params]
    fA, fb = sp.lambdify(args, A, "numpy", cse=True), sp.lambdify(args, b, "numpy", cse=True)
    params = list(robot.values())
    ref, breaks = _y_gait_by_expit(p)

    def rhs(t, y):
        phi, dphi, ddphi = (float(v) for v in ref(t))
        vals = [*y, phi, dphi, ddphi, *params]
        acc = np.linalg.solve(np.array(fA(*vals), float), np.array(fb(*vals), float).ravel())
        return np.concatenate([y[3:], acc])

    y, edges = np.zeros(6), [0.0, *breaks[1:]]
    for t0, t1 in zip(edges[:-1], edges[1:]):
        sol = solve_ivp(rhs, (t0, t1), y, method="DOP853", rtol=1e-12, atol=1e-14)
        assert sol.success, sol.message
        y = sol.y[:, -1]
    assert abs(y[1]) > 0.1  # the y-gait moves: -0.380 m in the paper's run
    assert_allclose(ours, y, rtol=0, atol=1e-8)
