"""Configuration: validation against the schema, cross-key rules, run names.

Every user-facing input (``config/config.yaml``, ``--configfile``, ``--config
key=value``) passes :func:`check_config` before any rule runs: the run name's
length and characters first, then renamed and unknown keys, then the JSON
schema (jsonschema, Draft 2020-12) and finally the rules that relate keys
(``a < b``, ``kappa > b``, pad within the links, ...). Every error is one
:class:`ConfigError` line naming the key, the value and the allowed range.
:func:`check_run_folder` then refuses a run folder that cannot be (re)used.

The schema ships as package data (``paperrepro/data/config.schema.yaml``);
``workflow/schemas/config.schema.yaml`` is a link to it.
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import math
import os
import re
import stat
from importlib import resources
from pathlib import Path

import yaml

from paperrepro.paths import RESERVED_RUNS, run_paths

__all__ = [
    "ConfigError",
    "CONFIG_FILE_MAX",
    "RENAMED",
    "brief",
    "load_config_file",
    "RESERVED_RUNS",
    "load_schema",
    "paper_defaults",
    "range_text",
    "check_config",
    "check_run_folder",
    "check_run_paths",
    "check_recorded_run",
    "HISTORY_NAME",
    "record_history",
    "run_update",
    "run_name",
    "config_digest",
    "differences",
    "readme_table",
    "recorded_config",
]

PAPER_RUN = "paper"
RUN_MAX = 80
_RUN_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._=+-]*$")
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
NAME_MAX = 60  # an automatic run name longer than this gets a hash
_LN99 = 2 * math.log(99.0)  # logistic: s (b - a) / 2 >= ln 99 leaves a jump <= 1 % of B - A at a and b
_MIN_STEP = 0.01  # rad: smallest |B - A| (see the schema's x-reason of phi_to)
_MAX_STEP = 1.5  # rad: below pi/2, where the roller racer's wheels meet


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


class _StrictLoader(yaml.SafeLoader):
    """YAML for config files: no aliases (``*name``), no repeated keys; every refusal names the line.

    The pure-Python loader, because the checks hook into its composer and constructor.
    Refusing aliases bounds the work: nine levels of nine aliases expand to 9^9 values.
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


def _num(v) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def range_text(spec: dict) -> str:
    """The allowed values of one schema entry in words, e.g. ``a number >= 0.001 and <= 1000``."""
    if "enum" in spec:
        return "one of " + ", ".join(map(str, spec["enum"]))
    parts = []
    for word, op in (("exclusiveMinimum", ">"), ("minimum", ">="), ("exclusiveMaximum", "<"), ("maximum", "<=")):
        if word in spec:
            parts.append(f"{op} {_num(spec[word])}")
    kind = {"number": "a number", "integer": "an integer", "string": "a string"}[spec["type"]]
    if spec["type"] == "string" and "maxLength" in spec:
        parts.append(f"of at most {spec['maxLength']} characters")
    return kind + (" " + " and ".join(parts) if parts else "")


def _check_run_text(run) -> str:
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


def _coerce(value, spec: dict):
    """Numbers given as strings (``--configfile`` quotes) become numbers; the schema judges the rest."""
    kind = spec.get("type")
    if kind in ("number", "integer") and isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            return value
    if kind in ("number", "integer") and isinstance(value, (int, float)) and not isinstance(value, bool):
        if not math.isfinite(value):
            return value
        if kind == "integer":
            return int(value) if float(value).is_integer() else value
        return float(value) + 0.0  # -0.0 becomes 0.0: one value, one run folder (pad=-0.0 is pad=0)
    return value


def _schema_error(cfg: dict, schema: dict) -> str | None:
    """The first schema violation (in the schema's key order) as one line, or None."""
    from jsonschema import Draft202012Validator

    props = schema["properties"]
    for key, value in cfg.items():  # NaN passes every comparison of jsonschema: refuse it here
        if isinstance(value, float) and not math.isfinite(value):
            return f"config key '{key}': {value!r} is not {range_text(props[key])} (must be finite)"
        if not isinstance(value, str | int | float | bool) and value is not None:
            # before jsonschema, whose messages would format the whole value (an alias bomb: 9^9 items)
            return f"config key '{key}': {brief(value)} is not {range_text(props[key])}"
    errors = list(Draft202012Validator(schema).iter_errors(cfg))
    if not errors:
        return None
    order = {k: i for i, k in enumerate(props)}
    errors.sort(key=lambda e: order.get(e.path[0], -1) if e.path else -1)
    err = errors[0]
    if not err.path:  # pragma: no cover - unknown keys are refused before
        return f"invalid configuration: {err.message}"
    key = err.path[0]
    spec, value = props[key], cfg[key]
    if err.validator in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        return f"config key '{key}' = {brief(value)} is out of range: must be {range_text(spec)}"
    if err.validator == "enum":
        return f"config key '{key}' = {brief(value)} is not allowed: must be {range_text(spec)}"
    return f"config key '{key}': {brief(value)} is not {range_text(spec)}"


def _need(cond: bool, msg: str) -> None:
    if not cond:
        raise ConfigError(msg)


def _gait_checks(c: dict) -> None:
    """Rules between the gait keys (Eqs. 17, 18, 27, 30 and the Fig. 3 input)."""
    a, b, dt = c["active_start"], c["active_end"], c["dt"]
    _need(
        a < b,
        f"config keys 'active_start' = {a} and 'active_end' = {b}: the sigmoid needs active_start < active_end (a < b in Eq. 17)",
    )
    _need(
        b - a >= 4 * dt,
        f"config key 'active_end' = {b}: active_end - active_start must be >= 4 dt = {4 * dt:g} s (a few output samples)",
    )
    _need(
        c["kappa"] > b, f"config key 'kappa' = {c['kappa']} is out of range: Eq. 18 needs kappa > b (active_end = {b})"
    )
    need_period = c["kappa"] + b - a
    _need(
        c["x_period"] >= need_period,
        f"config key 'x_period' = {c['x_period']} is out of range: must be >= kappa + active_end - active_start "
        f"= {need_period:g} so the x-gait's segments do not overlap",
    )
    step = abs(c["phi_to"] - c["phi_from"])
    _need(
        step >= _MIN_STEP,
        f"config key 'phi_to' = {c['phi_to']}: must differ from phi_from = {c['phi_from']} by >= {_MIN_STEP} rad "
        "(a gait with B = A does not move the robot)",
    )
    # The exact roller racer of Sec. 4.6 (part of every run) is singular where the y-gait moves the
    # shape through the straight configuration phi = 0 (measured: phi_from = -1, phi_to = 1 never
    # finishes), and its two wheels meet at |phi| = pi/2 for the y-gait's pads.
    _need(
        c["phi_from"] * c["phi_to"] >= 0,
        f"config keys 'phi_from' = {c['phi_from']} and 'phi_to' = {c['phi_to']}: must not have opposite signs "
        "(the y-gait would move through phi = 0, where the exact roller racer of Sec. 4.6 is singular)",
    )
    _need(
        step <= _MAX_STEP,
        f"config key 'phi_to' = {c['phi_to']} is out of range: |phi_to - phi_from| must be <= {_MAX_STEP} rad "
        "(the x-gait swings phi over +-(phi_to - phi_from); at pi/2 the roller racer's wheels meet)",
    )
    fa, fb = c["fig3_a"], c["fig3_b"]
    _need(fa < fb, f"config keys 'fig3_a' = {fa} and 'fig3_b' = {fb}: the sigmoid needs a < b")
    _need(fb - fa >= 4 * dt, f"config key 'fig3_b' = {fb}: fig3_b - fig3_a must be >= 4 dt = {4 * dt:g} s")
    _need(
        c["fig3_duration"] >= fb,
        f"config key 'fig3_duration' = {c['fig3_duration']} is out of range: must be >= fig3_b = {fb}",
    )
    _need(
        abs(c["fig3_B"]) >= _MIN_STEP,
        f"config key 'fig3_B' = {c['fig3_B']} is out of range: must be |fig3_B| >= {_MIN_STEP} rad (A = 0)",
    )
    if c["sigmoid"] != "quintic":
        s = c["slope"]
        for key, width in (("active_end - active_start", b - a), ("fig3_b - fig3_a", fb - fa)):
            _need(
                s * width >= _LN99,
                f"config key 'slope' = {s} is out of range: must be >= 2 ln 99 / ({key}) = {_LN99 / width:.4g} "
                "so the logistic step reaches B within its section (jump <= 1 % of B - A)",
            )
        _need(
            s * dt <= 1,
            f"config key 'slope' = {s} is out of range: must be <= 1/dt = {1 / dt:g} so a step spans several output samples",
        )


def _sampling_checks(c: dict) -> None:
    for key, dur in (("kappa", 2 * c["kappa"]), ("x_period", 4 * c["x_period"]), ("fig3_duration", c["fig3_duration"])):
        steps = dur / c["dt"]
        _need(
            abs(steps - round(steps)) < 1e-6,
            f"config key 'dt' = {c['dt']}: the duration {dur:g} s set by '{key}' must be a multiple of dt",
        )
        _need(steps <= 2_000_000, f"config key '{key}': {dur:g} s at dt = {c['dt']} gives too many samples (> 2e6)")
    per = c["dt"] / (2 * c["mujoco_step"])
    _need(
        per >= 1 - 1e-9 and abs(per - round(per)) < 1e-6,
        f"config key 'mujoco_step' = {c['mujoco_step']}: dt = {c['dt']} must be a multiple of 2 mujoco_step "
        "(the engine check's coarse MuJoCo run samples every dt)",
    )


def _robot_checks(c: dict) -> None:
    """Rules between the robot keys (relative where the physics is relative)."""
    L = c["half_length"]
    _need(
        abs(c["pad"]) <= 4 * L,
        f"config key 'pad' = {c['pad']} is out of range: must be |pad| <= 4 half_length = {4 * L:g} "
        "(within two link lengths of the link's centre)",
    )
    ratio = c["inertia"] / (c["mass"] * L**2)
    _need(
        1e-3 <= ratio <= 10,
        f"config key 'inertia' = {c['inertia']} is out of range: must be 0.001 <= inertia / (mass half_length^2) <= 10 "
        f"(here {ratio:.3g}; the paper's is 1/12)",
    )
    _relaxation_checks(c)
    _need(c["mu"] > 0 or c["nu"] > 0, "config keys 'mu' and 'nu' are both 0: the viscous robot needs mu > 0 or nu > 0")
    _need(
        c["roller_nu"] >= 10 * c["roller_mu"],
        f"config key 'roller_mu' = {c['roller_mu']} is out of range: must be <= roller_nu / 10 = {c['roller_nu'] / 10:g} "
        "(a wheel rolls along its link)",
    )


ROLLER_STUDY_NU = 1e5  # largest penalty of the roller convergence study (studies/roller_study.py)
TAU_VISCOUS = 1e-5  # s: shortest relaxation time LSODA resolved over a whole x-gait (1e-6 s: "Excess work done")
TAU_ROLLER = 3e-7  # s: the same for the stiff roller penalty model (1e-7 s: "Repeated convergence failures")
TAU_SWEEP = 3e-4  # s: the sweeps' explicit integrator takes steps ~ this time (the paper's grid: 0.012 s)


def _relaxation_checks(c: dict) -> None:
    """Relaxation times ``sqrt(M J) / (L nu)`` of the damped links: the model's stiffness, relative to what it resolves."""
    inertial = math.sqrt(c["mass"] * c["inertia"]) / c["half_length"]
    tau = inertial / max(c["mu"], c["nu"])
    _need(
        tau >= TAU_VISCOUS,
        f"config keys 'mass', 'inertia', 'mu', 'nu': relaxation time sqrt(mass inertia) / (half_length max(mu, nu)) "
        f"= {tau:.3g} s is out of range: must be >= {TAU_VISCOUS:g} s (stiffer than the integrator resolves)",
    )
    penalty = max(c["roller_nu"], ROLLER_STUDY_NU)
    tau = inertial / penalty
    _need(
        tau >= TAU_ROLLER,
        f"config keys 'mass', 'inertia', 'roller_nu': relaxation time sqrt(mass inertia) / (half_length "
        f"{penalty:g}) = {tau:.3g} s is out of range: must be >= {TAU_ROLLER:g} s (the roller penalty model "
        f"up to nu = max(roller_nu, {ROLLER_STUDY_NU:g}) is stiffer than the integrator resolves)",
    )
    reach = max(abs(c["sweep_dL_min"]), abs(c["sweep_dL_max"]))
    tau = inertial / (c["mu"] * c["sweep_ratio_max"] * (1 + reach**2))
    _need(
        tau >= TAU_SWEEP,
        f"config keys 'mass', 'inertia', 'mu', 'sweep_ratio_max', 'sweep_dL_*': the stiffest sweep point's "
        f"relaxation time sqrt(mass inertia) / (half_length mu sweep_ratio_max (1 + (d/L)^2)) = {tau:.3g} s "
        f"is out of range: must be >= {TAU_SWEEP:g} s (the explicit sweep integrator would take hours; "
        "lower mu or sweep_ratio_max)",
    )


def _sweep_checks(c: dict) -> None:
    for lo, hi in (("sweep_dL_min", "sweep_dL_max"), ("sweep_ratio_min", "sweep_ratio_max")):
        _need(c[lo] < c[hi], f"config keys '{lo}' = {c[lo]} and '{hi}' = {c[hi]}: need min < max")
    if c.get("sweep_n_slope", 1) > 1:
        lo, hi = "sweep_slope_min", "sweep_slope_max"
        _need(c[lo] < c[hi], f"config keys '{lo}' = {c[lo]} and '{hi}' = {c[hi]}: need min < max")
    points = c["sweep_n_dL"] * c["sweep_n_ratio"]
    _need(
        c["sweep_chunks"] <= points,
        f"config key 'sweep_chunks' = {c['sweep_chunks']} is out of range: must be <= sweep_n_dL sweep_n_ratio = {points}",
    )


def _cross_checks(cfg: dict) -> None:
    _gait_checks(cfg)
    _sampling_checks(cfg)
    _robot_checks(cfg)
    _sweep_checks(cfg)


def _format_value(v) -> str:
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
    parts = [f"{k}-{_format_value(cfg[k])}" for k in defaults if k in cfg and cfg[k] != defaults[k]]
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


def _old_key_error(config: dict) -> None:
    for key in config:
        if key in RENAMED:
            new = RENAMED[key]
            raise ConfigError(
                f"config key '{key}' was renamed to '{new}': use {new}={brief(config[key])} "
                f"(in a config file: `{new}: {brief(config[key])}`)"
            )


def check_config(config: dict, schema: dict | None = None) -> dict:
    """Validate a configuration and fill in defaults and the run name.

    Parameters
    ----------
    config : dict
        The merged Snakemake configuration (``config.yaml`` plus overrides).
    schema : dict, optional
        The schema; the packaged one when omitted.

    Returns
    -------
    dict
        A new dict: every schema key present, values coerced to their types,
        ``run`` resolved.

    Raises
    ------
    ConfigError
        One line: renamed or unknown key, wrong type, value out of range,
        inconsistent keys, or an invalid or misused run name.
    """
    run = config.get("run")
    if run is not None:
        run = _check_run_text(run)
    schema = schema or load_schema()
    props = schema["properties"]
    _old_key_error(config)
    unknown = [k for k in config if k not in props]
    if unknown:
        raise ConfigError(f"unknown config key {brief(unknown[0])}: allowed keys are " + ", ".join(sorted(props)))
    defaults = paper_defaults(schema)
    cfg = dict(defaults)
    cfg.update({k: _coerce(v, props[k]) for k, v in config.items() if k != "run"})
    message = _schema_error(cfg, schema)
    if message:
        raise ConfigError(message)
    _cross_checks(cfg)
    auto = run_name(cfg, defaults)
    if run == PAPER_RUN and auto != PAPER_RUN:
        raise ConfigError(
            f"config key 'run' = 'paper' is reserved for the paper's parameters, but these differ: {auto}; "
            "choose another run name or omit run="
        )
    cfg["run"] = auto if run is None else run
    return cfg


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


def readme_table(schema: dict | None = None) -> str:
    """The key table of ``config/README.md``: meaning, symbol, unit, default, range, rule and reason of every key."""
    schema = schema or load_schema()
    lines = [
        "| key | paper symbol | meaning | unit | default | allowed | why |",
        "|---|---|---|---|---|---|---|",
    ]
    for key, spec in schema["properties"].items():
        allowed = range_text(spec) + (f"; {' '.join(spec['x-rule'].split())}" if "x-rule" in spec else "")
        default = _format_value(spec["default"]) if "default" in spec else "(from overrides)"
        cells = [f"`{key}`", spec.get("x-symbol", ""), " ".join(spec["description"].split()), spec.get("x-unit", "")]
        cells += [default, allowed, " ".join(spec.get("x-reason", "").split())]
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(lines) + "\n"


def differences(cfg: dict, defaults: dict | None = None) -> dict:
    """``{key: (value, paper_value)}`` for every key that differs from the paper's."""
    defaults = defaults or paper_defaults()
    return {k: (cfg[k], v) for k, v in defaults.items() if cfg.get(k) != v}
