"""The experiments: each built from its own config keys, run from a cached derivation."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.catalogue import experiment_params
from paperrepro.studies.experiments import build_experiment, run_experiment, run_mujoco_experiment

TINY_Y = {"active_end": 1.0, "kappa": 2.0, "slope": 12.0}
"""A 4 s y-gait (tests/conftest.py's TINY): a MuJoCo run of three cycles in well under a second."""


def built(name, cfg):
    return build_experiment(name, experiment_params(name, cfg))


def test_reverse_input_is_the_negated_forward_input(paper_cfg):
    _, fwd, _ = built("fig3_forward", paper_cfg)
    _, rev, _ = built("fig3_reverse", paper_cfg)
    t = np.linspace(0, fwd.duration, 301)
    assert_allclose(rev(t)[0], -fwd(t)[0], rtol=0, atol=1e-15)  # Definition 4, exact negation


def test_cycles_repeat_the_gait(paper_cfg):
    _, one, _ = built("y_gait", paper_cfg)
    _, many, _ = built("y_gait_cycles", paper_cfg)
    assert many.duration == pytest.approx(paper_cfg["cycles"] * one.duration, rel=1e-12)
    t = np.linspace(0, one.duration, 97)
    assert_allclose(many(t + one.duration)[0], one(t)[0], atol=1e-12)  # second cycle = first


def test_roller_racers_take_their_own_friction(paper_cfg):
    robot, _, integ = built("roller_x_gait", paper_cfg)
    assert robot.mu == (paper_cfg["roller_mu"],) * 2 and robot.d == (paper_cfg["pad"],) * 2
    assert integ.use_jacobian  # stiff penalty model (nu = 1e4)
    exact, _, none = built("roller_exact_y_gait", paper_cfg)
    assert exact.mu == exact.nu == (0.0, 0.0) and none is None


def test_unknown_experiment_is_refused(paper_cfg):
    with pytest.raises(KeyError, match="unknown experiment 'z_gait'"):
        build_experiment("z_gait", paper_cfg)


def test_wrong_derivation_is_refused(paper_cfg, der2, tmp_path):
    from paperrepro.model.derivation import save_derivation

    path = tmp_path / "upm_n2.pkl"
    save_derivation(der2, path)
    with pytest.raises(ValueError, match="three_link_y_gait needs the 3-link derivation"):
        run_experiment("three_link_y_gait", experiment_params("three_link_y_gait", paper_cfg), str(path))


@pytest.mark.parametrize("gait", ["y_gait", "x_gait"])
def test_mujoco_experiments_run_the_viscous_robot_for_cycles(gait, paper_cfg):
    robot, many, settings = built(f"mujoco_{gait}", paper_cfg)
    ref_robot, one, _ = built(gait, paper_cfg)
    assert robot == ref_robot and settings.h == paper_cfg["mujoco_step"] and settings.formulation == "rk4"
    assert many.duration == pytest.approx(paper_cfg["cycles"] * one.duration, rel=1e-12)


def test_mujoco_first_cycle_is_exactly_a_one_cycle_run(paper_cfg):
    """Fixed-step RK4 is deterministic and the repeated input equals the single one on the first cycle."""
    from paperrepro.dynamics.mujoco_engine import simulate_mujoco
    from paperrepro.setup import y_gait_from

    p = experiment_params("mujoco_y_gait", paper_cfg | TINY_Y | {"cycles": 3})
    one_cycle, cycles = run_mujoco_experiment("mujoco_y_gait", p)
    robot, _, settings = build_experiment("mujoco_y_gait", p)
    alone = simulate_mujoco(robot, y_gait_from(p), dt=p["dt"], settings=settings)
    assert cycles.t.iloc[-1] == pytest.approx(3 * alone.t.iloc[-1], rel=1e-12)
    assert list(one_cycle.columns) == list(alone.columns) and len(one_cycle) == len(alone)
    assert_allclose(one_cycle.to_numpy(), alone.to_numpy(), rtol=0, atol=0)  # bit for bit


def test_run_mujoco_experiment_refuses_other_kinds(paper_cfg):
    with pytest.raises(KeyError, match="'y_gait' is not a MuJoCo experiment"):
        run_mujoco_experiment("y_gait", experiment_params("y_gait", paper_cfg))
