"""Sweeps: the 3-D grid (d/L x nu/mu x slope), kernel vs adaptive chunks, and the time estimate."""

import numpy as np
import pandas as pd
import pytest

from paperrepro.studies.sweeps import (
    JOB_STARTUP_SECONDS,
    PER_POINT_SECONDS,
    estimate_sweep_seconds,
    sweep_chunk,
    sweep_estimate_message,
    sweep_grid,
)

SMALL = {"sweep_n_dL": 3, "sweep_n_ratio": 2, "sweep_chunks": 1, "kappa": 6.0, "x_period": 12.0}
SLOPES = {"sweep_n_slope": 2, "sweep_slope_min": 4.0, "sweep_slope_max": 8.0}


def test_3d_grid_has_every_slope_for_every_point(paper_cfg):
    grid = sweep_grid(paper_cfg | SMALL | SLOPES)
    assert len(grid) == 3 * 2 * 2
    assert sorted(grid.slope.unique()) == [4.0, 8.0]
    assert grid.groupby(["dL", "ratio"]).slope.nunique().eq(2).all()
    assert "slope" not in sweep_grid(paper_cfg | SMALL)  # the 2-D grid keeps its columns


@pytest.mark.parametrize("gait", ["y_gait", "x_gait"])
def test_3d_chunk_equals_2d_sweeps_at_each_slope(der2, paper_cfg, gait):
    """A slope of the 3-D grid is the 2-D sweep with the run's s set to it (same points, same numbers)."""
    cube = sweep_chunk(der2, paper_cfg | SMALL | SLOPES, gait, 0)
    for s in (4.0, 8.0):
        flat = sweep_chunk(der2, paper_cfg | SMALL | {"slope": s}, gait, 0)
        part = cube[cube.slope == s]
        np.testing.assert_allclose(
            part[["x", "y", "theta"]].to_numpy(), flat[["x", "y", "theta"]].to_numpy(), atol=1e-12
        )  # same kernel calls up to the order of points in a batch


@pytest.mark.parametrize("gait", ["y_gait", "x_gait"])
def test_kernel_and_adaptive_chunks_agree(der2, paper_cfg, gait):
    """Two independent integrators of the same sweep: agree to 1e-6 (each is ~1e-8 from a tight reference)."""
    cfg = paper_cfg | SMALL | {"sweep_rtol": 1e-9}
    a = sweep_chunk(der2, cfg, gait, 0, method="kernel")
    b = sweep_chunk(der2, cfg, gait, 0, method="adaptive")
    np.testing.assert_allclose(a[["x", "y", "theta"]].to_numpy(), b[["x", "y", "theta"]].to_numpy(), atol=1e-6)


def test_estimate_is_linear_in_points_and_uses_the_measured_cost():
    one = estimate_sweep_seconds(10_000, "x_gait")
    two = estimate_sweep_seconds(20_000, "x_gait")
    np.testing.assert_allclose(two - one, 10_000 * PER_POINT_SECONDS["x_gait"], rtol=1e-12)
    np.testing.assert_allclose(one, JOB_STARTUP_SECONDS + 10_000 * PER_POINT_SECONDS["x_gait"], rtol=1e-12)
    scaling = pd.DataFrame(
        {
            "gait": ["x_gait", "x_gait", "x_gait"],
            "chunks": [1, 1, 4],
            "n_points": [256, 65536, 65536],
            "per_point_s": [9.0, 1e-3, 5.0],
        }
    )
    # the largest one-chunk run is the estimate's cost; chunk jobs on 4 cores run in one wave
    np.testing.assert_allclose(
        estimate_sweep_seconds(8_000, "x_gait", chunks=4, cores=4, scaling=scaling),
        JOB_STARTUP_SECONDS + 8_000 * 1e-3 / 4,
        rtol=1e-12,
    )


def test_estimate_refuses_unknown_gait():
    with pytest.raises(ValueError, match="unknown sweep gait 'z_gait'"):
        estimate_sweep_seconds(100, "z_gait")


def test_estimate_message_only_for_large_sweeps(paper_cfg):
    assert sweep_estimate_message(paper_cfg) is None  # the default 32 x 32 grid
    msg = sweep_estimate_message(paper_cfg | {"sweep_n_dL": 256, "sweep_n_ratio": 256}, cores=2)
    assert msg.startswith("paperrepro: sweep of 65,536 points") and "x-gait" in msg
