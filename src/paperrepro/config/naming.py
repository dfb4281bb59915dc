"""Run names and run folders: the automatic name of a configuration, and whether a folder may be (re)used.

An automatic name is made from the values that differ from the paper's (``mu-0.3_nu-2``), exact,
so a folder named that way always holds those values; ``paper`` always holds the paper's. A run
named explicitly is updated in place (:func:`run_update`), its earlier values kept in
``analyse/run_config_history.yaml`` (:func:`record_history`).
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

import yaml

from paperrepro.config.loading import ConfigError, brief, paper_defaults, safe_load
from paperrepro.paths import RESERVED_RUNS, run_paths

__all__ = [
    "HISTORY_NAME",
    "NAME_MAX",
    "PAPER_RUN",
    "RUN_MAX",
    "check_recorded_run",
    "check_run_folder",
    "check_run_paths",
    "check_run_text",
    "config_digest",
    "differences",
    "format_value",
    "record_history",
    "recorded_config",
    "run_name",
    "run_update",
]


PAPER_RUN = "paper"
RUN_MAX = 80
_RUN_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._=+-]*$")
NAME_MAX = 60  # an automatic run name longer than this gets a hash


def check_run_text(run) -> str:
    """The run name's type, length and characters: checked before anything else."""
    if isinstance(run, (int, float)) and not isinstance(run, bool):
        run = str(run)
    if not isinstance(run, str):
        raise ConfigError(f"config key 'run': {brief(run)} is not a string")
    if len(run) > RUN_MAX:
        raise ConfigError(f"config key 'run' is {len(run)} characters long: must be at most {RUN_MAX}")
    if not _RUN_RE.match(run) or ".." in run:
        raise ConfigError(
            f"config key 'run' = {brief(run)} is not allowed: must be a non-empty name of letters, digits, "
            "'.', '_', '=', '+', '-' starting with a letter or digit, without path separators or '..'"
        )
    if run in RESERVED_RUNS:
        raise ConfigError(f"config key 'run' = {run!r} is reserved (results/{run} is not a run); choose another name")
    return run


def format_value(v) -> str:
    """Shortest text that reads back as exactly ``v`` (``repr`` of a float, ``2`` for 2.0)."""
    if isinstance(v, float):
        text = repr(v)
        return text[:-2] if text.endswith(".0") else text
    return str(v)


def config_digest(cfg: dict, length: int = 10) -> str:
    """Short sha256 of the canonical configuration (every key but ``run``, sorted, floats exact)."""
    canon = json.dumps({k: cfg[k] for k in sorted(cfg) if k != "run"}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canon.encode()).hexdigest()[:length]


def run_name(cfg: dict, defaults: dict) -> str:
    """Name made from the keys that differ from the paper's, e.g. ``mu-0.3_nu-2``.

    Values are written exactly (``mu-0.3000001``, never ``mu-0.3``). When the name
    would be longer than :data:`NAME_MAX` or would not read back exactly, it is its
    readable start plus ``_h`` and a short hash of the full configuration, so two
    configurations never share an automatic name.
    """
    parts = [f"{k}-{format_value(cfg[k])}" for k in defaults if k in cfg and cfg[k] != defaults[k]]
    if not parts:
        return PAPER_RUN
    name = "_".join(parts)
    if len(name) <= NAME_MAX and _RUN_RE.match(name) and ".." not in name:
        return name
    tail = "_h" + config_digest(cfg)
    keep = []
    for part in parts:
        if len("_".join(keep + [part])) + len(tail) > NAME_MAX:
            break
        keep.append(part)
    readable = re.sub(r"[^A-Za-z0-9._=+-]", "", "_".join(keep)).replace("..", ".")
    return (readable or "cfg") + tail


def recorded_config(folder: str | Path) -> dict | None:
    """The configuration a run folder was built with (``analyse/run_config.yaml``), None if not recorded.

    Raises
    ------
    ConfigError
        If the record exists but is not a YAML mapping.
    """
    path = Path(folder) / "analyse" / "run_config.yaml"  # RunPaths.run_config of the folder
    if not path.exists():
        return None
    try:
        data = safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ConfigError(f"run folder {folder} is damaged: {path} cannot be read ({exc.__class__.__name__})") from None
    if not isinstance(data, dict):
        raise ConfigError(f"run folder {folder} is damaged: {path} is not a mapping of config keys")
    return data


def _diff_text(old: dict, new: dict, defaults: dict) -> str:
    keys = [k for k in new if k != "run" and old.get(k, defaults.get(k)) != new[k]]
    keys += [k for k in old if k not in new and k != "run"]
    shown = [f"{k}: recorded {brief(old.get(k, defaults.get(k)))}, requested {brief(new.get(k))}" for k in keys[:6]]
    return "; ".join(shown) + (f"; and {len(keys) - 6} more" if len(keys) > 6 else "")


def check_run_paths(cfg: dict, root: str | Path = ".") -> None:
    """Refuse a run whose ``results/<run>``, ``report/<run>`` or ``logs/<run>`` exists as a non-folder.

    Raises
    ------
    ConfigError
        One line naming the path.
    """
    run = cfg["run"]
    for top, path in run_paths(run, root).top_folders().items():
        if path.exists() and not path.is_dir():
            raise ConfigError(
                f"config key 'run' = {run!r}: {top}/{run} exists and is not a folder; remove it or choose another run name"
            )


def check_recorded_run(cfg: dict, root: str | Path = ".", defaults: dict | None = None) -> None:
    """Refuse a run folder whose recorded configuration differs from ``cfg``: that run is never overwritten.

    The record is ``results/<run>/analyse/run_config.yaml``; keys it lacks (added to
    the schema after it was built) count as their defaults.

    Raises
    ------
    ConfigError
        One line naming the run and the differences (recorded and requested values),
        or saying the record is damaged.
    """
    run = cfg["run"]
    old = recorded_config(run_paths(run, root).results)
    if old is None:
        return
    diff = _diff_text(old, cfg, defaults or paper_defaults())
    if diff:
        raise ConfigError(
            f"run '{run}' was built with other parameters (results/{run}/analyse/run_config.yaml): {diff}. "
            f"Choose another run= name (or omit run=), or delete results/{run} to rebuild it"
            + ("" if run == PAPER_RUN else f" (or name it explicitly, run={run}, to update it in place)")
        )


def run_update(cfg: dict, root: str | Path = ".", defaults: dict | None = None, explicit: bool = False) -> str | None:
    """How ``cfg`` differs from what its run folder was built with, if the run may be updated in place.

    A run named explicitly (``--config run=soft mu=0.4``) other than ``paper`` is updated in
    place: Snakemake reruns exactly the rules whose ``params`` changed, and the previous
    values go to ``analyse/run_config_history.yaml`` (:func:`record_history`). ``paper``
    always holds the paper's values, and an automatic name is made from the values, so
    neither is ever updated.

    Returns
    -------
    str or None
        The differences (recorded and requested values, one line), or None when the folder
        is new or was built with these values.

    Raises
    ------
    ConfigError
        The run is ``paper`` or automatically named (by this request, or its folder's name is the
        automatic name of the values it holds, e.g. ``mu-0.3``) and was built with other values,
        or its record is damaged.
    """
    run = cfg["run"]
    old = recorded_config(run_paths(run, root).results)
    if old is None:
        return None
    defaults = defaults or paper_defaults()
    diff = _diff_text(old, cfg, defaults)
    if diff and explicit and run != PAPER_RUN and _named_by_values(old, run, defaults):
        raise ConfigError(
            f"run '{run}' is named after the values it was built with (an automatic name), so it is never "
            f"updated in place ({diff}); choose another run= name, or omit run= for the automatic one"
        )
    if diff and (run == PAPER_RUN or not explicit):
        check_recorded_run(cfg, root, defaults)  # raises, with the differences
    return diff or None


def _named_by_values(recorded: dict, run: str, defaults: dict) -> bool:
    """Whether ``run`` is the automatic name of the values ``recorded`` (so the folder says what it holds)."""
    try:
        return run_name({**defaults, **{k: v for k, v in recorded.items() if k != "run"}}, defaults) == run
    except (TypeError, ValueError):
        return False


HISTORY_NAME = "run_config_history.yaml"


def record_history(cfg: dict, root: str | Path = ".") -> Path | None:
    """Append the run's recorded configuration to ``analyse/run_config_history.yaml`` before it changes.

    Returns the history file, or None when the run has no record yet or the record equals ``cfg``
    or is the history's last entry already (a restarted update does not record it twice).
    """
    paths = run_paths(cfg["run"], root)
    old = recorded_config(paths.results)
    if old is None or old == cfg:
        return None
    history = paths.file("analyse", HISTORY_NAME)
    entries = safe_load(history.read_text(encoding="utf-8")) if history.exists() else None
    entries = entries if isinstance(entries, list) else []
    if entries and entries[-1] == old:
        return history
    tmp = history.with_name(f".{history.name}.tmp")
    try:  # config sits below io (no atomic_path here): the same rename, and no partial file left
        tmp.write_text(yaml.safe_dump(entries + [old], sort_keys=False), encoding="utf-8")
        tmp.replace(history)
    finally:
        tmp.unlink(missing_ok=True)
    return history


def check_run_folder(cfg: dict, root: str | Path = ".", defaults: dict | None = None) -> None:
    """Both :func:`check_run_paths` and :func:`check_recorded_run`."""
    check_run_paths(cfg, root)
    check_recorded_run(cfg, root, defaults)


def differences(cfg: dict, defaults: dict | None = None) -> dict:
    """``{key: (value, paper_value)}`` for every key that differs from the paper's."""
    defaults = defaults or paper_defaults()
    return {k: (cfg[k], v) for k, v in defaults.items() if cfg.get(k) != v}
