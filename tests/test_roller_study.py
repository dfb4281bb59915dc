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
