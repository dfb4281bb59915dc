"""Claims: the catalogue, every check failing on a perturbed run, the causes and the headline counts.

The base evidence is the paper's run computed here (y- and x-gait integrated in-process, the
symbolic Table 1) with small constructed study tables.  Each claim is then judged on a perturbed
copy built to flip it (a check that cannot fail is a defect): the perturbation is physical where
one is cheap (pads swapped, 30 s locking, a friction coefficient, a time shift of the shape) and
otherwise a constructed input (a scaled trajectory, a study table with one row changed).
"""

import inspect
import math

import numpy as np
import pandas as pd
import pytest
import sympy as sp

from paperrepro.catalogue import claims as cat
from paperrepro.studies import claims as cl
from paperrepro.studies.symmetry import parity, prop1_residuals, symmetry_table, symmetry_with_residuals


def test_parity():
    phi = sp.Symbol("phi1", real=True)
    assert parity(sp.cos(phi) * sp.sin(phi) ** 2, phi) == 1
    assert parity(sp.sin(phi) / (2 + sp.cos(2 * phi)), phi) == -1
    assert parity(sp.sin(phi) + sp.cos(phi), phi) is None


# --- the catalogue ---------------------------------------------------------------------------------


def test_every_catalogued_claim_has_one_check_and_valid_metadata():
    ids = [c.claim_id for c in cat.CLAIMS]
    assert len(ids) == len(set(ids))
    assert set(cat.CHECKS) == set(ids)
    for c in cat.CLAIMS:
        assert c.kind in {"paper", "finding"} and c.measure in {"numeric", "qualitative"}
        assert c.rule in cat.TOLERANCE_RULES
        assert set(c.reads) <= {"derivation", *cat.CLAIM_EXPERIMENTS, *cat.CLAIM_TABLES}


def test_design_ids_are_kept():
    design = (
        "prop1_x_even prop1_y_odd prop1_theta_odd table1_unique_choice pads_y_gait pads_x_gait y_gait_net_y "
        "y_gait_net_x_theta drift_time_constants locked_duration x_gait_net_x x_gait_net_y x_gait_net_theta "
        "roller_y_gait_no_motion roller_x_gait_larger"
    ).split()
    assert set(design) <= {c.claim_id for c in cat.CLAIMS}


def test_check_decorator_refuses_unknown_and_duplicate_claims():
    with pytest.raises(KeyError, match="not in the catalogue"):
        cat.check("no_such_claim")
    with pytest.raises(ValueError, match="already has a check"):
        cat.check("y_gait_net_y")(lambda ev: None)


def test_printed_tolerance_is_half_a_unit_of_the_last_digit():
    assert cat.printed_tolerance("0.372") == pytest.approx(5e-4)
    assert cat.printed_tolerance("-0.452") == pytest.approx(5e-4)
    assert cat.printed_tolerance("2.0") == pytest.approx(0.05)
    assert cat.printed_tolerance("10") == pytest.approx(0.5)
    with pytest.raises(ValueError, match="printed number"):
        cat.rule_tolerance("printed")


def test_functions_are_short():
    for mod in (cl, cat):
        for name, fn in inspect.getmembers(mod, inspect.isfunction):
            if fn.__module__ == mod.__name__:
                assert len(inspect.getsource(fn).splitlines()) < 80, name


# --- base evidence: the paper's run ------------------------------------------------------------------


def _sim(model, gait, robot):
    from paperrepro.dynamics.simulation import Integrator, simulate

    return simulate(model, gait, robot, integrator=Integrator(rtol=1e-10, atol=1e-12))


@pytest.fixture(scope="module")
def sims(model2, paper_cfg):
    from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot

    y = _sim(model2, y_gait_from(paper_cfg), y_gait_robot(paper_cfg))
    x = _sim(model2, x_gait_from(paper_cfg), x_gait_robot(paper_cfg))
    return {"y_gait": y, "x_gait": x}


@pytest.fixture(scope="module")
def long_rest(model2, paper_cfg):
    """The paper's gaits with 30 s locked sections (kappa = 35 s)."""
    from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot

    cfg = paper_cfg | {"kappa": 35.0, "x_period": 70.0}
    return cfg, _sim(model2, y_gait_from(cfg), y_gait_robot(cfg)), _sim(model2, x_gait_from(cfg), x_gait_robot(cfg))


@pytest.fixture(scope="module")
def pads_swapped(model2, paper_cfg):
    """The y-gait on the x-gait's pads d1 = d2 = d."""
    from paperrepro.setup import x_gait_robot, y_gait_from

    return _sim(model2, y_gait_from(paper_cfg), x_gait_robot(paper_cfg))


@pytest.fixture(scope="module")
def sym(der2, sims):
    y = sims["y_gait"]
    return symmetry_with_residuals(symmetry_table(der2), prop1_residuals(y, y.assign(y=-y.y, theta=-y.theta)))


def _engine_table(sims, offsets=None) -> pd.DataFrame:
    """A constructed engine check: 'MuJoCo' = our run + an offset on x, y, theta shrinking 16x per halved step."""
    from paperrepro.studies.engine_check import engine_check

    offsets = offsets or {}
    runs = {}
    for gait, df in sims.items():
        coarse, fine = offsets.get(gait, (16e-9, 1e-9))
        runs[gait] = {
            h: df.assign(x=df.x + e, y=df.y + e, theta=df.theta + e) for h, e in ((1e-2, coarse), (5e-3, fine))
        }
    return engine_check(sims, runs)


def _engine_perturbed(base, **offsets):
    sims = {g: base.sims[g] for g in ("y_gait", "x_gait")}
    return _ev(base, tables={"engine_check": _engine_table(sims, offsets)})


def _tables(sym, sims=None) -> dict:
    sens = [
        ("locked_duration", v, q, r)
        for v, r in ((5.0, 4e-2), (10.0, 6.6e-3), (30.0, 3.7e-6))
        for q in ("x_gait_net_y", "x_gait_net_theta")
    ]
    sens += [("s", s, "y_gait_net_y", y) for s, y in ((4.0, 0.356), (5.0, 0.380), (10.0, 0.439))]
    sens += [("s", s, "x_gait_net_x", x) for s, x in ((4.0, -0.413), (5.0, -0.430), (10.0, -0.457))]
    return {
        "symmetry": sym,
        "sensitivity": pd.DataFrame(sens, columns=["factor", "value", "quantity", "result"]),
        "erratum": pd.DataFrame(
            [{"location": loc, "term": "t", "agrees": True, "note": ""} for loc in cl._ERRATUM_LOCATIONS.values()]
            + [{"location": "Eq. 26", "term": "Gamma_d", "agrees": False, "note": "agrees after mu and nu swapped"}]
        ),
        "three_link_summary": pd.DataFrame({"quantity": ["a", "b"], "holds": [True, True]}),
        **({"engine_check": _engine_table(sims)} if sims else {}),
        "roller_summary": pd.DataFrame(
            {
                "gait": ["x_gait"] * 2,
                "model": ["exact", "exact, s +1%"],
                "end_speed": [15.0, 15.0],
                "at_rest": [False, False],
                "shift_from_baseline": [0.0, 279.0],
            }
        ),
    }


def _roller(y, x) -> dict:
    """Constructed roller runs: no net motion for the y-gait, ten times the x-gait, stopped, models agreeing."""
    still = y.assign(x=0.0 * y.x, y=1e-4 * y.y)
    far = x.assign(x=10 * x.x, y=10 * x.y, dx=0.0 * x.dx, dy=0.0 * x.dy)
    return {
        "roller_y_gait": still,
        "roller_exact_y_gait": y.assign(x=0.0, y=0.0),
        "roller_x_gait": far,
        "roller_exact_x_gait": far,
    }


@pytest.fixture(scope="module")
def base(der2, model2, paper_cfg, sims, sym):
    s = dict(sims) | {"y_gait_cycles": sims["y_gait"], "x_gait_cycles": sims["x_gait"]}
    s |= _roller(sims["y_gait"], sims["x_gait"])
    return cl.Evidence(der2, paper_cfg, s, _tables(sym, sims), model=model2)


def _ev(base, cfg=None, **sims):
    tables = sims.pop("tables", {})
    return cl.Evidence(base.der, cfg or base.cfg, base.sims | sims, base.tables | tables, model=base.model)


def _status(ev, claim_id) -> bool:
    return bool(cat.CHECKS[claim_id](ev).holds)


@pytest.fixture(scope="module")
def base_status(base):
    return {c.claim_id: _status(base, c.claim_id) for c in cat.CLAIMS}


# --- every check flips on a perturbed run ----------------------------------------------------------------


def _symmetry_broken(base):
    sym = base.tables["symmetry"].copy()
    sym.loc[sym.kind == "numeric", "residual"] += 1e-3
    return _ev(base, tables={"symmetry": sym})


def _two_valid_choices(base):
    sym = base.tables["symmetry"].copy()
    sym.loc[(sym.kind == "symbolic") & (sym.pads == "general") & (sym.choice == "(-1, -1, -1)"), "choice_valid"] = True
    return _ev(base, tables={"symmetry": sym})


def _flip_phi(base):
    """The y-gait's shape mirrored in time (phi -> B - phi): folded first, straight second."""
    y = base.sims["y_gait"]
    return _ev(base, y_gait=y.assign(phi=base.cfg["phi_to"] - y.phi))


def _second_half_doubled(base):
    y, k = base.sims["y_gait"].copy(), base.cfg["kappa"]
    yk = float(y.y[np.argmin(np.abs(y.t - k))])
    return _ev(base, y_gait=y.assign(y=np.where(y.t < k, y.y, yk + 2 * (y.y - yk))))


def _scaled(base, name, col, target):
    df = base.sims[name]
    net = df[col].iloc[-1] - df[col].iloc[0]
    return _ev(base, **{name: df.assign(**{col: df[col] * abs(target / net)})})


def _long_rest(base, long_rest):
    cfg, y, x = long_rest
    return _ev(base, cfg, y_gait=y, x_gait=x, x_gait_cycles=x)


def _erratum_inverted(base):
    err = base.tables["erratum"]
    return _ev(base, tables={"erratum": err.assign(agrees=~err.agrees.astype(bool), note="no single candidate")})


PERTURB = {
    "input_interfaces_smooth": lambda b: _ev(b, b.cfg | {"sigmoid": "quintic"}),
    "gait_cyclic": lambda b: _ev(b, y_gait=b.sims["y_gait"].assign(phi=lambda d: d.phi + 1e-3 * d.t)),
    **{cid: _erratum_inverted for cid in cl._ERRATUM_LOCATIONS},
    "printed_terms_eq26": lambda b: _ev(b, tables={"erratum": b.tables["erratum"].assign(agrees=True)}),
    "prop1_x_even": _symmetry_broken,
    "prop1_y_odd": _symmetry_broken,
    "prop1_theta_odd": _symmetry_broken,
    "table1_unique_choice": _two_valid_choices,
    "y_gait_net_x_theta": lambda b, p: _ev(b, y_gait=p),
    "fig7_y_cycles": lambda b, p: _ev(b, y_gait_cycles=p),
    "gamma_d_positive": lambda b: _ev(b, b.cfg | {"nu": -0.1}),
    "locked_exponential_decay": lambda b: _ev(
        b, y_gait=b.sims["y_gait"].assign(dy=lambda d: d.dy * np.exp(0.01 * d.t))
    ),
    "fig4_example": "example d/L = +1/3",
    "printed_fig4_example": "example d/L = +1",
    "push_one_signed_dL1": lambda b: _ev(b, b.cfg | {"pad": -0.25}),
    "y_gait_time_constant": lambda b: _ev(b, b.cfg | {"mu": 0.5, "nu": 0.5}),
    "printed_y_gait_time_constant": lambda b: _ev(b, b.cfg | {"mu": 1.0, "nu": 1.0}),
    "y_gait_locked_sufficient": lambda b: _ev(b, b.cfg | {"kappa": 12.0}),
    "y_gait_push_sign": lambda b: _ev(b, y_gait=b.sims["y_gait"].assign(phi=lambda d: 2 * d.phi)),
    "y_gait_net_y": lambda b: _scaled(b, "y_gait", "y", 0.372),
    "y_gait_first_half_larger": _second_half_doubled,
    "y_gait_drift_higher_second": _flip_phi,
    "printed_drift_higher_second": _flip_phi,
    "y_gait_rest_after_locked": lambda b: _ev(b, y_gait=b.sims["y_gait"].assign(dy=lambda d: d.dy + 0.01)),
    "x_gait_structure": lambda b: _ev(
        b, x_gait=b.sims["x_gait"].assign(phi=lambda d: np.where(d.t > 60, 0.5, 1) * d.phi)
    ),
    "x_gait_translated_at_60": lambda b: _ev(b, x_gait=b.sims["x_gait"].assign(y=0.0)),
    "x_gait_net_x": lambda b: _scaled(b, "x_gait", "x", -0.452),
    "roller_y_gait_no_motion": lambda b: _ev(b, roller_y_gait=b.sims["y_gait"]),
    "roller_x_gait_larger": lambda b: _ev(b, roller_x_gait=b.sims["x_gait"].assign(x=lambda d: 0.5 * d.x, y=0.0)),
    "three_link_verified": lambda b: _ev(
        b, tables={"three_link_summary": pd.DataFrame({"quantity": ["a", "b"], "holds": [True, False]})}
    ),
    "roller_exact_y_gait_no_motion": lambda b: _ev(b, roller_exact_y_gait=b.sims["y_gait"]),
    # the engine claims: MuJoCo's fine run moved 1e-5 (10x the tolerance), or its difference growing with the step
    "engine_agrees_y_gait": lambda b: _engine_perturbed(b, y_gait=(16e-9, 1e-5)),
    "engine_agrees_x_gait": lambda b: _engine_perturbed(b, x_gait=(16e-9, 1e-5)),
    "webots_identical_motion": lambda b: _engine_perturbed(b, x_gait=(16e-9, 1e-5)),
    "engine_converges": lambda b: _engine_perturbed(b, y_gait=(1e-9, 1e-8)),
    "roller_penalty_is_roller_racer_x": lambda b: _ev(b, roller_x_gait=b.sims["x_gait"]),
    "roller_x_gait_at_rest": lambda b: _ev(b, roller_exact_x_gait=b.sims["x_gait"].assign(dx=1.0)),
}
LONG_REST = (
    "locked_duration x_gait_theta_restored_60 x_gait_identity_x x_gait_identity_y x_gait_identity_theta x_gait_net_y "
    "x_gait_net_theta fig11_x_cycles"
).split()
DRIFT = "drift_time_constants drift_average_x drift_average_y drift_average_theta".split()
PATCHED = {
    "terms_shape_only": ("_coefficient_symbols", lambda der: {"theta", "phi1"}),
    "pads_y_gait": ("pad_solutions", lambda der, terms: [{sp.Symbol("d1"): sp.Symbol("d2")}]),
    "x_conditions_unsatisfiable": ("pad_solutions", lambda der, terms: [{sp.Symbol("d1"): 0}]),
    "printed_y_gait_net_y": ("y_equation_net", lambda g, gd, gp: 0.372),
    "printed_drift_averages": ("printed_drift_averages", lambda p: {"x": 3.91, "y": 0.75, "theta": 0.75}),
}


def test_every_claim_has_a_perturbation():
    covered = set(PERTURB) | set(LONG_REST) | set(DRIFT) | set(PATCHED) | {"pads_x_gait"}
    assert covered == {c.claim_id for c in cat.CLAIMS}


@pytest.mark.parametrize("claim_id", sorted(PERTURB))
def test_perturbed_run_flips_the_check(claim_id, base, base_status, pads_swapped, monkeypatch):
    how = PERTURB[claim_id]
    if isinstance(how, str):  # the worked example of Fig. 4 moved to another d/L
        dL = {"example d/L = +1/3": 1.0 / 3.0, "example d/L = +1": 1.0}[how]
        monkeypatch.setitem(cl.PAPER, "fig4_example", {"dL": dL, "ratio": 0.5})
        ev = base
    else:
        ev = how(base, pads_swapped) if how.__code__.co_argcount == 2 else how(base)
    assert _status(ev, claim_id) != base_status[claim_id]


@pytest.mark.parametrize("claim_id", LONG_REST)
def test_thirty_seconds_of_locking_pass_the_x_residual_rows(claim_id, base, base_status, long_rest):
    assert base_status[claim_id] is False
    assert _status(_long_rest(base, long_rest), claim_id) is True


def test_pads_swapped_flip_the_y_gait_claims(base, pads_swapped):
    ev = _ev(base, y_gait=pads_swapped, y_gait_cycles=pads_swapped)
    assert not _status(ev, "y_gait_net_x_theta") and not _status(ev, "fig7_y_cycles")
    assert _status(base, "y_gait_net_x_theta") and _status(base, "fig7_y_cycles")


@pytest.mark.parametrize("claim_id", DRIFT)
def test_drift_rows_follow_the_averages(claim_id, base, base_status):
    ev = _ev(base)
    ev.drift_avg = {"x": -3.91, "y": -0.75, "theta": -0.75}  # the paper's labels
    assert _status(ev, claim_id) is True
    ev.drift_avg = {"x": -0.75, "y": -3.91, "theta": -0.75}
    assert _status(ev, claim_id) is (claim_id == "drift_average_theta")


@pytest.mark.parametrize("claim_id", sorted(PATCHED))
def test_symbolic_checks_fail_when_the_solver_says_otherwise(claim_id, base, base_status, monkeypatch):
    name, fake = PATCHED[claim_id]
    monkeypatch.setattr(cl, name, fake)
    assert _status(base, claim_id) != base_status[claim_id]


def test_pads_x_gait_fails_for_a_push_odd_in_the_pads(base, monkeypatch):
    orig = cl._robot
    assert _status(base, "pads_x_gait")
    monkeypatch.setattr(cl, "_robot", lambda p, d1, d2: orig(p, d1, -d2))
    assert not _status(base, "pads_x_gait")


# --- causes ---------------------------------------------------------------------------------------------------


def test_causes_explain_every_paper_failure(base):
    claims, causes = cl.claims_table(base)
    failed = claims[(claims.status == "not_reproduced") & (claims.kind == "paper")]
    assert (failed.cause != "").all()
    assert set(failed.cause) <= set(causes.cause_id)
    for r in causes.itertuples():
        assert set(r.claims.split("; ")) == set(claims.claim_id[claims.cause == r.cause_id])
    assert (claims.cause[claims.status == "reproduced"] == "").all()


def test_locking_cause_needs_the_long_rest_limit(base):
    assert cl._locking_too_short(base)["cause_id"] == "locking_too_short"
    sens = base.tables["sensitivity"].copy()
    sens.loc[sens.value == 30.0, "result"] = 1e-3  # residual that does not vanish with rest
    assert cl._locking_too_short(_ev(base, tables={"sensitivity": sens})) is None


def test_slope_cause_absent_when_one_slope_matches_both(base):
    assert "no single slope" in cl._slope_unmatched(base)["description"]
    sens = base.tables["sensitivity"].copy()
    sens.loc[(sens.quantity == "x_gait_net_x") & (sens.value == 5.0), "result"] = -0.452
    sens.loc[(sens.quantity == "y_gait_net_y") & (sens.value == 5.0), "result"] = 0.372
    assert cl._slope_unmatched(_ev(base, tables={"sensitivity": sens})) is None


def test_label_swap_found_by_sorted_values(base):
    assert "theta" in cl._labels_swapped(base)["description"]
    ev = _ev(base)
    ev.drift_avg = {"x": -3.91, "y": -0.75, "theta": -0.75}
    assert cl._labels_swapped(ev) is None
    ev.drift_avg = {"x": -1.0, "y": -0.75, "theta": -3.91}  # not a permutation either
    assert cl._labels_swapped(ev) is None


def test_swap_and_roller_causes_follow_their_tables(base):
    assert cl._printed_swap(base) and cl._roller_keeps_energy(base)
    agree = base.tables["erratum"].assign(agrees=True)
    assert cl._printed_swap(_ev(base, tables={"erratum": agree})) is None
    rest = base.tables["roller_summary"].assign(at_rest=True)
    assert cl._roller_keeps_energy(_ev(base, tables={"roller_summary": rest})) is None


# --- headline, parameter dependence, files ------------------------------------------------------------------------


def test_headline_counts_paper_claims_only():
    claims = pd.DataFrame(
        {
            "claim_id": list("abcdef"),
            "kind": ["paper"] * 4 + ["finding"] * 2,
            "measure": ["numeric", "numeric", "qualitative", "qualitative", "numeric", "numeric"],
            "status": ["reproduced", "not_reproduced", "not_reproduced", "reproduced", "not_reproduced", "reproduced"],
            "cause": ["", "c1", "c1", "", "c2", ""],
        }
    )
    causes = pd.DataFrame(
        {"cause_id": ["c1", "c2"], "description": ["one", "two"], "evidence": ["", ""], "claims": ["b; c", "e"]}
    )
    h = cl.headline(claims, causes)
    assert h["paper_total"] == 4 and h["paper_not_reproduced"] == 2
    assert h["paper"]["numeric"] == {"reproduced": 1, "not_reproduced": 1}
    assert list(h["causes"]) == ["c1"] and h["unexplained"] == 0
    assert h["findings"] == {"not_reproduced": 1, "reproduced": 1}
    assert "2 not reproduced, from 1 causes: c1" in h["text"]


def test_changed_parameters_make_dependent_claims_qualitative(base):
    claims, _ = cl.claims_table(base, {"mu": (0.3, 0.5)})
    c = claims.set_index("claim_id")
    assert c.loc["y_gait_net_y", "status"] == "qualitative" and c.loc["y_gait_net_y", "cause"] == ""
    assert "paper value assumes the paper's parameters" in c.loc["y_gait_net_y", "interpretation"]
    assert c.loc["prop1_x_even", "status"] == "reproduced"  # holds for any parameters


def test_claims_from_files_writes_both_tables_and_skips_missing_inputs(tmp_path, der2, base):
    from paperrepro.model.derivation import save_derivation

    save_derivation(der2, tmp_path / "upm.pkl")
    paths = {"derivation": tmp_path / "upm.pkl"}
    for name in ("y_gait", "x_gait"):
        base.sims[name].to_csv(tmp_path / f"{name}.csv", index=False)
        paths[name] = tmp_path / f"{name}.csv"
    out = cl.claims_from_files(paths, cl.claim_params(base.cfg))
    assert set(out) == {"claims", "causes"}
    assert list(out["claims"].columns) == cl.CLAIM_COLUMNS and list(out["causes"].columns) == cl.CAUSE_COLUMNS
    ids = set(out["claims"].claim_id)
    assert "y_gait_net_y" in ids and "prop1_x_even" not in ids and "roller_x_gait_larger" not in ids
    assert math.isfinite(float(out["claims"].set_index("claim_id").loc["x_gait_net_x", "reproduced_value"]))


def test_erratum_and_reading_causes(base):
    assert cl._printed_garbled(base) is None  # only swap-explained rows
    assert "no single correction" in cl._printed_garbled(_erratum_inverted(base))["description"]
    assert "C^2" in cl._eq17_reading(base)["description"]
    assert cl._eq17_reading(_ev(base, base.cfg | {"sigmoid": "quintic"})) is None


def test_a_truncated_simulation_stops_the_claims_with_the_rebuild_command(tmp_path):
    """Issue 16: a damaged intermediate is refused when read, never judged (no nan in claims.csv)."""
    from paperrepro.io import DamagedFile, write_csv

    t = np.linspace(0.0, 1.0, 101)
    path = tmp_path / "results" / "r" / "simulate" / "y_gait.csv"
    write_csv(pd.DataFrame({"t": t, "x": t, "y": t, "theta": t, "phi": t}), path)
    path.write_text("".join(path.read_text().splitlines(keepends=True)[:50]))
    with pytest.raises(DamagedFile, match="y_gait.csv.*snakemake"):
        cl.claims_from_files({"y_gait": str(path)}, {"cfg": {}})
