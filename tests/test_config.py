"""Configuration validation: every bad input gives one message naming key and range; run names never collide."""

import math
import os
import re

import pytest
import yaml

from paperrepro.config import (
    CONFIG_FILE_MAX,
    RENAMED,
    ConfigError,
    check_config,
    check_recorded_run,
    check_run_folder,
    check_run_paths,
    load_config_file,
    load_schema,
    paper_defaults,
    readme_table,
    record_history,
    run_update,
)

from .conftest import ROOT, TINY


def test_config_yaml_holds_the_paper_defaults():
    with open(ROOT / "config" / "config.yaml") as fh:
        cfg = yaml.safe_load(fh)
    assert cfg == paper_defaults()
    assert check_config(cfg)["run"] == "paper"


def test_workflow_schema_is_the_packaged_schema():
    assert load_schema(ROOT / "workflow" / "schemas" / "config.schema.yaml") == load_schema()
    assert load_schema(ROOT / "src" / "paperrepro" / "data" / "config.schema.yaml") == load_schema()


def test_schema_documents_every_key_and_readme_shows_it():
    schema = load_schema()
    assert schema["additionalProperties"] is False
    readme = (ROOT / "config" / "README.md").read_text()
    assert readme_table(schema) in readme, "config/README.md is out of date: paste paperrepro.config.readme_table()"
    for key, spec in schema["properties"].items():
        assert spec.get("description") and spec.get("x-reason") and spec.get("x-symbol"), key
        if key != "run":
            assert "default" in spec and "type" in spec, key
        if spec.get("type") in ("number", "integer"):  # every number is bounded on both sides
            assert {"minimum", "exclusiveMinimum"} & set(spec) and {"maximum", "exclusiveMaximum"} & set(spec), key


def test_new_study_keys():
    cfg = check_config({})
    assert cfg["sensitivity_n"] == 8 and cfg["optimise_maxiter"] == 40
    with pytest.raises(
        ConfigError, match=r"config key 'sensitivity_n' = 9 is out of range: must be an integer >= 2 and <= 8"
    ):
        check_config({"sensitivity_n": 9})
    with pytest.raises(
        ConfigError, match=r"config key 'optimise_maxiter' = 0 is out of range: must be an integer >= 1"
    ):
        check_config({"optimise_maxiter": 0})


@pytest.mark.parametrize(
    "over, pattern",
    [
        ({"foo": 1}, "unknown config key 'foo'"),
        ({"mu": "abc"}, "config key 'mu': 'abc' is not a number >= 0.001 and <= 1000"),
        ({"mu": float("nan")}, "config key 'mu': nan is not a number .* finite"),
        ({"nu": math.inf}, "config key 'nu': inf is not a number"),
        ({"mass": -1}, r"config key 'mass' = -1.0 is out of range: must be a number >= 0.001 and <= 1000"),
        ({"inertia": 0}, r"config key 'inertia' = 0.0 is out of range: must be a number >= 1e-09"),
        ({"half_length": 0.0}, r"config key 'half_length' = 0.0 is out of range"),
        ({"mu": 0}, r"config key 'mu' = 0.0 is out of range: must be a number >= 0.001"),
        ({"nu": -2}, r"config key 'nu' = -2.0 is out of range"),
        ({"nu": 0}, r"config key 'nu' = 0.0 is out of range: must be a number >= 0.001"),
        ({"slope": 0}, r"config key 'slope' = 0.0 is out of range: must be a number > 0"),
        ({"active_start": 5, "active_end": 5}, "the sigmoid needs active_start < active_end"),
        ({"kappa": 4}, r"config key 'kappa' = 4.0 is out of range: Eq. 18 needs kappa > b \(active_end = 5.0\)"),
        (
            {"x_period": 10},
            r"config key 'x_period' = 10.0 is out of range: must be >= kappa \+ active_end - active_start",
        ),
        ({"fig3_a": 6}, "the sigmoid needs a < b"),
        ({"sigmoid": "tanh"}, "config key 'sigmoid' = 'tanh' is not allowed: must be one of logistic"),
        ({"cycles": 1.5}, "config key 'cycles': 1.5 is not an integer"),
        ({"dt": 0.007}, "must be a multiple of dt"),
        ({"roller_nu": 0}, r"config key 'roller_nu' = 0.0 is out of range"),
        ({"mu": True}, "config key 'mu': True is not a number"),
        ({"run": ""}, "config key 'run' = '' is not allowed"),
        ({"run": "a/b"}, "config key 'run' = 'a/b' is not allowed"),
        ({"run": ".."}, "config key 'run' = '..' is not allowed"),
        ({"run": "x..y"}, "config key 'run' = 'x..y' is not allowed"),
        ({"run": "paper", "mu": 0.3}, "'paper' is reserved for the paper's parameters"),
        # a phi_from equal to phi_to is no input: refused before any rule, not partway through a run
        ({"phi_to": 0}, r"config key 'phi_to' = 0.0: must differ from phi_from = 0.0 by >= 0.01 rad"),
        ({"slope": 1e-6}, r"config key 'slope' = 1e-06 is out of range: must be >= 2 ln 99"),
        ({"mass": 1e-300}, r"config key 'mass' = 1e-300 is out of range: must be a number >= 0.001 and <= 1000"),
        ({"mass": 1e308}, r"config key 'mass' = 1e\+308 is out of range"),
        ({"rtol": 1e-300}, r"config key 'rtol' = 1e-300 is out of range: must be a number >= 1e-13"),
        ({"sweep_rtol": 1e-300}, r"config key 'sweep_rtol' = 1e-300 is out of range: must be a number >= 1e-12"),
        (
            {"pad": 10, "half_length": 0.001, "inertia": 1e-7},
            r"config key 'pad' = 10.0 is out of range: must be \|pad\| <= 4 half_length = 0.004",
        ),
        ({"run": "x" * 300}, "config key 'run' is 300 characters long: must be at most 80"),
        ({"run": "y" * 100}, "config key 'run' is 100 characters long: must be at most 80"),
        ({"run": "symbolic"}, "config key 'run' = 'symbolic' is reserved"),
        ({"run": "logs"}, "config key 'run' = 'logs' is reserved"),
        # relative bounds
        ({"slope": 200}, r"config key 'slope' = 200.0 is out of range: must be <= 1/dt = 100"),
        (
            {"inertia": 20},
            r"config key 'inertia' = 20.0 is out of range: must be 0.001 <= inertia / \(mass half_length\^2\) <= 10",
        ),
        ({"mass": 1e-3, "inertia": 1e-5, "mu": 500, "sweep_ratio_max": 0.2}, "relaxation time .* must be >= 1e-05 s"),
        ({"roller_nu": 1e8}, r"relaxation time .* must be >= 3e-07 s \(the roller penalty model"),
        ({"mu": 100}, r"the stiffest sweep point's relaxation time .* must be >= 0.0003 s"),
        ({"roller_mu": 2000, "roller_nu": 10000}, "config key 'roller_mu' = 2000.0 is out of range"),
        ({"fig3_B": 0.001}, r"config key 'fig3_B' = 0.001 is out of range: must be \|fig3_B\| >= 0.01"),
        (
            {"sweep_chunks": 5, "sweep_n_dL": 2, "sweep_n_ratio": 2},
            "config key 'sweep_chunks' = 5 is out of range: must be <= sweep_n_dL sweep_n_ratio = 4",
        ),
        ({"active_end": 0.03, "kappa": 1, "x_period": 2}, r"active_end - active_start must be >= 4 dt"),
        ({"mujoco_step": 0.004}, r"config key 'mujoco_step' = 0.004: dt = 0.01 must be a multiple of 2 mujoco_step"),
        ({"mujoco_step": 0.02}, r"config key 'mujoco_step' = 0.02 is out of range: must be a number >= 0.0005"),
    ],
)
def test_bad_inputs(over, pattern):
    with pytest.raises(ConfigError, match=pattern) as info:
        check_config(paper_defaults() | over)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("old", sorted(RENAMED))
def test_one_letter_keys_name_their_new_key(old):
    with pytest.raises(ConfigError, match=rf"^config key '{old}' was renamed to '{RENAMED[old]}'"):
        check_config({old: 1})


def test_run_name_is_checked_before_anything_else():
    with pytest.raises(ConfigError, match="characters long"):
        check_config({"run": "z" * 81, "M": 2, "foo": 1, "mass": -1})


def test_string_numbers_are_coerced():
    # Snakemake passes --config values it cannot parse as numbers as strings
    assert check_config({"mu": "0.25"})["mu"] == 0.25
    assert check_config({"cycles": "3"})["cycles"] == 3


def test_run_names():
    assert check_config({})["run"] == "paper"
    assert check_config({"run": "paper"})["run"] == "paper"
    assert check_config({"mu": 0.3, "nu": 2})["run"] == "mu-0.3_nu-2"
    assert check_config({"mu": 0.3, "run": "mine"})["run"] == "mine"
    assert check_config({"run": 42})["run"] == "42"
    name = check_config({"sigmoid": "quintic", "slope": 7.5})["run"]
    assert name == "slope-7.5_sigmoid-quintic" and re.fullmatch(r"[\w.=+-]+", name)


def test_run_names_are_exact():
    # a value that rounds to another run's name gets a name of its own, not that run's folder
    assert check_config({"mu": 0.3000001})["run"] == "mu-0.3000001"
    assert check_config({"mu": 0.3000001})["run"] != check_config({"mu": 0.3})["run"]


def test_long_run_names_differ_in_late_keys():
    # two configs differing only in a late key must not get the same truncated name
    a = check_config(TINY | {"sweep_rtol": 1e-9})["run"]
    b = check_config(TINY | {"sweep_rtol": 2e-9})["run"]
    assert a != b and len(a) <= 60 and len(b) <= 60
    assert re.fullmatch(r"slope-12_active_end-1_.*_h[0-9a-f]{10}", a), a
    assert check_config(TINY | {"sweep_rtol": 1e-9})["run"] == a  # deterministic


def _record(root, cfg):
    folder = root / "results" / cfg["run"] / "analyse"
    folder.mkdir(parents=True)
    (folder / "run_config.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))


def test_recorded_run_with_other_values_is_refused(tmp_path):
    _record(tmp_path, check_config({"mu": 0.3, "run": "soft"}))
    check_run_folder(check_config({"mu": 0.3, "run": "soft"}), tmp_path)  # same values: a rerun
    with pytest.raises(
        ConfigError, match=r"run 'soft' was built with other parameters .*mu: recorded 0.3, requested 0.4"
    ):
        check_run_folder(check_config({"mu": 0.4, "run": "soft"}), tmp_path)


def test_recorded_run_missing_new_keys_counts_them_as_defaults(tmp_path):
    cfg = check_config({"run": "old"})
    _record(tmp_path, {k: v for k, v in cfg.items() if k != "sensitivity_n"})
    check_recorded_run(cfg, tmp_path)
    with pytest.raises(ConfigError, match="sensitivity_n: recorded 8, requested 3"):
        check_recorded_run(check_config({"run": "old", "sensitivity_n": 3}), tmp_path)


def test_an_explicitly_named_run_is_updated_in_place_and_its_old_values_kept(tmp_path):
    old = check_config({"mu": 0.3, "run": "soft"})
    _record(tmp_path, old)
    new = check_config({"mu": 0.4, "run": "soft"})
    assert run_update(old, tmp_path, explicit=True) is None  # same values: nothing to update
    assert "mu: recorded 0.3, requested 0.4" in run_update(new, tmp_path, explicit=True)
    history = record_history(new, tmp_path)
    assert yaml.safe_load(history.read_text()) == [old]
    record_history(new, tmp_path)  # a restarted update records the old values once
    assert yaml.safe_load(history.read_text()) == [old]
    assert [p.name for p in history.parent.iterdir() if p.name.endswith(".tmp")] == []


@pytest.mark.parametrize("run, explicit", [("paper", True), ("mu-0.3", False)])
def test_paper_and_automatically_named_runs_are_never_updated(tmp_path, run, explicit):
    """`paper` holds the paper's values, an automatic name is made from the values: both are refused."""
    _record(tmp_path, check_config({"run": run}) | {"mu": 0.7})
    with pytest.raises(ConfigError, match=rf"run '{run}' was built with other parameters .*mu: recorded 0.7"):
        run_update(check_config({"run": run}), tmp_path, explicit=explicit)


def test_damaged_record_is_refused(tmp_path):
    folder = tmp_path / "results" / "bad" / "analyse"
    folder.mkdir(parents=True)
    (folder / "run_config.yaml").write_text("- not\n- a mapping\n")
    with pytest.raises(ConfigError, match="run folder .* is damaged"):
        check_recorded_run(check_config({"run": "bad"}), tmp_path)


@pytest.mark.parametrize("top", ["results", "report", "logs"])
def test_run_path_that_is_a_file_is_refused(tmp_path, top):
    (tmp_path / top).mkdir()
    (tmp_path / top / "ro").write_text("")
    with pytest.raises(ConfigError, match=f"{top}/ro exists and is not a folder"):
        check_run_paths(check_config({"run": "ro"}), tmp_path)


def test_the_fast_yaml_loader_reads_our_files_as_pyyaml_does():
    """safe_load (libyaml's parser when present) gives the same documents as yaml.safe_load."""
    from pathlib import Path

    import yaml

    from paperrepro.config import safe_load

    root = Path(__file__).resolve().parents[1]
    files = [root / "config" / "config.yaml", root / "src" / "paperrepro" / "data" / "config.schema.yaml"]
    files += sorted((root / "profiles").rglob("*.yaml"))
    for path in files:
        assert safe_load(path.read_text()) == yaml.safe_load(path.read_text()), path
    assert safe_load("a: 1e-3\nb: 1.0e-3\nc: [1, x]\n") == {
        "a": "1e-3",
        "b": 0.001,
        "c": [1, "x"],
    }  # YAML 1.1 as PyYAML


def _alias_bomb(levels: int = 9) -> str:
    """A YAML value that expands to 9^levels items through nested aliases (each level nine of the last)."""
    lines = ["a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, levels)]
    return "\n".join(lines) + "\n"


def test_config_file_refuses_aliases_in_one_line(tmp_path):
    path = tmp_path / "bomb.yaml"
    path.write_text(_alias_bomb())
    with pytest.raises(ConfigError, match=r"^config file .*bomb.yaml: line 2: YAML aliases \(\*a0\) are not allowed"):
        load_config_file(path)


@pytest.mark.timeout(20)  # the expanded value took 82 s and 3.5 GB to format before ending in MemoryError
def test_alias_bomb_value_is_refused_without_expanding_it():
    bomb = [1] * 9
    for _ in range(8):
        bomb = [bomb] * 9  # shared references, as YAML aliases build them: 9^9 leaves
    with pytest.raises(ConfigError, match=r"^config key 'mu': a list of 9 items is not a number >= 0.001"):
        check_config({"mu": bomb})


def test_config_file_refuses_repeated_keys_naming_both_lines(tmp_path):
    path = tmp_path / "dup.yaml"
    path.write_text("mu: 0.3\nnu: 2\nmu: 0.4\n")
    with pytest.raises(ConfigError, match=r"^config file .*dup.yaml: key 'mu' is given twice \(lines 1 and 3\)"):
        load_config_file(path)


@pytest.mark.parametrize(
    "text, message",
    [
        ("- mu\n- nu\n", r"holds a list of 2 items, not a mapping of config keys"),
        ("just text\n", r"holds 'just text', not a mapping"),
        ("mu: [1,\n", r"line 2: not valid YAML"),
        ("\nM: 2\n", r"line 2: config key 'M' was renamed to 'mass': write `mass: 2`$"),
        ("mu: 0.3\nbogus: 1\n", r"line 2: unknown config key 'bogus'"),
        ("mu: !!python/object:os.system ls\n", r"not valid YAML"),
    ],
)
def test_config_file_shapes_are_refused_in_one_line(tmp_path, text, message):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=message) as info:
        load_config_file(path)
    assert "\n" not in str(info.value) and "DESIGN.md" not in str(info.value)


def test_config_file_size_is_bounded(tmp_path):
    path = tmp_path / "big.yaml"
    path.write_text("mu: 0.3\n" + "#" * CONFIG_FILE_MAX)
    with pytest.raises(ConfigError, match=r"big.yaml is over \d+ bytes: a config file is at most"):
        load_config_file(path)
    with pytest.raises(ConfigError, match=r"nope.yaml does not exist \(examples: config/examples/\)"):
        load_config_file(tmp_path / "nope.yaml")


@pytest.mark.parametrize("key", ["mu", "run", "sigmoid", "zzz" * 1000])
def test_a_hostile_value_is_never_echoed_whole(key):
    with pytest.raises(ConfigError) as info:
        check_config({key: "x" * 1_000_000})
    assert len(str(info.value)) < 1200 and "\n" not in str(info.value)


def test_renamed_key_message_names_both_syntaxes():
    with pytest.raises(ConfigError) as info:
        check_config({"M": 2})
    assert str(info.value) == "config key 'M' was renamed to 'mass': use mass=2 (in a config file: `mass: 2`)"


def test_examples_are_valid_config_files():
    examples = sorted((ROOT / "config" / "examples").glob("*.yaml"))
    assert examples
    for path in examples:
        check_config(load_config_file(ROOT / "config" / "config.yaml") | load_config_file(path))


def test_minus_zero_is_zero_one_run_folder():
    minus, plus = check_config({"pad": -0.0}), check_config({"pad": 0.0})
    assert minus["run"] == plus["run"] == "pad-0"
    assert math.copysign(1.0, minus["pad"]) == 1.0  # the value itself, not only its name


@pytest.mark.parametrize("kind", ["fifo", "device", "folder"])
def test_config_file_that_is_not_a_regular_file_is_refused_at_once(tmp_path, kind):
    path = tmp_path / "c.yaml"
    if kind == "fifo":
        os.mkfifo(path)  # would wait for a writer forever if opened for reading with blocking
    elif kind == "device":
        path.symlink_to("/dev/zero")  # never ends
    else:
        path.mkdir()
    expected = {"fifo": "a FIFO", "device": "a device", "folder": "a folder"}[kind]
    with pytest.raises(ConfigError, match=rf"c.yaml is {expected}, not a regular file"):
        load_config_file(path)


def test_an_automatic_run_is_never_updated_by_naming_it(tmp_path):
    defaults = paper_defaults()
    recorded = check_config({"mu": 0.3})
    folder = tmp_path / "results" / recorded["run"] / "analyse"
    folder.mkdir(parents=True)
    (folder / "run_config.yaml").write_text(yaml.safe_dump(recorded, sort_keys=False), encoding="utf-8")
    request = check_config({"run": "mu-0.3", "mu": 0.3, "nu": 2.0})
    with pytest.raises(ConfigError, match="run 'mu-0.3' is named after the values it was built with"):
        run_update(request, tmp_path, defaults, explicit=True)
    assert run_update(check_config({"mu": 0.3}), tmp_path, defaults) is None  # its own values: a rerun
