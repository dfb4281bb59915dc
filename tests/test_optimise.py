"""Gait optimisation: the optimum, re-simulated independently, meets its constraints and beats the paper's gait."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.studies.optimise import (
    TOL_REST,
    TOL_THETA,
    TOL_Y,
    Design,
    comparison_table,
    design_robot,
    evaluate,
    optimise_x_gait,
    paper_design,
    resimulate,
    result_table,
)


def test_fast_evaluation_agrees_with_reference_simulation(model2, paper_cfg):
    """The optimiser's final-state-only integration vs the dense reference simulation: 1e-6 in the net motion."""
    x = Design(0.8, 7.0, 3.0, 6.0, 0.5, 0.9)
    e = evaluate(model2, x, paper_cfg)
    df = resimulate(model2, x, paper_cfg)
    for q in ("x", "y", "theta", "dissipated"):
        assert_allclose(e[q], df[q].iloc[-1], atol=1e-6)


def test_snapped_design_is_a_whole_number_of_samples():
    x = Design(1.0, 5.0, 1.2345, 7.891, 1.0, 1.0)
    y = x.snapped(0.01)
    assert abs(y.duration / 0.01 - round(y.duration / 0.01)) < 1e-9
    assert abs(y.locked - x.locked) <= 0.01 / 16 + 1e-12


def test_unknown_objective_is_an_error(model2, paper_cfg):
    with pytest.raises(ValueError, match="objective must be one of"):
        optimise_x_gait(model2, paper_cfg, "distance")


@pytest.fixture(scope="module")
def time_optimum(der2, paper_cfg):
    """The optimum per unit time, on the model the pipeline optimises with (specialised to the
    links, pads free: 3x faster than the generic model); checked below on the generic one."""
    from paperrepro.model.numeric import compile_model

    model = compile_model(der2, design_robot(paper_design(paper_cfg), paper_cfg), free=("d1", "d2"))
    return optimise_x_gait(model, paper_cfg, "time")


def test_time_optimum_resimulated_meets_constraints_and_beats_paper(model2, paper_cfg, time_optimum):
    res = time_optimum
    assert res["feasible"], res["message"]
    df = resimulate(model2, res["design"], paper_cfg)  # independent integrator, dense output
    last = df.iloc[-1]
    assert abs(last.y) <= TOL_Y
    assert abs(last.theta) <= TOL_THETA
    assert np.sqrt(last.dx**2 + last.dy**2 + (paper_cfg["half_length"] * last.dtheta) ** 2) <= TOL_REST
    paper = resimulate(model2, paper_design(paper_cfg), paper_cfg)
    assert last.x / last.t < paper.x.iloc[-1] / paper.t.iloc[-1]  # further along -x per second
    # the design respects every bound and the logistic edge condition
    d = res["design"]
    assert 0.2 <= d.B <= 1.5 and 2 <= d.s <= 20 and 1 <= d.active <= 10 and 2 - 1e-9 <= d.locked <= 30
    assert abs(d.d1) <= paper_cfg["half_length"] and abs(d.d2) <= paper_cfg["half_length"]
    assert d.s * d.active / 2 >= 10 * (1 - 1e-9)


def test_comparison_table_improvement_is_relative_to_the_paper(model2, paper_cfg, time_optimum):
    row = result_table(time_optimum, "time").iloc[-1]
    sim = resimulate(model2, time_optimum["design"], paper_cfg)
    paper = resimulate(model2, paper_design(paper_cfg), paper_cfg)
    comp = comparison_table(paper, {"time": (row, sim)}, paper_cfg)
    assert_allclose(comp.time_improvement.iloc[0], 1.0)
    assert_allclose(comp.time_improvement.iloc[1], comp.per_time.iloc[1] / comp.per_time.iloc[0])
    for _, r in comp.iterrows():
        expected = abs(r.y) <= TOL_Y and abs(r.theta) <= TOL_THETA and r.end_speed <= TOL_REST
        assert r.meets_constraints == expected


def test_optimise_from_files_passes_the_iteration_budget(tmp_path, der2, paper_cfg, monkeypatch):
    """Config optimise_maxiter reaches SLSQP through optimise_from_files (default 40)."""
    from paperrepro.model.derivation import save_derivation
    from paperrepro.studies import optimise

    seen = []

    def fake(model, cfg, objective, maxiter=None):
        seen.append(maxiter)
        raise RuntimeError("stop after the call")

    save_derivation(der2, tmp_path / "upm.pkl")
    monkeypatch.setattr(optimise, "optimise_x_gait", fake)
    for kw in ({"maxiter": 3}, {}):
        with pytest.raises(RuntimeError, match="stop after the call"):
            optimise.optimise_from_files(tmp_path / "upm.pkl", paper_cfg, "time", **kw)
    assert seen == [3, 40]
