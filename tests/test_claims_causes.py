"""Causes (``causes.csv``): every failing paper row under exactly one cause, causes that come and go with the physics.

Claims are built from perturbed runs (30 s of locking, the pads swapped, a run with a changed
parameter) and the causes are expected to change for the reason each one names.
"""

import math

import numpy as np
import pytest

from paperrepro.studies import claims as cl
from paperrepro.studies.claims import causes, distances, judging
from tests.claims_base import _ev

pytest_plugins = ("tests.claims_base",)  # the fixtures: base, long_rest, pads_swapped


@pytest.fixture(scope="module")
def table(base):
    return cl.claims_table(base)


def _one_cause_each(claims, found):
    failed = claims[(claims.status == "not_reproduced") & (claims.kind == "paper")]
    assert (failed.cause != "").all(), list(failed.claim_id[failed.cause == ""])
    assert set(failed.cause) <= set(found.cause_id)
    for r in found.itertuples():
        assert set(r.claims.split("; ")) == set(claims.claim_id[claims.cause == r.cause_id])
    assert (claims.cause[claims.status == "reproduced"] == "").all()


def test_every_failing_paper_row_names_exactly_one_cause(table):
    claims, found = table
    _one_cause_each(claims, found)
    assert found.cause_id.is_unique
    assert not any(found.cause_id.str.startswith("unexplained_"))  # every failure explained or the distances row


def test_the_paper_run_has_the_locking_turning_and_distance_divergences(table):
    claims, found = table
    ids = set(found.cause_id)
    assert {judging.LOCK, judging.TURNS, judging.DISTANCES} <= ids
    assert "slope_unmatched" not in ids  # a restatement of the two distance rows, not a cause
    c = claims.set_index("claim_id")
    assert c.loc["orientation_fixed", "status"] == "not_reproduced"
    assert c.loc["orientation_fixed", "cause"] == judging.TURNS
    assert c.loc["fig11_x_cycles", "status"] == "reproduced"  # overall motion along x: y is ~1.5 % of x


def test_thirty_seconds_of_locking_remove_the_locking_cause(base, long_rest):
    cfg, y, x = long_rest
    claims, found = cl.claims_table(_ev(base, cfg, y_gait=y, x_gait=x, x_gait_cycles=x))
    c = claims.set_index("claim_id")
    for cid in ("x_gait_net_y", "x_gait_net_theta", "x_gait_identity_y", "x_gait_identity_theta"):
        assert c.loc[cid, "status"] == "reproduced", cid
    assert judging.LOCK not in set(found.cause_id)
    _one_cause_each(claims, found)


def test_pads_swapped_fail_the_y_gait_rows_under_one_cause(base, pads_swapped):
    claims, found = cl.claims_table(_ev(base, y_gait=pads_swapped, y_gait_cycles=pads_swapped))
    c = claims.set_index("claim_id")
    rows = ["y_gait_net_x_theta", "fig7_y_cycles"]
    assert (c.loc[rows, "status"] == "not_reproduced").all()
    assert set(c.loc[rows, "cause"]) == {judging.TURNS}
    _one_cause_each(claims, found)


def test_slow_mode_is_the_decay_of_the_last_locked_section(base):
    """The slowest eigenvalue of A_D is the rate at which the x-gait's y velocity dies in its last locked section."""
    sm = base.slow_mode
    x = base.sims["x_gait"]
    late = x[(x.t >= x.t.iloc[-1] - 4.0)]
    slope = np.polyfit(late.t, np.log(np.abs(late.dy)), 1)[0]
    np.testing.assert_allclose(-slope, sm["rate"], rtol=0.02)
    lock = causes._locking_too_short(base)
    tau = 1.0 / sm["rate"]
    assert f"{tau:.2f} s" in lock["description"]
    assert f"{math.exp(-base.locked / tau):.1%}" in lock["size"]


def test_locking_cause_absent_when_the_locked_sections_outlast_five_slow_time_constants(base):
    assert causes._locking_too_short(base)["cause_id"] == judging.LOCK
    ev = _ev(base)
    ev.slow_mode = base.slow_mode | {"rate": 1.0}  # tau = 1 s: 10 s of locking are ten of them
    assert causes._locking_too_short(ev) is None


def test_label_swap_found_by_sorted_values(base):
    assert "theta" in causes._labels_swapped(base)["description"]
    ev = _ev(base)
    ev.drift_avg = {"x": -3.91, "y": -0.75, "theta": -0.75}
    assert causes._labels_swapped(ev) is None
    ev.drift_avg = {"x": -1.0, "y": -0.75, "theta": -3.91}  # not a permutation either
    assert causes._labels_swapped(ev) is None


def test_swap_and_roller_causes_follow_their_tables(base):
    assert causes._printed_swap(base) and causes._roller_keeps_energy(base)
    agree = base.tables["erratum"].assign(agrees=True)
    assert causes._printed_swap(_ev(base, tables={"erratum": agree})) is None
    rest = base.tables["roller_summary"].assign(at_rest=True)
    assert causes._roller_keeps_energy(_ev(base, tables={"roller_summary": rest})) is None


def test_turning_cause_follows_the_stroke(base, sims):
    assert causes._robot_turns(base)["cause_id"] == judging.TURNS
    assert causes._robot_turns(_ev(base, turning_stroke=sims["y_gait"])) is None  # y-gait pads: no turn


def test_distances_are_unexplained_with_their_hypotheses(base):
    row = distances.distances_unexplained(base)
    assert row["description"].startswith("unexplained")
    hyp = row["hypotheses"].split(" | ")
    assert any("mu and nu swapped" in h for h in hyp) and any("printed Gamma_d" in h for h in hyp)
    assert any(h.startswith("slope s") for h in hyp)
    scaled = {
        "y_gait": base.sims["y_gait"].assign(y=lambda d: d.y * 0.372 / d.y.iloc[-1]),
        "x_gait": base.sims["x_gait"].assign(x=lambda d: d.x * -0.452 / d.x.iloc[-1]),
    }
    assert distances.distances_unexplained(_ev(base, **scaled)) is None
