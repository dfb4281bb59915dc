"""Planning with allowable segments: SE(2) algebra, the inputs' structure, refusals, and planned motions
verified by fresh simulations of the whole input (e2e)."""

import math

import numpy as np
import pytest

from paperrepro.setup import robot_from, x_gait_robot
from paperrepro.studies import planning as P


@pytest.fixture(scope="module")
def setup(generated2, paper_cfg):
    from paperrepro.model.numeric import compile_model

    robot = x_gait_robot(paper_cfg)
    return compile_model(generated2, robot), robot, paper_cfg


def test_compose_and_relative_are_inverse():
    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(2, 50, 3))
    ab = P.compose(a, b)
    for k in range(50):
        np.testing.assert_allclose(P.relative(a[k], ab[k]), b[k], atol=1e-12)  # a^-1 (a b) = b


def test_levels_gait_is_allowable(paper_cfg):
    """Every active section keeps the sign of phi_dot (Eq. 17), every locked section has phi_dot = 0 (Eq. 18)."""
    timing = P.timing_from(paper_cfg)
    levels = (0.0, 0.7, -1.2, 0.3, 0.0)
    gait = P.levels_gait(levels, timing)
    assert gait.duration == pytest.approx(4 * timing.period + timing.settle)
    for k, (lo, hi) in enumerate(zip(levels[:-1], levels[1:])):
        t0 = k * timing.period
        t = np.linspace(t0 + 1e-6, t0 + timing.active - 1e-6, 400)
        assert np.all(np.sign(gait(t)[1]) == np.sign(hi - lo))
        locked = np.linspace(t0 + timing.active + 1e-6, t0 + timing.period - 1e-6, 50)
        phi, dphi, _ = gait(locked)
        np.testing.assert_allclose(dphi, 0.0, atol=0)
        np.testing.assert_allclose(phi, hi, atol=1e-5 * abs(hi - lo))  # the clamped logistic's end jump


def test_wrap():
    np.testing.assert_allclose(
        P.wrap([0.0, math.pi, -math.pi, 3 * math.pi / 2, 2 * math.pi]),
        [0, math.pi, math.pi, -math.pi / 2, 0],
        atol=1e-15,
    )


@pytest.mark.parametrize("target", [(math.nan, 0.0, 0.0), (0.0, math.inf, 0.0), (0.0, 0.0, math.nan)])
def test_non_finite_target_is_refused_before_any_work(target, paper_cfg):
    with pytest.raises(P.PlanError, match="finite"):
        P.plan_motion(None, None, paper_cfg, target)


def test_far_target_is_refused(setup):
    model, robot, cfg = setup
    with pytest.raises(P.PlanError, match="out of reach within 600 s"):
        P.plan_motion(model, robot, cfg, (1e9, 0.0, 0.0), max_time=600.0)


def test_kernel_evaluator_matches_lsoda(setup):
    """The planner's kernel (its own layout, cached segment tables) against the paper runs' integrator."""
    model, robot, cfg = setup
    ev = P.Evaluator(model, robot, P.timing_from(cfg))
    levels = (0.0, -0.7, -1.35, 0.48, 1.4, 0.0)
    got = ev.final(levels)[:3]
    ref = P.verify(model, robot, levels, ev.timing, cfg)["reached"]
    np.testing.assert_allclose(got, ref, atol=1e-7)


@pytest.mark.e2e
@pytest.mark.parametrize(
    "target",
    [(0.0, 0.0, 0.3), (0.5, 0.0, 0.0), (0.3, -0.2, 0.2)],
    ids=["pure_turn", "pure_translation", "mixed"],
)
def test_plan_reaches_target_in_a_fresh_simulation(setup, target):
    from paperrepro.dynamics.simulation import simulate
    from paperrepro.setup import integrator_from

    model, robot, cfg = setup
    plan = P.plan_motion(model, robot, cfg, target)
    # a fresh simulation of the whole planned input from rest, independent of the planner's own verification
    df = simulate(model, P.levels_gait(plan.levels, plan.timing), robot, dt=cfg["dt"], integrator=integrator_from(cfg))
    last = df.iloc[-1]
    np.testing.assert_allclose([last.x, last.y], target[:2], atol=P.TOL_POSITION)
    assert abs(P.wrap(last.theta - target[2])) <= P.TOL_ANGLE
    assert math.hypot(last.dx, last.dy) < 1e-4  # at rest
    lv = np.array(plan.levels)
    assert lv[0] == lv[-1] == 0.0 and np.all(np.abs(lv) <= P.PHI_MAX)


@pytest.mark.e2e
def test_planner_with_wrong_pads_misses(setup):
    """Levels planned for pads (0.5 d, 0.5 d) do not reach the target on the run's robot (d1 = d2 = d)."""
    model, robot, cfg = setup
    wrong = robot_from(cfg, (0.5 * cfg["pad"], 0.5 * cfg["pad"]))
    target = (0.3, -0.2, 0.2)
    levels = P.search_plan(P.Evaluator(model, wrong, P.timing_from(cfg)), target, 600.0)
    err = P.verify(model, robot, levels, P.timing_from(cfg), cfg, target)["error"]
    assert max(err) > 10 * P.TOL_POSITION


def test_sequences_are_every_cycle_in_lexicographic_order():
    """The numpy enumeration lists what itertools.product does, in its order (ties in a ranking keep it)."""
    import itertools

    grid = np.array([-1.0, 0.0, 1.0])
    table = np.arange(27, dtype=float).reshape(3, 3, 3) * 1e-2
    full, pose = P.sequences(table, grid, 3)
    want = [(1, i, j, 1) for i, j in itertools.product(range(3), repeat=2) if i != 1 and j != i and j != 1]
    assert [tuple(r) for r in full.tolist()] == want
    one = P.compose(P.compose(P.compose(np.zeros(3), table[1, 0]), table[0, 2]), table[2, 1])
    np.testing.assert_allclose(pose[want.index((1, 0, 2, 1))], one, rtol=1e-15)


def test_evaluator_continues_from_a_traced_state_to_the_bit(setup):
    """An input integrated from segment i in the state another input with the same first i segments reached
    there ends where the whole integration ends, exactly (the segments are integrated one after another)."""
    model, robot, cfg = setup
    ev = P.Evaluator(model, robot, P.timing_from(cfg))
    levels = [0.0, 0.7, -1.2, 0.3, 1.1, 0.0]
    trace = np.empty((len(levels) - 1, 7))
    whole = ev.final(levels, trace=trace)
    np.testing.assert_array_equal(trace[-1], whole, strict=True)
    for i in range(1, len(levels) - 1):
        changed = list(levels)
        changed[i] += 0.01 * i  # moves segments i - 1 and i: integration may start at segment i - 1
        np.testing.assert_array_equal(
            ev.final(changed, start=i - 1, state=trace[i - 2] if i > 1 else None), ev.final(changed), strict=True
        )


@pytest.mark.parametrize("at_bound", [False, True])
def test_refinement_jacobian_is_least_squares_own_difference(setup, at_bound):
    """The refinement's Jacobian is, to the bit, the 2-point difference least_squares takes of the residual
    (its steps; at the upper bound a step backwards)."""
    from scipy.optimize._numdiff import approx_derivative

    model, robot, cfg = setup
    ev = P.Evaluator(model, robot, P.timing_from(cfg))
    target = np.array([0.05, -0.02, 0.3])
    residual, jacobian = P._residuals(ev, target, float(np.mean(robot.L)))
    z = np.array([0.7, -1.2, P.PHI_MAX if at_bound else 0.3, 1.1])
    expected = approx_derivative(residual, z, method="2-point", f0=residual(z), bounds=(-P.PHI_MAX, P.PHI_MAX))
    np.testing.assert_array_equal(jacobian(z), expected, strict=True)
    assert np.all(expected != 0.0)  # every level moves the end pose: a wrong prefix state would show


def test_segments_tabulated_together_equal_those_tabulated_alone(setup, monkeypatch):
    """A few new segments and locks tabulated in one call of the model's rows give each the numbers of a call
    of its own, so the end state is the same to the bit."""
    model, robot, cfg = setup
    levels = [0.0, 0.7, -1.2, 0.3, 1.1, -0.4, 0.9, 0.0]  # more segments than one call takes
    together = P.Evaluator(model, robot, P.timing_from(cfg))
    end = together.final(levels)
    monkeypatch.setattr(P.Evaluator, "_fill", lambda self, keys, lock_keys: None)  # each segment, lock by itself
    alone = P.Evaluator(model, robot, P.timing_from(cfg))
    np.testing.assert_array_equal(alone.final(levels), end, strict=True)
    assert together._active.keys() == alone._active.keys() and together._locked.keys() == alone._locked.keys()
    for key, table in alone._active.items():
        np.testing.assert_array_equal(together._active[key], table, strict=True)
    for key, (row, steps) in alone._locked.items():
        np.testing.assert_array_equal(together._locked[key][0], row, strict=True)
        assert together._locked[key][1] == steps
