"""Configuration: validation against the schema, cross-key rules, run names.

Every user-facing input (``config/config.yaml``, ``--configfile``, ``--config
key=value``) passes :func:`check_config` before any rule runs.  Errors are a
single :class:`ConfigError` line naming the key, the value and the allowed
range.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import yaml

__all__ = ["ConfigError", "SCHEMA_PATH", "load_schema", "paper_defaults", "check_config", "run_name"]

ROOT = Path(__file__).resolve().parents[2]
SCHEMA_PATH = ROOT / "workflow" / "schemas" / "config.schema.yaml"
PAPER_RUN = "paper"
_RUN_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._=+-]*$")


class ConfigError(ValueError):
    """Invalid configuration value; the message names key, value and allowed range."""


def load_schema(path: str | Path | None = None) -> dict:
    """Read the JSON schema (YAML file) of the configuration."""
    with open(path or SCHEMA_PATH) as fh:
        return yaml.safe_load(fh)


def paper_defaults(schema: dict | None = None) -> dict:
    """The paper's parameter values: the ``default`` of every schema key."""
    schema = schema or load_schema()
    return {k: v["default"] for k, v in schema["properties"].items() if "default" in v}


def _range_text(spec: dict) -> str:
    parts = []
    if "enum" in spec:
        return "one of " + ", ".join(map(str, spec["enum"]))
    if "exclusiveMinimum" in spec:
        parts.append(f"> {spec['exclusiveMinimum']}")
    if "minimum" in spec:
        parts.append(f">= {spec['minimum']}")
    if "exclusiveMaximum" in spec:
        parts.append(f"< {spec['exclusiveMaximum']}")
    if "maximum" in spec:
        parts.append(f"<= {spec['maximum']}")
    kind = {"number": "a number", "integer": "an integer", "string": "a string"}[spec["type"]]
    return kind + (" " + " and ".join(parts) if parts else "")


def _coerce(key: str, value, spec: dict):
    kind = spec["type"]
    if kind in ("number", "integer"):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            if isinstance(value, str):
                try:
                    value = float(value) if kind == "number" else int(value)
                except ValueError:
                    raise ConfigError(f"config key '{key}': {value!r} is not {_range_text(spec)}") from None
            else:
                raise ConfigError(f"config key '{key}': {value!r} is not {_range_text(spec)}")
        if kind == "integer" and float(value) != int(value):
            raise ConfigError(f"config key '{key}': {value!r} is not {_range_text(spec)}")
        value = int(value) if kind == "integer" else float(value)
        if not math.isfinite(value):
            raise ConfigError(f"config key '{key}': {value!r} is not {_range_text(spec)}")
        bad = (
            ("exclusiveMinimum" in spec and not value > spec["exclusiveMinimum"])
            or ("minimum" in spec and not value >= spec["minimum"])
            or ("exclusiveMaximum" in spec and not value < spec["exclusiveMaximum"])
            or ("maximum" in spec and not value <= spec["maximum"])
        )
        if bad:
            raise ConfigError(f"config key '{key}' = {value!r} is out of range: must be {_range_text(spec)}")
        return value
    if kind == "string":
        if isinstance(value, (int, float)) and not isinstance(value, bool) and key == "run":
            value = str(value)
        if not isinstance(value, str):
            raise ConfigError(f"config key '{key}': {value!r} is not {_range_text(spec)}")
        if "enum" in spec and value not in spec["enum"]:
            raise ConfigError(f"config key '{key}' = {value!r} is not allowed: must be {_range_text(spec)}")
        return value
    raise ConfigError(f"config key '{key}': unsupported schema type {kind}")  # pragma: no cover


def _cross_checks(cfg: dict) -> None:
    def need(cond: bool, msg: str):
        if not cond:
            raise ConfigError(msg)

    need(
        cfg["active_start"] < cfg["active_end"],
        f"config keys 'active_start' = {cfg['active_start']} and 'active_end' = {cfg['active_end']}: the sigmoid needs active_start < active_end (a < b in Eq. 17)",
    )
    need(
        cfg["kappa"] > cfg["active_end"],
        f"config key 'kappa' = {cfg['kappa']} is out of range: Eq. 18 needs kappa > active_end = {cfg['active_end']}",
    )
    need(
        cfg["x_period"] >= cfg["kappa"] + cfg["active_end"] - cfg["active_start"],
        f"config key 'x_period' = {cfg['x_period']} is out of range: must be >= kappa + active_end - active_start "
        f"= {cfg['kappa'] + cfg['active_end'] - cfg['active_start']} so the x-gait's segments do not overlap",
    )
    need(
        cfg["fig3_a"] < cfg["fig3_b"],
        f"config keys 'fig3_a' = {cfg['fig3_a']} and 'fig3_b' = {cfg['fig3_b']}: the sigmoid needs a < b",
    )
    need(
        cfg["fig3_duration"] >= cfg["fig3_b"],
        f"config key 'fig3_duration' = {cfg['fig3_duration']} is out of range: must be >= fig3_b = {cfg['fig3_b']}",
    )
    need(
        cfg["mu"] > 0 or cfg["nu"] > 0,
        "config keys 'mu' and 'nu' are both 0: the viscous robot needs mu > 0 or nu > 0",
    )
    need(
        cfg["sweep_dL_min"] < cfg["sweep_dL_max"],
        f"config keys 'sweep_dL_min' = {cfg['sweep_dL_min']} and 'sweep_dL_max' = {cfg['sweep_dL_max']}: need min < max",
    )
    need(
        cfg["sweep_ratio_min"] < cfg["sweep_ratio_max"],
        f"config keys 'sweep_ratio_min' = {cfg['sweep_ratio_min']} and 'sweep_ratio_max' = "
        f"{cfg['sweep_ratio_max']}: need min < max",
    )
    need(
        abs(cfg["phi_from"]) <= math.pi,
        f"config key 'phi_from' = {cfg['phi_from']} is out of range: must be a number with |phi_from| <= pi",
    )
    for key, dur in (
        ("kappa", 2 * cfg["kappa"]),
        ("x_period", 4 * cfg["x_period"]),
        ("fig3_duration", cfg["fig3_duration"]),
    ):
        steps = dur / cfg["dt"]
        need(
            abs(steps - round(steps)) < 1e-6,
            f"config key 'dt' = {cfg['dt']}: the duration {dur} s set by '{key}' must be a multiple of dt",
        )
        need(steps <= 2_000_000, f"config key '{key}': {dur} s at dt = {cfg['dt']} gives too many samples (> 2e6)")


def _format_value(v) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


def run_name(cfg: dict, defaults: dict) -> str:
    """Name made from the keys that differ from the paper's, e.g. ``mu-0.3_nu-2``."""
    diffs = [k for k in defaults if k in cfg and cfg[k] != defaults[k]]
    if not diffs:
        return PAPER_RUN
    name = "_".join(f"{k}-{_format_value(cfg[k])}" for k in diffs)
    return name[:80]


def check_config(config: dict, schema: dict | None = None) -> dict:
    """Validate a configuration and fill in defaults and the run name.

    Parameters
    ----------
    config : dict
        The merged Snakemake configuration (``config.yaml`` plus overrides).
    schema : dict, optional
        The schema; read from ``workflow/schemas`` when omitted.

    Returns
    -------
    dict
        A new dict: every schema key present, values coerced to their types,
        ``run`` resolved.

    Raises
    ------
    ConfigError
        Unknown key, wrong type, value out of range, inconsistent keys, or an
        invalid or misused run name.
    """
    schema = schema or load_schema()
    props = schema["properties"]
    unknown = sorted(set(config) - set(props))
    if unknown:
        raise ConfigError(f"unknown config key '{unknown[0]}': allowed keys are " + ", ".join(sorted(props)))
    defaults = paper_defaults(schema)
    cfg = dict(defaults)
    for key, value in config.items():
        if key == "run" and value is None:
            continue
        cfg[key] = _coerce(key, value, props[key])
    _cross_checks(cfg)
    auto = run_name(cfg, defaults)
    run = cfg.get("run")
    if run is None:
        run = auto
    else:
        if run == "" or "/" in run or "\\" in run or ".." in run or not _RUN_RE.match(run):
            raise ConfigError(
                f"config key 'run' = {run!r} is not allowed: must be a non-empty name of letters, digits, "
                "'.', '_', '=', '+', '-' without path separators or '..'"
            )
        if run == PAPER_RUN and auto != PAPER_RUN:
            raise ConfigError(
                f"config key 'run' = 'paper' is reserved for the paper's parameters, but these differ: {auto}; "
                "choose another run name or omit run="
            )
    cfg["run"] = run
    return cfg


def differences(cfg: dict, defaults: dict | None = None) -> dict:
    """``{key: (value, paper_value)}`` for every key that differs from the paper's."""
    defaults = defaults or paper_defaults()
    return {k: (cfg[k], v) for k, v in defaults.items() if cfg.get(k) != v}
