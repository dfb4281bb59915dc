"""End-to-end: snakemake on a tiny config in a temporary directory (marker e2e)."""

import subprocess
import sys

import pandas as pd
import pytest

from .conftest import run_snakemake

pytestmark = pytest.mark.e2e


@pytest.fixture(scope="module")
def project(tiny_project):
    return tiny_project


@pytest.fixture(scope="module")
def tiny_run(tiny_project):
    return tiny_project / "results" / "tiny"


def run(project, *args, config=None, check=True):
    return run_snakemake(project, *args, config=config, check=check)


def test_tiny_run_makes_the_contract_files(tiny_run):
    terms = pd.read_csv(tiny_run / "derive" / "reduced_terms.csv")
    assert list(terms.columns) == ["n_links", "pads", "equation", "term", "expression"]
    err = pd.read_csv(tiny_run / "derive" / "erratum.csv")
    assert list(err.columns) == ["location", "term", "printed", "derived", "agrees", "note"]
    for exp, end in [
        ("fig3_forward", 2.0),
        ("fig3_reverse", 2.0),
        ("y_gait", 4.0),
        ("x_gait", 16.0),
        ("roller_y_gait", 4.0),
        ("roller_x_gait", 16.0),
    ]:
        df = pd.read_csv(tiny_run / "simulate" / f"{exp}.csv")
        assert {"t", "x", "y", "theta", "phi"} <= set(df.columns)
        assert df.t.iloc[0] == 0.0 and abs(df.t.iloc[-1] - end) < 1e-9
        assert len(df) == round(end / 0.01) + 1
    assert (tiny_run.parent / "symbolic" / "upm_n2.pkl").exists()


def test_tiny_run_analysis_figures_report(tiny_run):
    from paperrepro.studies.claims import CLAIM_COLUMNS

    claims = pd.read_csv(tiny_run / "analyse" / "claims.csv")
    assert list(claims.columns) == CLAIM_COLUMNS
    design_ids = {
        "prop1_x_even",
        "prop1_y_odd",
        "prop1_theta_odd",
        "table1_unique_choice",
        "pads_y_gait",
        "pads_x_gait",
        "y_gait_net_y",
        "y_gait_net_x_theta",
        "drift_time_constants",
        "locked_duration",
        "x_gait_net_x",
        "x_gait_net_y",
        "x_gait_net_theta",
        "roller_y_gait_no_motion",
        "roller_x_gait_larger",
    }
    assert design_ids <= set(claims.claim_id)
    assert set(claims.status) <= {"reproduced", "not_reproduced", "qualitative"}
    # tiny gaits change the paper's parameters: their paper values are not judged
    assert claims.set_index("claim_id").loc["y_gait_net_y", "status"] == "qualitative"
    sym = pd.read_csv(tiny_run / "analyse" / "symmetry.csv")
    assert {"symbolic", "numeric"} == set(sym.kind)
    for n in ("02", "03", "04", "05", "06", "07", "08", "09", "10", "11"):
        assert (tiny_run / "figures" / f"fig{n}.png").stat().st_size > 1000
    html = (tiny_run.parents[1] / "report" / "tiny" / "index.html").read_text()
    assert "claims reproduced" in html and html.count("data:image/png;base64,") >= 10


def test_bad_config_fails_before_any_rule(project):
    proc = run(project, config={"mu": -1, "run": "bad"}, check=False)
    assert proc.returncode != 0
    assert "config key 'mu' = -1.0 is out of range: must be a number >= 0" in proc.stderr
    assert not (project / "results" / "bad").exists()


def test_one_letter_overrides_name_the_run(project):
    """DESIGN.md's override keys M, J, L, d, s parse on the command line (snakemake#3015 guard)."""
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "snakemake",
            "-n",
            "--cores",
            "1",
            "--config",
            "mass=2",
            "pad=0.5",
            "slope=4",
            "inertia=0.1",
            "half_length=1.5",
        ],
        cwd=project,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "results/M-2_J-0.1_L-1.5_d-0.5_s-4/" in proc.stdout
    assert not (project / "results" / "M-2_J-0.1_L-1.5_d-0.5_s-4").exists()
