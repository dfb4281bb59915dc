"""Sensitivity study: structure, and physics it must show (residual decay with the locked duration)."""

import numpy as np
import pytest

from paperrepro.studies.sensitivity import residual_decay_rate, sensitivity_study


@pytest.fixture(scope="module")
def sens(der2, paper_cfg):
    return sensitivity_study(der2, paper_cfg, s_grid=(3.0, 5.0, 10.0), locked_grid=(5.0, 10.0, 20.0), roller=False)


def test_factors_and_baseline(sens, paper_cfg):
    assert set(sens.factor) == {"sigmoid", "s", "locked_duration", "none (robot only)"}
    base = sens[(sens.factor == "sigmoid") & sens.baseline]
    assert set(base.value) == {paper_cfg["sigmoid"]}


def test_x_gait_residual_shrinks_with_locked_duration(sens):
    """Longer locked sections let the robot come to rest, so the x-gait's y and theta residuals decay."""
    d = sens[(sens.factor == "locked_duration") & (sens.quantity == "x_gait_net_y")].sort_values("value")
    assert np.all(np.diff(np.abs(d.result.to_numpy())) < 0)
    # decay rate must be positive and no faster than the fastest drift mode (|drift| <= ~4 1/s)
    rate = residual_decay_rate(sens)
    assert 0 < rate < 4


def test_drift_averages_do_not_depend_on_the_gait(sens):
    d = sens[sens.quantity.str.startswith("drift_average")]
    assert set(d.factor) == {"none (robot only)"}


def test_baseline_experiments_stand_in_for_the_run_setting(der2, model2, paper_cfg, sens):
    """Rows at the run's own setting read from the experiments equal the integrated ones (1e-9)."""
    from paperrepro.dynamics.simulation import simulate
    from paperrepro.studies.experiments import build_experiment, experiment_params

    sims = {}
    for name in ("y_gait", "x_gait"):
        robot, gait, integ = build_experiment(name, experiment_params(name, paper_cfg))
        sims[name] = simulate(model2, gait, robot, integrator=integ)
    reused = sensitivity_study(
        der2, paper_cfg, s_grid=(3.0, 5.0, 10.0), locked_grid=(5.0, 10.0, 20.0), roller=False, baseline=sims
    )
    assert list(reused.quantity) == list(sens.quantity)
    np.testing.assert_allclose(reused.result.to_numpy(), sens.result.to_numpy(), rtol=1e-9, atol=1e-9)


def test_grid_subset_takes_even_points_with_both_ends():
    from paperrepro.studies.sensitivity import LOCKED_GRID, S_GRID, grid_subset

    assert grid_subset(S_GRID, 8) == S_GRID
    assert grid_subset(S_GRID, 2) == (S_GRID[0], S_GRID[-1])
    sub = grid_subset(LOCKED_GRID, 4)
    assert len(sub) == 4 and sub[0] == LOCKED_GRID[0] and sub[-1] == LOCKED_GRID[-1]
    with pytest.raises(ValueError, match="sensitivity_n must be between 2 and 8"):
        grid_subset(S_GRID, 1)


def test_sensitivity_n_limits_the_grids(der2, paper_cfg):
    sens = sensitivity_study(der2, paper_cfg, roller=False, n=2)
    assert sorted(set(sens[sens.factor == "s"].value.astype(float))) == [2.0, 20.0]
    assert sorted(set(sens[sens.factor == "locked_duration"].value.astype(float))) == [5.0, 30.0]
