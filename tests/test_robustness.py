"""The robustness study's tables: per-mode summary and findings from a made-up summary, seeds, refusals."""

import math

import numpy as np
import pandas as pd
import pytest

from paperrepro.cli import main
from paperrepro.studies.robustness import ACCEPT, TARGETS, findings_table, seeds_from, summarise


def fake_summary(n=20, reached=19):
    """``n`` worlds per mode on the first target; ``reached`` of the estimating loop's within ACCEPT."""
    rng = np.random.default_rng(0)
    rows = []
    for mode in ("open", "replan", "replan+estimate"):
        for seed in range(n):
            ok = mode == "replan+estimate" and seed < reached
            d = rng.uniform(0.1, 0.5) * ACCEPT[0] if ok else rng.uniform(2, 50) * ACCEPT[0]
            rows.append(
                {
                    "seed": seed,
                    "target": 0,
                    "target_x": TARGETS[0][0],
                    "target_y": TARGETS[0][1],
                    "target_theta": TARGETS[0][2],
                    "mode": mode,
                    "status": "reached" if ok else "budget",
                    "miss_position": d,
                    "miss_angle": 0.001,
                    "within": ok,
                    "segments": 40,
                    "input_time": 1800.0,
                    "replan_median": 0.5,
                }
            )
    return pd.DataFrame(rows)


def fake_inputs(times):
    return pd.DataFrame({"mode": "replan", "segment": np.arange(2, len(times) + 2), "planning_time": times})


def test_findings_follow_the_table():
    s = fake_summary(20, 19)
    f = findings_table(s, fake_inputs([0.5, 1.0, 3.0])).set_index("finding")
    assert f.loc["estimate_within", "value"] == pytest.approx(19 / 20)
    assert bool(f.loc["estimate_within", "holds"])
    assert f.loc["open_miss_median", "value"] == pytest.approx(s[s["mode"] == "open"].miss_position.median())
    assert f.loc["replan_time_median", "value"] == pytest.approx(1.0) and bool(f.loc["replan_time_median", "holds"])
    g = findings_table(fake_summary(20, 18), fake_inputs([2.5, 3.0])).set_index("finding")
    assert not bool(g.loc["estimate_within", "holds"]) and not bool(g.loc["replan_time_median", "holds"])


def test_summary_counts_worlds_per_mode():
    m = summarise(fake_summary(20, 19)).set_index("mode")
    assert (m.worlds == 20).all()
    assert m.loc["replan+estimate", "within"] == pytest.approx(0.95)
    assert m.loc["open", "within"] == 0.0


def test_seeds_follow_the_config():
    assert seeds_from({"robustness_seed": 7, "robustness_worlds": 3}) == [7, 8, 9]


def test_the_first_target_is_the_reports_planned_example():
    """The study's main target is the pose the report plans to, (0.5 m, 0.5 m, pi/2)."""
    np.testing.assert_allclose(TARGETS[0], (0.5, 0.5, math.pi / 2), rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["plan", "0.5", "0.5", "1.57", "--world", "-1"], "world seed"),
        (["plan", "0.5", "0.5", "1.57", "--world", "abc"], "world seed"),
        (["plan", "nan", "0.5", "1.57", "--world", "1"], "finite"),
    ],
)
def test_plan_world_refuses_in_one_line(args, match, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert match in err and "\n" not in err
