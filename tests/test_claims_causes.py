"""Causes (``causes.csv``): each a correction that is run; every failing paper row attributed to the smallest set
of corrections under which it holds; each correction flips exactly the rows it lists; independence checked.

The evidence is the paper's run of :mod:`tests.claims_base` with the real erratum (the printed
formulas against the derivation) and a roller racer that keeps moving, so that every correction
has rows to flip.
"""

import itertools
import math

import numpy as np
import pytest

from paperrepro.studies import claims as cl
from paperrepro.studies.claims import causes, corrections, distances, judging
from paperrepro.studies.claims.claims_csv import _compose, _same, judge, verdict_of
from paperrepro.studies.claims.evidence import printed_drift
from tests.claims_base import _ev

pytest_plugins = ("tests.claims_base",)  # the fixtures: base, base_table, long_rest, pads_swapped


@pytest.fixture(scope="module")
def erratum(der2):
    from paperrepro.model.erratum import erratum_table

    return erratum_table(der2)


@pytest.fixture(scope="module")
def rich(base, erratum):
    """The paper's run with the real erratum and a roller racer still moving at the end (1 m/s)."""
    y, x = base.sims["y_gait"], base.sims["x_gait"]
    moving = x.assign(x=10 * x.x, y=10 * x.y, dx=x.dx * 0 + 1.0, dy=x.dy * 0)
    still = y.assign(x=0.0, y=0.0, dx=0.0, dy=0.0)
    return _ev(
        base,
        roller_x_gait=moving,
        roller_exact_x_gait=moving,
        roller_exact_y_gait=still,
        tables={"erratum": erratum},
    )


@pytest.fixture(scope="module")
def table(rich):
    return cl.claims_table(rich)


def _rows_of(claims, cause: str) -> set:
    return {cid for cid, c in zip(claims.claim_id, claims.cause) if cause in str(c).split("; ")}


def test_every_failing_paper_row_is_attributed_and_each_cause_lists_its_rows(table):
    claims, found = table
    failed = claims[(claims.verdict == "not_reproduced") & (claims.kind == "paper")]
    assert (failed.cause != "").all(), list(failed.claim_id[failed.cause == ""])
    for r in found.itertuples():
        assert set(r.claims.split("; ")) == _rows_of(claims, r.cause_id)
        assert r.n_rows == len(r.claims.split("; ")) and 1 <= r.n_sentences <= r.n_rows
        assert r.correction and r.kind in ("correction", "misprint", "unexplained")
    assert (claims.cause[claims.verdict == "reproduced"] == "").all()
    assert found.cause_id.is_unique


def test_every_correction_flips_exactly_the_rows_it_lists(rich, table):
    """Applied alone, a correction changes the verdict of no paper row outside its list, and every listed row
    attributed to it alone holds under it; a row attributed to a set holds under the set applied together."""
    claims, found = table
    before = judge(rich)
    by_id = {c.cause_id: c for c in corrections.CORRECTIONS}
    paper = set(claims.claim_id[claims.kind == "paper"])
    for r in found[found.cause_id.isin(list(by_id))].itertuples():
        after = judge(by_id[r.cause_id].apply(rich))
        changed = {
            cid
            for cid, out in after.items()
            if cid in paper
            and verdict_of(before[cid]) != "not_meaningful"
            and verdict_of(out) != verdict_of(before[cid])
        }
        listed = set(r.claims.split("; "))
        assert changed <= listed, (r.cause_id, changed - listed)
        for cid in listed:
            ids = claims.set_index("claim_id").at[cid, "cause"].split("; ")
            if ids == [r.cause_id] and verdict_of(before[cid]) == "not_reproduced":
                assert after[cid].holds, (r.cause_id, cid)
    for cid, ids in zip(claims.claim_id, claims.cause):
        ids = [i for i in str(ids).split("; ") if i in by_id]
        if len(ids) > 1:
            chain = [by_id[i] for i in ids]
            assert judge(_compose(chain[0].apply(rich), chain[1:]), {cid})[cid].holds, (cid, ids)


def test_independence_is_checked_for_every_pair_and_the_headline_says_it_only_when_it_holds(rich, table):
    claims, found = table
    by_id = {c.cause_id: c for c in corrections.CORRECTIONS}
    before = judge(rich)
    over = dict(zip(found.cause_id, found.overlaps.fillna("")))
    for x, y in itertools.permutations(found.cause_id, 2):
        if x not in by_id or y in str(over[x]).split("; "):
            continue
        after = judge(by_id[x].apply(rich), _rows_of(claims, y) - _rows_of(claims, x))
        for cid, out in after.items():
            assert _same(out, before[cid]), (x, "moves", y, cid)
    h = cl.headline(claims, found)
    assert h["independent"] == (not any(over.values()))
    assert ("independent," in h["text"]) == h["independent"]


def test_the_locked_sections_overlap_the_distances(table):
    """Longer locking moves x at the gait's end, a row of the unexplained distances: the two are not independent."""
    _, found = table
    f = found.set_index("cause_id")
    assert judging.DISTANCES in f.at[judging.LOCK, "overlaps"].split("; ")
    assert judging.LOCK in f.at[judging.DISTANCES, "overlaps"].split("; ")


def test_the_formula_corrections_follow_the_erratum_search(erratum, der2):
    """A printed term the mu <-> nu correction covers agrees with the derivation once mu and nu are swapped
    (alone, or with the companion its note names); one the denominator swap covers, once sin^2, cos^2 are
    swapped in its denominator; no isolated misprint agrees under either."""
    from paperrepro.model.erratum import _ALT, PRINTED, _numerically_zero, derived_expression

    swap, den = _ALT["mu and nu swapped"], _ALT["sin^2 and cos^2 swapped in the denominator"]
    for pe, note in zip(PRINTED, erratum.note):
        fix = corrections.erratum_fix(note)
        derived = derived_expression(der2, pe.term, pe.pads)
        if fix == judging.SWAP:
            companion = [k for k in _ALT if k != "mu and nu swapped" and f"and {k}" in note]
            e = swap(pe.printed)
            e = _ALT[companion[0]](e) if companion else e
            assert _numerically_zero(e - derived), pe.term
        elif fix == corrections.DENOMINATOR:
            assert _numerically_zero(den(pe.printed) - derived), pe.term
        elif fix == judging.GARBLED:
            assert not _numerically_zero(swap(pe.printed) - derived), pe.term
            assert not _numerically_zero(den(pe.printed) - derived), pe.term


def test_every_formula_row_is_under_the_corrections_of_its_terms(table, erratum):
    claims, found = table
    from paperrepro.studies.claims.sec2_and_3 import ERRATUM_LOCATIONS

    c = claims.set_index("claim_id")
    for cid, loc in ERRATUM_LOCATIONS.items():
        rows = erratum[erratum.location == loc]
        fixes = {corrections.erratum_fix(n) for n, a in zip(rows.note, rows.agrees) if not a}
        assert set(str(c.at[cid, "cause"]).split("; ")) - {""} == fixes - {""}, cid
    swap = found.set_index("cause_id").loc[judging.SWAP]
    n = sum(corrections.erratum_fix(v) == judging.SWAP for v in erratum.note)
    assert swap.ours.startswith(f"{n} agree")


def test_thirty_seconds_of_locking_remove_the_locking_cause(base, long_rest):
    cfg, y, x = long_rest
    claims, found = cl.claims_table(_ev(base, cfg, y_gait=y, x_gait=x, x_gait_cycles=x))
    c = claims.set_index("claim_id")
    for cid in ("x_gait_net_y", "x_gait_net_theta", "x_gait_identity_y", "x_gait_identity_theta"):
        assert c.loc[cid, "verdict"] == "reproduced", cid
    assert judging.LOCK not in set(found.cause_id)


def test_pads_swapped_fail_the_y_gait_rows_and_every_failing_row_is_still_attributed(base, pads_swapped):
    claims, found = cl.claims_table(_ev(base, y_gait=pads_swapped, y_gait_cycles=pads_swapped))
    c = claims.set_index("claim_id")
    assert c.loc["y_gait_net_x_theta", "verdict"] == "not_reproduced"
    failed = claims[(claims.verdict == "not_reproduced") & (claims.kind == "paper")]
    assert (failed.cause != "").all()
    assert set(found.cause_id) >= {cs for cs in failed.cause if "; " not in cs}


def test_the_slow_mode_is_sized_at_its_maximum_over_the_gait(rich, table):
    sm = rich.slow_mode
    assert sm["slowest"] == min(sm["rates"].values()) and sm["slowest"] <= sm["rate"]
    tau = 1.0 / sm["slowest"]
    _, found = table
    lock = found.set_index("cause_id").loc[judging.LOCK]
    assert f"{tau:.2f} s" in lock.description and lock.ours == f"5 tau_max = {5 * tau:.1f} s"
    assert f"{math.exp(-rich.locked / tau):.1%}" in lock.description
    np.testing.assert_allclose(corrections.locked_for_rest(rich), 5 * tau, atol=0.1)
    assert corrections.locked_for_rest(rich) >= 5 * tau


def test_no_passing_row_sizes_a_cause_and_no_label_permutation_has_a_percentage(table):
    claims, found = table
    verdict = dict(zip(claims.claim_id, claims.verdict))
    for r in found.itertuples():
        assert verdict[r.lead_claim] != "reproduced", (r.cause_id, r.lead_claim)
    labels = found.set_index("cause_id").loc[judging.LABELS]
    assert "%" not in labels.difference and "<->" in labels.difference


def test_relabelling_is_a_permutation_or_nothing(base):
    new = corrections.CORRECTIONS[[c.cause_id for c in corrections.CORRECTIONS].index(judging.LABELS)].apply(base)
    relabelled, printed = printed_drift(new.paper), printed_drift(base.paper)
    assert relabelled != printed and sorted(relabelled.values()) == sorted(printed.values())
    ev = _ev(base)
    ev.drift_avg = {"x": -1.0, "y": -0.75, "theta": -3.91}  # not a permutation of the printed values
    assert corrections._relabel(ev) is None


def test_the_roller_rows_comparing_end_positions_are_not_meaningful_while_it_moves(table, base_table):
    claims, _ = table
    c = claims.set_index("claim_id")
    for cid in ("roller_x_gait_larger", "roller_x_gait_similar", "roller_penalty_is_roller_racer_x"):
        assert c.loc[cid, "verdict"] == "not_meaningful" and c.loc[cid, "cause"] == judging.ROLLER
        assert c.loc[cid, "status"] == "qualitative"  # the output contract's column: not judged
    still, _ = base_table  # the base roller stops: judged
    assert still.set_index("claim_id").loc["roller_x_gait_larger", "verdict"] == "reproduced"


def test_distances_are_unexplained_with_every_correction_tried(table, base):
    _, found = table
    row = found.set_index("cause_id").loc[judging.DISTANCES]
    assert row.kind == "unexplained"
    for c in corrections.CORRECTIONS:
        assert f"{c.cause_id}: " in row.hypotheses
    hyp = distances.distances_unexplained(base)["hypotheses"].split(" | ")
    assert any("mu and nu swapped" in h for h in hyp) and any(h.startswith("slope s") for h in hyp)
    scaled = {
        "y_gait": base.sims["y_gait"].assign(y=lambda d: d.y * 0.372 / d.y.iloc[-1]),
        "x_gait": base.sims["x_gait"].assign(x=lambda d: d.x * -0.452 / d.x.iloc[-1]),
    }
    assert distances.distances_unexplained(_ev(base, **scaled)) is None


def test_every_cause_has_a_describer_and_a_correction():
    ids = {c.cause_id for c in corrections.CORRECTIONS}
    assert ids == set(causes.DESCRIBERS)
    assert {c.kind for c in corrections.CORRECTIONS} == {"correction", "misprint"}


def test_each_failing_row_is_attributed_to_the_correction_of_its_own_cause(table):
    """The rows the paper's run fails, each under the correction that names what is wrong with it."""
    claims, _ = table
    c = dict(zip(claims.claim_id, claims.cause))
    expected = {
        "printed_terms_eq26": judging.SWAP,
        "fig4_example": corrections.FIG4_SIGN,
        "drift_average_x": judging.LABELS,
        "drift_time_constants": judging.LABELS,
        "x_gait_net_y": judging.LOCK,
        "locked_duration": judging.LOCK,
        "orientation_fixed": judging.TURNS,
        "roller_driftless": judging.ROLLER,
        "x_gait_net_x": judging.DISTANCES,
    }
    for cid, cause in expected.items():
        assert c[cid] == cause, (cid, c[cid])
    assert set(c["printed_terms_sec4_4_1"].split("; ")) == {judging.SWAP, corrections.DENOMINATOR}
