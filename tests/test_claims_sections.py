"""Claims checks of every section module: the catalogue's metadata, and every check flipping on a perturbed run."""

import inspect

import pytest

from paperrepro.catalogue import claims as cat
from paperrepro.studies.claims import findings, sec1_and_6, sec2_and_3, sec4_3
from tests.claims_base import _ev, _status, theta_gait_summary

pytest_plugins = ("tests.claims_base",)  # the fixtures: base, base_status, long_rest, pads_swapped

# --- the catalogue ---------------------------------------------------------------------------------


def test_every_catalogued_claim_has_one_check_and_valid_metadata():
    ids = [c.claim_id for c in cat.CLAIMS]
    assert len(ids) == len(set(ids))
    assert set(cat.CHECKS) == set(ids)
    for c in cat.CLAIMS:
        assert c.kind in {"paper", "finding"} and c.measure in {"numeric", "qualitative"}
        assert c.tolerance in cat.TOLERANCE_RULES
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

    with pytest.raises(KeyError, match="check 'no_such_claim' is not in the catalogue"):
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


LONG_REST = (
    "locked_duration x_gait_identity_y x_gait_identity_theta x_gait_net_y max_time_constant_rest x_gait_rest_at_30"
).split()
DRIFT = "drift_time_constants drift_average_x drift_average_y drift_average_theta".split()


def _long_rest(base, long_rest):
    cfg, y, x = long_rest
    return _ev(base, cfg, y_gait=y, x_gait=x, x_gait_cycles=x)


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
