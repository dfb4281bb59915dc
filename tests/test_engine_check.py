"""Engine-check table and claims."""

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from paperrepro.studies.engine_check import COLUMNS, QUANTITIES, cases_from, engine_check, engine_claims, mujoco_runs


def table(t, **vals):
    return pd.DataFrame({"t": t, **{q: vals.get(q, np.zeros_like(t)) for q in QUANTITIES}})


def synthetic(order=4.0, scale=1e-2, steps=(2e-3, 1e-3), gaits=("y_gait", "x_gait")):
    """Our tables and 'MuJoCo' tables whose error is scale * h^order (per quantity, different signs)."""
    t = np.linspace(0.0, 1.0, 11)
    ours, runs = {}, {}
    for k, gait in enumerate(gaits):
        base = {q: np.sin(t + j + k) for j, q in enumerate(QUANTITIES)}
        ours[gait] = table(t, **base)
        runs[gait] = {}
        for h in steps:
            err = {q: (-1) ** j * scale * (j + 1) * h**order for j, q in enumerate(QUANTITIES)}
            runs[gait][h] = table(t, **{q: base[q] + err[q] for q in QUANTITIES})
            runs[gait][h].attrs["runtime_s"] = 1.0 / h
    return ours, runs


def test_table_has_the_documented_columns_and_recovers_a_known_order():
    ours, runs = synthetic(order=4.0, scale=1e3)  # differences 1.6e-8 .. 8e-8 on values of order 1
    tab = engine_check(ours, runs, floor=0.0)
    assert list(tab.columns) == COLUMNS
    assert len(tab) == 2 * len(QUANTITIES)
    assert_allclose(tab.order, 4.0, rtol=1e-6)  # errors are exactly scale * h^4: round-off ~1e-16/1e-9
    assert_allclose(tab.diff_coarse, tab.mujoco_coarse - tab.ours)
    assert (tab.h_coarse > tab.h_fine).all()
    assert_allclose(tab.runtime_fine_s, 1e3)


def test_no_order_below_the_floor_and_comparison_time_is_selectable():
    ours, runs = synthetic(order=4.0, scale=1e-4)  # fine-step differences ~1e-16 .. 5e-16
    tab = engine_check(ours, runs, times={"y_gait": 0.5}, floor=1e-10)
    assert tab.order.isna().all()
    assert set(tab[tab.gait == "y_gait"].t) == {0.5}
    with pytest.raises(ValueError, match="no sample at t = 0.55 s"):
        engine_check(ours, runs, times={"y_gait": 0.55})


def test_needs_exactly_two_steps():
    ours, runs = synthetic(steps=(4e-3, 2e-3, 1e-3))
    with pytest.raises(ValueError, match="exactly two steps"):
        engine_check(ours, runs)


def test_claims_follow_the_tolerance_and_the_convergence():
    ours, runs = synthetic(order=4.0, scale=1e3)  # fine-step difference 5e3 * 1e-12 = 5e-9
    claims = {c["claim_id"]: c for c in engine_claims(engine_check(ours, runs, floor=0.0), tolerance=1e-6)}
    assert set(claims) == {"engine_agrees_y_gait", "engine_agrees_x_gait", "engine_converges"}
    assert all(set(c) == {"claim_id", "description", "value", "tolerance", "status"} for c in claims.values())
    assert claims["engine_agrees_x_gait"]["status"] == "reproduced"
    assert_allclose(claims["engine_agrees_x_gait"]["value"], 3e3 * 1e-12)  # largest of x, y, theta: theta's 3x
    assert claims["engine_converges"]["status"] == "reproduced"
    strict = engine_claims(engine_check(ours, runs, floor=0.0), tolerance=1e-9)
    assert {c["status"] for c in strict if c["claim_id"].startswith("engine_agrees")} == {"not_reproduced"}
    ours, runs = synthetic(order=-1.0, scale=1e-9)  # the difference grows as the step shrinks
    diverging = {c["claim_id"]: c for c in engine_claims(engine_check(ours, runs, floor=0.0))}
    assert diverging["engine_converges"]["status"] == "not_reproduced"


def test_real_runs_give_rk4_order():
    """Real MuJoCo runs of a tiny y-gait at two steps against a reference at a 2.5x finer step: order ~4.

    (Agreement with our integration of Eq. 16 is tested in test_mujoco_engine.py; here the reference is
    MuJoCo itself so the test needs no derivation.)
    """
    from paperrepro.dynamics import gaits
    from paperrepro.model.robot import Robot

    robot, gait = Robot.two_link(), gaits.y_gait(b=1.0, kappa=2.0, s=12.0, duration=4.0)
    runs = mujoco_runs({"y_gait": (robot, gait)}, steps=(5e-3, 2.5e-3, 1e-3))
    ref = {"y_gait": runs["y_gait"].pop(1e-3)}
    tab = engine_check(ref, runs, floor=1e-12).set_index("quantity")
    assert abs(tab.loc["y", "ours"]) > 1e-2  # the gait moves the robot along y
    assert abs(tab.loc["y", "diff_fine"]) < abs(tab.loc["y", "diff_coarse"])
    assert 3.0 < tab.loc["y", "order"] < 5.0  # RK4; the reference's own error (1/39 of the fine) shifts it slightly
    claims = {c["claim_id"]: c for c in engine_claims(engine_check(ref, runs))}
    assert claims["engine_agrees_y_gait"]["status"] == "reproduced"


def test_cases_come_from_the_config(paper_cfg):
    cases = cases_from(paper_cfg)
    assert set(cases) == {"y_gait", "x_gait"}
    d = paper_cfg["pad"]
    assert cases["y_gait"][0].d == (-d, d)  # Eq. 25
    assert cases["x_gait"][0].d == (d, d)  # Eq. 29
    assert cases["x_gait"][1].duration == 4 * paper_cfg["x_period"]


def test_check_engine_reads_the_fine_run_and_runs_the_coarse_one_at_twice_the_step(der2, paper_cfg):
    """The pipeline's check on a 4 s y-gait: coarse at 2 mujoco_step run here, fine taken as given (not rerun)."""
    from paperrepro.dynamics.mujoco_engine import EngineSettings, simulate_mujoco
    from paperrepro.studies.engine_check import check_engine

    cfg = paper_cfg | {"active_end": 1.0, "kappa": 2.0, "slope": 12.0, "mujoco_step": 2.5e-3}
    robot, gait = cases_from(cfg)["y_gait"]
    fine = simulate_mujoco(robot, gait, dt=cfg["dt"], settings=EngineSettings(h=2.5e-3))
    tab = check_engine(der2, cfg, {"y_gait": fine}).set_index("quantity")
    assert set(tab.gait) == {"y_gait"} and (tab.h_coarse == 5e-3).all() and (tab.h_fine == 2.5e-3).all()
    assert_allclose(tab.loc["y", "mujoco_fine"], fine.y.iloc[-1], rtol=0, atol=0)  # the given table, as is
    assert abs(tab.loc["y", "diff_fine"]) < abs(tab.loc["y", "diff_coarse"]) < 1e-6  # RK4 at 5e-3 s: ~1e-8 m
    shifted = check_engine(der2, cfg, {"y_gait": fine.assign(y=fine.y + 1e-3)}).set_index("quantity")
    assert_allclose(shifted.loc["y", "diff_fine"], tab.loc["y", "diff_fine"] + 1e-3, rtol=1e-9)
