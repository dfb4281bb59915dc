"""The theta-gait (turning in place with allowable segments): when it counts as a turn, its table, the stroke's dependence
on the pads, and (e2e) its end state against the independent inertial Euler-Lagrange model."""

import numpy as np
import pandas as pd
import pytest

from paperrepro.setup import x_gait_robot
from paperrepro.studies import planning as P
from paperrepro.studies import turning as T


def test_turns_in_place_needs_the_origin_and_a_tenth_of_a_radian():
    assert T.turns_in_place(2e-4, -3e-4, -0.18)
    assert not T.turns_in_place(2e-3, 0.0, -0.18)  # not back at the origin
    assert not T.turns_in_place(0.0, 0.0, -0.05)  # too little turn


def test_the_claims_rule_judges_with_the_search_tolerance():
    from paperrepro.catalogue.claims import rule_tolerance

    assert rule_tolerance("turn_in_place") == T.TOL_XY


def test_levels_read_back_from_a_table(paper_cfg):
    timing = P.timing_from(paper_cfg)
    levels = (0.0, 1.057, -1.223, 0.29, 1.228, -1.211, 0.0)
    gait = P.levels_gait(levels, timing)
    t = np.round(np.arange(0, gait.duration + 1e-9, 0.01), 10)
    df = pd.DataFrame({"t": t, "phi": gait(t)[0]})
    np.testing.assert_allclose(T.levels_from_table(df, timing), levels, atol=1e-12)


def test_y_gait_pads_do_not_turn_x_gait_pads_do(generated2, paper_cfg):
    """Eq. 25: with d1 = -d2 the theta push and cross terms vanish, so a stroke cannot turn; with d1 = d2 it does."""
    pads = T.stroke_rotation_sweep(lambda robot: generated2.model, paper_cfg, pads_over_L=(-1.0, -0.5, 0.5, 1.0))
    sym = pads[np.isclose(pads.d1, -pads.d2)]
    np.testing.assert_allclose(sym.theta, 0.0, atol=1e-9)
    np.testing.assert_allclose(sym.x, 0.0, atol=1e-9)
    same = pads[np.isclose(pads.d1, pads.d2) & (pads.d1 > 0)]
    assert (same.theta.abs() > T.MIN_TURN).all()


def _naive_final(levels, timing, robot):
    """End state of the input from rest with the inertial Euler-Lagrange model (model/naive.py), DOP853."""
    from scipy.integrate import solve_ivp

    from paperrepro.model.naive import naive_model

    f = naive_model()
    gait = P.levels_gait(levels, timing)
    par = (robot.M[0], robot.J[0], robot.L[0], robot.mu[0], robot.nu[0], robot.d[0], robot.d[1])

    def rhs(t, s):
        phi, dphi, ddphi = gait.at(t)
        return [s[3], s[4], s[5], *np.asarray(f(*s, phi, dphi, ddphi, *par), float)]

    s = np.zeros(6)
    for t0, t1 in zip(gait.breaks[:-1], gait.breaks[1:]):
        seg = gait.segment(t0, t1)
        h = seg.max_step()
        sol = solve_ivp(
            rhs, (t0, t1), s, method="DOP853", rtol=1e-11, atol=1e-12, max_step=h if np.isfinite(h) else np.inf
        )
        s = sol.y[:, -1]
    return s


@pytest.mark.e2e
def test_theta_gait_turns_in_place_in_an_independent_model(generated2, paper_cfg):
    from paperrepro.model.numeric import compile_model

    robot = x_gait_robot(paper_cfg)
    found = T.find_theta_gait(compile_model(generated2, robot), robot, paper_cfg)
    x, y, theta = found["reached"]
    assert found["meets"] and max(abs(x), abs(y)) <= T.TOL_XY and abs(theta) >= T.MIN_TURN
    lv = np.array(found["levels"])
    assert lv[0] == lv[-1] == 0 and np.all(np.abs(lv) <= P.PHI_MAX)
    naive = _naive_final(found["levels"], found["timing"], robot)
    np.testing.assert_allclose(naive[:3], found["reached"], atol=1e-4)
    assert np.abs(naive[3:]).max() < 1e-4  # at rest
