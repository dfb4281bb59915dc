"""Every check can fail: each catalogue entry names a change of its inputs (``perturbation``), applied here, under
which its check must give the other verdict.

A perturbation is physical where one is cheap (pads swapped, 30 s locking, a friction coefficient, a
time shift of the shape) and otherwise a constructed input (a scaled trajectory, a study table with one
row changed, a symbolic solver's answer replaced).  Each function of :data:`PERTURBATIONS` takes the
:class:`Inputs` of the paper's run (:mod:`tests.claims_base`) and returns the perturbed evidence.
"""

import dataclasses

import numpy as np
import pandas as pd
import pytest
import sympy as sp

from paperrepro.catalogue import claims as cat
from paperrepro.setup import x_gait_robot
from paperrepro.studies import claims as cl
from paperrepro.studies.claims import findings, sec1_and_6, sec2_and_3, sec4_3
from tests.claims_base import _engine_perturbed, _ev, _status, roller_convergence, theta_gait_summary

pytest_plugins = ("tests.claims_base",)  # the fixtures: base, base_status, long_rest, pads_swapped


@dataclasses.dataclass
class Inputs:
    """The paper's run and the fixtures a perturbation may use."""

    base: cl.Evidence
    pads_swapped: pd.DataFrame
    long_rest: tuple
    monkeypatch: pytest.MonkeyPatch

    @property
    def cfg(self) -> dict:
        return self.base.cfg

    def sim(self, name: str) -> pd.DataFrame:
        return self.base.sims[name]


def _symmetry_broken(i):
    sym = i.base.tables["symmetry"].copy()
    sym.loc[sym.kind == "numeric", "residual"] += 1e-3
    return _ev(i.base, tables={"symmetry": sym})


def _two_valid_choices(i):
    sym = i.base.tables["symmetry"].copy()
    sym.loc[(sym.kind == "symbolic") & (sym.pads == "general") & (sym.choice == "(-1, -1, -1)"), "choice_valid"] = True
    return _ev(i.base, tables={"symmetry": sym})


def _shape_reversed(i):
    """The y-gait's shape mirrored in time (phi -> B - phi): folded first, straight second."""
    y = i.sim("y_gait")
    return _ev(i.base, y_gait=y.assign(phi=i.cfg["phi_to"] - y.phi))


def _second_half_doubled(i):
    y, k = i.sim("y_gait").copy(), i.cfg["kappa"]
    yk = float(y.y[np.argmin(np.abs(y.t - k))])
    return _ev(i.base, y_gait=y.assign(y=np.where(y.t < k, y.y, yk + 2 * (y.y - yk))))


def _scaled(i, name, col, target):
    """Experiment ``name`` with ``col`` scaled so that its net motion is the paper's ``target``."""
    df = i.sim(name)
    net = df[col].iloc[-1] - df[col].iloc[0]
    return _ev(i.base, **{name: df.assign(**{col: df[col] * abs(target / net)})})


def _long_rest(i):
    """The paper's gaits with 30 s locked sections (kappa = 35 s)."""
    cfg, y, x = i.long_rest
    return _ev(i.base, cfg, y_gait=y, x_gait=x, x_gait_cycles=x)


def _shifted_from(i, col: str, t0: float, by: float = 0.01):
    """The x-gait with ``col`` shifted by ``by`` from ``t0`` on (the states at rest from there move with it)."""
    x = i.sim("x_gait")
    return _ev(i.base, x_gait=x.assign(**{col: x[col] + by * (x.t >= t0 - 1e-9)}))


def _not_turning(i):
    """A turning stroke that ends where it started in orientation (the paper's claim)."""
    ev = _ev(i.base)
    ev.turning_stroke = {"x": 0.0, "y": 1.0, "theta": 0.0, "t_rest": 0.0, "theta_end": 0.0}
    return ev


def _mass_changed(i, how):
    """The derivation with its mass matrix changed by ``how`` (a perturbed Eq. 13)."""
    der = dataclasses.replace(i.base.der, mass_matrix=how(i.base.der.mass_matrix.copy()))
    return cl.Evidence(der, i.cfg, i.base.sims, i.base.tables, model=i.base.model)


def _entry(m, r, c, value):
    m[r, c] = value
    return m


def _table1_changed(i):
    """Table 1 as printed with drift_theta's coefficient ratio flipped in every equation."""
    ev = _ev(i.base)
    for eq in ("x", "y", "theta"):
        entries = dict(ev.paper[f"table1_{eq}_entries"])
        c = entries["coefficient"]
        entries["coefficient"] = (*c[:2], -c[2], *c[3:])
        ev.paper[f"table1_{eq}_entries"] = entries
    return ev


def _erratum_inverted(i):
    err = i.base.tables["erratum"]
    return _ev(i.base, tables={"erratum": err.assign(agrees=~err.agrees.astype(bool), note="no single candidate")})


def _fig4_example_at(dL: float):
    def perturb(i):
        ev = _ev(i.base)
        ev.paper["fig4_example"] = {"dL": dL, "ratio": 0.5}
        return ev

    return perturb


def _drift_averages(values: dict):
    def perturb(i):
        ev = _ev(i.base)
        ev.drift_avg = dict(values)
        return ev

    return perturb


def _patched(module, name, fake):
    """The paper's run with ``module.name`` (a solver or a computed quantity) replaced by ``fake``."""

    def perturb(i):
        i.monkeypatch.setattr(module, name, fake)
        return i.base

    return perturb


def _push_odd_in_pads(i):
    """The pads' push computed with d2 -> -d2 (a push odd in the pads has its maximum at d1 = -d2)."""
    orig = sec4_3._robot
    i.monkeypatch.setattr(sec4_3, "_robot", lambda p, d1, d2: orig(p, d1, -d2))
    return i.base


def _cfg(**changes):
    return lambda i: _ev(i.base, i.cfg | changes)


def _phi_drifting(i):
    return _ev(i.base, y_gait=i.sim("y_gait").assign(phi=lambda d: d.phi + 1e-3 * d.t))


PERTURBATIONS = {
    "sigmoid_quintic": _cfg(sigmoid="quintic"),
    "y_gait_phi_drifting": _phi_drifting,
    "erratum_inverted": _erratum_inverted,
    "erratum_all_agree": lambda i: _ev(i.base, tables={"erratum": i.base.tables["erratum"].assign(agrees=True)}),
    "prop1_residuals_raised": _symmetry_broken,
    "second_valid_choice": _two_valid_choices,
    "y_gait_on_x_pads": lambda i: _ev(i.base, y_gait=i.pads_swapped),
    "y_gait_cycles_on_x_pads": lambda i: _ev(i.base, y_gait_cycles=i.pads_swapped),
    "nu_negative": _cfg(nu=-0.1),
    "y_gait_decay_slowed": lambda i: _ev(i.base, y_gait=i.sim("y_gait").assign(dy=lambda d: d.dy * np.exp(0.01 * d.t))),
    "fig4_example_dL_plus_third": _fig4_example_at(1.0 / 3.0),
    "fig4_example_dL_plus_one": _fig4_example_at(1.0),
    "pads_negative": _cfg(pad=-0.25),
    "friction_0_4": _cfg(mu=0.4, nu=0.4),  # 1/Gamma_d = 2.5 s > 2.0
    "friction_1": _cfg(mu=1.0, nu=1.0),
    "kappa_12": _cfg(kappa=12.0),
    "y_gait_phi_doubled": lambda i: _ev(i.base, y_gait=i.sim("y_gait").assign(phi=lambda d: 2 * d.phi)),
    "y_gait_scaled_to_paper": lambda i: _scaled(i, "y_gait", "y", 0.372),
    "y_gait_second_half_doubled": _second_half_doubled,
    "y_gait_shape_reversed": _shape_reversed,
    "y_gait_never_at_rest": lambda i: _ev(i.base, y_gait=i.sim("y_gait").assign(dy=lambda d: d.dy + 0.01)),
    "x_gait_held_phi_halved_after_60": lambda i: _ev(
        i.base, x_gait=i.sim("x_gait").assign(phi=lambda d: np.where(d.t > 60, 0.5, 1) * d.phi)
    ),
    "x_gait_along_x_only": lambda i: _ev(i.base, x_gait=i.sim("x_gait").assign(y=0.0, dy=0.0, theta=0.0, dtheta=0.0)),
    "x_gait_scaled_to_paper": lambda i: _scaled(i, "x_gait", "x", -0.452),
    "roller_y_gait_viscous": lambda i: _ev(i.base, roller_y_gait=i.sim("y_gait")),
    "roller_x_gait_halved": lambda i: _ev(i.base, roller_x_gait=i.sim("x_gait").assign(x=lambda d: 0.5 * d.x, y=0.0)),
    "three_link_check_failing": lambda i: _ev(
        i.base, tables={"three_link_summary": pd.DataFrame({"quantity": ["a", "b"], "holds": [True, False]})}
    ),
    "roller_exact_y_gait_viscous": lambda i: _ev(i.base, roller_exact_y_gait=i.sim("y_gait")),
    # MuJoCo's fine run moved 1e-5 (10x the tolerance), or its difference growing with the step
    "mujoco_y_gait_off": lambda i: _engine_perturbed(i.base, y_gait=(16e-9, 1e-5)),
    "mujoco_x_gait_off": lambda i: _engine_perturbed(i.base, x_gait=(16e-9, 1e-5)),
    "mujoco_y_gait_diverging": lambda i: _engine_perturbed(i.base, y_gait=(1e-9, 1e-8)),
    "roller_x_gait_viscous": lambda i: _ev(i.base, roller_x_gait=i.sim("x_gait")),
    "roller_exact_x_gait_moving": lambda i: _ev(i.base, roller_exact_x_gait=i.sim("x_gait").assign(dx=1.0)),
    # judged at rest: a position shifted from a section boundary on moves the state continued to rest
    "x_gait_theta_shifted_from_60": lambda i: _shifted_from(i, "theta", 2 * i.cfg["x_period"]),
    "x_gait_x_shifted_from_60": lambda i: _shifted_from(i, "x", 2 * i.cfg["x_period"]),
    "x_gait_theta_shifted_at_end": lambda i: _shifted_from(i, "theta", 4 * i.cfg["x_period"]),
    "x_gait_y_shifted_at_end": lambda i: _shifted_from(i, "y", 4 * i.cfg["x_period"], 0.1),
    "x_gait_cycles_off_axis": lambda i: _ev(i.base, x_gait_cycles=i.sim("x_gait").assign(y=lambda d: d.y - 0.1 * d.x)),
    "turning_stroke_not_turning": _not_turning,
    # the independent engine ends the theta-gait 1 cm off its start: not a turn in place
    "mujoco_theta_gait_off_start": lambda i: _ev(
        i.base, tables={"theta_gait_summary": theta_gait_summary(mujoco_xy=(1e-2, 0.0))}
    ),
    "roller_exact_x_gait_viscous": lambda i: _ev(i.base, roller_exact_x_gait=i.sim("x_gait")),
    "inertia_negative": _cfg(inertia=-1.0),
    "mass_matrix_asymmetric": lambda i: _mass_changed(i, lambda m: _entry(m, 2, 3, m[2, 3] + sp.Symbol("phi1"))),
    "mass_matrix_entry_doubled": lambda i: _mass_changed(i, lambda m: _entry(m, 3, 3, 2 * m[3, 3])),
    "table1_drift_theta_ratio_flipped": _table1_changed,
    # the penalty model no closer to no slip at nu = 1e5 than at 1e4
    "roller_penalty_not_converging": lambda i: _ev(
        i.base, tables={"roller_convergence": roller_convergence((6.2e-2, 6.2e-3, 6.2e-4, 7e-4))}
    ),
    "roller_exact_x_gait_along_y": lambda i: _ev(
        i.base, roller_exact_x_gait=i.sim("x_gait").rename(columns={"x": "y", "y": "x"})
    ),
    "locked_30_s": _long_rest,
    "drift_labels_as_printed": _drift_averages({"x": -3.91, "y": -0.75, "theta": -0.75}),
    "drift_labels_x_y_swapped": _drift_averages({"x": -0.75, "y": -3.91, "theta": -0.75}),
    "coefficients_with_fiber_symbols": _patched(sec2_and_3, "_coefficient_symbols", lambda der: {"theta", "phi1"}),
    "pad_solution_d1_d2": _patched(sec4_3, "pad_solutions", lambda der, terms: [{sp.Symbol("d1"): sp.Symbol("d2")}]),
    "pad_solution_found": _patched(sec4_3, "pad_solutions", lambda der, terms: [{sp.Symbol("d1"): 0}]),
    "printed_y_equation_at_paper": _patched(findings, "y_equation_net", lambda g, gd, gp: 0.372),
    "printed_drift_matrix_at_paper": _patched(
        findings, "drift_averages_printed", lambda p: {"x": 3.91, "y": 0.75, "theta": 0.75}
    ),
    # a kinematic (driftless) motion: the same net y however slowly the gait runs
    "kinematic_motion": _patched(
        sec1_and_6, "slowed_net_y", lambda ev, factors=sec1_and_6.SLOWING: [0.38] * len(factors)
    ),
    # the y-gait on the x-gait's pads d1 = d2: one pad at the joint, the other 2 L from it
    "y_gait_pads_as_x_gait": _patched(sec4_3, "y_gait_robot", x_gait_robot),
    "push_odd_in_pads": _push_odd_in_pads,
}
"""Perturbation name (the entries' ``perturbation`` field) -> the perturbed evidence of the paper's run."""

PERTURBED = [c for c in cat.CLAIMS if c.perturbation in PERTURBATIONS]


def test_every_claim_names_a_perturbation_or_says_why_none_exists():
    """A name of :data:`PERTURBATIONS`, or ``none: <why>`` for a claim no change of its inputs can flip."""
    unknown = [
        (c.claim_id, c.perturbation)
        for c in cat.CLAIMS
        if c.perturbation not in PERTURBATIONS
        and not (c.perturbation.startswith("none: ") and len(c.perturbation) > 20)
    ]
    assert not unknown
    assert set(PERTURBATIONS) == {c.perturbation for c in cat.CLAIMS} & set(PERTURBATIONS), "unused perturbations"


@pytest.mark.parametrize("claim_id", [c.claim_id for c in PERTURBED])
def test_the_claims_perturbation_gives_the_other_verdict(
    claim_id, base, base_status, pads_swapped, long_rest, monkeypatch
):
    perturb = PERTURBATIONS[cat.spec(claim_id).perturbation]
    ev = perturb(Inputs(base, pads_swapped, long_rest, monkeypatch))
    assert _status(ev, claim_id) != base_status[claim_id]


def test_a_perturbation_built_from_parts_changes_only_its_copy(base):
    """The paper's printed values of the base evidence are untouched by a perturbation of its copy."""
    before = {k: base.paper[k] for k in ("table1_x_entries", "fig4_example")}
    _table1_changed(Inputs(base, None, None, None))
    _fig4_example_at(1.0)(Inputs(base, None, None, None))
    assert {k: base.paper[k] for k in before} == before
