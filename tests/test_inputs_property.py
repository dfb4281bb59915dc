"""Property: whatever the user gives is either refused up front in one line naming the key and range, or runs.

Values are drawn across and at the edges of every key's schema range (the bound
itself, the next float beyond it, far outside, and log-uniform inside), a few keys
at a time on top of the tiny config. Many examples go through :func:`check_config`
alone; fewer also build the robot and gait (the one setup layer) and simulate the
y-gait in-process; one (markers e2e and slow: CI) runs the tiny pipeline to its report beside the
tiny run (a whole pipeline run of ~1 minute on 2 cores; the in-process tiers carry the breadth).
"""

import math
import re
import subprocess

import numpy as np
import pandas as pd
import pytest
import yaml
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st

from paperrepro.config import ConfigError, check_config, load_schema

from .conftest import TINY, snakemake_cmd

SCHEMA = load_schema()
PROPS = SCHEMA["properties"]
NUMERIC = [k for k, v in PROPS.items() if v.get("type") in ("number", "integer")]
REFUSAL = r"(must|need|is not|reserved|renamed|unknown config key|too many samples)"


def _bounds(spec):
    lo = spec.get("minimum", spec.get("exclusiveMinimum"))
    hi = spec.get("maximum", spec.get("exclusiveMaximum"))
    return float(lo), float(hi)


def _edges(spec):
    """The bounds, the floats just beyond them, and values far outside."""
    lo, hi = _bounds(spec)
    vals = [lo, hi, math.nextafter(lo, -math.inf), math.nextafter(hi, math.inf), lo - 1, hi * 10 + 1, -1e308, 1e308]
    if spec["type"] == "integer":
        vals = [int(lo), int(hi), int(lo) - 1, int(hi) + 1, 2.5]
    return vals


def _inside(spec):
    lo, hi = _bounds(spec)
    if spec["type"] == "integer":
        return st.integers(int(lo), int(hi))
    if lo > 0:  # log-uniform over the decades of the range
        return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: float(min(max(10.0**e, lo), hi)))
    return st.floats(lo, hi, allow_nan=False)


def value_for(key):
    spec = PROPS[key]
    return st.one_of(
        st.sampled_from(_edges(spec)),
        _inside(spec),
        st.sampled_from([math.nan, math.inf, "abc", True, None]),
    )


other_inputs = st.sampled_from(
    [
        {"sigmoid": "tanh"},
        {"sigmoid": "quintic"},
        {"M": 2.0},
        {"B": 0.0},
        {"foo": 1},
        {"run": "symbolic"},
        {"run": "x" * 81},
        {"run": "a/b"},
        {"run": "paper"},
    ]
)


@st.composite
def overrides(draw, max_keys=3):
    keys = draw(st.lists(st.sampled_from(NUMERIC), min_size=1, max_size=max_keys, unique=True))
    over = {k: draw(value_for(k)) for k in keys}
    over = {k: v for k, v in over.items() if v is not None}
    if draw(st.booleans()) and draw(st.integers(0, 4)) == 0:
        over |= draw(other_inputs)
    return over


def _assert_one_line_refusal(err: ConfigError, over: dict):
    text = str(err)
    assert "\n" not in text, text
    keys = set(PROPS) | set(over)
    named = {k for k in keys if f"'{k}'" in text or f"'{k.rsplit('_', 1)[0]}_*'" in text}
    assert named, f"no key named in: {text}"
    assert re.search(REFUSAL, text), f"no allowed range in: {text}"


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(over=overrides())
def test_every_input_is_refused_in_one_line_or_accepted(over):
    try:
        cfg = check_config(TINY | over)
    except ConfigError as err:
        _assert_one_line_refusal(err, over)
        return
    for key, spec in PROPS.items():  # what is accepted is inside the schema's bounds
        if key in NUMERIC:
            lo, hi = _bounds(spec)
            assert lo <= cfg[key] <= hi and math.isfinite(cfg[key]), key


@pytest.mark.parametrize("key", NUMERIC)
def test_each_bound_is_enforced(key):
    """Just outside each bound is refused naming that key; the bound itself is accepted by the schema."""
    spec = PROPS[key]
    lo, hi = _bounds(spec)
    outside = [math.nextafter(lo, -math.inf), math.nextafter(hi, math.inf)]
    if spec["type"] == "integer":
        outside = [int(lo) - 1, int(hi) + 1]
    for value in outside:
        with pytest.raises(ConfigError, match=rf"config key '{key}' = .* is out of range: must be"):
            check_config(TINY | {key: value})


@pytest.fixture(scope="module")
def sim_model(model2):
    return model2


@settings(
    max_examples=12,
    deadline=None,
    derandomize=True,
    phases=[Phase.explicit, Phase.generate],
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(over=overrides(max_keys=2))
@example(over={})
@example(over={"phi_to": 0.01})
@example(over={"rtol": 1e-13, "atol": 1e-15})
@example(over={"mass": 1000.0, "inertia": 10000.0})
@example(over={"pad": -4.0, "nu": 0.001})
def test_accepted_inputs_build_and_simulate(sim_model, over):
    from paperrepro.dynamics.simulation import simulate
    from paperrepro.setup import fig3_from, x_gait_from, y_gait_from, y_gait_robot

    try:
        cfg = check_config(TINY | over)
    except ConfigError as err:
        _assert_one_line_refusal(err, over)
        return
    x_gait_from(cfg), fig3_from(cfg)  # every gait builds
    from paperrepro.dynamics.simulation import Integrator

    df = simulate(
        sim_model,
        y_gait_from(cfg),
        y_gait_robot(cfg),
        name="y_gait",
        dt=cfg["dt"],
        integrator=Integrator(rtol=cfg["rtol"], atol=cfg["atol"]),
    )
    assert len(df) == round(2 * cfg["kappa"] / cfg["dt"]) + 1
    assert np.isfinite(df[["x", "y", "theta", "phi"]].to_numpy()).all()


def _tree(folder):
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _changes_the_run(over):
    """Accepted, and some key really changed (an override equal to the tiny value names no new run)."""
    if not _accepted(TINY | over):
        return False
    cfg, tiny = check_config(TINY | over), check_config(TINY)
    return any(cfg[k] != tiny[k] for k in over if k in tiny)


# one whole pipeline per example, so one example and no shrinking (a failure prints its example);
# a second pipeline beside the tiny run: in CI (pytest -m slow)
@pytest.mark.e2e
@pytest.mark.slow
@settings(
    max_examples=1,
    deadline=None,
    derandomize=True,
    phases=[Phase.generate],
    suppress_health_check=list(HealthCheck),
)
@given(over=overrides(max_keys=2).filter(_changes_the_run))
def test_accepted_override_runs_to_its_report_beside_the_tiny_run(tiny_project, over):
    """An accepted --config override (drawn) runs to its own report, with finite claims, and the
    tiny run it was made beside is left byte for byte as it was (results and report).

    One whole pipeline run (~1 minute on 2 cores) serves both stories: whatever the schema accepts
    runs, and an override run does not clobber the run it varies (DESIGN.md section 3).
    """
    cfg = check_config(TINY | over)
    run = cfg["run"]
    before = _tree(tiny_project / "results" / "tiny") | _tree(tiny_project / "report" / "tiny")
    args = [f"{k}={v!r}" if isinstance(v, float) else f"{k}={v}" for k, v in (TINY | over).items()]
    proc = subprocess.run(snakemake_cmd() + ["--config", *args], cwd=tiny_project, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "Traceback" not in proc.stderr
    assert _tree(tiny_project / "results" / "tiny") | _tree(tiny_project / "report" / "tiny") == before
    recorded = yaml.safe_load((tiny_project / "results" / run / "analyse" / "run_config.yaml").read_text())
    assert recorded == cfg  # the run holds its own parameters
    claims = pd.read_csv(tiny_project / "results" / run / "analyse" / "claims.csv", dtype=str, keep_default_na=False)
    values = claims["reproduced_value"].str.strip().str.lower()  # "nan" stays text, "" empty
    bad = claims[values.isin(["nan", "+nan", "-nan", "inf", "+inf", "-inf"]) | values.str.contains(">= nan")]
    assert bad.empty, bad[["claim_id", "reproduced_value"]]
    net_x = claims.set_index("claim_id").loc["x_gait_net_x"]
    assert net_x.verdict == "not_judged" and "paper value assumes the paper's parameters" in net_x.interpretation
    html = (tiny_project / "report" / run / "index.html").read_text()
    paper = check_config({})
    for key in [k for k in cfg if k != "run" and cfg[k] != paper[k]]:  # listed against the paper's value
        assert f"<code>{key}</code> = " in html, key


def _accepted(cfg):
    try:
        check_config(cfg)
    except ConfigError:
        return False
    return True
