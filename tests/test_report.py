"""The HTML report: self-contained, every figure and table present, renders cleanly in Chromium."""

import re
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from paperrepro.config import check_config, paper_defaults  # noqa: E402
from paperrepro.present import report
from paperrepro.studies.claims import CLAIM_COLUMNS


@pytest.fixture
def inputs(tmp_path):
    claims = pd.DataFrame(
        [
            ["c1", "Sec. 1", "a claim", 1.0, 1.0, 0.0, 0.0, 0.1, "reproduced", "i1"],
            ["c2", "Sec. 2", "another", 1.0, 2.0, 1.0, 1.0, 0.1, "not_reproduced", "i2"],
            ["c3", "Sec. 3", "third", "larger", "yes", None, None, "exact", "qualitative", "i3"],
        ],
        columns=CLAIM_COLUMNS,
    )
    sym = pd.DataFrame(
        [
            {
                "kind": "symbolic",
                "pads": "general",
                "choice": "(+1, -1, -1)",
                "equation": "x",
                "term": "drift_x",
                "coefficient_parity": 1,
                "variable_sign": 1,
                "product": 1,
                "lhs_sign": 1,
                "consistent": True,
                "choice_valid": True,
                "quantity": "",
                "residual": None,
            },
            {
                "kind": "numeric",
                "pads": "d1=d2",
                "choice": None,
                "equation": None,
                "term": None,
                "coefficient_parity": None,
                "variable_sign": None,
                "product": None,
                "lhs_sign": None,
                "consistent": None,
                "choice_valid": None,
                "quantity": "max|x(r) - x(r_bar)|",
                "residual": 0.0,
            },
        ]
    )
    err = pd.DataFrame(
        [["Sec. 4.2", "x:drift_x", "a", "b", False, "mu and nu swapped"]],
        columns=["location", "term", "printed", "derived", "agrees", "note"],
    )
    terms = pd.DataFrame(
        [[2, "general", "x", "drift_x", "-mu/M"]], columns=["n_links", "pads", "equation", "term", "expression"]
    )
    paths = {}
    for name, df in (("claims", claims), ("symmetry", sym), ("erratum", err), ("terms", terms)):
        paths[name] = tmp_path / f"{name}.csv"
        df.to_csv(paths[name], index=False)
    for n in report.FIGURE_CAPTIONS:
        fig, ax = plt.subplots(figsize=(2, 1.5))
        ax.plot([0, 1], [0, 1])
        paths[f"fig{n}"] = tmp_path / f"fig{n}.png"
        fig.savefig(paths[f"fig{n}"])
        plt.close(fig)
    bench = tmp_path / "rule.tsv"
    bench.write_text("s\th:m:s\tmax_rss\n1.5\t0:00:01\t100\n")
    return paths, [bench]


def test_report_is_complete_and_offline(inputs, tmp_path):
    paths, bench = inputs
    out = tmp_path / "index.html"
    cfg = check_config({"mu": 0.3, "run": "soft"})
    report.write_report(paths, cfg, paper_defaults(), bench, out)
    text = out.read_text()
    assert text.count("<img src='data:image/png;base64,") == len(report.FIGURE_CAPTIONS)
    for n in report.FIGURE_CAPTIONS:
        assert f"id='fig{n}'" in text
    assert "1 of 3 claims reproduced, 1 not reproduced, 1 qualitative." in text
    assert '<tr class="not_reproduced">' in text
    assert "mu and nu swapped" in text and "Table 1" in text
    # no network: no http(s) URLs in src/href, no external scripts or stylesheets
    assert not re.search(r"""(src|href)\s*=\s*['"]?(https?:)?//""", text)
    assert "<script" not in text and "<link" not in text
    # override run: its differences from the paper are shown
    assert "differs from the paper's parameters" in text and "<code>mu</code> = 0.3 (paper 0.5)" in text
    assert "rule" in text and "1.5" in text  # wall time from the benchmark file


def _chromium():
    return shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.mark.skipif(_chromium() is None, reason="Debian package chromium not installed (.ci/run installs it)")
def test_report_renders_in_headless_chromium(inputs, tmp_path):
    sync_api = pytest.importorskip("playwright.sync_api")
    paths, bench = inputs
    out = tmp_path / "index.html"
    report.write_report(paths, check_config({}), paper_defaults(), bench, out)
    errors, requests = [], []
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=_chromium(),
            args=[
                "--no-sandbox",
                "--disable-gpu",
                "--disable-background-networking",
                "--disable-component-update",
                "--no-first-run",
                "--disable-sync",
            ],
        )
        page = browser.new_page()
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("request", lambda r: requests.append(r.url))
        page.goto(out.as_uri())
        page.wait_for_load_state("load")
        sizes = page.eval_on_selector_all("img", "imgs => imgs.map(i => [i.naturalWidth, i.naturalHeight])")
        summary = page.inner_text("#summary")
        browser.close()
    assert errors == []
    assert len(sizes) == len(report.FIGURE_CAPTIONS) and all(w > 0 and h > 0 for w, h in sizes)
    assert all(u.startswith(("file:", "data:")) for u in requests), requests
    assert "claims reproduced" in summary
