"""claims.csv and the headline: columns, quotes per row, not-judged rows in override runs, files in and out."""

import math

import numpy as np
import pandas as pd
import pytest

from paperrepro.io import write_csv
from paperrepro.studies import claims as cl

pytest_plugins = ("tests.claims_base",)  # the fixtures: base, base_table


def test_every_paper_row_carries_its_quote_and_place(base_table):
    claims, _ = base_table
    assert list(claims.columns) == cl.CLAIM_COLUMNS
    paper = claims[claims.kind == "paper"]
    assert (paper.quote.str.len() > 20).all() and (paper["where"] != "").all()
    assert (claims.quote[claims.kind == "finding"] == "").all()


def test_headline_counts_divergences_once_and_paper_rows_by_measure():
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
    assert h["divergences"] == ["c1"] and h["unexplained"] == [] and h["not_reproduced"] == 2
    assert h["numbers"] == {"total": 2, "judged": 2, "reproduced": 1, "not_judged": 0, "not_meaningful": 0}
    assert h["findings"]["reproduced"] == 1 and h["sentences"] == 2 and h["independent"]
    assert h["text"].startswith("1 causes, independent (0 unexplained), account for the 2 paper rows")
    overlapping = causes.assign(cause_id=["c1", "c3"], overlaps=["c3", "c1"], claims=["b", "c"])
    h = cl.headline(claims.assign(cause=["", "c1", "c3", "", "c2", ""]), overlapping)
    assert not h["independent"] and h["overlapping"] == [("c1", "c3")] and "not independent" in h["text"]


def test_an_override_run_marks_the_rows_it_cannot_judge(base):
    claims, causes = cl.claims_table(base, {"mu": (0.3, 0.5)})
    c = claims.set_index("claim_id")
    assert c.loc["y_gait_net_y", "verdict"] == "not_judged" and c.loc["y_gait_net_y", "cause"] == ""
    assert c.loc["y_gait_net_y", "status"] == "qualitative"  # the output contract's word for not judged
    assert c.loc["y_gait_net_y", "interpretation"].startswith(
        "not judged: the paper value assumes the paper's parameters"
    )
    assert c.loc["prop1_x_even", "verdict"] == "reproduced"  # holds for any parameters: judged
    assert c.loc["orientation_fixed", "verdict"] == "not_reproduced"  # the paper says it for any robot
    h = cl.headline(claims, causes, {"mu": (0.3, 0.5)})
    assert h["not_judged"] > 0 and "This run changes mu" in h["text"] and "not judged" in h["text"]
    assert "distances_unexplained" not in h["divergences"]  # the printed distances are not judged here
    assert set(causes.cause_id) <= {c.cause_id for c in cl.CORRECTIONS} | {"distances_unexplained"} | {
        f"unexplained_{c}" for c in claims.claim_id
    }


def test_claims_from_files_writes_both_tables_and_skips_missing_inputs(tmp_path, der2, base):
    from paperrepro.model.derivation import save_derivation

    save_derivation(der2, tmp_path / "upm.pkl")
    paths = {"derivation": tmp_path / "upm.pkl"}
    for name in ("y_gait", "x_gait"):
        write_csv(base.sims[name], tmp_path / f"{name}.csv")  # with its sidecar: the claims read it verified
        paths[name] = tmp_path / f"{name}.csv"
    out = cl.claims_from_files(paths, cl.claim_params(base.cfg))
    assert set(out) == {"claims", "causes"}
    assert list(out["claims"].columns) == cl.CLAIM_COLUMNS and list(out["causes"].columns) == cl.CAUSE_COLUMNS
    ids = set(out["claims"].claim_id)
    assert "y_gait_net_y" in ids and "prop1_x_even" not in ids and "orientation_fixed" not in ids
    assert math.isfinite(float(out["claims"].set_index("claim_id").loc["x_gait_net_x", "reproduced_value"]))


def test_a_truncated_simulation_stops_the_claims_with_the_rebuild_command(tmp_path):
    """A damaged intermediate is refused when read, never judged: no nan reaches claims.csv."""
    from paperrepro.io import DamagedFile, write_csv

    t = np.linspace(0.0, 1.0, 101)
    path = tmp_path / "results" / "r" / "simulate" / "y_gait.csv"
    write_csv(pd.DataFrame({"t": t, "x": t, "y": t, "theta": t, "phi": t}), path)
    path.write_text("".join(path.read_text().splitlines(keepends=True)[:50]))
    with pytest.raises(DamagedFile, match="y_gait.csv.*snakemake"):
        cl.claims_from_files({"y_gait": str(path)}, {"cfg": {}})


def test_one_statement_one_tolerance(base_table):
    """Sec. 6's 'only along the desired direction', Fig. 11 and the two directions of Sec. 1.2: one rule."""
    claims, _ = base_table
    c = claims.set_index("claim_id")
    rows = ["only_desired_direction", "fig11_x_cycles", "two_directions"]
    assert c.loc[rows, "tolerance"].nunique() == 1 and c.loc[rows[0], "tolerance"].endswith("(direction)")


def test_a_cancellation_verdict_states_its_margin(base_table):
    claims, _ = base_table
    text = claims.set_index("claim_id").at["x_gait_net_theta", "interpretation"]
    assert "the 0.0005 tolerance by" in text and ("within" in text or "beyond" in text)
