"""The catalogue: standard library only, every key in the schema, every figure input made by a rule."""

import ast
import importlib
import subprocess
import sys

import pytest

from paperrepro.catalogue import (
    EXPERIMENTS,
    FIGURES,
    REPORT_TABLES,
    ROBUSTNESS_KEYS,
    SWEEP_KEYS,
    SYMBOLIC,
    experiment_params,
    figure_name,
    figure_params,
    n_links,
)
from paperrepro.catalogue.claims import CLAIM_EXPERIMENTS, CLAIM_TABLES, CLAIMS
from paperrepro.catalogue.experiments import simulation_batches
from paperrepro.catalogue.figures import STAGES, figure_sheets
from paperrepro.config import load_schema

from .conftest import ROOT, copy_workflow

CATALOGUE = ROOT / "src" / "paperrepro" / "catalogue"
SCHEMA_KEYS = set(load_schema()["properties"])


def test_catalogue_imports_only_the_standard_library():
    """The catalogue is read at parse time; so is paths.py, which it may use and which must stay stdlib-only too."""
    allowed = set(sys.stdlib_module_names) | {"paperrepro"}
    for path in CATALOGUE.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
            if isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module]
            for name in names:
                assert name.split(".")[0] in allowed, f"{path.name} imports {name}"
                if name.startswith("paperrepro"):  # itself, or the paths module (standard library only too)
                    assert name.startswith(("paperrepro.catalogue", "paperrepro.paths")), f"{path.name} imports {name}"


def test_catalogue_import_loads_no_heavy_module():
    code = "import sys, paperrepro.catalogue; print(sorted({m.split('.')[0] for m in sys.modules}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    for heavy in ("numpy", "pandas", "sympy", "scipy", "matplotlib", "yaml"):
        assert f"'{heavy}'" not in out


@pytest.mark.parametrize("group", ["experiments", "figures", "claims", "sweeps"])
def test_every_config_key_exists_in_the_schema(group):
    keys = {
        "experiments": {k for e in EXPERIMENTS.values() for k in e.keys},
        "figures": {k for f in FIGURES.values() for k in f.keys},
        "claims": {k for c in CLAIMS for k in c.depends},
        "sweeps": set(SWEEP_KEYS),
    }[group]
    assert keys and keys <= SCHEMA_KEYS, sorted(keys - SCHEMA_KEYS)


# the rules whose params carry a copy of the whole config: recorded, shown, or judged against the paper's
# values (the claims), not what a computation reads
_WHOLE_CONFIG_RULES = {"record_config", "build_report", "compute_claims"}


def _job_params(project, cfg, api):
    """``{(rule, wildcards): params}`` of every job Snakemake plans for ``all`` and ``robustness``.

    Snakemake's public API prints the DAG only as text; the jobs' evaluated ``params`` (what decides
    a rerun) are read from the workflow object it builds, the same object ``--dry-run`` walks.
    """
    from snakemake.settings.enums import Quietness
    from snakemake.settings.types import ConfigSettings, DAGSettings, OutputSettings, ResourceSettings

    with api.SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as sm:
        wapi = sm.workflow(
            resource_settings=ResourceSettings(cores=1),
            config_settings=ConfigSettings(config=cfg),
            snakefile=project / "Snakefile",
            workdir=project,
        )
        wapi.dag(DAGSettings(targets={"all", "robustness"}, forceall=True))
        workflow = wapi._workflow
        workflow._prepare_dag(forceall=True, ignore_incomplete=True, lock_warn_only=True)
        workflow._build_dag()
        return {
            (job.rule.name, str(sorted(job.wildcards.items()))): dict(job.params)
            for job in workflow.dag.jobs
            if job.rule.name not in _WHOLE_CONFIG_RULES
        }


def _other_value(key, value, prop):
    """Values of ``key`` other than ``value`` inside the schema's range (candidates, nearest first)."""
    if "enum" in prop:
        return [v for v in prop["enum"] if v != value]
    if prop["type"] == "integer":
        return [value + 1, value - 1]
    return [v for v in (value * 1.01, value * 0.99, value + 0.01, value - 0.01, value / 2, value * 2) if v != value]


def test_every_schema_key_reaches_a_rule(tmp_path):
    """Every key a user can set changes some job's params (so a change reruns it), not only validated.

    Each key is moved, alone, to another valid value; Snakemake's jobs for the reproduce and the
    robustness targets are planned for both configs; some job's params must differ. The whole-config
    copies of the recorded config, the claims and the report do not count. Found ``sensitivity_n``,
    ``optimise_maxiter`` and the sweep's slope axis validated but read by no rule.
    """
    from snakemake import api

    from paperrepro.config import ConfigError, check_config

    from .conftest import TINY

    project = copy_workflow(tmp_path)
    schema = load_schema()["properties"]
    base_cfg = TINY | {"run": "keys"}
    base = _job_params(project, base_cfg, api)
    full = check_config(base_cfg)
    unread = []
    for key in sorted(SCHEMA_KEYS - {"run"}):
        for value in _other_value(key, full[key], schema[key]):
            try:
                check_config(base_cfg | {key: value})
            except ConfigError:
                continue
            break
        else:
            pytest.fail(f"no other valid value of {key!r} found to try")
        if _job_params(project, base_cfg | {key: value}, api) == base:
            unread.append(key)
    assert unread == []


def test_the_robustness_keys_are_the_schemas():
    """The study's keys are exactly the schema's ``robustness_*`` keys: one added to the schema reaches it."""
    assert set(ROBUSTNESS_KEYS) == {k for k in SCHEMA_KEYS if k.startswith("robustness_")}


def test_params_pick_exactly_the_listed_keys(paper_cfg):
    assert set(experiment_params("roller_y_gait", paper_cfg)) == set(EXPERIMENTS["roller_y_gait"].keys)
    assert "mu" not in experiment_params("roller_y_gait", paper_cfg)  # the roller brings its own friction
    assert figure_params("fig09", paper_cfg) == {}
    assert figure_params("fig12", paper_cfg) == {"roller_mu": paper_cfg["roller_mu"], "roller_nu": 10000.0}
    with pytest.raises(KeyError, match="unknown experiment 'nope'"):
        experiment_params("nope", paper_cfg)
    with pytest.raises(KeyError, match="unknown figure 'fig99'"):
        figure_params("fig99", paper_cfg)


@pytest.mark.parametrize("typed", ["fig5", "fig05", "Fig. 5", "fig. 5", "Figure 5", "FIG5", "fig05.png", " fig5 "])
def test_a_paper_figure_is_named_as_the_paper_prints_it(typed):
    assert figure_name(typed) == "fig05"


def test_figure_names_other_than_the_papers_pass_unchanged():
    assert figure_name("Fig. 12") == "fig12" and figure_name("fig2") == "fig02"
    assert all(figure_name(name) == name for name in FIGURES)
    assert figure_name("theta_gait.png") == "theta_gait" and figure_name("fig5x") == "fig5x"


def test_experiment_links_and_claim_inputs():
    assert n_links("three_link_y_gait") == 3 and n_links("y_gait") == 2
    assert set(CLAIM_EXPERIMENTS) <= set(EXPERIMENTS)
    readable = {"derivation", *CLAIM_EXPERIMENTS, *CLAIM_TABLES}
    for claim in CLAIMS:
        assert set(claim.reads) <= readable, (claim.claim_id, set(claim.reads) - readable)
    for path in CLAIM_TABLES.values():
        stage, _, filename = path.partition("/")
        assert stage in STAGES and "/" not in filename
    assert {e.kind for e in EXPERIMENTS.values()} == {
        "viscous",
        "roller",
        "roller_exact",
        "three_link",
        "mujoco",
        "theta",
    }
    mujoco = {name for name, e in EXPERIMENTS.items() if e.kind == "mujoco"}
    assert mujoco == {
        "mujoco_y_gait",
        "mujoco_x_gait",
        "mujoco_theta_gait",
    }  # DESIGN.md; their rule writes mujoco_<gait>_cycles.csv too
    assert all({"cycles", "mujoco_step"} <= set(EXPERIMENTS[m].keys) for m in mujoco)


def test_figures_7_and_11_come_from_the_mujoco_runs():
    for fig, gait in (("fig07", "y_gait"), ("fig11", "x_gait")):
        assert set(FIGURES[fig].inputs.values()) == {
            ("simulate", f"mujoco_{gait}.csv"),
            ("simulate", f"mujoco_{gait}_cycles.csv"),
        }
    assert REPORT_TABLES["engine_check"] == ("analyse", "engine_check.csv")


def test_figure_entries_are_complete():
    keys = [f.report_key for f in FIGURES.values()]
    assert len(set(keys)) == len(keys), "two figures share a report key"
    for name, fig in FIGURES.items():
        assert (ROOT / "workflow" / "report" / fig.caption).is_file(), f"{name}: no caption {fig.caption}"
        for stage, filename in [*fig.inputs.values(), *REPORT_TABLES.values()]:
            assert stage in STAGES or stage == SYMBOLIC, f"{name}: unknown stage {stage!r}"
            assert "/" not in filename


@pytest.mark.parametrize("name", list(FIGURES))
def test_figure_function_exists(name):
    module, _, attr = FIGURES[name].function.rpartition(".")
    assert callable(getattr(importlib.import_module(module), attr))


def test_every_figure_input_is_made_by_a_rule(tmp_path):
    """A dry run for every figure and report table succeeds only if some rule makes each input."""
    copy_workflow(tmp_path)
    targets = [f"results/paper/figures/{name}.png" for name in FIGURES]
    targets += [  # the shared symbolic stage lives in results/symbolic/, every other under the run
        f"results/{SYMBOLIC}/{file}" if stage == SYMBOLIC else f"results/paper/{stage}/{file}"
        for stage, file in REPORT_TABLES.values()
    ]
    cmd = [sys.executable, "-m", "snakemake", *targets, "-n", "--cores", "1"]
    proc = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    assert all(f"plot_{sheet}" in out for sheet in figure_sheets()), out[-2000:]


def test_every_simulation_is_in_one_batch_of_one_derivation():
    """Each non-MuJoCo experiment runs in exactly one simulate_<batch> job, whose experiments read one model."""
    batches = simulation_batches()
    members = [name for names in batches.values() for name in names]
    assert sorted(members) == sorted(n for n, e in EXPERIMENTS.items() if e.kind != "mujoco")
    for batch, names in batches.items():
        assert len({EXPERIMENTS[n].n_links for n in names}) == 1, batch


def test_every_figure_is_on_one_sheet():
    sheets = figure_sheets()
    assert sorted(n for names in sheets.values() for n in names) == sorted(FIGURES)
    assert not set(sheets) & {"figure", "figures"}  # rule names plot_<sheet> stay distinct from the script's


# --- the claims catalogue's data file ------------------------------------------------------------------

_ENTRY = """
[inputs]
experiments = ["y_gait"]

[key_sets]
PADS = ["pad"]

[[group]]
number = "4.4"
title = "Sec. 4.4"

[[group.claim]]
id = "y_gait_net_y"
section = "Sec. 4.4.4"
kind = "paper"
measure = "numeric"
tolerance = "printed"
value = "0.372"
description = "y Delta = 0.372"
where = "Sec. 4.4.4"
quote = '''
net motion along the y direction at the
end of the gait is $y\\Delta = 0.372$.'''
depends = ["PADS", "mu"]
reads = ["y_gait"]
perturbation = "y_gait_scaled_to_paper"
"""


def test_a_catalogue_entry_is_read_with_its_named_fields():
    from paperrepro.catalogue.claims import parse_catalogue

    cat = parse_catalogue(_ENTRY)
    (c,) = cat.claims
    assert (c.claim_id, c.check, c.tolerance, c.value, c.group) == (
        "y_gait_net_y",
        "y_gait_net_y",
        "printed",
        "0.372",
        "4.4",
    )
    assert c.quote == "net motion along the y direction at the end of the gait is $y\\Delta = 0.372$."  # wrap collapsed
    assert c.depends == ("pad", "mu") and c.reads == ("y_gait",)
    assert [(g.number, g.claims) for g in cat.groups] == [("4.4", ("y_gait_net_y",))]


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (('tolerance = "printed"', 'tolerance = "printed"\ntolerence = "printed"'), r"unknown field 'tolerence'"),
        (('tolerance = "printed"', 'tolerance = "half a digit"'), r"tolerance 'half a digit' is not one of .*printed"),
        (('perturbation = "y_gait_scaled_to_paper"\n', ""), r"claim 'y_gait_net_y': missing field 'perturbation'"),
        (("quote = '''", "nquote = '''"), r"unknown field 'nquote'"),
        (('reads = ["y_gait"]', 'reads = ["x_gait"]'), r"reads x_gait, which rule compute_claims does not read"),
        (('depends = ["PADS", "mu"]', 'depends = ["GAIT"]'), r"unknown key set 'GAIT'"),
        (('kind = "paper"', 'kind = "papers"'), r"kind 'papers' is not one of paper, finding"),
        (("[inputs]", "[input]"), r"unknown table 'input'"),
        (
            ('id = "y_gait_net_y"', 'id = "y_gait_net_y"\nid = "x"'),
            r"claims.toml: Cannot overwrite a value \(at line 14",
        ),
    ],
)
def test_a_faulty_catalogue_entry_is_refused_with_the_entry_named(change, message):
    from paperrepro.catalogue.claims import CatalogueError, parse_catalogue

    old, new = change
    assert old in _ENTRY
    with pytest.raises(CatalogueError, match=message):
        parse_catalogue(_ENTRY.replace(old, new, 1))


def test_a_claim_listed_twice_is_refused():
    from paperrepro.catalogue.claims import CatalogueError, parse_catalogue

    twice = _ENTRY + _ENTRY[_ENTRY.index("[[group.claim]]") :]
    with pytest.raises(CatalogueError, match=r"group 4.4, claim 'y_gait_net_y': duplicate id"):
        parse_catalogue(twice)


def test_a_claim_without_its_check_function_is_named(monkeypatch):
    import paperrepro.studies.claims  # noqa: F401  (registers every check)
    from paperrepro.catalogue import claims

    claims.verify_checks()
    monkeypatch.delitem(claims.CHECKS, "y_gait_net_y")
    with pytest.raises(claims.CatalogueError, match=r"no @check function for y_gait_net_y \(check 'y_gait_net_y'\)"):
        claims.verify_checks()


def test_the_catalogue_groups_are_the_reports_in_the_papers_order():
    """Each entry sits in the group the report shows its row in, and the groups follow the paper."""
    from paperrepro.catalogue.claims import CLAIMS, GROUPS
    from paperrepro.present.claims_view import paper_section

    assert [(c.claim_id, c.group) for c in CLAIMS] == [(c.claim_id, paper_section(c.section)) for c in CLAIMS]
    numbers = [tuple(int(p) for p in g.number.split(".")) for g in GROUPS]
    assert numbers == sorted(numbers) and len(set(numbers)) == len(numbers)
    assert [cid for g in GROUPS for cid in g.claims] == [c.claim_id for c in CLAIMS]


def test_every_printed_value_is_stated_as_printed():
    """A printed number keeps its printed text (its precision is the tolerance of the rule ``printed``)."""
    from paperrepro.catalogue.claims import CLAIMS, PAPER, printed_tolerance

    for c in CLAIMS:
        if c.measure == "numeric" and c.tolerance == "printed" and c.claim_id in PAPER:
            assert isinstance(PAPER[c.claim_id], str) and printed_tolerance(PAPER[c.claim_id]) > 0
    assert PAPER["y_gait_net_y"] == "0.372" and PAPER["fig4_example"] == {"dL": "-1/3", "ratio": "1/2"}
