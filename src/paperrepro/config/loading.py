"""Reading configuration files and the schema strictly: one :class:`ConfigError` line for each refusal.

A config file must be a regular file of at most :data:`CONFIG_FILE_MAX` bytes, valid YAML without
aliases or repeated keys, a mapping of known keys (a renamed one-letter key names its new name).
The schema ships as package data (``paperrepro/data/config.schema.yaml``; the workflow's
``workflow/schemas/config.schema.yaml`` is a link to it); its defaults are the paper's values.
"""

from __future__ import annotations

import copy
import functools
import os
import re
import stat
from importlib import resources
from pathlib import Path

import yaml

__all__ = [
    "BRIEF_MAX",
    "CONFIG_FILE_MAX",
    "ConfigError",
    "RENAMED",
    "brief",
    "load_config_file",
    "load_schema",
    "paper_defaults",
    "safe_load",
]


class ConfigError(ValueError):
    """Invalid configuration value; the message names key, value and allowed range."""


def safe_load(text):
    """``yaml.safe_load`` through libyaml's C parser when PyYAML has it (10x faster, same documents).

    The schema, the config and the recorded run configs are read by the Snakefile on every
    invocation, so this is part of every no-op rerun.
    """
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506 - a safe loader


CONFIG_FILE_MAX = 256 * 1024  # bytes: the paper's config is 3 kB; a larger file is not a config
BRIEF_MAX = 40  # characters of a value a message shows


def brief(value) -> str:
    """A value as a message shows it: ``repr`` up to :data:`BRIEF_MAX` characters, a container by its size.

    A hostile value (a megabyte string, a list built from nested YAML aliases) is never
    formatted whole: a list or mapping is described without looking inside it.
    """
    if isinstance(value, dict):
        return f"a mapping of {len(value)} keys"
    if isinstance(value, list | tuple | set):
        return f"a list of {len(value)} items"
    if isinstance(value, str) and len(value) > BRIEF_MAX:
        return repr(value[:BRIEF_MAX]) + f"... ({len(value)} characters)"
    text = repr(value)
    return text if len(text) <= BRIEF_MAX else text[:BRIEF_MAX] + "..."


RENAMED = {
    "M": "mass",
    "J": "inertia",
    "L": "half_length",
    "d": "pad",
    "s": "slope",
    "a": "active_start",
    "b": "active_end",
    "A": "phi_from",
    "B": "phi_to",
}


class _StrictLoader(yaml.SafeLoader):
    """YAML for config files: no aliases (``*name``), no repeated keys; every refusal names the line.

    The pure-Python loader, because the checks hook into its composer and constructor.
    Refusing aliases bounds the work: nine levels of nine aliases expand to 9^9 values.
    PyYAML is what Snakemake reads the config with, so it costs no import; ``ruamel.yaml``
    refuses repeated keys by itself but expands aliases (the composer hook would stay), and
    its import adds about 45 ms to every parse of the workflow.
    """

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise ConfigError(
                f"line {event.start_mark.line + 1}: YAML aliases (*{event.anchor[:BRIEF_MAX]}) are not "
                "allowed in a config file; write the value itself"
            )
        return super().compose_node(parent, index)

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            try:
                first = seen.setdefault(key, line)
            except TypeError:  # an unhashable key ([1, 2]: ...): the constructor refuses it below
                continue
            if first != line:
                raise ConfigError(
                    f"key {brief(key)} is given twice (lines {first} and {line}); keep one (otherwise the last "
                    "would silently win)"
                )
        return super().construct_mapping(node, deep=deep)


def _read_regular(path: Path, where: str) -> bytes:
    """The bytes of a regular file of at most :data:`CONFIG_FILE_MAX` bytes.

    Opened without blocking and judged by ``fstat`` of what was opened, so a FIFO (which would wait
    for a writer), a device (``/dev/zero`` never ends) or a folder is refused at once, and at most
    one byte over the limit is ever read.
    """
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = "a folder" if stat.S_ISDIR(st.st_mode) else "a FIFO" if stat.S_ISFIFO(st.st_mode) else "a device"
            raise ConfigError(f"{where} is {kind}, not a regular file")
        chunks, size = [], 0
        while size <= CONFIG_FILE_MAX:
            chunk = os.read(fd, CONFIG_FILE_MAX + 1 - size)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    finally:
        os.close(fd)
    if size > CONFIG_FILE_MAX:
        raise ConfigError(f"{where} is over {CONFIG_FILE_MAX} bytes: a config file is at most {CONFIG_FILE_MAX} bytes")
    return b"".join(chunks)


def load_config_file(path: str | Path) -> dict:
    """Read a config file strictly: size, YAML syntax, aliases, repeated and unknown keys, shape.

    Values are left to :func:`check_config`, which judges the merged configuration; a
    renamed (one-letter) or unknown key is refused here, with its line.

    Raises
    ------
    ConfigError
        One line beginning ``config file <path>``: missing or unreadable, over
        :data:`CONFIG_FILE_MAX` bytes, not YAML, an alias, a repeated key (both lines),
        not a mapping, or a renamed or unknown key.
    """
    path = Path(path)
    where = f"config file {path}"
    try:
        text = _read_regular(path, where).decode("utf-8")
    except FileNotFoundError:
        raise ConfigError(f"{where} does not exist (examples: config/examples/)") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{where} cannot be read ({exc.__class__.__name__})") from None
    try:
        data = yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except ConfigError as err:
        raise ConfigError(f"{where}: {err}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f", line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or exc.__class__.__name__
        raise ConfigError(f"{where}{at}: not valid YAML ({str(problem)[:80]})") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{where}: holds {brief(data)}, not a mapping of config keys (write `key: value` lines)")
    props = load_schema()["properties"]
    lines = _key_lines(text)
    for key, value in data.items():
        at = f", line {lines[key]}" if key in lines else ""
        if key in RENAMED:
            raise ConfigError(
                f"{where}{at}: config key '{key}' was renamed to '{RENAMED[key]}': write `{RENAMED[key]}: {brief(value)}`"
            )
        if key not in props:
            raise ConfigError(f"{where}{at}: unknown config key {brief(key)}: allowed keys are " + ", ".join(props))
    return data


def _key_lines(text: str) -> dict:
    """Line of each top-level key of a YAML mapping (for messages only)."""
    lines = {}
    for i, line in enumerate(text.splitlines(), 1):
        m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)\s*:", line)
        if m:
            lines.setdefault(m.group(1), i)
    return lines


@functools.lru_cache(maxsize=1)
def _packaged_schema() -> dict:
    return safe_load(resources.files("paperrepro.data").joinpath("config.schema.yaml").read_text(encoding="utf-8"))


def load_schema(path: str | Path | None = None) -> dict:
    """Read the JSON schema (a YAML file); the packaged one when ``path`` is omitted."""
    if path is None:
        return copy.deepcopy(_packaged_schema())
    with open(path, encoding="utf-8") as fh:
        return safe_load(fh)


def paper_defaults(schema: dict | None = None) -> dict:
    """The paper's parameter values: the ``default`` of every schema key."""
    schema = schema or load_schema()
    return {k: v["default"] for k, v in schema["properties"].items() if "default" in v}
