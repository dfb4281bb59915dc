"""Checks of Sec. 4.3 and the pad conditions (Secs. 4.4.1, 4.5, 4.5.1): Proposition 1, Table 1, Eqs. 25 and 29."""

from __future__ import annotations

import numpy as np

from paperrepro.catalogue.claim_rules import TABLE1_TERMS
from paperrepro.catalogue.claims import check
from paperrepro.model.robot import Robot
from paperrepro.setup import x_gait_robot, y_gait_robot
from paperrepro.studies.quantities import pad_solutions
from paperrepro.studies.symmetry import choice_label, valid_choices

from .evidence import Evidence, Outcome
from .judging import exact, zero

__all__: list[str] = []


def _prop1(ev: Evidence, key: str, var: str) -> Outcome:
    sym = ev.tables["symmetry"]
    num = sym[sym.kind == "numeric"]
    res = dict(zip(num.quantity, num.residual))
    return zero(
        "symmetry", res[key], f"max residual over the Fig. 3 run; motion scale max|{var}| = {res[f'max|{var}(r)|']:.3g}"
    )


@check
def prop1_x_even(ev):
    return _prop1(ev, "max|x(r) - x(r_bar)|", "x")


@check
def prop1_y_odd(ev):
    return _prop1(ev, "max|y(r) + y(r_bar)|", "y")


@check
def prop1_theta_odd(ev):
    return _prop1(ev, "max|theta(r) + theta(r_bar)|", "theta")


@check
def table1_unique_choice(ev):
    sym = ev.tables["symmetry"]
    valid, paper = valid_choices(sym, "general"), choice_label(ev.paper["table1_unique_choice"])
    others = {p: ", ".join(valid_choices(sym, p)) for p in ("d1=-d2", "d1=d2")}
    return exact(
        paper,
        "; ".join(valid),
        valid == [paper],
        "parity of every drift, push and cross coefficient, general pads. Valid for d1 = -d2: "
        f"{others['d1=-d2']}; for d1 = d2: {others['d1=d2']} (x, theta vanish for d1 = -d2, their sign is free).",
    )


def _solutions_text(sols: list) -> str:
    return "; ".join(", ".join(f"{k} = {v}" for k, v in s.items()) for s in sols) or "no solution"


@check
def pads_y_gait(ev):
    sols = pad_solutions(ev.der, [("x", "push_dphi1"), ("theta", "drift_y"), ("theta", "push_dphi1")])
    ok = any(s and all(str(k) == "d1" and str(v) == "-d2" for k, v in s.items()) for s in sols)
    return exact(
        "d1 = -d2",
        _solutions_text(sols),
        ok,
        "derived x push = theta drift_y = theta push = 0 identically in phi, solved for (d1, d2). The theta cross "
        "term does not vanish, as the paper notes; it is harmless from rest.",
    )


@check
def pads_x_gait(ev):
    p, box = ev.cfg, np.linspace(-ev.cfg["pad"], ev.cfg["pad"], 21)
    best = max(
        ((abs(ev.model.push([0.5], _robot(p, d1, d2).values())[0, 0]), d1, d2) for d1 in box for d2 in box),
        key=lambda r: r[0],
    )
    return exact(
        "d1 = d2",
        f"argmax at d1 = {best[1]:g}, d2 = {best[2]:g}",
        bool(np.isclose(best[1], best[2])),
        "|x push| over the box |d_i| <= d at phi = 0.5 rad; derived x push is nu (d1 + d2) sin(phi) / 2M (the paper "
        "prints mu).",
    )


def _robot(p: dict, d1: float, d2: float):
    return Robot.two_link(M=p["mass"], J=p["inertia"], L=p["half_length"], mu=p["mu"], nu=p["nu"], d1=d1, d2=d2)


@check
def x_conditions_unsatisfiable(ev):
    sols = pad_solutions(ev.der, [("y", "drift_x"), ("y", "push_dphi1"), ("theta", "drift_x"), ("theta", "push_dphi1")])
    return exact(
        "no solution",
        _solutions_text(sols),
        not sols,
        "y drift_x, y push, theta drift_x, theta push = 0 identically in phi (the theta cross term, never zero, "
        "left out as in Sec. 4.4.1): the cos(3 phi) parts are L (nu - mu), independent of the pads.",
    )


def _table1(ev, eq: str) -> Outcome:
    sym = ev.tables["symmetry"]
    label = choice_label(ev.paper["table1_unique_choice"])
    rows = sym[(sym.kind == "symbolic") & (sym.pads == "general") & (sym.choice == label) & (sym.equation == eq)]
    rows = rows[rows.n_links.astype(int) == 2].set_index("term")
    printed = ev.paper[f"table1_{eq}_entries"]
    parts, bad, free = [], [], []
    for k, term in enumerate(TABLE1_TERMS):
        coef = int(rows.at[term, "coefficient_parity"])
        ours = {
            "coefficient": coef,
            "variable": int(rows.at[term, "variable_sign"]),
            "product": int(rows.at[term, "product"]),
        }
        for what in ("coefficient", "variable", "product"):
            p = printed[what][k]
            ok = ours[what] == p or (coef == 0 and what != "variable")
            if coef == 0 and what != "variable" and ours[what] != p:
                free.append(f"{term} {what}")
            if not ok:
                bad.append(f"{term} {what}: printed {p:+d}, ours {ours[what]:+d}")
        parts.append(f"{term} {printed['coefficient'][k]:+d}/{coef:+d}")
    lhs = int(rows.lhs_sign.iloc[0])
    if lhs != printed["lhs"]:
        bad.append(f"left-hand side: printed {printed['lhs']:+d}, ours {lhs:+d}")
    n = 3 * len(TABLE1_TERMS) + 1
    return exact(
        f"{n} entries as printed",
        f"{n - len(bad)} of {n} agree",
        not bad,
        f"analyse/symmetry.csv, choice {label}, general pads; coefficient ratio printed/ours: {', '.join(parts)}. "
        + (f"Differing: {'; '.join(bad)}. " if bad else "")
        + (
            f"Printed for a coefficient that vanishes identically (even and odd, so any ratio agrees; the paper "
            f"ignores zeros): {', '.join(free)}."
            if free
            else ""
        ),
    )


@check
def table1_x_entries(ev):
    return _table1(ev, "x")


@check
def table1_y_entries(ev):
    return _table1(ev, "y")


@check
def table1_theta_entries(ev):
    return _table1(ev, "theta")


def joint_distances(d1: float, d2: float, half_length: float) -> tuple[float, float]:
    """Distances (m) of pads ``d1``, ``d2`` from the interlink joint: pad ``i`` sits at ``p_i + d_i e_i`` and the
    joint at ``p_1 + L e_1 = p_2 - L e_2`` (:mod:`paperrepro.model.derivation`), so they are ``|d1 - L|, |d2 + L|``."""
    return abs(d1 - half_length), abs(d2 + half_length)


@check
def pads_equal_distance(ev):
    L = ev.cfg["half_length"]
    (d1, d2), (e1, e2) = (tuple(r.d) for r in (y_gait_robot(ev.cfg), x_gait_robot(ev.cfg)))
    a, b = joint_distances(d1, d2, L)
    xa, xb = joint_distances(e1, e2, L)
    return exact(
        "equal distances",
        f"{a:g} m and {b:g} m",
        bool(np.isclose(a, b, rtol=1e-12, atol=0.0)),
        f"y-gait pads d1 = {d1:g}, d2 = {d2:g} m (Eq. 25) from the joint; the x-gait's d1 = d2 = {e1:g} m sit at "
        f"{xa:g} m and {xb:g} m. With this sign of d, Fig. 4's d/L = -1/3 puts the pads between the link centres "
        "and the joint.",
    )
