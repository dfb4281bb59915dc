"""Claims checks of every section module: the catalogue's metadata, and every check flipping on a perturbed run."""

import functools
import inspect

import numpy as np
import pandas as pd
import pytest
import sympy as sp

from paperrepro.catalogue import claims as cat
from paperrepro.studies import claims as cl
from paperrepro.studies.claims import findings, sec1_and_6, sec2_and_3, sec4_3
from paperrepro.studies.claims.sec2_and_3 import ERRATUM_LOCATIONS
from tests.claims_base import _engine_perturbed, _ev, _status, roller_convergence, theta_gait_summary

pytest_plugins = ("tests.claims_base",)  # the fixtures: base, base_status, long_rest, pads_swapped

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
    def no_such_claim(ev):
        return None

    def y_gait_net_y(ev):
        return None

    with pytest.raises(KeyError, match="not in the catalogue"):
        cat.check(no_such_claim)
    with pytest.raises(ValueError, match="already has a check"):
        cat.check(y_gait_net_y)
    assert "y_gait_net_y" in cat.CHECKS and cat.CHECKS["y_gait_net_y"] is not y_gait_net_y


def test_printed_tolerance_is_half_a_unit_of_the_last_digit():
    assert cat.printed_tolerance("0.372") == pytest.approx(5e-4)
    assert cat.printed_tolerance("-0.452") == pytest.approx(5e-4)
    assert cat.printed_tolerance("2.0") == pytest.approx(0.05)
    assert cat.printed_tolerance("10") == pytest.approx(0.5)
    with pytest.raises(ValueError, match="printed number"):
        cat.rule_tolerance("printed")


def test_functions_are_short():
    import paperrepro.studies.claims as pkg

    mods = [cat] + [getattr(pkg, m) for m in ("evidence", "judging", "at_rest", "causes", "distances", "claims_csv")]
    for mod in mods + [findings, sec2_and_3, sec4_3]:
        for name, fn in inspect.getmembers(mod, inspect.isfunction):
            if fn.__module__ == mod.__name__:
                assert len(inspect.getsource(fn).splitlines()) < 80, name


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


def _shifted_from(base, col: str, t0: float, by: float = 0.01):
    """The x-gait with ``col`` shifted by ``by`` from ``t0`` on (the states at rest from there move with it)."""
    x = base.sims["x_gait"]
    return _ev(base, x_gait=x.assign(**{col: x[col] + by * (x.t >= t0 - 1e-9)}))


def _not_turning(base):
    """A turning stroke that ends where it started in orientation (the paper's claim)."""
    ev = _ev(base)
    ev.turning_stroke = {"x": 0.0, "y": 1.0, "theta": 0.0, "t_rest": 0.0, "theta_end": 0.0}
    return ev


def _mass_changed(base, how):
    """The derivation with its mass matrix changed by ``how`` (a perturbed Eq. 13)."""
    import dataclasses

    der = dataclasses.replace(base.der, mass_matrix=how(base.der.mass_matrix.copy()))
    return cl.Evidence(der, base.cfg, base.sims, base.tables, model=base.model)


def _entry(m, i, j, value):
    m[i, j] = value
    return m


def _table1_changed(base, eq: str):
    ev = _ev(base)
    entries = dict(ev.paper["table1"][eq])
    c = entries["coefficient"]
    entries["coefficient"] = (*c[:2], -c[2], *c[3:])  # drift_theta's ratio flipped
    ev.paper["table1"] = ev.paper["table1"] | {eq: entries}
    return ev


def _erratum_inverted(base):
    err = base.tables["erratum"]
    return _ev(base, tables={"erratum": err.assign(agrees=~err.agrees.astype(bool), note="no single candidate")})


PERTURB = {
    "input_interfaces_smooth": lambda b: _ev(b, b.cfg | {"sigmoid": "quintic"}),
    "gait_cyclic": lambda b: _ev(b, y_gait=b.sims["y_gait"].assign(phi=lambda d: d.phi + 1e-3 * d.t)),
    **{cid: _erratum_inverted for cid in ERRATUM_LOCATIONS},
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
    "y_gait_time_constant": lambda b: _ev(b, b.cfg | {"mu": 0.4, "nu": 0.4}),  # 1/Gamma_d = 2.5 s > 2.0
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
    "x_gait_translated_at_60": lambda b: _ev(b, x_gait=b.sims["x_gait"].assign(y=0.0, dy=0.0, theta=0.0, dtheta=0.0)),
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
    # judged at rest: a position shifted from a section boundary on moves the state continued to rest
    "x_gait_theta_restored_60": lambda b: _shifted_from(b, "theta", 2 * b.cfg["x_period"]),
    "x_gait_identity_x": lambda b: _shifted_from(b, "x", 2 * b.cfg["x_period"]),
    "x_gait_net_theta": lambda b: _shifted_from(b, "theta", b.cfg["x_period"] * 4),
    "fig11_x_cycles": lambda b: _ev(b, x_gait_cycles=b.sims["x_gait"].assign(y=lambda d: d.y - 0.1 * d.x)),
    "orientation_fixed": _not_turning,
    # the independent engine ends the theta-gait 1 cm off its start: not a turn in place
    "theta_gait_turns": lambda b: _ev(b, tables={"theta_gait_summary": theta_gait_summary(mujoco_xy=(1e-2, 0.0))}),
    "two_directions": lambda b: _shifted_from(b, "y", 4 * b.cfg["x_period"], 0.1),
    "roller_driftless": lambda b: _ev(b, roller_exact_x_gait=b.sims["x_gait"]),
    "lemma1_mass_nonsingular": lambda b: _ev(b, b.cfg | {"inertia": -1.0}),
    "gait_mirrored": lambda b: _ev(b, y_gait=b.sims["y_gait"].assign(phi=lambda d: d.phi + 1e-3 * d.t)),
    "y_gait_structure": lambda b: _ev(b, b.cfg | {"kappa": 12.0}),
    "roller_zero_phase_shift": lambda b: _ev(b, roller_exact_y_gait=b.sims["y_gait"]),
    "matrices_symmetric": lambda b: _mass_changed(b, lambda m: _entry(m, 2, 3, m[2, 3] + sp.Symbol("phi1"))),
    "kinetic_energy_sec4_1": lambda b: _mass_changed(b, lambda m: _entry(m, 3, 3, 2 * m[3, 3])),
    "only_desired_direction": lambda b: _shifted_from(b, "y", 4 * b.cfg["x_period"], 0.1),
    # Table 1 with one printed entry changed: the row of that equation fails
    **{f"table1_{eq}_entries": functools.partial(_table1_changed, eq=eq) for eq in ("x", "y", "theta")},
    # the penalty model no closer to no slip at nu = 1e5 than at 1e4
    "roller_penalty_no_slip": lambda b: _ev(
        b, tables={"roller_convergence": roller_convergence((6.2e-2, 6.2e-3, 6.2e-4, 7e-4))}
    ),
    "roller_x_gait_similar": lambda b: _ev(
        b, roller_exact_x_gait=b.sims["x_gait"].rename(columns={"x": "y", "y": "x"})
    ),
}
LONG_REST = (
    "locked_duration x_gait_identity_y x_gait_identity_theta x_gait_net_y max_time_constant_rest x_gait_rest_at_30"
).split()
DRIFT = "drift_time_constants drift_average_x drift_average_y drift_average_theta".split()
PATCHED = {
    "terms_shape_only": (sec2_and_3, "_coefficient_symbols", lambda der: {"theta", "phi1"}),
    "pads_y_gait": (sec4_3, "pad_solutions", lambda der, terms: [{sp.Symbol("d1"): sp.Symbol("d2")}]),
    "x_conditions_unsatisfiable": (sec4_3, "pad_solutions", lambda der, terms: [{sp.Symbol("d1"): 0}]),
    "printed_y_gait_net_y": (findings, "y_equation_net", lambda g, gd, gp: 0.372),
    "printed_drift_averages": (findings, "drift_averages_printed", lambda p: {"x": 3.91, "y": 0.75, "theta": 0.75}),
    # a kinematic (driftless) motion: the same net y however slowly the gait runs
    "drift_mechanism": (sec1_and_6, "slowed_net_y", lambda ev, factors=sec1_and_6.SLOWING: [0.38] * len(factors)),
    # the y-gait on the x-gait's pads d1 = d2: one pad at the joint, the other 2 L from it
    "pads_equal_distance": (
        "paperrepro.setup",
        "y_gait_robot",
        lambda p: __import__("paperrepro.setup").setup.x_gait_robot(p),
    ),
}


def test_every_claim_has_a_perturbation():
    covered = set(PERTURB) | set(LONG_REST) | set(DRIFT) | set(PATCHED) | {"pads_x_gait"}
    assert covered == {c.claim_id for c in cat.CLAIMS}


@pytest.mark.parametrize("claim_id", sorted(PERTURB))
def test_perturbed_run_flips_the_check(claim_id, base, base_status, pads_swapped, monkeypatch):
    how = PERTURB[claim_id]
    if isinstance(how, str):  # the worked example of Fig. 4 moved to another d/L
        dL = {"example d/L = +1/3": 1.0 / 3.0, "example d/L = +1": 1.0}[how]
        ev = _ev(base)
        ev.paper["fig4_example"] = {"dL": dL, "ratio": 0.5}
    else:
        args = inspect.signature(how).parameters
        ev = how(base, pads_swapped) if len([a for a in args.values() if a.default is a.empty]) == 2 else how(base)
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
    module, name, fake = PATCHED[claim_id]
    monkeypatch.setattr(__import__(module, fromlist=["_"]) if isinstance(module, str) else module, name, fake)
    assert _status(base, claim_id) != base_status[claim_id]


def test_pads_x_gait_fails_for_a_push_odd_in_the_pads(base, monkeypatch):
    orig = sec4_3._robot
    assert _status(base, "pads_x_gait")
    monkeypatch.setattr(sec4_3, "_robot", lambda p, d1, d2: orig(p, d1, -d2))
    assert not _status(base, "pads_x_gait")


def test_theta_gait_turns_needs_a_turn_of_at_least_a_tenth_of_a_radian(base):
    assert _status(base, "theta_gait_turns")
    small = _ev(base, tables={"theta_gait_summary": theta_gait_summary(theta=-0.05)})
    assert not _status(small, "theta_gait_turns")
    off = _ev(base, tables={"theta_gait_summary": theta_gait_summary(ours_xy=(2e-3, 0.0))})
    assert not _status(off, "theta_gait_turns")  # our integration not back at the origin


def test_drift_mechanism_needs_every_slowing_to_move_less():
    assert sec1_and_6.drift_is_mechanism([0.38, 0.30, 0.20, 0.12, 0.06])
    assert not sec1_and_6.drift_is_mechanism([0.38, 0.30, 0.31, 0.12, 0.06])  # not monotone
    assert not sec1_and_6.drift_is_mechanism([0.38, 0.35, 0.30, 0.25, 0.20])  # keeps over a quarter


def test_table1_entries_of_a_vanishing_coefficient_are_free_and_named(base):
    out = cat.CHECKS["table1_x_entries"](base)
    assert out.holds and "drift_y coefficient" in out.interpretation  # x gamma_y = 0: printed -1 is free


def test_joint_distances_follow_the_pad_convention():
    assert sec4_3.joint_distances(-1.0, 1.0, 1.0) == (2.0, 2.0)
    assert sec4_3.joint_distances(1.0, 1.0, 1.0) == (0.0, 2.0)
