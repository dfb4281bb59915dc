"""The turning section's tables, from small synthetic tables."""

import pandas as pd

from paperrepro.present import turning_tables as V
from paperrepro.setup import x_gait_robot

CFG = {"mass": 1.0, "inertia": 1 / 12, "half_length": 1.0, "mu": 0.5, "nu": 1.0, "pad": 1.0}


def test_tables_only_for_files_that_exist(tmp_path):
    from paperrepro.studies.turning import summary_table

    path = tmp_path / "theta_gait.csv"
    found = {"levels": (0.0, 1.0, -1.0, 0.0), "duration": 75.0, "reached": (1e-7, -2e-7, -0.18), "end_speed": 1e-8}
    summary_table(found | {"meets": True}, x_gait_robot(CFG)).to_csv(path, index=False)
    out = V.turning_tables({"theta_gait_summary": path, "plan_example": tmp_path / "missing.csv"})
    assert set(out) == {"theta_gait_summary"} and "<table" in out["theta_gait_summary"]


def test_the_sentence_above_the_table_is_what_claims_csv_says(tmp_path):
    """Quote, verdict and reading come from the claims table, not judged again here (it says 'does not hold'
    although the summary's own 'meets' column is True)."""
    from paperrepro.studies.turning import summary_table

    path = tmp_path / "theta_gait.csv"
    found = {"levels": (0.0, 1.0, -1.0, 0.0), "duration": 75.0, "reached": (1e-7, -2e-7, -0.18), "end_speed": 1e-8}
    summary_table(found | {"meets": True}, x_gait_robot(CFG)).to_csv(path, index=False)
    claims = pd.DataFrame(
        [
            {"claim_id": "orientation_fixed", "quote": "cannot change its orientation.", "where": "Sec. 1.2",
             "status": "not_reproduced", "interpretation": ""},
            {"claim_id": "theta_gait_turns", "quote": "", "where": "", "status": "not_reproduced",
             "interpretation": "MuJoCo ends 1 cm off."},
        ]
    )  # fmt: skip
    html = V.turning_tables({"theta_gait_summary": path}, claims)["theta_gait_summary"]
    assert "cannot change its orientation." in html and "(Sec. 1.2)" in html
    assert "Found here (does not hold): MuJoCo ends 1 cm off." in html
    assert "Found here" not in V.turning_tables({"theta_gait_summary": path})["theta_gait_summary"]
