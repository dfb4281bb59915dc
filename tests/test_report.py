"""The HTML report: a reader's document, self-contained, every verdict from the result files, fits 1,280 px."""

import functools
import io
import re
import stat
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402
import yaml  # noqa: E402

from paperrepro.catalogue.claim_rules import STATUS_OF_VERDICT  # noqa: E402
from paperrepro.config import check_config, paper_defaults  # noqa: E402
from paperrepro.io import write_csv  # noqa: E402
from paperrepro.present import browser_check, report  # noqa: E402
from paperrepro.present.captions import FIGURES  # noqa: E402
from paperrepro.present.claims_view import figure_verdict, paper_section  # noqa: E402
from paperrepro.present.compare import write_comparison  # noqa: E402
from paperrepro.studies.claims import CLAIM_COLUMNS  # noqa: E402

COLUMNS = CLAIM_COLUMNS  # the claims.csv contract (DESIGN.md section 4), defined once


def _claims(y_value=0.3803, y_verdict="not_reproduced"):
    rows = [
        [
            "prop1_x_even",
            "Prop. 1, Fig. 3",
            "x(r_bar) = x(r)",
            "0.0",
            "0.0",
            0,
            None,
            "1e-09",
            "reproduced",
            "integrator error",
            "paper",
            "numeric",
            "",
            r"it is clear from Fig. 3 that $x(\phi_1) = x(\bar{\phi}_1)$",
            "Sec. 4.3, Fig. 3",
        ],
        [
            "y_gait_net_y",
            "Sec. 4.4.3",
            "net y of the y-gait",
            "0.372",
            str(y_value),
            0.008,
            0.02,
            "0.0005",
            y_verdict,
            "half a unit of the last digit. More text.",
            "paper",
            "numeric",
            "slope" if y_verdict != "reproduced" else "",
            r"the net motion along the y direction at the end of the gait is $y\Delta = 0.372$",
            "Sec. 4.4.4, Fig. 5",
        ],
        [
            "pads_y_gait",
            "Eq. 25",
            "d1 = -d2 nulls the x push",
            "d1 = -d2",
            "d1 = -d2",
            None,
            None,
            "exact",
            "reproduced",
            "solved",
            "paper",
            "qualitative",
            "",
            "The solution that ensures the first three conditions are satisfied is given by",
            "Sec. 4.4.1, Eq. 25",
        ],
        [
            "roller_x_gait_at_rest",
            "Sec. 4.6, Fig. 12b",
            "roller racer at rest at the end",
            "0.0",
            "15.09",
            15,
            None,
            "1e-06",
            "not_reproduced",
            "keeps its energy",
            "finding",
            "numeric",
            "rolling",
            "",
            "",
        ],
    ]
    written = [c for c in COLUMNS if c != "status"]  # each row gives its verdict; status follows from it
    claims = pd.DataFrame(rows, columns=written)
    return claims.assign(status=claims.verdict.map(STATUS_OF_VERDICT))[COLUMNS]


def _sim(duration, n=61, drift=(0.0, -0.01, 0.0)):
    t = np.linspace(0, duration, n)
    return pd.DataFrame(
        {
            "t": t,
            "x": drift[0] * t,
            "y": drift[1] * t,
            "theta": drift[2] * t,
            "phi": 0.5 * np.sin(2 * np.pi * t / duration),
        }
    )


@functools.cache
def _png_bytes(w=3, h=2) -> bytes:
    """A small real PNG, drawn once per process (the report embeds and sizes it; its content is not read)."""
    buf = io.BytesIO()
    fig, ax = plt.subplots(figsize=(w, h))
    ax.plot([0, 1], [0, 1])
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()


def _png(path, w=3, h=2):
    Path(path).write_bytes(_png_bytes(w, h))


@pytest.fixture
def inputs(tmp_path):
    d = tmp_path / "in"
    d.mkdir()
    paths = {
        "claims": d / "claims.csv",
        "causes": d / "causes.csv",
        "symmetry": d / "symmetry.csv",
        "erratum": d / "erratum.csv",
        "terms": d / "terms.csv",
    }
    _claims().to_csv(paths["claims"], index=False)
    pd.DataFrame(
        [
            [
                "slope",
                "unexplained: both distances",
                "unexplained: no single slope s matches both printed distances",
                "sensitivity.csv factor s",
                "0.372; -0.452 m",
                "0.380; -0.430 m",
                "+2.2%; -4.8%",
                "mu and nu swapped: y 0.2156",
                "y_gait_net_y",
            ],
            [
                "rolling",
                "keeps energy",
                "The roller racer is never at rest",
                "roller_convergence.csv",
                "0",
                "15",
                "",
                "",
                "roller_x_gait_at_rest",
            ],
        ],
        columns=[
            "cause_id",
            "title",
            "description",
            "evidence",
            "paper_value",
            "ours",
            "difference",
            "hypotheses",
            "claims",
        ],
    ).to_csv(paths["causes"], index=False)
    pd.DataFrame(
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
            {"kind": "numeric", "pads": "d1=d2", "quantity": "max|x(r) - x(r_bar)|", "residual": 0.0},
        ]
    ).to_csv(paths["symmetry"], index=False)
    pd.DataFrame(
        [
            ["Sec. 4.2 (Eq. 22)", "x:drift_y", "0", "0", True, ""],
            [
                "Sec. 4.2 (Eq. 22)",
                "x:drift_x",
                "(-mu*sin(phi1)**2 - nu*cos(phi1)**2)/M",
                "(-mu*cos(2*phi1) - mu + nu*cos(2*phi1) - nu)/(2*M)",
                False,
                "agrees with the derivation after mu and nu swapped",
            ],
        ],
        columns=["location", "term", "printed", "derived", "agrees", "note"],
    ).to_csv(paths["erratum"], index=False)
    pd.DataFrame(
        [[2, "general", "x", "drift_x", "-mu/M"]], columns=["n_links", "pads", "equation", "term", "expression"]
    ).to_csv(paths["terms"], index=False)
    for info in FIGURES:
        paths[info.key] = d / f"{info.key}.png"
        _png(paths[info.key])
    for name, dur in (("y_gait", 30.0), ("x_gait", 120.0)):
        paths[name] = d / f"{name}.csv"
        write_csv(_sim(dur), paths[name])  # with its sidecar: the comparison reads it verified
    bench = []
    for job, secs in (("derive_equations", 2.5), ("plot_fig05", 1.25)):
        bench.append(d / f"{job}.tsv")
        bench[-1].write_text(f"s\th:m:s\tmax_rss\n{secs}\t0:00:01\t100\n")
    return paths, bench


def _build(inputs, tmp_path, cfg=None, **extra):
    paths, bench = inputs
    out = tmp_path / "report" / "index.html"
    extra.setdefault("paper_run", tmp_path / "no-paper-run")
    report.write_report(
        paths,
        cfg or check_config({}),
        paper_defaults(),
        bench,
        out,
        root=tmp_path,
        command="snakemake --cores 2",
        cores=2,
        **extra,
    )
    return out, out.read_text()


def test_report_is_complete_offline_and_readable_by_all(inputs, tmp_path):
    out, text = _build(inputs, tmp_path)
    assert stat.S_IMODE(out.stat().st_mode) == 0o644
    for info in FIGURES:
        assert f'id="{info.key}"' in text
    assert text.count('src="data:image/png;base64,') == len(FIGURES)
    assert not re.search(r"""(src|href)\s*=\s*['"]?(https?:)?//""", text)
    assert not re.search(r"<script[^>]*\bsrc=", text) and "<link" not in text
    assert 'id="claim-y_gait_net_y"' in text and 'href="#claim-y_gait_net_y"' in text
    # provenance: command, cores, total job time of the benchmark files, every job listed
    assert "snakemake --cores 2" in text and "3.8 s of job time over 2 jobs" in text
    assert "derive_equations" in text and "plot_fig05" in text


def test_the_top_lists_the_divergences_then_the_counts(inputs, tmp_path):
    _, text = _build(inputs, tmp_path)
    top = text[text.index('id="summary"') : text.index('id="divergences"')]
    # one divergence: the failing finding (roller) is not the paper's and its cause is not counted
    assert "1 cause for the 1 paper row not reproduced (1 distinct sentence)" in top and "1 unexplained" in top
    row = top[top.index("<tbody>") : top.index("</tbody>")]
    assert row.count("<tr>") == 1
    assert "the net motion along the y direction" in row and "<math" in row  # the quote, its LaTeX typeset
    assert "0.372; −0.452 m" in row and "0.380; −0.430 m" in row and "+2.2%; −4.8%" in row
    assert 'href="#cause-slope"' in row and "keeps energy" not in row
    # counts, secondary: paper numbers prop1 ok, y_gait_net_y not; statements: pads; findings 0 of 1; formulas 1 of 2
    counts = top[top.index('class="counts"') :]
    assert "printed numbers 1 of 2 reproduced" in counts and "statements 1 of 1" in counts
    assert "printed formulas 1 of 2 agree" in counts and "checks of our own 0 of 1 hold" in counts
    assert "mu" not in re.sub(r"<[^>]+>", "", row)  # no ASCII stand-ins


def test_every_claim_and_cause_link_resolves_and_every_row_is_on_the_page(inputs, tmp_path):
    paths, _ = inputs
    _, text = _build(inputs, tmp_path)
    ids = set(re.findall(r'id="([^"]+)"', text))
    links = set(re.findall(r'href="#((?:claim|cause)-[^"]+)"', text))
    assert links and links <= ids, links - ids
    claims = pd.read_csv(paths["claims"])
    assert {f"claim-{c}" for c in claims.claim_id} <= ids  # every row of claims.csv in a table


def test_the_top_says_what_reproduces_first(inputs, tmp_path):
    paths, _ = inputs
    claims = _claims()
    claims.loc[claims.claim_id == "prop1_x_even", "reproduced_value"] = "2e-12"
    claims.to_csv(paths["claims"], index=False)
    _, text = _build(inputs, tmp_path)
    top = text[text.index('id="summary"') : text.index('id="divergences"')]
    assert top.index("What reproduces") < top.index('class="top"')
    assert "Proposition 1 holds" in top and "largest residual 2e-12" in top


def test_the_divergences_show_size_evidence_and_hypotheses(inputs, tmp_path):
    _, text = _build(inputs, tmp_path)
    div = text[text.index('id="divergences"') : text.index('id="claims"')]
    assert "no single slope s matches both printed distances" in div and "μ and ν swapped" in div
    assert 'href="#err-1"' in div


def test_an_override_run_says_what_was_judged(inputs, tmp_path):
    paths, _ = inputs
    claims = _claims()
    claims.loc[claims.claim_id == "y_gait_net_y", ["status", "verdict", "cause"]] = ["qualitative", "not_judged", ""]
    claims.to_csv(paths["claims"], index=False)
    _, text = _build(inputs, tmp_path, cfg=check_config({"mu": 0.3}) | {"run": "mu_03"})
    top = text[text.index('id="summary"') : text.index('id="divergences"')]
    assert "0 causes" in top and "1 sentence whose value assumes" in top
    assert "<code>mu</code> = 0.3 (paper 0.5)" in top and "not judged" in top
    assert "printed numbers 1 of 1 reproduced" in top
    row = text[text.index('id="claim-y_gait_net_y"') : text.index("</tr>", text.index('id="claim-y_gait_net_y"'))]
    assert "not judged" in row


def test_reproduced_only_where_the_claims_are(inputs, tmp_path):
    paths, bench = inputs
    _, text = _build(inputs, tmp_path)
    fig03 = text[text.index('id="fig03"') : text.index("</figure>", text.index('id="fig03"'))]
    fig05 = text[text.index('id="fig05"') : text.index("</figure>", text.index('id="fig05"'))]
    assert 'badge reproduced">reproduced' in fig03
    assert "not reproduced" in fig05 and 'badge reproduced">reproduced<' not in fig05
    # the same figure flips when its claim is reproduced
    _claims(0.372, "reproduced").to_csv(paths["claims"], index=False)
    _, text = _build(inputs, tmp_path)
    fig05 = text[text.index('id="fig05"') : text.index("</figure>", text.index('id="fig05"'))]
    assert 'badge reproduced">reproduced<' in fig05


def test_figure_verdict_and_sections():
    by_id = {"a": {"verdict": "reproduced"}, "b": {"verdict": "not_reproduced"}}
    assert figure_verdict(["a"], by_id)["badge"] == "reproduced"
    assert figure_verdict(["a", "b"], by_id)["text"] == "partly reproduced (1 of 2 claims)"
    assert figure_verdict(["b"], by_id)["badge"] == "not_reproduced"
    assert figure_verdict([], by_id)["badge"] == "none"
    assert [paper_section(s) for s in ("Prop. 1, Fig. 3", "Eq. 25", "Sec. 4.5.2", "Sec. 4.6, Fig. 12a", "Eq. 29")] == [
        "4.3",
        "4.4",
        "4.5",
        "4.6",
        "4.5",
    ]


def test_erratum_typeset_as_mathml_with_the_difference_marked(inputs, tmp_path):
    _, text = _build(inputs, tmp_path)
    err = text[text.index('id="erratum"') : text.index('id="inputs"')]
    assert err.count("<math") >= 4 and 'class="diff"' in err
    assert "cos" in err and "(2" not in err.split('id="err-1"')[1].split("</tr>")[0]  # no cos(2 phi) in the row


def _paper_run(root, mu):
    run = root / "results" / "paper"
    (run / "analyse").mkdir(parents=True)
    (run / "simulate").mkdir()
    write_csv(_claims(0.372, "reproduced"), run / "analyse" / "claims.csv")  # read verified by the comparison
    (run / "analyse" / "run_config.yaml").write_text(yaml.safe_dump({**check_config({}), "mu": mu}))
    for name, dur in (("y_gait", 30.0), ("x_gait", 120.0)):
        write_csv(_sim(dur, drift=(0.0, -0.012, 0.0)), run / "simulate" / f"{name}.csv")
    return run


def test_override_run_is_compared_with_the_paper_run(inputs, tmp_path):
    paper = _paper_run(tmp_path, mu=0.5)
    _, text = _build(inputs, tmp_path, cfg=check_config({"run": "soft", "mu": 0.3, "nu": 2}), paper_run=paper)
    assert "<code>nu</code> = 2 (paper 1)" in text  # values as typed, not 2.0
    cmp = text[text.index('id="comparison"') : text.index('id="erratum"')]
    assert "<code>mu</code> = 0.3 (paper run: 0.5)" in cmp
    assert "trajectories of this run (soft) overlaid on paper run" in cmp
    assert 'class="num dv"' in cmp  # y_gait_net_y changed value and verdict
    _, text = _build(inputs, tmp_path, cfg=check_config({"run": "soft", "mu": 0.3}))
    assert "No paper run to compare with" in text


def test_write_comparison_page(tmp_path):
    a = _paper_run(tmp_path / "a", mu=0.5)
    b = _paper_run(tmp_path / "b", mu=0.3)
    out = write_comparison(a, b, tmp_path / "cmp.html")
    text = out.read_text()
    assert "<code>mu</code> = 0.3" in text and "data:image/png;base64," in text
    assert stat.S_IMODE(out.stat().st_mode) == 0o644
    with pytest.raises(FileNotFoundError, match="claims.csv not found"):
        write_comparison(a, tmp_path / "nothing", tmp_path / "x.html")


@pytest.mark.skipif(
    browser_check.chromium() is None, reason="Debian package chromium not installed (.ci/run installs it)"
)
def test_report_reads_well_in_headless_chromium(inputs, tmp_path):
    pytest.importorskip("playwright.sync_api")
    out, _ = _build(inputs, tmp_path)
    seen = browser_check.check_report(out, figure="#fig12")
    assert seen.problems() == []
    assert seen.client_width == browser_check.WIDTH
    assert len(seen.images) == len(FIGURES) and set(seen.animations) == {"anim-y", "anim-x"}
    assert [p.name for p in seen.screenshots] == ["screenshot_top.png", "screenshot_figure.png"]
    assert all(p.exists() and p.parent == out.parent for p in seen.screenshots)


def test_browser_check_reports_problems():
    seen = browser_check.BrowserCheck(
        scroll_width=1400,
        client_width=1280,
        images=[[0, 0, "x"]],
        animations={"anim-y": False},
        requests=["https://example.org/a.js"],
        errors=["boom"],
    )
    problems = "\n".join(seen.problems())
    for text in ("scrolls sideways", "not decoded", "no MathML", "did not change frame", "left the file", "boom"):
        assert text in problems


def test_older_claims_and_benchmarks(inputs, tmp_path):
    paths, bench = inputs
    old = _claims().drop(columns=["kind", "measure", "cause"])
    old.to_csv(paths["claims"], index=False)
    del paths["causes"], paths["y_gait"], paths["x_gait"]
    paths["benchmarks"] = tmp_path / "benchmarks.csv"
    pd.DataFrame({"case": ["y-gait", "sweep"], "speedup": [3.0, 40.0], "notes": ["fair", "naive python"]}).to_csv(
        paths["benchmarks"], index=False
    )
    _, text = _build(inputs, tmp_path)
    top = text[text.index('id="divergences"') : text.index('id="claims"')]
    # without causes.csv every failing claim is its own entry, with the first sentence of its interpretation
    assert "net y of the y-gait" in top and "half a unit of the last digit." in top and "More text" not in top
    # without kind/measure: every claim is the paper's, numeric where its value is a number
    assert "printed numbers 1 of 3 reproduced" in text
    assert 'id="fig_speedups"' in text
    assert 'class="anim"' not in text  # no simulations passed: no animation, no error


def _engine_table(fine_error):
    """An engine check of two constant 'runs': MuJoCo = ours + 16 e (coarse) and + e (fine), order 4."""
    from paperrepro.studies.engine_check import QUANTITIES, engine_check

    t = np.linspace(0.0, 30.0, 4)
    ours = pd.DataFrame({"t": t, **{q: np.full_like(t, 0.25) for q in QUANTITIES}})
    runs = {h: ours + np.r_[0.0, [k * fine_error] * len(QUANTITIES)] for h, k in ((1e-2, 16.0), (5e-3, 1.0))}
    return engine_check({"y_gait": ours}, {"y_gait": {h: df.assign(t=t) for h, df in runs.items()}})


def test_independent_engine_section_is_generated_from_its_table(inputs, tmp_path):
    paths, _ = inputs
    _, text = _build(inputs, tmp_path)
    assert 'id="engine"' not in text  # no table, no section
    paths["engine_check"] = tmp_path / "engine_check.csv"
    _engine_table(2e-8).to_csv(paths["engine_check"], index=False)
    _, text = _build(inputs, tmp_path)
    section = text[text.index('<section id="engine"') : text.index("</section>", text.index('<section id="engine"'))]
    assert "<h2>Independent engine</h2>" in section and "<table" in section and 'href="#engine"' in text
    sentence = re.search(r'<p id="engine-sentence">(.*?)</p>', section).group(1)
    assert "y-gait (t = 30 s) within 2.0e-08" in sentence and "h = 0.005 s" in sentence
    assert "order 4.00 to 4.00" in sentence and "shrink," in sentence
    _engine_table(3e-5).to_csv(paths["engine_check"], index=False)  # another table, another sentence
    _, text = _build(inputs, tmp_path)
    assert "within 3.0e-05" in text and "within 2.0e-08" not in text


def test_provenance_says_whether_the_environment_matches_the_lock(inputs, tmp_path):
    paths, _ = inputs
    _, text = _build(inputs, tmp_path)
    assert "environment not recorded for this run" in text
    paths["environment"] = tmp_path / "environment.csv"
    rows = [["numpy", "2.4.6", "2.4.6", "match"], ["rich", "not installed", "15.0.0", "not in lock"]]
    pd.DataFrame(rows, columns=["package", "locked", "installed", "status"]).to_csv(paths["environment"], index=False)
    _, text = _build(inputs, tmp_path)
    assert "environment matches requirements.lock (1 package)" in text
    rows[0] = ["numpy", "2.4.6", "2.5.0", "differs"]
    pd.DataFrame(rows, columns=["package", "locked", "installed", "status"]).to_csv(paths["environment"], index=False)
    _, text = _build(inputs, tmp_path)
    env = text[text.index('id="environment"') : text.index("</li>", text.index('id="environment"'))]
    assert "environment differs from requirements.lock in 1 of 1 packages: numpy 2.5.0 (locked 2.4.6)" in env
    assert "<td>numpy</td><td>2.5.0</td><td>2.4.6</td>" in env and "rich" not in env.split("<table>")[1]


def test_findings_are_badged_by_what_they_show_about_the_paper():
    from paperrepro.present.claims_view import finding_badge

    assert finding_badge("theta_gait_turns", "reproduced") == ("finding-refutes", "refutes the paper")
    assert finding_badge("engine_agrees_x_gait", "reproduced") == ("finding-supports", "supports the paper")
    assert finding_badge("roller_x_gait_at_rest", "not_reproduced") == ("finding-refutes", "refutes the paper")
    assert finding_badge("printed_y_gait_net_y", "not_reproduced") == ("none", "does not hold")


def test_the_navigation_indexes_every_figure(inputs, tmp_path):
    _, text = _build(inputs, tmp_path)
    index = re.search(r'<nav id="figure-index"[^>]*>(.*?)</nav>', text, re.S).group(1)
    links = re.findall(r'<a href="#([^"]+)">', index)
    assert sorted(links) == sorted(info.key for info in FIGURES)
    assert all(f'<figure id="{key}">' in text for key in links)
    assert '<a href="#fig05">Fig. 5</a>' in index


def test_a_paper_run_report_is_built_without_sympy_or_matplotlib(inputs, tmp_path):
    """build_report reads the MathML typeset beside the derivation: in a fresh interpreter, building a paper
    run's report (figures are files it embeds) loads neither sympy nor matplotlib."""
    import json
    import subprocess
    import sys

    from paperrepro.present.erratum_view import typeset_erratum
    from paperrepro.present.terms_view import typeset_terms

    paths, bench = inputs
    paths = dict(paths)
    for key, typeset in (("erratum", typeset_erratum), ("terms", typeset_terms)):
        paths[f"{key}_typeset"] = tmp_path / f"{key}_typeset.csv"
        typeset(pd.read_csv(paths[key])).to_csv(paths[f"{key}_typeset"], index=False)
    job = {"paths": {k: str(v) for k, v in paths.items()}, "bench": [str(b) for b in bench], "root": str(tmp_path)}
    code = (
        "import json, sys\n"
        "from paperrepro.config import check_config, paper_defaults\n"
        "from paperrepro.present import report\n"
        f"job = json.loads({json.dumps(json.dumps(job))})\n"
        "report.write_report(job['paths'], check_config({}), paper_defaults(), job['bench'],\n"
        "    job['root'] + '/report/index.html', root=job['root'], paper_run=job['root'] + '/no-paper-run')\n"
        "print(json.dumps(sorted({'sympy', 'matplotlib'} & set(sys.modules))))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == []
    assert "<math" in (tmp_path / "report" / "index.html").read_text()
