"""Roller-racer study (Sec. 4.6) on the tiny gaits: baselines reused, variants and convergence rows."""

import pytest

from tests.conftest import TINY


@pytest.fixture(scope="module")
def study(der2):
    from paperrepro.config import check_config
    from paperrepro.studies.roller_study import roller_study

    return roller_study(der2, check_config(TINY), nus=(1e2, 1e4))


def test_variants_and_baselines(study):
    summary, conv, curves = study
    assert len(summary) == 2 * 6 and set(summary.gait) == {"y_gait", "x_gait"}
    base = summary[summary.model.isin(["exact", "penalty nu=10000"])]
    assert (base.shift_from_baseline == 0).all()
    # tighter tolerances move the exact model's end by integrator error only (1e-6 m: LSODA at 1e-10)
    tight = summary[summary.model == "exact, tolerances /10"]
    assert (tight.shift_from_baseline < 1e-6).all()
    assert set(conv.nu) == {1e2, 1e4} and len(conv) == 4
    assert "t" in curves.columns


def test_exact_roller_racer_has_no_net_motion_for_the_y_gait(study):
    """Single-input roller racer: zero geometric phase over a cyclic input (Sec. 4.6)."""
    ex = study[0].set_index(["gait", "model"]).loc[("y_gait", "exact")]
    assert abs(ex.x_end) < 1e-6 and abs(ex.y_end) < 1e-6


@pytest.mark.parametrize("kind", ["logistic", "quintic"])
@pytest.mark.parametrize("gait_name", ["y_gait", "x_gait"])
def test_exact_ends_are_the_ends_of_the_sampled_run(der2, generated2, kind, gait_name):
    """exact_ends integrates as simulate_exact does: its two rows are the sampled run's first and last rows.

    The study reads only the end rows of its variants; both roller models (symbolic and
    generated) must give the same numbers, bit for bit, as the sampled run.
    """
    import numpy as np

    from paperrepro.config import check_config
    from paperrepro.dynamics.roller import EXACT, exact_ends, exact_roller, simulate_exact
    from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot

    cfg = check_config(TINY | {"sigmoid": kind})
    gait, robot = {"y_gait": (y_gait_from, y_gait_robot), "x_gait": (x_gait_from, x_gait_robot)}[gait_name]
    for der in (der2, generated2):
        model = exact_roller(der)
        for integrator in (EXACT, EXACT.tightened()):
            full = simulate_exact(model, gait(cfg), robot(cfg, mu=0.0), dt=cfg["dt"], integrator=integrator)
            ends = exact_ends(model, gait(cfg), robot(cfg, mu=0.0), dt=cfg["dt"], integrator=integrator)
            assert list(ends.t) == [full.t.iloc[0], full.t.iloc[-1]]
            np.testing.assert_array_equal(ends.to_numpy(), full.iloc[[0, -1]][ends.columns].to_numpy())
