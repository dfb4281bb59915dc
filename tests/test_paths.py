"""The one module that spells the project's folders (paperrepro.paths)."""

import sys
from pathlib import Path

import pytest

from paperrepro.paths import RESERVED_RUNS, STAGES, run_names, run_paths, symbolic_bench, symbolic_file


def test_run_paths_layout_relative_to_root(tmp_path):
    p = run_paths("soft", tmp_path)
    assert p.file("simulate", "y_gait.csv") == tmp_path / "results" / "soft" / "simulate" / "y_gait.csv"
    assert p.report == tmp_path / "report" / "soft" / "index.html"
    assert p.bench("compute_claims") == tmp_path / "logs" / "soft" / "bench" / "compute_claims.tsv"
    assert p.run_config == tmp_path / "results" / "soft" / "analyse" / "run_config.yaml"
    assert p.file("symbolic", "upm_n2.pkl") == symbolic_file("upm_n2.pkl", tmp_path)


def test_default_root_gives_the_relative_strings_snakemake_uses():
    assert str(run_paths("paper").file("analyse", "claims.csv")) == "results/paper/analyse/claims.csv"
    assert str(symbolic_bench("compile_kernels")) == "logs/symbolic/bench/compile_kernels.tsv"


def test_unknown_stage_is_refused():
    with pytest.raises(ValueError, match="unknown stage 'simulation'.*simulate"):
        run_paths("paper").file("simulation", "x.csv")


def test_run_names_skips_the_cache_hidden_folders_and_files(tmp_path):
    for name in ("paper", "soft", *RESERVED_RUNS, ".tmp"):
        (tmp_path / "results" / name).mkdir(parents=True)
    (tmp_path / "results" / "stray.csv").write_text("x\n")
    assert run_names(tmp_path) == ["paper", "soft"]
    assert run_names(tmp_path / "nowhere") == []


def test_stages_are_the_folders_a_run_has():
    assert set(STAGES) >= {"derive", "simulate", "analyse", "figures"}
    assert all(Path(s).name == s for s in STAGES)


def test_paths_module_imports_only_the_standard_library():
    import ast

    import paperrepro.paths as mod

    tree = ast.parse(open(mod.__file__).read())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import | ast.ImportFrom):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            for name in names:
                assert name.split(".")[0] in sys.stdlib_module_names | {"__future__"}, name
