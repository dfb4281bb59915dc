"""The paper's claims and our findings, one small check per claim, and the causes of the failures.

Every claim is catalogued in :mod:`paperrepro.catalogue.claims` (id, section, kind, measure,
tolerance rule, config keys, inputs); its check here is a function of an :class:`Evidence`
(pipeline outputs) returning an :class:`Outcome`.  Nothing here holds a reproduced number:
values come from the derivation, simulations and study tables; the paper's printed values sit in
:data:`paperrepro.catalogue.claims.PAPER` and are only compared against.  Tolerances come from
the catalogue's rules (:data:`~paperrepro.catalogue.claims.TOLERANCE_RULES`), applied here.

A ``not_reproduced`` row names its cause: an id of ``causes.csv``, found by the detectors at the
end of this module (each returns a cause only when the evidence shows it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pandas as pd

from paperrepro.catalogue.claims import (
    CHECKS,
    CLAIM_EXPERIMENTS,
    CLAIMS,
    PAPER,
    TOLERANCE_RULES,
    check,
    printed_tolerance,
    rule_tolerance,
)
from paperrepro.io import SIMULATION_COLUMNS, read_csv
from paperrepro.model.derivation import FIBER
from paperrepro.studies.quantities import (
    drift_along,
    drift_averages,
    exponential_rate,
    gamma_functions,
    gamma_p_functions,
    locked_rest_ratios,
    locked_sections,
    net_motion,
    pad_solutions,
    printed_drift_averages,
    push_along,
    sign_boundary,
    y_equation_net,
)
from paperrepro.studies.symmetry import choice_label, valid_choices

__all__ = [
    "CLAIM_COLUMNS",
    "CAUSE_COLUMNS",
    "CLAIM_EXPERIMENTS",
    "Evidence",
    "Outcome",
    "claims_table",
    "claims_from_files",
    "claim_params",
    "headline",
    "headline_from_files",
    "tolerance_rules",
]

CLAIM_COLUMNS = [
    "claim_id",
    "section",
    "description",
    "paper_value",
    "reproduced_value",
    "abs_error",
    "rel_error",
    "tolerance",
    "status",
    "interpretation",
    "kind",
    "measure",
    "cause",
]
CAUSE_COLUMNS = ["cause_id", "description", "evidence", "claims"]
_SWAP, _GARBLED, _EQ17, _LOCK, _SLOPE, _LABELS, _ROLLER = (
    "printed_mu_nu_swap",
    "printed_terms_garbled",
    "eq17_reading",
    "locking_too_short",
    "slope_unmatched",
    "drift_labels_swapped",
    "roller_keeps_energy",
)


@dataclass
class Outcome:
    """What a check found: values, whether the claim holds, and the causes that could explain a failure."""

    paper_value: object
    reproduced_value: object
    holds: bool
    tolerance: object
    interpretation: str
    causes: tuple = ()


class Evidence:
    """The pipeline outputs the checks read, with the quantities several checks share.

    Parameters
    ----------
    der : UPMDerivation
        Two-link derivation.
    cfg : dict
        Validated configuration of the run.
    sims : dict
        Experiment name -> simulation DataFrame (any of :data:`CLAIM_EXPERIMENTS`).
    tables : dict
        ``symmetry``, ``sensitivity``, ``roller_summary``, ``three_link_summary``, ``erratum``
        -> DataFrame (any subset).
    model : CompiledModel, optional
        Compiled from ``der`` when not given.
    """

    def __init__(self, der, cfg: dict, sims: dict, tables: dict, model=None):
        self.der, self.cfg, self.sims, self.tables = der, dict(cfg), dict(sims), dict(tables)
        self._model = model

    def has(self, name: str) -> bool:
        return name == "derivation" or name in self.sims or name in self.tables

    @cached_property
    def model(self):
        from paperrepro.model.numeric import compile_model

        return self._model if self._model is not None else compile_model(self.der)

    @cached_property
    def gammas(self) -> dict:
        return gamma_functions(self.der, self.cfg)

    @cached_property
    def drift_avg(self) -> dict:
        from paperrepro.setup import x_gait_robot

        return drift_averages(self.model, x_gait_robot(self.cfg))

    @property
    def locked(self) -> float:
        """Length of a locked section (s): ``kappa - (b - a)``."""
        return self.cfg["kappa"] - (self.cfg["active_end"] - self.cfg["active_start"])

    def x_segments(self) -> list[dict]:
        """Net motion of the x-gait's four composite sections a, b, c, d (Sec. 4.5.3)."""
        P = self.cfg["x_period"]
        return [net_motion(self.sims["x_gait"], k * P, (k + 1) * P) for k in range(4)]


# --- tolerance rules, applied once --------------------------------------------------------------


def _printed(paper: str, value: float, interp: str, causes=()) -> Outcome:
    """Numeric claim judged at half a unit of the printed number's last digit."""
    tol = printed_tolerance(paper)
    return Outcome(float(paper), float(value), abs(value - float(paper)) <= tol, tol, interp, tuple(causes))


def _zero(rule: str, value: float, interp: str, causes=(), paper=0.0) -> Outcome:
    """A quantity the paper says vanishes, judged by ``rule``."""
    tol = rule_tolerance(rule)
    return Outcome(paper, float(value), abs(value) <= tol, tol, interp, tuple(causes))


def _exact(paper: str, ours: str, holds: bool, interp: str, causes=()) -> Outcome:
    """A symbolic, sign or count statement: holds or not, no tolerance."""
    return Outcome(paper, ours, bool(holds), "exact", interp, tuple(causes))


# --- inputs (Sec. 3.1, Definition 3) and the structure of Eq. 16 (Sec. 4.2) -----------------------


def interface_jumps(gait) -> float:
    """Largest jump of ``phi``, ``phi'``, ``phi''`` across an active/locked interface, made dimensionless.

    Jumps are scaled by ``B - A`` and by ``(b - a)`` per time derivative; 0 for a C^2 step (Sec. 3.1).
    """
    worst = 0.0
    for st in gait.steps:
        h, size = st.b - st.a, abs(st.B - st.A) or 1.0
        for t in st.breaks:
            eps = 1e-12 * h
            left, right = np.array(gait.at(t - eps)), np.array(gait.at(t + eps))
            scale = np.array([1.0, h, h * h]) / size
            worst = max(worst, float(np.max(np.abs(right - left) * scale)))
    return worst


@check("input_interfaces_smooth")
def input_interfaces_smooth(ev):
    from paperrepro.setup import y_gait_from

    return _zero(
        "symmetry",
        interface_jumps(y_gait_from(ev.cfg)),
        f"{_reading(ev)}; largest jump of phi/(B-A), phi' (b-a)/(B-A), phi'' (b-a)^2/(B-A) at the interfaces.",
        (_EQ17,),
    )


@check("gait_cyclic")
def gait_cyclic(ev):
    y, x, P = ev.sims["y_gait"], ev.sims["x_gait"], ev.cfg["x_period"]
    ends = [float(y.phi.iloc[-1] - y.phi.iloc[0])]
    ends += [float(x.phi.iloc[int(np.argmin(np.abs(x.t - k * P)))] - x.phi.iloc[0]) for k in range(1, 5)]
    worst = max(abs(v) for v in ends)
    return _zero("symmetry", worst, "phi at the end of the y-gait and of each x-gait subsegment minus phi(0) (rad).")


def _coefficient_symbols(der) -> set:
    from paperrepro.model.tables import coefficient_table

    return {str(v) for r in coefficient_table(der, "general") for v in r["expr"].free_symbols}


@check("terms_shape_only")
def terms_shape_only(ev):
    found = sorted(_coefficient_symbols(ev.der) & set(FIBER))
    return _exact(
        "functions of phi only",
        "fiber symbols in the terms: " + (", ".join(found) or "none"),
        not found,
        "free symbols of every drift, push and cross coefficient (general pads).",
    )


_ERRATUM_LOCATIONS = {
    "printed_terms_sec4_1": "Sec. 4.1",
    "printed_terms_eq22": "Sec. 4.2 (Eq. 22)",
    "printed_terms_sec4_4_1": "Sec. 4.4.1",
    "printed_terms_eq26": "Eq. 26",
    "printed_terms_a_d": "Sec. 4.5.2 (A_D)",
}


def _printed_terms(ev, claim_id: str) -> Outcome:
    err = ev.tables["erratum"]
    rows = err[err.location == _ERRATUM_LOCATIONS[claim_id]]
    bad = rows[~rows.agrees.astype(str).eq("True")]
    swap = bad.note.fillna("").str.contains("mu and nu swapped")
    return _exact(
        f"{len(rows)} expressions as printed",
        f"{len(rows) - len(bad)} of {len(rows)} agree with the derivation",
        bad.empty,
        f"derive/erratum.csv; differing: {', '.join(bad.term) or 'none'} ({int(swap.sum())} explained by mu <-> nu "
        "swapped, alone or with one more correction).",
        (_SWAP,) if swap.all() else (_GARBLED,),
    )


@check("printed_terms_sec4_1")
def printed_terms_sec4_1(ev):
    return _printed_terms(ev, "printed_terms_sec4_1")


@check("printed_terms_eq22")
def printed_terms_eq22(ev):
    return _printed_terms(ev, "printed_terms_eq22")


@check("printed_terms_sec4_4_1")
def printed_terms_sec4_4_1(ev):
    return _printed_terms(ev, "printed_terms_sec4_4_1")


@check("printed_terms_eq26")
def printed_terms_eq26(ev):
    return _printed_terms(ev, "printed_terms_eq26")


@check("printed_terms_a_d")
def printed_terms_a_d(ev):
    return _printed_terms(ev, "printed_terms_a_d")


# --- Proposition 1, Table 1, pads ----------------------------------------------------------------


def _prop1(ev: Evidence, key: str, var: str) -> Outcome:
    sym = ev.tables["symmetry"]
    num = sym[sym.kind == "numeric"]
    res = dict(zip(num.quantity, num.residual))
    return _zero(
        "symmetry", res[key], f"max residual over the Fig. 3 run; motion scale max|{var}| = {res[f'max|{var}(r)|']:.3g}"
    )


@check("prop1_x_even")
def prop1_x_even(ev):
    return _prop1(ev, "max|x(r) - x(r_bar)|", "x")


@check("prop1_y_odd")
def prop1_y_odd(ev):
    return _prop1(ev, "max|y(r) + y(r_bar)|", "y")


@check("prop1_theta_odd")
def prop1_theta_odd(ev):
    return _prop1(ev, "max|theta(r) + theta(r_bar)|", "theta")


@check("table1_unique_choice")
def table1_unique_choice(ev):
    sym = ev.tables["symmetry"]
    valid, paper = valid_choices(sym, "general"), choice_label(PAPER["table1_choice"])
    others = {p: ", ".join(valid_choices(sym, p)) for p in ("d1=-d2", "d1=d2")}
    return _exact(
        paper,
        "; ".join(valid),
        valid == [paper],
        "parity of every drift, push and cross coefficient, general pads. Valid for d1 = -d2: "
        f"{others['d1=-d2']}; for d1 = d2: {others['d1=d2']} (x, theta vanish for d1 = -d2, their sign is free).",
    )


def _solutions_text(sols: list) -> str:
    return "; ".join(", ".join(f"{k} = {v}" for k, v in s.items()) for s in sols) or "no solution"


@check("pads_y_gait")
def pads_y_gait(ev):
    sols = pad_solutions(ev.der, [("x", "push_dphi1"), ("theta", "drift_y"), ("theta", "push_dphi1")])
    ok = any(s and all(str(k) == "d1" and str(v) == "-d2" for k, v in s.items()) for s in sols)
    return _exact(
        "d1 = -d2",
        _solutions_text(sols),
        ok,
        "derived x push = theta drift_y = theta push = 0 identically in phi, solved for (d1, d2). The theta cross "
        "term does not vanish, as the paper notes; it is harmless from rest.",
    )


@check("pads_x_gait")
def pads_x_gait(ev):
    p, box = ev.cfg, np.linspace(-ev.cfg["pad"], ev.cfg["pad"], 21)
    best = max(
        ((abs(ev.model.push([0.5], _robot(p, d1, d2).values())[0, 0]), d1, d2) for d1 in box for d2 in box),
        key=lambda r: r[0],
    )
    return _exact(
        "d1 = d2",
        f"argmax at d1 = {best[1]:g}, d2 = {best[2]:g}",
        bool(np.isclose(best[1], best[2])),
        "|x push| over the box |d_i| <= d at phi = 0.5 rad; derived x push is nu (d1 + d2) sin(phi) / 2M (the paper "
        "prints mu).",
    )


def _robot(p: dict, d1: float, d2: float):
    from paperrepro.model.robot import Robot

    return Robot.two_link(M=p["mass"], J=p["inertia"], L=p["half_length"], mu=p["mu"], nu=p["nu"], d1=d1, d2=d2)


@check("x_conditions_unsatisfiable")
def x_conditions_unsatisfiable(ev):
    sols = pad_solutions(ev.der, [("y", "drift_x"), ("y", "push_dphi1"), ("theta", "drift_x"), ("theta", "push_dphi1")])
    return _exact(
        "no solution",
        _solutions_text(sols),
        not sols,
        "y drift_x, y push, theta drift_x, theta push = 0 identically in phi (the theta cross term, never zero, "
        "left out as in Sec. 4.4.1): the cos(3 phi) parts are L (nu - mu), independent of the pads.",
    )


# --- y-gait (Sec. 4.4) ------------------------------------------------------------------------------


@check("y_gait_net_x_theta")
def y_gait_net_x_theta(ev):
    y = ev.sims["y_gait"]
    worst = max(float(np.max(np.abs(y.x))), float(np.max(np.abs(y.theta))))
    return _zero("symmetry", worst, "max |x|, |theta| over the y-gait, pads d1 = -d, d2 = d")


@check("gamma_d_positive")
def gamma_d_positive(ev):
    gd = ev.gammas["derived"][0](np.linspace(-np.pi, np.pi, 4097))
    low = min(ev.cfg["mu"], ev.cfg["nu"]) / ev.cfg["mass"]
    return _exact(
        "Gamma_d > 0",
        f"min Gamma_d = {gd.min():.4g} 1/s over |phi| <= pi",
        gd.min() > 0,
        f"derived Gamma_d = (nu c^2 + mu s^2)/M >= min(mu, nu)/M = {low:.4g}.",
    )


@check("locked_exponential_decay")
def locked_exponential_decay(ev):
    from paperrepro.setup import y_gait_from

    y, gd = ev.sims["y_gait"], ev.gammas["derived"][0]
    worst, parts = 0.0, []
    for a, b in locked_sections(y_gait_from(ev.cfg)):
        sel = y[(y.t > a + min(0.5, 0.1 * (b - a))) & (y.t <= b)]
        rate, want = exponential_rate(sel.t, sel.dy), float(gd(sel.phi.iloc[0]))
        worst = max(worst, abs(rate / want - 1) if math.isfinite(rate) else math.inf)
        parts.append(
            f"[{a:g}, {b:g}] s: fitted {rate:.5g}, Gamma_d {want:.5g}, printed {ev.gammas['printed'][0](sel.phi.iloc[0]):.4g}"
        )
    tol = rule_tolerance("rate")
    return Outcome(
        "rate = Gamma_d", worst, worst <= tol, tol, "relative error of the decay rate of y_dot; " + "; ".join(parts)
    )


def _fig4_boundary(ev, dL: float, ratio: float, which: int) -> float:
    gp = gamma_p_functions(ev.der)[which]
    return sign_boundary(lambda ph: gp(ph, dL, ratio), np.pi / 2)


@check("fig4_example")
def fig4_example(ev):
    ex = PAPER["fig4_example"]
    derived, printed = (_fig4_boundary(ev, ex["dL"], ex["ratio"], k) for k in (0, 1))
    return _exact(
        "phi_allowable < pi/2 exists",
        "no sign change in (0, pi/2]" if math.isnan(derived) else f"phi_allowable = {derived:.4f} rad",
        not math.isnan(derived),
        f"derived Gamma_p at d/L = -1/3, nu/mu = 1/2; the printed Gamma_p gives {printed:.4f} rad. The derived "
        f"Gamma_p has that boundary at d/L = +1/3 ({_fig4_boundary(ev, -ex['dL'], ex['ratio'], 0):.4f} rad): "
        "with the opposite sign convention for d the example would hold.",
        (_SWAP,),
    )


@check("push_one_signed_dL1")
def push_one_signed_dL1(ev):
    p = ev.cfg
    gp = ev.gammas["derived"][1]
    bound = sign_boundary(gp, np.pi)
    top = float(np.max(np.abs(ev.sims["y_gait"].phi)))
    step = np.pi / 20000
    ok = bound >= np.pi / 2 - step and top < bound
    return _exact(
        "|phi_1| <= pi/2",
        f"first sign change of Gamma_p at {bound:.4f} rad; y-gait max |phi| = {top:.3g}",
        ok,
        f"derived Gamma_p at d/L = {p['pad'] / p['half_length']:g}, nu/mu = {p['nu'] / p['mu']:g}; the printed "
        f"Gamma_p changes sign at {sign_boundary(ev.gammas['printed'][1], np.pi):.4f} rad.",
    )


def _tau_max(ev, which: str) -> float:
    lo, hi = sorted((ev.cfg["phi_from"], ev.cfg["phi_to"]))
    return float(1.0 / ev.gammas[which][0](np.linspace(lo, hi, 2001)).min())


@check("y_gait_time_constant")
def y_gait_time_constant(ev):
    return _printed(
        PAPER["y_gait_tau_max"],
        _tau_max(ev, "derived"),
        "max of 1/Gamma_d over the y-gait's range of phi, derived Gamma_d = (nu c^2 + mu s^2)/M; the paper prints "
        f"'Gamma_p <= 2.0' (read as tau_d <= 2 s since T >= 5 tau = 10 s). Printed Gamma_d gives "
        f"{_tau_max(ev, 'printed'):.4g} s.",
        (_SWAP,),
    )


@check("y_gait_locked_sufficient")
def y_gait_locked_sufficient(ev):
    need = 5 * _tau_max(ev, "derived")
    return _exact(
        f"T = {ev.locked:g} s >= 5 tau_d",
        f"5 tau_d = {need:.3f} s",
        ev.locked >= need,
        f"derived Gamma_d (printed: 5 tau_d = {5 * _tau_max(ev, 'printed'):.3f} s).",
    )


@check("y_gait_push_sign")
def y_gait_push_sign(ev):
    from paperrepro.setup import y_gait_robot

    y = ev.sims["y_gait"]
    robot = y_gait_robot(ev.cfg)
    act = np.abs(y.dphi.to_numpy()) > 1e-6
    push = push_along(ev.model, robot, y.phi.to_numpy()[act])[:, 1, 0]
    gam = -drift_along(ev.model, robot, y.phi.to_numpy())[:, 1, 1]
    ok = (np.all(push < 0) or np.all(push > 0)) and gam.min() > 0
    return _exact(
        "Gamma_p < 0, Gamma_d > 0",
        f"Gamma_p in [{push.min():.3f}, {push.max():.3f}], Gamma_d >= {gam.min():.3f}",
        ok,
        "along the active sections (|dphi| > 1e-6); the sign of Gamma_p depends on the unstated orientation "
        "convention, the one-sign property does not.",
    )


def _reading(ev) -> str:
    return f"Eq. 17 read as '{ev.cfg['sigmoid']}' with s = {ev.cfg['slope']:g} 1/s"


@check("y_gait_net_y")
def y_gait_net_y(ev):
    ny = net_motion(ev.sims["y_gait"])["y"]
    return _printed(
        PAPER["y_gait_net_y"],
        abs(ny),
        f"{_reading(ev)}; our y is {ny:+.4f} (orientation of Fig. 1 unstated: magnitudes compared).",
        (_SLOPE,),
    )


@check("y_gait_first_half_larger")
def y_gait_first_half_larger(ev):
    y, k = ev.sims["y_gait"], ev.cfg["kappa"]
    a, b = abs(net_motion(y, 0, k)["y"]), abs(net_motion(y, k, 2 * k)["y"])
    return _exact("|yDa| > |yDb|", f"|yDa| = {a:.4f}, |yDb| = {b:.4f}", a > b, "halves split at t = kappa.")


def _drift_halves(ev, which: str) -> tuple[float, float]:
    y, k = ev.sims["y_gait"], ev.cfg["kappa"]
    gd = ev.gammas[which][0]
    return float(np.mean(gd(y.phi[y.t < k]))), float(np.mean(gd(y.phi[y.t >= k])))


@check("y_gait_drift_higher_second")
def y_gait_drift_higher_second(ev):
    a, b = _drift_halves(ev, "derived")
    return _exact("higher in the 2nd", f"mean Gamma_d {a:.3f} (1st), {b:.3f} (2nd) 1/s", b > a, "derived Gamma_d.")


@check("y_gait_rest_after_locked")
def y_gait_rest_after_locked(ev):
    from paperrepro.setup import y_gait_from

    worst = float(locked_rest_ratios(ev.sims["y_gait"], locked_sections(y_gait_from(ev.cfg))).ratio.max())
    tol = rule_tolerance("rest")
    return Outcome("at rest", worst, worst <= tol, tol, "worst end/start speed ratio of the y-gait's locked sections.")


@check("fig7_y_cycles")
def fig7_y_cycles(ev):
    c = ev.sims["y_gait_cycles"]
    worst = max(float(np.max(np.abs(c.x))), float(np.max(np.abs(c.theta))))
    moved = abs(net_motion(c)["y"])
    out = _zero("symmetry", worst, f"max |x|, |theta| over {ev.cfg.get('cycles', '?')} cycles; net y {moved:.4f} m")
    out.holds = out.holds and moved > rule_tolerance("cancellation")
    return out


# --- drift time constants (Sec. 4.5.2) ------------------------------------------------------------


@check("drift_time_constants")
def drift_time_constants(ev):
    paper, avg = PAPER["drift_averages"], ev.drift_avg
    ok = all(abs(abs(avg[k]) - float(paper[k])) <= printed_tolerance(paper[k]) for k in FIBER)
    return _exact(
        ", ".join(f"{k}: {v}" for k, v in paper.items()),
        ", ".join(f"{k}: {abs(v):.3f}" for k, v in avg.items()),
        ok,
        "pads d1 = d2 = d; magnitudes of the diagonal drift terms, periodic trapezoid rule.",
        (_LABELS,),
    )


def _drift_average(ev, k: str) -> Outcome:
    return _printed(PAPER["drift_averages"][k], abs(ev.drift_avg[k]), "magnitude, the paper's label.", (_LABELS,))


@check("drift_average_x")
def drift_average_x(ev):
    return _drift_average(ev, "x")


@check("drift_average_y")
def drift_average_y(ev):
    return _drift_average(ev, "y")


@check("drift_average_theta")
def drift_average_theta(ev):
    return _drift_average(ev, "theta")


@check("locked_duration")
def locked_duration(ev):
    from paperrepro.setup import x_gait_from, y_gait_from

    lr = pd.concat(
        [
            locked_rest_ratios(ev.sims["y_gait"], locked_sections(y_gait_from(ev.cfg))).assign(gait="y"),
            locked_rest_ratios(ev.sims["x_gait"], locked_sections(x_gait_from(ev.cfg))).assign(gait="x"),
        ]
    )
    worst, tol = float(lr.ratio.max()), rule_tolerance("rest")
    return Outcome(
        f"at rest after {PAPER['locked_duration']} s",
        worst,
        worst <= tol,
        tol,
        f"worst end/start speed ratio over {len(lr)} locked sections ({ev.locked:g} s; y-gait worst "
        f"{lr[lr.gait == 'y'].ratio.max():.2e}, x-gait worst {lr[lr.gait == 'x'].ratio.max():.2e}).",
        (_LOCK,),
    )


# --- x-gait (Secs. 4.5.3-4.5.4) ----------------------------------------------------------------------


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges ``[i, j)`` of the runs of True in ``mask``."""
    edges = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    return list(zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]))


@check("x_gait_structure")
def x_gait_structure(ev):
    x = ev.sims["x_gait"]
    moving = np.abs(x.dphi.to_numpy()) > 1e-6
    active, locked = _runs(moving), [r for r in _runs(~moving) if r[0] > 0]
    held = [float(x.phi.iloc[(i + j) // 2]) for i, j in locked]
    nonzero = [abs(v) for v in held if abs(v) > 1e-6]
    ok = len(active) == 8 and len(locked) == 8 and bool(nonzero) and np.ptp(nonzero) <= 1e-6
    return _exact(
        "8 active, 8 locked, equal |phi|",
        f"{len(active)} active, {len(locked)} locked, held phi {', '.join(f'{v:.3g}' for v in held)}",
        ok,
        "sections of the simulated x-gait (|dphi| > 1e-6 active); held phi at each locked section's midpoint.",
    )


@check("x_gait_theta_restored_60")
def x_gait_theta_restored_60(ev):
    a, b, _, _ = ev.x_segments()
    return _zero("cancellation", a["theta"] + b["theta"], _reading(ev), (_LOCK,))


@check("x_gait_translated_at_60")
def x_gait_translated_at_60(ev):
    a, b, _, _ = ev.x_segments()
    x, P = ev.sims["x_gait"], ev.cfg["x_period"]
    straight = abs(float(x.phi.iloc[int(np.argmin(np.abs(x.t - 2 * P)))]))
    tol = rule_tolerance("cancellation")
    ok = abs(a["x"] + b["x"]) > tol and abs(a["y"] + b["y"]) > tol and straight <= 1e-9
    return _exact(
        "x, y != 0, phi = 0",
        f"x {a['x'] + b['x']:.4f}, y {a['y'] + b['y']:.4f}, phi {straight:.1e}",
        ok,
        "net motion over [0, 2P]; nonzero = beyond the cancellation tolerance.",
    )


@check("x_gait_identity_x")
def x_gait_identity_x(ev):
    a, b, c, d = ev.x_segments()
    return _zero("cancellation", a["x"] + b["x"] - c["x"] - d["x"], "residual of the identity", (_LOCK,))


@check("x_gait_identity_y")
def x_gait_identity_y(ev):
    a, b, c, d = ev.x_segments()
    return _zero("cancellation", a["y"] + b["y"] + c["y"] + d["y"], "residual of the identity", (_LOCK,))


@check("x_gait_identity_theta")
def x_gait_identity_theta(ev):
    _, _, c, d = ev.x_segments()
    return _zero("cancellation", c["theta"] + d["theta"], "residual of the identity", (_LOCK,))


@check("x_gait_net_x")
def x_gait_net_x(ev):
    return _printed(PAPER["x_gait_net_x"], net_motion(ev.sims["x_gait"])["x"], f"{_reading(ev)}.", (_SLOPE,))


@check("x_gait_net_y")
def x_gait_net_y(ev):
    return _zero("cancellation", net_motion(ev.sims["x_gait"])["y"], f"{_reading(ev)}.", (_LOCK,))


@check("x_gait_net_theta")
def x_gait_net_theta(ev):
    return _zero("cancellation", net_motion(ev.sims["x_gait"])["theta"], f"{_reading(ev)}.", (_LOCK,))


@check("fig11_x_cycles")
def fig11_x_cycles(ev):
    n = net_motion(ev.sims["x_gait_cycles"])
    worst = max(abs(n["y"]), abs(n["theta"]))
    out = _zero("cancellation", worst, f"max(|net y|, |net theta|) after the cycles; net x {n['x']:.4f} m", (_LOCK,))
    out.holds = out.holds and abs(n["x"]) > rule_tolerance("cancellation")
    return out


# --- roller racer (Sec. 4.6), three links (Sec. 5) -----------------------------------------------------


def _distance(df: pd.DataFrame) -> float:
    n = net_motion(df)
    return math.hypot(n["x"], n["y"])


@check("roller_y_gait_no_motion")
def roller_y_gait_no_motion(ev):
    scale = _distance(ev.sims["y_gait"])
    tol = rule_tolerance("no_motion") * scale
    dist = _distance(ev.sims["roller_y_gait"])
    return Outcome(0.0, dist, dist <= tol, tol, f"penalty model; viscous robot's distance {scale:.3f} m.")


@check("roller_x_gait_larger")
def roller_x_gait_larger(ev):
    r, v = _distance(ev.sims["roller_x_gait"]), _distance(ev.sims["x_gait"])
    return _exact("larger", f"{r:.4g} m vs {v:.4g} m", r > v, "net distance at the gait's end.")


@check("three_link_verified")
def three_link_verified(ev):
    t = ev.tables["three_link_summary"]
    holds = t.holds.astype(str).eq("True")
    bad = "; ".join(t.quantity[~holds]) or "none"
    return _exact("verified", f"{int(holds.sum())} of {len(t)} checks hold", bool(holds.all()), f"failing: {bad}.")


def _engine(ev) -> dict:
    """The engine claims of :func:`paperrepro.studies.engine_check.engine_claims`, by id."""
    from paperrepro.studies.engine_check import engine_claims

    rows = engine_claims(ev.tables["engine_check"], tolerance=rule_tolerance("engine"))
    return {r["claim_id"]: r for r in rows}


def _engine_agrees(ev, gait: str) -> Outcome:
    r = _engine(ev)[f"engine_agrees_{gait}"]
    return Outcome(0.0, r["value"], r["status"] == "reproduced", r["tolerance"], r["description"] + " (m, rad).")


@check("engine_agrees_y_gait")
def engine_agrees_y_gait(ev):
    return _engine_agrees(ev, "y_gait")


@check("engine_agrees_x_gait")
def engine_agrees_x_gait(ev):
    return _engine_agrees(ev, "x_gait")


@check("engine_converges")
def engine_converges(ev):
    r = _engine(ev)["engine_converges"]
    return _exact(
        "shrinks with the step",
        f"smallest observed order {r['value']:.2f}",
        r["status"] == "reproduced",
        r["description"] + ".",
    )


@check("webots_identical_motion")
def webots_identical_motion(ev):
    by = _engine(ev)
    agree = [by[f"engine_agrees_{g}"] for g in ("y_gait", "x_gait")]
    worst = max(r["value"] for r in agree)
    return Outcome(
        "identical motion",
        worst,
        all(r["status"] == "reproduced" for r in agree),
        rule_tolerance("engine"),
        "max |MuJoCo - ours| of the final x, y, theta over both gaits (m, rad); MuJoCo in place of WEBOTS "
        "(not on the package index), with the paper's viscous pad forces.",
    )


@check("roller_exact_y_gait_no_motion")
def roller_exact_y_gait_no_motion(ev):
    return _zero("integrator", _distance(ev.sims["roller_exact_y_gait"]), "exact no-slip model, net distance (m).")


@check("roller_penalty_is_roller_racer_x")
def roller_penalty_is_roller_racer_x(ev):
    ex, pe = ev.sims["roller_exact_x_gait"], ev.sims["roller_x_gait"]
    gap = math.hypot(ex.x.iloc[-1] - pe.x.iloc[-1], ex.y.iloc[-1] - pe.y.iloc[-1])
    return _zero("model_gap", gap, "end-position gap, penalty vs exact model (m).", (_ROLLER,))


@check("roller_x_gait_at_rest")
def roller_x_gait_at_rest(ev):
    ex = ev.sims["roller_exact_x_gait"]
    speed = float(np.hypot(ex.dx.iloc[-1], ex.dy.iloc[-1]))
    return _zero("integrator", speed, "exact model end speed (m/s).", (_ROLLER,))


# --- which expression the paper's numbers follow (findings) --------------------------------------------


def _follows(paper: str, printed: float, derived: float, unit: str) -> Outcome:
    tol = printed_tolerance(paper)
    p_ok, d_ok = abs(printed - float(paper)) <= tol, abs(derived - float(paper)) <= tol
    which = {(True, False): "the printed", (False, True): "the derived", (True, True): "both"}.get((p_ok, d_ok))
    if which is None:
        near = "printed" if abs(printed - float(paper)) < abs(derived - float(paper)) else "derived"
        which = f"neither at the printed precision (the {near} one is closer)"
    return Outcome(
        float(paper),
        float(printed),
        p_ok,
        tol,
        f"printed expression gives {printed:.4g} {unit}, derived {derived:.4g} {unit}: the paper's number follows "
        f"{which} expression (reproduced = the printed expression gives it).",
    )


@check("printed_y_gait_time_constant")
def printed_y_gait_time_constant(ev):
    return _follows(PAPER["y_gait_tau_max"], _tau_max(ev, "printed"), _tau_max(ev, "derived"), "s")


@check("printed_fig4_example")
def printed_fig4_example(ev):
    ex = PAPER["fig4_example"]
    derived, printed = (_fig4_boundary(ev, ex["dL"], ex["ratio"], k) for k in (0, 1))
    return _exact(
        "phi_allowable < pi/2 exists",
        f"printed: {printed:.4f} rad; derived: " + ("none" if math.isnan(derived) else f"{derived:.4f} rad"),
        not math.isnan(printed),
        "the example's boundary exists with the printed Gamma_p (acos(sqrt(2/3)) = 0.6155 rad) and not with the "
        "derived one: the example follows the printed (misprinted) Gamma_p, or the derived one with d -> -d "
        f"({_fig4_boundary(ev, -ex['dL'], ex['ratio'], 0):.4f} rad).",
    )


@check("printed_y_gait_net_y")
def printed_y_gait_net_y(ev):
    from paperrepro.setup import y_gait_from

    g = y_gait_from(ev.cfg)
    printed, derived = (abs(y_equation_net(g, *ev.gammas[k])) for k in ("printed", "derived"))
    return _follows(PAPER["y_gait_net_y"], printed, derived, "m")


@check("printed_drift_averages")
def printed_drift_averages_row(ev):
    paper, pr = PAPER["drift_averages"], printed_drift_averages(ev.cfg)
    direct = all(abs(abs(pr[k]) - float(paper[k])) <= printed_tolerance(paper[k]) for k in FIBER)
    return _exact(
        ", ".join(f"{k}: {v}" for k, v in paper.items()),
        "printed A_D: " + ", ".join(f"{k}: {abs(v):.3f}" for k, v in pr.items()),
        direct,
        "derived: " + ", ".join(f"{k}: {abs(v):.3f}" for k, v in ev.drift_avg.items()) + ". The paper's set of values "
        "is the derived one with x and theta labels swapped, not the printed A_D's.",
    )


@check("printed_drift_higher_second")
def printed_drift_higher_second(ev):
    a, b = _drift_halves(ev, "printed")
    return _exact(
        "higher in the 2nd",
        f"printed Gamma_d: {a:.3f} (1st), {b:.3f} (2nd) 1/s",
        b > a,
        "the statement follows the derived Gamma_d.",
    )


# --- assembling the table ---------------------------------------------------------------------------------


def _row(spec, out: Outcome) -> dict:
    pv, rv = out.paper_value, out.reproduced_value
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (pv, rv))
    abs_err = abs(rv - pv) if numeric else np.nan
    return {
        "claim_id": spec.claim_id,
        "section": spec.section,
        "description": spec.description,
        "paper_value": pv,
        "reproduced_value": rv,
        "abs_error": abs_err,
        "rel_error": abs_err / abs(pv) if numeric and pv != 0 else np.nan,
        "tolerance": f"{out.tolerance:g} ({spec.rule})" if isinstance(out.tolerance, float) else out.tolerance,
        "status": "reproduced" if out.holds else "not_reproduced",
        "interpretation": out.interpretation,
        "kind": spec.kind,
        "measure": spec.measure,
        "cause": "",
    }


def claims_table(ev: Evidence, differing: dict | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Every catalogued claim whose inputs are present, with causes assigned.

    Returns
    -------
    claims, causes : pandas.DataFrame
        Columns :data:`CLAIM_COLUMNS` and :data:`CAUSE_COLUMNS`.
    """
    rows, candidates = [], {}
    for spec in CLAIMS:
        if not all(ev.has(r) for r in spec.reads):
            continue
        out = CHECKS[spec.claim_id](ev)
        rows.append(_row(spec, out))
        candidates[spec.claim_id] = out.causes
    claims = pd.DataFrame(rows, columns=CLAIM_COLUMNS)
    found = {c["cause_id"]: c for c in (detect(ev) for detect in CAUSE_DETECTORS) if c}
    explained: dict[str, list[str]] = {k: [] for k in found}
    for i, r in claims.iterrows():
        hit = next((c for c in candidates[r.claim_id] if c in found), "") if r.status == "not_reproduced" else ""
        claims.at[i, "cause"] = hit
        if hit:
            explained[hit].append(r.claim_id)
    causes = pd.DataFrame(
        [found[k] | {"claims": "; ".join(v)} for k, v in explained.items() if v], columns=CAUSE_COLUMNS
    )
    return _mark_parameter_dependence(claims, differing or {}), causes


def _mark_parameter_dependence(df: pd.DataFrame, differing: dict) -> pd.DataFrame:
    """Claims whose paper value assumes parameters this run changed become ``qualitative`` (not judged)."""
    from paperrepro.catalogue.claims import spec

    df = df.copy()
    for i, cid in enumerate(df.claim_id):
        keys = [k for k in spec(cid).depends if k in differing]
        if not keys or df.at[i, "status"] == "qualitative":
            continue
        changed = ", ".join(f"{k} = {differing[k][0]} (paper {differing[k][1]})" for k in keys)
        df.at[i, "interpretation"] = (
            f"paper value assumes the paper's parameters; this run changes {changed}, so it is shown for comparison, "
            f"not judged (status without the change: {df.at[i, 'status']}). " + df.at[i, "interpretation"]
        )
        df.at[i, "status"], df.at[i, "cause"] = "qualitative", ""
    return df


# --- causes, found from the evidence ----------------------------------------------------------------------


def _cause(cause_id: str, description: str, evidence: str) -> dict:
    return {"cause_id": cause_id, "description": description, "evidence": evidence}


def _labels_swapped(ev: Evidence) -> dict | None:
    """The drift averages match the paper's only as a set: the printed labels are permuted."""
    paper, avg = PAPER["drift_averages"], ev.drift_avg
    tol = max(printed_tolerance(v) for v in paper.values())
    ours, theirs = sorted(abs(v) for v in avg.values()), sorted(float(v) for v in paper.values())
    same_set = all(abs(a - b) <= tol for a, b in zip(ours, theirs))
    direct = all(abs(abs(avg[k]) - float(paper[k])) <= tol for k in FIBER)
    if not same_set or direct:
        return None
    big = max(avg, key=lambda k: abs(avg[k]))
    return _cause(
        _LABELS,
        f"the printed drift averages are ours with the labels permuted: {abs(avg[big]):.3f} is the {big} average, "
        f"0.75 the others (paper: x 3.91, y = theta 0.75)",
        "analyse/sensitivity.csv rows factor='none (robot only)', quantity=drift_average_*; claims.csv "
        "drift_average_* (sorted values agree)",
    )


def _locking_too_short(ev: Evidence) -> dict | None:
    """The x-gait's residuals decay with the locked duration and vanish in the long-rest limit."""
    from paperrepro.studies.sensitivity import residual_decay_rate

    sens = ev.tables.get("sensitivity")
    if sens is None:
        return None
    tol = rule_tolerance("cancellation")
    d = sens[(sens.factor == "locked_duration") & sens.quantity.isin(["x_gait_net_y", "x_gait_net_theta"])]
    d = d.assign(value=d.value.astype(float))
    longest = d[d.value == d.value.max()]
    base = d[np.isclose(d.value, ev.locked)]
    if longest.empty or not (longest.result.abs() <= tol).all() or (base.result.abs() <= tol).all():
        return None
    rate = residual_decay_rate(sens, "x_gait_net_y")
    need = ev.locked + math.log(float(base.result.abs().max()) / tol) / rate if rate > 0 and len(base) else math.nan
    return _cause(
        _LOCK,
        f"{ev.locked:g} s of locking is too short for the x-gait: its y, theta residuals decay as exp(-{rate:.3f} t) "
        f"with the locked duration (time constant {1 / rate:.2f} s), fall below 5e-4 only after ~{need:.0f} s and are "
        f"{float(longest.result.abs().max()):.1e} at {longest.value.iloc[0]:g} s: the paper's cancellation argument "
        "holds in the long-rest limit",
        "analyse/sensitivity.csv rows factor=locked_duration, quantity=x_gait_net_y and x_gait_net_theta",
    )


def _printed_swap(ev: Evidence) -> dict | None:
    """The erratum shows the printed Eq. 26 with mu and nu swapped."""
    err = ev.tables.get("erratum")
    if err is None:
        return None
    rows = err[(err.location == "Eq. 26") & ~err.agrees.astype(str).eq("True") & err.note.str.contains("mu and nu")]
    if rows.empty:
        return None
    return _cause(
        _SWAP,
        "the paper's Eq. 26 is printed with mu and nu swapped (Gamma_p also with s^2 and c^2 swapped), and its "
        f"numbers follow the misprint: the printed Gamma_d gives its {PAPER['y_gait_tau_max']} s "
        f"({_tau_max(ev, 'printed'):.3f} s; derived {_tau_max(ev, 'derived'):.3f} s) and Fig. 4's phi_allowable",
        "derive/erratum.csv rows location='Eq. 26', term=" + ", ".join(rows.term) + "; claims.csv printed_* rows",
    )


def _crossings(d: pd.DataFrame, target: float) -> list[float]:
    s, v = d.value.astype(float).to_numpy(), d.result.to_numpy() - target
    return [
        float(s[i] - v[i] * (s[i + 1] - s[i]) / (v[i + 1] - v[i])) for i in range(len(s) - 1) if v[i] * v[i + 1] <= 0
    ]


def _slope_unmatched(ev: Evidence) -> dict | None:
    """No slope s of the sensitivity grid gives both printed distances."""
    sens = ev.tables.get("sensitivity")
    if sens is None:
        return None
    q = {
        k: sens[(sens.factor == "s") & (sens.quantity == k)].sort_values("value", key=lambda c: c.astype(float))
        for k in ("y_gait_net_y", "x_gait_net_x")
    }
    if any(len(v) < 2 for v in q.values()):
        return None
    sy = _crossings(q["y_gait_net_y"], float(PAPER["y_gait_net_y"]))
    sx = _crossings(q["x_gait_net_x"], float(PAPER["x_gait_net_x"]))
    grid = q["y_gait_net_y"].value.astype(float).to_numpy()

    def at(name, s):
        return float(np.interp(s, grid, q[name].result.to_numpy()))

    tol = printed_tolerance(PAPER["y_gait_net_y"])
    if any(abs(at("x_gait_net_x", s) - float(PAPER["x_gait_net_x"])) <= tol for s in sy):
        return None
    y_txt = ", ".join(f"{s:.2f}" for s in sy) or "none on the grid"
    x_txt = ", ".join(f"{s:.2f}" for s in sx) or "none on the grid"
    xy = ", ".join(f"{at('x_gait_net_x', s):.3f}" for s in sy)
    far = [s for s in grid if at("x_gait_net_x", s) <= float(PAPER["x_gait_net_x"]) + tol] + sx
    y_far = [at("y_gait_net_y", s) for s in far]
    yx = f"{min(y_far):.3f}-{max(y_far):.3f}" if y_far else "n/a"
    return _cause(
        _SLOPE,
        f"no single slope s of Eq. 17 matches both printed distances: y Delta = 0.372 needs s ~ {y_txt} 1/s "
        f"(x Delta there {xy}); x Delta reaches -0.452 from s ~ {x_txt} on, where y Delta is {yx}",
        "analyse/sensitivity.csv rows factor=s, quantity=y_gait_net_y and x_gait_net_x",
    )


def _roller_keeps_energy(ev: Evidence) -> dict | None:
    """The roller racer dissipates nothing along its wheels: no rest, end position ill-conditioned."""
    t = ev.tables.get("roller_summary")
    if t is None:
        return None
    x = t[(t.gait == "x_gait") & (t.model == "exact")]
    shift = t[(t.gait == "x_gait") & t.model.str.contains(r"s \+1%")].shift_from_baseline
    if x.empty or x.at_rest.astype(str).eq("True").all():
        return None
    return _cause(
        _ROLLER,
        f"the roller racer keeps its kinetic energy in locked sections (x-gait end speed {float(x.end_speed.iloc[0]):.3g} "
        f"m/s), so its end position is no net motion and shifts by up to {float(shift.max()):.3g} m for s + 1 %",
        "analyse/roller_summary.csv rows gait=x_gait (at_rest, shift_from_baseline)",
    )


def _printed_garbled(ev: Evidence) -> dict | None:
    """Printed expressions that no candidate correction (swaps, signs, pads) maps onto the derivation."""
    err = ev.tables.get("erratum")
    if err is None:
        return None
    rows = err[~err.agrees.astype(str).eq("True") & err.note.fillna("").str.contains("no single candidate")]
    if rows.empty:
        return None
    return _cause(
        _GARBLED,
        f"{len(rows)} printed expressions differ from the derivation in ways no single correction or pair of them "
        "(mu <-> nu, s^2 <-> c^2, sign, pads, phi -> -phi) explains: misprints beyond the mu <-> nu swap",
        "derive/erratum.csv rows " + "; ".join(f"{a} {b}" for a, b in zip(rows.location, rows.term)),
    )


def _eq17_reading(ev: Evidence) -> dict | None:
    """The reading of the garbled Eq. 17 in force is not C^2 at the interfaces, where a quintic reading is."""
    from paperrepro.setup import y_gait_from

    jump = interface_jumps(y_gait_from(ev.cfg))
    if jump <= rule_tolerance("symmetry") or interface_jumps(
        y_gait_from(ev.cfg | {"sigmoid": "quintic"})
    ) > rule_tolerance("symmetry"):
        return None
    return _cause(
        _EQ17,
        f"Eq. 17 is garbled in print; the '{ev.cfg['sigmoid']}' reading jumps by {jump:.1e} (scaled) at the "
        "active/locked interfaces, where the quintic reading is C^2",
        "config sigmoid/slope; claims.csv input_interfaces_smooth (computed from the gait)",
    )


CAUSE_DETECTORS = (
    _printed_swap,
    _printed_garbled,
    _eq17_reading,
    _locking_too_short,
    _slope_unmatched,
    _labels_swapped,
    _roller_keeps_energy,
)


# --- headline, files ------------------------------------------------------------------------------------------


def headline(claims: pd.DataFrame, causes: pd.DataFrame) -> dict:
    """Counts for the report: paper claims by measure and status, causes behind their failures, findings apart."""
    paper, found = claims[claims.kind == "paper"], claims[claims.kind == "finding"]
    by = {m: paper[paper.measure == m].status.value_counts().to_dict() for m in ("numeric", "qualitative")}
    failed = paper[paper.status == "not_reproduced"]
    ids = sorted(c for c in failed.cause.fillna("") if c)
    distinct = list(dict.fromkeys(ids))
    unexplained = int((failed.cause.fillna("") == "").sum())
    not_judged = int((paper.status == "qualitative").sum())
    desc = dict(zip(causes.cause_id, causes.description)) if len(causes) else {}
    text = (
        f"{int((paper.status == 'reproduced').sum())} of {len(paper)} paper claims reproduced "
        f"({by['numeric'].get('reproduced', 0)} of {sum(by['numeric'].values())} numeric, "
        f"{by['qualitative'].get('reproduced', 0)} of {sum(by['qualitative'].values())} qualitative); "
        f"{len(failed)} not reproduced, from {len(distinct)} causes: {', '.join(distinct) or 'none'}"
        + (f" ({unexplained} without a cause)" if unexplained else "")
        + (f"; {not_judged} shown for comparison only (parameters changed)" if not_judged else "")
        + f". Findings apart: {int((found.status == 'reproduced').sum())} of {len(found)} hold."
    )
    return {
        "paper": by,
        "paper_total": len(paper),
        "paper_not_reproduced": len(failed),
        "causes": {c: desc.get(c, "") for c in distinct},
        "unexplained": unexplained,
        "not_judged": not_judged,
        "findings": found.status.value_counts().to_dict(),
        "text": text,
    }


def headline_from_files(claims_path, causes_path) -> dict:
    """:func:`headline` from ``claims.csv`` and ``causes.csv``."""
    causes = pd.read_csv(causes_path) if causes_path else pd.DataFrame(columns=CAUSE_COLUMNS)
    return headline(pd.read_csv(claims_path, keep_default_na=False), causes)


def tolerance_rules() -> pd.DataFrame:
    """The tolerance rules, once each (for the report)."""
    return pd.DataFrame(
        [{"rule": k, "tolerance": "" if v[0] is None else v[0], "statement": v[1]} for k, v in TOLERANCE_RULES.items()]
    )


def claim_params(cfg: dict) -> dict:
    """The configuration (and how it differs from the paper's) that the claims depend on."""
    from paperrepro.config import differences

    diff = differences(cfg)
    return {"cfg": {k: v for k, v in cfg.items() if k != "run"}, "differing": {k: list(v) for k, v in diff.items()}}


def claims_from_files(paths: dict, values: dict) -> dict:
    """Rule compute_claims: ``{"claims": claims.csv, "causes": causes.csv}`` from the rule's inputs.

    ``paths``: ``derivation`` (pickle), optionally ``model`` (the generated module), the experiments of :data:`CLAIM_EXPERIMENTS` and the tables of
    :data:`paperrepro.catalogue.claims.CLAIM_TABLES` by name (any missing one drops the claims that
    read it); ``values``: :func:`claim_params` of the run.
    """
    from paperrepro.catalogue.claims import CLAIM_TABLES
    from paperrepro.model.derivation import load_derivation

    # checked reads: a truncated or edited intermediate stops here with the command that rebuilds it
    sims = {
        n: read_csv(paths[n], columns=SIMULATION_COLUMNS, finite=SIMULATION_COLUMNS)
        for n in CLAIM_EXPERIMENTS
        if n in paths
    }
    tables = {n: read_csv(paths[n]) for n in CLAIM_TABLES if n in paths}
    # the numbers (drift averages, push terms) from the generated model when given: no lambdify here
    model = None
    if "model" in paths:
        from paperrepro.model.numeric import load_model

        model = load_model(paths["model"]).model
    ev = Evidence(load_derivation(str(paths["derivation"])), dict(values["cfg"]), sims, tables, model=model)
    differing = {k: tuple(v) for k, v in dict(values.get("differing", {})).items()}
    claims, causes = claims_table(ev, differing)
    return {"claims": claims, "causes": causes}
