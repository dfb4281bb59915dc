"""Configuration validation: every bad input gives one message naming key and range."""

import re

import pytest
import yaml

from paperrepro.config import ConfigError, check_config, load_schema, paper_defaults

from .conftest import ROOT


def test_config_yaml_holds_the_paper_defaults():
    with open(ROOT / "config" / "config.yaml") as fh:
        cfg = yaml.safe_load(fh)
    assert cfg == paper_defaults()
    assert check_config(cfg)["run"] == "paper"


def test_schema_documents_every_key():
    schema = load_schema()
    assert schema["additionalProperties"] is False
    readme = (ROOT / "config" / "README.md").read_text()
    for key, spec in schema["properties"].items():
        assert spec.get("description"), key
        assert f"`{key}`" in readme, f"config/README.md does not explain {key}"
        if key != "run":
            assert "default" in spec and "type" in spec, key


@pytest.mark.parametrize(
    "over, pattern",
    [
        ({"foo": 1}, "unknown config key 'foo'"),
        ({"mu": "abc"}, "config key 'mu': 'abc' is not a number >= 0"),
        ({"mass": -1}, r"config key 'mass' = -1.0 is out of range: must be a number > 0"),
        ({"inertia": 0}, r"config key 'inertia' = 0.0 is out of range: must be a number > 0"),
        ({"half_length": 0.0}, r"config key 'half_length' = 0.0 is out of range"),
        ({"mu": -0.1}, r"config key 'mu' = -0.1 is out of range: must be a number >= 0"),
        ({"nu": -2}, r"config key 'nu' = -2.0 is out of range"),
        ({"mu": 0, "nu": 0}, "'mu' and 'nu' are both 0"),
        ({"slope": 0}, r"config key 'slope' = 0.0 is out of range: must be a number > 0"),
        ({"active_start": 5, "active_end": 5}, "the sigmoid needs active_start < active_end"),
        ({"kappa": 4}, r"config key 'kappa' = 4.0 is out of range: Eq. 18 needs kappa > active_end = 5.0"),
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
    ],
)
def test_bad_inputs(over, pattern):
    with pytest.raises(ConfigError, match=pattern):
        check_config(paper_defaults() | over)


def test_string_numbers_are_coerced():
    # Snakemake passes --config values it cannot parse as numbers as strings
    assert check_config({"mu": "0.25"})["mu"] == 0.25


def test_run_names():
    assert check_config({})["run"] == "paper"
    assert check_config({"run": "paper"})["run"] == "paper"
    assert check_config({"mu": 0.3, "nu": 2})["run"] == "mu-0.3_nu-2"
    assert check_config({"mu": 0.3, "run": "mine"})["run"] == "mine"
    assert check_config({"run": 42})["run"] == "42"
    name = check_config({"sigmoid": "quintic", "slope": 7.5})["run"]
    assert name == "slope-7.5_sigmoid-quintic" and re.fullmatch(r"[\w.=+-]+", name)
