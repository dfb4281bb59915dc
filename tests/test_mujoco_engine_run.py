"""MuJoCo engine, runs (:mod:`paperrepro.dynamics.mujoco_engine.run`): energy, agreement with Eq. (16), sampling, errors."""

import mujoco
import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics import gaits
from paperrepro.dynamics.mujoco_engine import EngineError, EngineSettings, MujocoRobot, simulate_mujoco
from paperrepro.dynamics.mujoco_engine import run as mujoco_run
from paperrepro.model.robot import Robot

from .mujoco_cases import TINY, Wrapped, random_robot, random_state, tiny_x_gait


def test_energy_balance():
    """Input work = dissipated energy + kinetic energy at every sample (smooth quintic input: no jumps).

    Measured residual 4e-9 J of 44 J at h = 1e-3 s; 1e-7 J allows for RK4's error at h = 2.5e-3 s (1.8e-7).
    """
    robot = Robot.two_link(d1=1.0, d2=1.0, mu=0.3, nu=1.7)
    df = simulate_mujoco(robot, tiny_x_gait("quintic"), h=2.5e-3)
    assert df.work.iloc[-1] > 1.0  # the gait does work
    assert_allclose(df.work, df.dissipated + df.kinetic, atol=5e-7)


def test_agreement_with_our_simulation_shrinks_with_the_step(der2):
    """Same robot and gait in both engines: the difference is small and falls ~h^4 (RK4) as h halves."""
    from paperrepro.dynamics.simulation import Integrator, simulate_specialised

    robot = Robot.two_link(d1=1.0, d2=1.0, mu=0.3, nu=1.7)
    gait = gaits.x_gait(period=4.0, duration=8.0, **TINY)  # the first two of the four sections
    ours = simulate_specialised(der2, gait, robot, integrator=Integrator(rtol=1e-12, atol=1e-14))
    errs = []
    for h in (5e-3, 2.5e-3):
        df = simulate_mujoco(robot, gait, h=h)
        errs.append(np.abs(df[["x", "y", "theta"]].to_numpy() - ours[["x", "y", "theta"]].to_numpy()).max())
    assert errs[0] < 1e-5  # measured ~1e-6 (x-gait's full 16 s: 1.7e-6 over a net motion of 1.85 m)
    assert errs[1] < errs[0] / 8  # at least order 3 (measured 16x: order 4)


def test_non_finite_state_raises_with_time_reached():
    """The roller racer (nu = 1e4) is beyond RK4's stability at h = 1e-3 s: a clear error, not garbage."""
    robot = Robot.two_link(d1=1.0, d2=1.0, mu=0.0, nu=1e4)
    with pytest.raises(EngineError, match=r"non-finite before t = \d+\.\d+ s .*h = 0.001 s"):
        simulate_mujoco(robot, tiny_x_gait(), t_end=1.0, name="roller")


def test_implicit_formulation_keeps_the_roller_racer_stable():
    """Pad damping as MuJoCo actuators under implicitfast: stable where RK4 is not, and still tracking."""
    robot = Robot.two_link(d1=1.0, d2=1.0, mu=0.0, nu=1e4)
    df = simulate_mujoco(robot, tiny_x_gait(), t_end=1.0, settings=EngineSettings(h=1e-3, formulation="implicit"))
    assert np.all(np.isfinite(df[["x", "y", "theta"]].to_numpy()))
    assert df.tracking.max() < 1e-3  # first-order integrator: tracking error ~h


def test_inputs_and_steps_are_checked():
    robot = Robot.two_link()
    with pytest.raises(ValueError, match="3 links need 2 shape inputs"):
        MujocoRobot(Robot.identical(3), [gaits.y_gait()])
    with pytest.raises(ValueError, match="whole number of steps"):
        simulate_mujoco(robot, gaits.y_gait(), dt=0.01, h=3e-3)


def test_generic_inputs_run_like_gaits():
    """Any object with ``at(t)`` and ``duration`` drives the engine the same way (no breakpoints used)."""
    gait = gaits.y_gait(kind="quintic", duration=4.0, **TINY)
    a = simulate_mujoco(Robot.two_link(), gait, h=5e-3)
    b = simulate_mujoco(Robot.two_link(), Wrapped(gait), h=5e-3)
    assert_allclose(b[["x", "y", "theta"]], a[["x", "y", "theta"]], atol=1e-9)  # C^2 input: piecewise = whole


@pytest.mark.parametrize("n", [2, 3])
def test_recorded_columns_equal_the_state_methods(n):
    """The table computed for all samples at once equals state(), kinetic(), link_poses() row by row.

    The same operations per sample, but the table's are numpy's vectorised ones over all samples and
    the methods' scalar ones: their rounding may differ by an ulp or two, by CPU (SIMD width and FMA
    contraction differ between x86-64 machines). So equal to a few ulps of the values (rtol 1e-14;
    atol 1e-15 for entries near zero), far below any mistake in a formula (a wrong sign, term or link
    is a relative error of order 1).
    """

    rng = np.random.default_rng(10 + n)
    eng = MujocoRobot(random_robot(rng, n), [gaits.y_gait(duration=4.0, **TINY)] * (n - 1))
    rec = mujoco_run._Recorder(eng, 5)
    want = []
    for i in range(5):
        g, phi, dg, dphi = random_state(rng, n)
        eng.set_state(*g, phi, *dg, dphi)
        rec.record(i)
        st = eng.state()
        poses = eng.link_poses()
        row = {**st, "kinetic": eng.kinetic(), "work": 0.0, "dissipated": 0.0}
        row["tracking"] = float(np.max(np.abs(eng.data.qpos[eng.hinge_q] / n - eng.desired(0.5 - 1e-12)[0] / n)))
        row.update({f"link{j + 1}_{c}": poses[j, k] for j in range(n) for k, c in enumerate(("x", "y", "angle"))})
        want.append(row)
    cols = rec.columns(np.full(5, 0.5))
    for key in want[0]:
        assert_allclose(cols[key], [row[key] for row in want], rtol=1e-14, atol=1e-15, err_msg=key)


def test_end_samples_are_the_full_run_s_ends():
    """samples='ends' records t = 0 and t_end of the same run (the steps between batched per input piece)."""
    robot = Robot.two_link(d1=1.0, d2=1.0)
    full = simulate_mujoco(robot, tiny_x_gait(), h=5e-3)
    ends = simulate_mujoco(robot, tiny_x_gait(), h=5e-3, samples="ends")
    assert list(ends.columns) == list(full.columns)
    assert_allclose(ends.to_numpy(), full.iloc[[0, -1]].to_numpy(), rtol=0, atol=0)
    with pytest.raises(ValueError, match="samples must be one of"):
        simulate_mujoco(robot, tiny_x_gait(), h=5e-3, samples="some")


def test_a_run_gives_back_mujoco_s_callbacks(monkeypatch):
    """The control callback and the warning handler are MuJoCo's process-wide state: set for a run only.

    Also when the run fails (the roller racer under RK4), so the next MuJoCo user in the process (another
    run, the engine check) starts from MuJoCo's defaults.
    """
    previous = mujoco.get_mju_user_warning()
    simulate_mujoco(Robot.two_link(), tiny_x_gait(), h=5e-3, t_end=2.0)
    assert mujoco.get_mjcb_control() is None and mujoco.get_mju_user_warning() is previous
    with pytest.raises(EngineError):
        simulate_mujoco(Robot.two_link(d1=1.0, d2=1.0, mu=0.0, nu=1e4), tiny_x_gait(), t_end=1.0)
    assert mujoco.get_mjcb_control() is None and mujoco.get_mju_user_warning() is previous
