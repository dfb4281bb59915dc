"""Simulation invariants: energy balance, rest, Prop. 1 parity, tolerance convergence, failures."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics import gaits
from paperrepro.dynamics.simulation import COLUMNS, VISCOUS, Integrator, SimulationError, simulate
from paperrepro.model.robot import Robot
from paperrepro.studies.experiments import build_experiment, experiment_params


def _run(model, name, cfg, **over):
    p = experiment_params(name, cfg | over)
    robot, gait, integ = build_experiment(name, p)
    return simulate(model, gait, robot, name=name, integrator=integ)


@pytest.mark.parametrize("kind", ["quintic", "logistic"])
@pytest.mark.parametrize("name", ["y_gait", "x_gait", "fig3_forward"])
def test_energy_balance(model2, paper_cfg, name, kind):
    """Actuator work = dissipated energy + change of kinetic energy at every sample.

    Both sides are integrated at rtol 1e-10: worst measured 1.8e-8 of the total work (logistic
    x-gait, its steep edges), so 2e-7.
    """
    df = _run(model2, name, paper_cfg, sigmoid=kind)
    work = df.work.to_numpy()
    balance = df.dissipated.to_numpy() + df.kinetic.to_numpy() - df.kinetic.iloc[0]
    assert work[-1] > 0
    assert np.max(np.abs(work - balance)) <= 2e-7 * work[-1]


def test_energy_balance_general_robot(model2):
    robot = Robot((1.3, 0.7), (0.11, 0.05), (0.9, 1.2), (0.4, 0.8), (1.1, 1.7), (-0.3, 0.6))
    df = simulate(model2, gaits.y_gait(kind="quintic"), robot)
    # energy balance at the end, unequal links: measured 1.2e-10 of the work
    assert abs(df.work.iloc[-1] - df.dissipated.iloc[-1] - df.kinetic.iloc[-1]) <= 1e-9 * df.work.iloc[-1]


@pytest.mark.parametrize("offset", [0.0, 0.7])
def test_constant_shape_stays_at_rest(model2, offset):
    g = gaits.Gait((), 10.0, "locked", offset=offset)
    df = simulate(model2, g, Robot.two_link(d1=0.3, d2=0.8))
    assert np.all(df[["x", "y", "theta", "dx", "dy", "dtheta", "work"]].to_numpy() == 0.0)


def test_locked_robot_comes_to_rest(model2):
    """With phi locked, an initial velocity decays (drift terms negative, Sec. 4.4.2)."""
    g = gaits.Gait((), 30.0, "coast", offset=0.5)
    df = simulate(model2, g, Robot.two_link(), state0=[0, 0, 0, 0.3, -0.2, 0.1])
    assert np.all(np.diff(df.kinetic.to_numpy()) <= 1e-15)
    assert df.kinetic.iloc[-1] < 1e-6 * df.kinetic.iloc[0]


def test_prop1_parity_fig3(model2, paper_cfg):
    fwd = _run(model2, "fig3_forward", paper_cfg)
    rev = _run(model2, "fig3_reverse", paper_cfg)
    assert np.max(np.abs(fwd.x)) > 1e-3 and np.max(np.abs(fwd.theta)) > 1e-3  # non-trivial motion
    assert_allclose(rev.phi, -fwd.phi, atol=0)
    # the mirrored run takes the mirrored steps: measured difference exactly 0, 1e-12 allows rounding
    assert np.max(np.abs(fwd.x - rev.x)) <= 1e-12
    assert np.max(np.abs(fwd.y + rev.y)) <= 1e-12
    assert np.max(np.abs(fwd.theta + rev.theta)) <= 1e-12


@pytest.mark.parametrize("name", ["y_gait", "x_gait"])
def test_tolerance_converged(model2, paper_cfg, name):
    """Self-convergence: tightening rtol and atol tenfold moves the final (x, y, theta) by < 1e-9.

    Measured 8.5e-12 (y-gait) and 1.0e-10 (x-gait), so about 10x the worse.
    """
    base = _run(model2, name, paper_cfg)
    tight = _run(model2, name, paper_cfg, rtol=paper_cfg["rtol"] / 10, atol=paper_cfg["atol"] / 10)
    cols = ["x", "y", "theta"]
    assert np.max(np.abs(base[cols].iloc[-1].to_numpy() - tight[cols].iloc[-1].to_numpy())) < 1e-9


def test_output_grid_and_columns(model2, paper_cfg):
    df = _run(model2, "y_gait", paper_cfg)
    assert list(df.columns) == COLUMNS
    assert_allclose(df.t.to_numpy(), np.arange(3001) * 0.01, atol=1e-12)
    assert df.t.iloc[0] == 0.0 and df.t.iloc[-1] == 30.0


class _BrokenGait(gaits.Gait):
    def at(self, t):
        return (float("nan"), 0.0, 0.0) if t > 2.0 else (0.1 * t, 0.1, 0.0)


def test_non_finite_state_is_named(model2):
    """LSODA integrates through NaN and reports success; the run must fail as a non-finite state."""
    g = _BrokenGait((gaits.sigmoid_step(0, 5, 0, 1),), 10.0, "broken")
    with pytest.raises(
        SimulationError, match=r"'broken_run' failed at t = \d+\.\d+ s \(of 10.0 s\): non-finite state"
    ) as err:
        simulate(model2, g, Robot.two_link(), name="broken_run")
    assert "Integration successful" not in str(err.value)


@pytest.mark.parametrize(
    "robot, integrator, reason",
    [
        # a pad force 1e12 times the inertia: the corrector cannot converge at any step size
        (Robot.two_link(nu=1e12), VISCOUS, r"step size underflow: repeated corrector convergence failures"),
        (Robot.two_link(), Integrator("LSODA", 1e-20, 1e-22), r"excess accuracy requested"),
    ],
    ids=["blow-up", "tolerance"],
)
def test_failure_says_why_and_when(model2, robot, integrator, reason):
    with pytest.raises(
        SimulationError, match=r"simulation 'doomed' failed at t = (\d+\.\d+) s \(of 30.0 s\): " + reason
    ) as err:
        simulate(model2, gaits.y_gait(), robot, name="doomed", integrator=integrator)
    reached = float(str(err.value).split("t = ")[1].split(" s")[0])
    assert 0.0 <= reached < 30.0


def test_wrong_number_of_inputs(model2):
    with pytest.raises(ValueError, match="need 1 shape inputs"):
        simulate(model2, [gaits.y_gait(), gaits.y_gait()], Robot.two_link(), name="two")


def test_final_state_is_the_last_sample(model2, paper_cfg):
    """final_state integrates the same segments as simulate without sampling.

    Only LSODA's interpolation to the samples differs: measured 1.9e-11 (state), 3.9e-11 (energies, rel.).
    """
    from paperrepro.dynamics.simulation import final_state

    p = experiment_params("x_gait", paper_cfg)
    robot, gait, integ = build_experiment("x_gait", p)
    df = simulate(model2, gait, robot, integrator=integ)
    end = final_state(model2, gait, robot, integrator=integ)
    assert_allclose(end[:6], df[["x", "y", "theta", "dx", "dy", "dtheta"]].iloc[-1].to_numpy(), atol=2e-10)
    assert_allclose(end[6:], df[["dissipated", "work"]].iloc[-1].to_numpy(), rtol=4e-10)


@pytest.mark.parametrize("kind", ["logistic", "quintic"])
def test_flat_start_of_a_step_is_not_stepped_over(model2, kind):
    """A steep step in a long active interval starts flat to machine precision (rate ~ e^-100 here).

    Unbounded, LSODA's first step jumps the whole transition and reports no motion at all;
    bounded by Gait.max_step, the net motion and the dissipated energy agree with DOP853 at
    rtol 1e-11 (measured 4.0e-9 m and 4.8e-9 relative, the loose LSODA's rtol 1e-8), so 5e-8.
    """
    from paperrepro.dynamics.simulation import Integrator, final_state

    g = gaits.Gait((gaits.sigmoid_step(0.0, 10.0, 0.0, 1.5, s=20.0, kind=kind),), 10.0, "steep")
    robot = Robot.two_link(d1=-1.0, d2=1.0)
    loose = final_state(model2, g, robot, integrator=Integrator("LSODA", 1e-8, 1e-10))
    ref = final_state(model2, g, robot, integrator=Integrator("DOP853", 1e-11, 1e-13))
    assert ref[6] > 1.0  # the step dissipates energy: there is motion to miss
    assert_allclose(loose[:3], ref[:3], atol=5e-8)
    assert_allclose(loose[6], ref[6], rtol=5e-8)


def test_duration_a_hair_off_the_grid(model2):
    """A duration 1e-10 s off a whole number of dt (a design read back from a CSV) still fills every sample."""
    g = gaits.Gait((gaits.sigmoid_step(0.0, 5.0 + 1e-10, 0.0, 0.5, kind="quintic"),), 5.0 + 1e-10, "hair")
    df = simulate(model2, g, Robot.two_link(d1=0.3, d2=0.8))
    assert len(df) == 501 and np.all(np.isfinite(df[["x", "y", "theta"]].to_numpy()))
    assert df.work.iloc[-1] > 0


def test_duration_off_the_grid_is_refused(model2):
    g = gaits.Gait((gaits.sigmoid_step(0.0, 5.0, 0.0, 0.5),), 5.005, "off")
    with pytest.raises(ValueError, match=r"duration 5.005 s is not a multiple of dt = 0.01 s"):
        simulate(model2, g, Robot.two_link())


@pytest.mark.e2e
@pytest.mark.parametrize("name", ["fig3_forward", "y_gait", "x_gait", "roller_y_gait"])
def test_pipeline_simulation_is_the_configured_one(tiny_project, name):
    """The tiny run's simulation file holds the simulation of its own config (parameters passed through).

    Same code in-process, so the only difference is the CSV's 12 significant digits (at most 5e-12
    relative). The file keeps the energy balance (work = dissipated + change of kinetic energy) on
    every smooth piece of the input: 2e-7 of the total work as above; the stiff roller penalty
    model at rtol 1e-8: measured 8.4e-5 on the paper run, so 1e-3. At the ends of an active
    section the logistic reading of Eq. (17) jumps (by 1/(1 + exp(s (b - a) / 2)) of the step:
    2.5e-3 at the tiny run's s (b - a) = 12), an impulse whose work the smooth equations cannot
    hold; so sample intervals that touch a breakpoint of the gait are left out of the balance.
    """
    import pandas as pd

    from paperrepro.config import check_config
    from paperrepro.studies.experiments import run_experiment

    from .conftest import TINY

    run = tiny_project / "results" / "tiny"
    df = pd.read_csv(run / "simulate" / f"{name}.csv")
    cfg = check_config(TINY | {"run": "tiny"})
    p = experiment_params(name, cfg)
    # the pipeline's own model file (rule derive_equations): same code, in-process
    ref = run_experiment(name, p, str(tiny_project / "results" / "symbolic" / "upm_n2_model.py"))
    cols = ["t", "x", "y", "theta", "phi", "dissipated", "work"]
    assert_allclose(df[cols].to_numpy(), ref[cols].to_numpy(), rtol=1e-11, atol=1e-13)

    _, gait, _ = build_experiment(name, p)
    breaks = np.concatenate([[0.0], gait.breaks])
    t = df.t.to_numpy()
    smooth = ~np.any((breaks[:, None] >= t[None, :-1] - 1e-9) & (breaks[:, None] <= t[None, 1:] + 1e-9), axis=0)
    assert smooth.sum() > 0.9 * len(smooth)  # the breakpoints are few: most of the run is checked
    residual = np.diff(df.work - (df.dissipated + df.kinetic))
    tol = (1e-3 if name.startswith("roller") else 2e-7) * df.work.iloc[-1]
    assert np.sum(np.abs(residual[smooth])) <= tol
