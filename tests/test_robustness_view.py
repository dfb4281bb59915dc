"""The robustness figures and sentences: drawn from the tables, every number in words read from them."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from paperrepro.present.robustness_view import plot_misses, plot_paths, robustness_sentences  # noqa: E402
from paperrepro.studies.robustness import findings_table, summarise  # noqa: E402

from .test_robustness import fake_inputs, fake_summary  # noqa: E402


def test_sentences_carry_the_tables_numbers():
    s = fake_summary(20, 19)
    modes, findings = summarise(s), findings_table(s, fake_inputs([0.25, 0.75]))
    text = " ".join(robustness_sentences(modes, findings))
    med = s[s["mode"] == "open"].miss_position.median()
    assert f"{med:.3g} m" in text
    assert "95 %" in text and "met" in text
    assert f"{np.median([0.25, 0.75]):.3g} s" in text


def test_figures_are_drawn():
    s = fake_summary(3, 2)
    rows = []
    for mode in ("open", "replan", "replan+estimate"):
        for k in range(1, 4):
            rows.append({"seed": 0, "target": 0, "mode": mode, "segment": k, "x_true": 0.1 * k, "y_true": 0.2 * k})
    assert plot_paths(pd.DataFrame(rows), s).axes
    assert len(plot_misses(s).axes) == 2


def test_report_section_only_when_the_study_exists(tmp_path):
    from paperrepro.present.robustness_view import robustness_context

    paths = {"robustness_modes": tmp_path / "m.csv", "robustness_findings": tmp_path / "f.csv"}
    assert robustness_context(paths) is None
    s = fake_summary(20, 19)
    summarise(s).to_csv(paths["robustness_modes"], index=False)
    findings_table(s, fake_inputs([0.5])).to_csv(paths["robustness_findings"], index=False)
    ctx = robustness_context(paths)
    assert ctx["sentences"] and "Robustness: findings" in str(ctx["findings"])
