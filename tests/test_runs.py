"""paperrepro.open_run: a finished run's tables and files from Python, on a small fake run folder."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

import paperrepro
from paperrepro.io import DamagedFile, write_csv, write_meta, write_yaml
from paperrepro.paths import run_paths
from paperrepro.runs import find_project


@pytest.fixture
def project(tmp_path):
    """A project folder with one run ``paper``: config, claims, causes, erratum, one simulation, a figure, the report."""
    paths = run_paths("paper", tmp_path)
    for stage in ("analyse", "derive", "simulate", "figures"):
        (paths.results / stage).mkdir(parents=True)
    write_yaml({"run": "paper", "mu": 1.0, "nu": 10.0}, paths.run_config)
    write_csv(
        pd.DataFrame({"claim_id": ["y_gait_net_y"], "status": ["not_reproduced"]}), paths.file("analyse", "claims.csv")
    )
    write_csv(pd.DataFrame({"cause_id": ["slope"], "claims": ["y_gait_net_y"]}), paths.file("analyse", "causes.csv"))
    write_csv(pd.DataFrame({"term": ["drift_x"], "agrees": [True]}), paths.file("derive", "erratum.csv"))
    t = np.linspace(0.0, 1.0, 11)
    sim = pd.DataFrame({"t": t, "x": 0 * t, "y": -0.38 * t, "theta": 0 * t, "phi": np.sin(t)})
    write_csv(sim, paths.file("simulate", "y_gait.csv"))
    paths.file("figures", "fig05.png").write_bytes(b"\x89PNG")
    write_meta(paths.file("figures", "fig05.png"))  # as a plot job records it
    paths.report.parent.mkdir(parents=True)
    paths.report.write_text("<html></html>")
    (tmp_path / "results" / "symbolic").mkdir()  # the shared cache is not a run
    (tmp_path / "Snakefile").write_text("")  # what marks the project's root (find_project)
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text("")
    return tmp_path


def test_open_run_reads_each_table_and_path(project):
    r = paperrepro.open_run("paper", root=project)
    assert r.name == "paper" and r.config == {"run": "paper", "mu": 1.0, "nu": 10.0}
    assert list(r.claims.claim_id) == ["y_gait_net_y"] and list(r.causes.cause_id) == ["slope"]
    assert bool(r.erratum.agrees.iloc[0]) is True
    assert_allclose(r.simulation("y_gait").y.iloc[-1], -0.38, rtol=0, atol=1e-12)
    assert r.experiments == ["y_gait"] and r.figures == ["fig05"]
    assert r.figure("fig05") == r.figure("fig05.png") == project / "results/paper/figures/fig05.png"
    assert r.figure("fig5") == r.figure("Fig. 5") == r.figure("Figure 5") == r.figure("fig05")
    assert r.report == project / "report/paper/index.html"


def test_open_run_by_folder_path(project):
    r = paperrepro.open_run(project / "results" / "paper")
    assert r.name == "paper" and r.experiments == ["y_gait"]
    with pytest.raises(FileNotFoundError, match="is not a run folder"):
        paperrepro.open_run(project / "results" / "other")


def test_unknown_run_experiment_figure_say_what_exists(project):
    with pytest.raises(FileNotFoundError, match=r"no run 'soft' under .*results; runs there: paper$"):
        paperrepro.open_run("soft", root=project)
    with pytest.raises(FileNotFoundError, match="runs there: none"):
        paperrepro.open_run("paper", root=project / "elsewhere")
    r = paperrepro.open_run("paper", root=project)
    with pytest.raises(ValueError, match=r"unknown experiment 'y_giat'; run 'paper' has: y_gait$"):
        r.simulation("y_giat")
    with pytest.raises(FileNotFoundError, match="no simulation 'x_gait' yet"):
        r.simulation("x_gait")
    with pytest.raises(ValueError, match=r"unknown figure 'fig99'; run 'paper' has: fig05$"):
        r.figure("fig99")
    with pytest.raises(FileNotFoundError, match="no figure 'fig06' yet"):
        r.figure("fig06")
    (project / "report/paper/index.html").unlink()
    with pytest.raises(FileNotFoundError, match="no report yet"):
        _ = r.report


@pytest.mark.parametrize("sub", [".", "notebooks", "notebooks/deep/er", "results/paper/figures"])
def test_open_run_finds_the_project_from_a_folder_inside_it(project, sub, monkeypatch):
    (project / sub).mkdir(parents=True, exist_ok=True)
    monkeypatch.chdir(project / sub)
    r = paperrepro.open_run("paper")
    assert r.folder.resolve() == (project / "results" / "paper").resolve()
    with pytest.raises(FileNotFoundError, match=r"no run 'soft' under .*results.*; runs there: paper$"):
        paperrepro.open_run("soft")


def test_open_run_outside_a_project_says_where_it_looked(tmp_path, monkeypatch):
    (tmp_path / "a" / "b").mkdir(parents=True)
    (tmp_path / "a" / "Snakefile").write_text("")  # a Snakefile without config/config.yaml is not the project
    monkeypatch.chdir(tmp_path / "a" / "b")
    with pytest.raises(FileNotFoundError, match="no project folder") as info:
        paperrepro.open_run("paper")
    message = str(info.value)
    assert str(tmp_path / "a" / "b") in message and str(tmp_path / "a") in message and "root=" in message
    root, looked = find_project(tmp_path / "a" / "b")
    assert root is None and looked[:2] == [tmp_path.resolve() / "a" / "b", tmp_path.resolve() / "a"]
    assert looked[-1] == Path("/")


def test_run_is_read_only_and_tables_are_copies(project):
    r = paperrepro.open_run("paper", root=project)
    with pytest.raises(AttributeError, match="read-only"):
        r.name = "other"
    r.config["mu"] = 99.0
    claims = r.claims
    claims.loc[0, "status"] = "reproduced"
    assert r.config["mu"] == 1.0 and r.claims.status.iloc[0] == "not_reproduced"


def test_open_run_is_loaded_lazily():
    code = "import sys, paperrepro; a = 'paperrepro.runs' in sys.modules; paperrepro.open_run; print(a, 'paperrepro.runs' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "True"]
    with pytest.raises(AttributeError, match="no attribute 'open_runs'"):
        _ = paperrepro.open_runs


@pytest.mark.e2e
def test_open_run_reads_a_real_run(tiny_project):
    """The tiny end-to-end run, opened by name: each table as the workflow wrote it."""
    r = paperrepro.open_run("tiny", root=tiny_project)
    folder = tiny_project / "results" / "tiny"
    want = pd.read_csv(folder / "simulate" / "y_gait.csv")
    assert_allclose(r.simulation("y_gait")[["t", "y"]].to_numpy(), want[["t", "y"]].to_numpy(), rtol=0, atol=0)
    assert r.config["run"] == "tiny"
    assert list(r.claims.claim_id) == list(pd.read_csv(folder / "analyse" / "claims.csv").claim_id)
    assert {"y_gait", "x_gait"} <= set(r.experiments) and "fig05" in r.figures
    assert r.report == tiny_project / "report" / "tiny" / "index.html"


def _one_line_refusal(call, match):
    with pytest.raises(DamagedFile, match=match) as info:
        call()
    assert "\n" not in str(info.value) and "rebuild it with: snakemake" in str(info.value)


@pytest.mark.parametrize(
    "damage, match",
    [
        (lambda p: p.with_name(".y_gait.csv.meta.json").unlink(), "has no record of how it was written"),
        (lambda p: p.with_name(".y_gait.csv.meta.json").write_text("{garbled"), "its record .* is not readable"),
        (lambda p: p.write_bytes(p.read_bytes()[: len(p.read_bytes()) // 3]), "damaged .its bytes differ"),
        (lambda p: p.write_text(p.read_text().replace("-0.38", "nan")), "damaged .its bytes differ"),
    ],
    ids=["sidecar deleted", "sidecar garbled", "truncated", "NaN-filled"],
)
def test_open_run_refuses_a_damaged_table_in_one_line(project, damage, match):
    r = paperrepro.open_run("paper", root=project)
    damage(run_paths("paper", project).file("simulate", "y_gait.csv"))
    _one_line_refusal(lambda: r.simulation("y_gait"), match)


def test_open_run_refuses_paths_outside_and_folders(project):
    r = paperrepro.open_run("paper", root=project)
    with pytest.raises(ValueError, match="unknown experiment '../analyse/claims'"):
        r.simulation("../analyse/claims")
    sim = run_paths("paper", project).file("simulate", "y_gait.csv")
    sim.unlink()
    sim.mkdir()
    _one_line_refusal(lambda: r.simulation("y_gait"), "a folder, not a file")
    figure = run_paths("paper", project).file("figures", "fig05.png")
    figure.write_bytes(b"\x89PNG edited")
    _one_line_refusal(lambda: r.figure("fig05"), "damaged")
