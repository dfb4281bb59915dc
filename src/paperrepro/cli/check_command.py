"""``paperrepro check``: a configuration validated as the workflow validates it, without Snakemake."""

from __future__ import annotations

import yaml

from paperrepro.config import ConfigError, check_config, check_run_paths, load_config_file, run_update

from .arguments import CliError, UsageError, project_root

__all__ = ["cmd_check"]


def _parse_overrides(items: list[str]) -> dict:
    """``KEY=VALUE`` overrides as ``snakemake --config`` reads them (values as YAML, else strings)."""
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise UsageError(f"override {item!r} is not KEY=VALUE")
        try:
            out[key] = yaml.safe_load(value) if value else value
        except yaml.YAMLError:  # as snakemake --config: what is not YAML is a string (the check judges it)
            out[key] = value
    return out


def cmd_check(args) -> int:
    """Validate config/config.yaml, ``--configfile`` files and KEY=VALUE overrides as the workflow does."""
    root = project_root(args.root)
    cfg = {}
    base = root / "config" / "config.yaml"  # outside a project: the packaged defaults
    try:
        for name in [base] * base.is_file() + list(args.configfile or []):
            cfg.update(load_config_file(name))
        cfg.update(_parse_overrides(args.overrides))
        checked = check_config(cfg)
        check_run_paths(checked, root)
        # as the workflow judges it: a run named explicitly (here or in a config file) is updated in place
        update = run_update(checked, root, explicit="run" in cfg)
    except ConfigError as err:
        raise CliError(f"invalid configuration: {err}") from None
    print(f"configuration valid; run name: {checked['run']}")
    if update:
        print(f"run '{checked['run']}' exists with other values and would be updated in place: {update}")
    return 0
