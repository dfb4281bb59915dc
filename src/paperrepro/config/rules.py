"""The configuration's values: the schema (jsonschema, Draft 2020-12) and the rules that relate keys.

:func:`check_config` judges a merged configuration: the run name's length and characters first,
then renamed and unknown keys, then the schema, and finally the cross-key rules (``a < b``,
``kappa > b``, pad within the links, relaxation times the integrators resolve, ...). Every error is
one :class:`ConfigError` line naming the key, the value and the allowed range.
"""

from __future__ import annotations

import math

from paperrepro.config.loading import RENAMED, ConfigError, brief, load_schema, paper_defaults
from paperrepro.config.naming import PAPER_RUN, check_run_text, format_value, run_name

__all__ = [
    "ROLLER_STUDY_NU",
    "TAU_ROLLER",
    "TAU_SWEEP",
    "TAU_VISCOUS",
    "check_config",
    "range_text",
    "readme_table",
]


_LN99 = 2 * math.log(99.0)  # logistic: s (b - a) / 2 >= ln 99 leaves a jump <= 1 % of B - A at a and b
_MIN_STEP = 0.01  # rad: smallest |B - A| (see the schema's x-reason of phi_to)
_MAX_STEP = 1.5  # rad: below pi/2, where the roller racer's wheels meet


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
        run = check_run_text(run)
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


def readme_table(schema: dict | None = None) -> str:
    """The key table of ``config/README.md``: meaning, symbol, unit, default, range, rule and reason of every key."""
    schema = schema or load_schema()
    lines = [
        "| key | paper symbol | meaning | unit | default | allowed | why |",
        "|---|---|---|---|---|---|---|",
    ]
    for key, spec in schema["properties"].items():
        allowed = range_text(spec) + (f"; {' '.join(spec['x-rule'].split())}" if "x-rule" in spec else "")
        default = format_value(spec["default"]) if "default" in spec else "(from overrides)"
        cells = [f"`{key}`", spec.get("x-symbol", ""), " ".join(spec["description"].split()), spec.get("x-unit", "")]
        cells += [default, allowed, " ".join(spec.get("x-reason", "").split())]
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(lines) + "\n"
