"""Two runs side by side: the comparison page (present/compare.py) and ``paperrepro compare`` in a terminal."""

import re

import pandas as pd
import pytest

from paperrepro.cli import main
from paperrepro.io import write_csv
from paperrepro.present import browser_check
from paperrepro.present.compare import write_comparison

from .test_cli import _run


@pytest.fixture
def two_runs(tmp_path):
    _run(tmp_path, "paper")
    soft = _run(tmp_path, "soft", {"mu": 0.3}, verdicts=("reproduced", "not_reproduced", "not_judged"))
    claims = pd.read_csv(soft / "claims.csv", dtype={"paper_value": object})
    claims.loc[0, "description"] = "Gamma_d > 0 and |phi_1| <= pi/2"
    claims.loc[0, "paper_value"] = "x Delta = theta Delta = 0"
    claims.loc[2, "reproduced_value"] = claims.loc[2, "reproduced_value"] + 5.0  # differs in value only
    write_csv(claims, soft / "claims.csv")
    return tmp_path


def _page(root, a, b):
    return write_comparison(root / "results" / a, root / "results" / b, root / f"{a}-{b}.html").read_text()


def test_the_page_is_titled_in_the_commands_order(two_runs):
    for a, b in (("paper", "soft"), ("soft", "paper")):
        html = _page(two_runs, a, b)
        assert f"<title>paperrepro: {a} vs {b}</title>" in html and f"Run comparison: {a} vs {b}</h1>" in html


def test_the_papers_value_and_the_paper_run_have_distinct_headers(two_runs):
    html = _page(two_runs, "paper", "soft")
    headers = re.findall(r"<th>(.*?)</th>", html.split("<thead>")[1].split("</thead>")[0])
    assert headers == ["claim", "the paper's value", "run paper", "run soft"]


def test_symbols_are_typeset_as_in_the_report(two_runs):
    html = _page(two_runs, "soft", "paper")
    assert "Gamma_d" not in html and "theta Delta" not in html and "<=" not in html
    assert "<mi>Γ</mi>" in html and "<mi>Δ</mi>" in html and "<mo>≤</mo>" in html


@pytest.mark.skipif(browser_check.chromium() is None, reason="Debian package chromium not installed")
def test_the_page_fits_1280_px(two_runs, tmp_path):
    """In headless Chromium at 1,280 px the page does not scroll sideways and no table is wider than its box."""
    import subprocess

    html = _page(two_runs, "paper", "soft")
    long = "first sign change of Gamma_p at 1.5710 rad; y-gait max |phi| = 1 " * 3
    page = tmp_path / "wide.html"
    page.write_text(html.replace("claim 1</td>", f"claim 1 {long}</td>").replace("0.11 ", f"{long} ", 1))
    probe = (
        "<script>addEventListener('load',()=>{const w=document.documentElement.scrollWidth;"
        "const t=[...document.querySelectorAll('table')].map(e=>e.scrollWidth-e.parentElement.clientWidth);"
        "document.title='W'+w+' T'+Math.max(...t,0);})</script>"
    )
    page.write_text(page.read_text().replace("</body>", probe + "</body>"))
    cmd = [browser_check.chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--window-size=1280,900"]
    dom = subprocess.run([*cmd, "--dump-dom", page.as_uri()], capture_output=True, text=True, timeout=120).stdout
    width, overflow = map(int, re.search(r"<title>W(\d+) T(-?\d+)</title>", dom).groups())
    assert width <= 1280 and overflow <= 0, (width, overflow)


def _compare(root, capsys, monkeypatch, columns, *flags):
    monkeypatch.setenv("COLUMNS", str(columns))
    assert main(["--root", str(root), "compare", "paper", "soft", *flags]) == 0
    return capsys.readouterr().out.splitlines()


def test_the_cli_prints_the_claims_that_differ_and_all_with_a_flag(two_runs, capsys, monkeypatch):
    lines = _compare(two_runs, capsys, monkeypatch, 120)
    rows = [ln.split()[0] for ln in lines[1:] if re.match(r"c\d\b", ln)]
    assert rows == ["c0", "c1", "c2"][1:]  # c0: same value and verdict in both runs; c1 verdict, c2 value
    assert "2 of 3 claims differ in value or verdict (--all prints every claim)" in lines
    lines = _compare(two_runs, capsys, monkeypatch, 120, "--all")
    assert [ln.split()[0] for ln in lines if re.match(r"c\d\b", ln)] == ["c0", "c1", "c2"]


@pytest.mark.parametrize("columns", [60, 80, 200])
def test_the_cli_table_fits_the_terminal(two_runs, capsys, monkeypatch, columns):
    lines = _compare(two_runs, capsys, monkeypatch, columns, "--all")
    assert max(map(len, lines)) <= columns
    header = lines[0].split()
    assert header[:2] == ["claim", "paper"] and "verdict" in header
    assert any("not_reproduced" in ln for ln in lines), "a verdict word is never cut"
