"""Three links (n_L = 3, inputs ``phi1, phi2``): the paper's method beyond two links.

Everything here starts from the same general derivation
(:func:`paperrepro.model.derivation.derive_upm` with ``n_links = 3``; identical links
``M, J, L, mu, nu``, general pads ``d1, d2, d3``).

Pads for a y-gait, by the reasoning of Sec. 4.4
-----------------------------------------------
With three links, ``alpha_1 - theta = -2 phi1 - phi2``, ``alpha_2 - theta =
phi1 - phi2`` and ``alpha_3 - theta = phi1 + 2 phi2`` (Eq. 1).  On the
symmetric shape ``phi1 = phi2`` the robot is an arc that is its own mirror
image under the body-frame reflection ``x -> -x`` (link 1 <-> link 3).  The
two-link y-gait (Eq. 25) chooses the pads so that the x and theta equations
lose every term that can start x or theta motion while only ``xi_y`` is
non-zero.  The same condition here -- the x and theta rows of Eq. (16) vanish
identically for ``phi1 = phi2``, ``xi_x = omega = 0`` and any ``xi_y``,
``phi``, ``phi_dot``, ``phi_ddot`` and link parameters -- is a polynomial
system in ``d1, d2, d3`` that :func:`y_gait_pad_conditions` solves with
sympy.  Its solution ``d1 = -d3, d2 = 0`` is the mirror-symmetric placement.

Proposition 1 for three links
-----------------------------
:func:`paperrepro.studies.symmetry.symmetry_table` checks Lemma 2's sign choices for
each set of reversed inputs (``phi1``, ``phi2``, both); :func:`prop1_numeric`
checks every choice on simulated pairs (input, reverse).
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import sympy as sp

from paperrepro.dynamics import gaits
from paperrepro.dynamics.simulation import Integrator, simulate
from paperrepro.model.derivation import UPMDerivation, load_derivation
from paperrepro.model.numeric import CompiledModel, compile_model, load_numeric
from paperrepro.model.tables import identical_substitution
from paperrepro.model.trig import Trig
from paperrepro.setup import integrator_from, joint_amplitude, three_link_robot, three_link_y_gait
from paperrepro.studies.symmetry import choice_label, reversal_label, reversals

__all__ = [
    "y_gait_pad_conditions",
    "three_link_y_gait",
    "three_link_robot",
    "PROP1_PADS",
    "prop1_inputs",
    "prop1_numeric",
    "joint_amplitude",
]

PROP1_PADS = {
    "general": (1.0, -0.5, 0.25),
    "d1=d2=d3": (1.0, 1.0, 1.0),
    "d1=-d3,d2=0": (-1.0, 0.0, 1.0),
}
"""Pads of the numeric Prop. 1 check, in units of the config's ``d`` (one per symbolic pad case)."""


def y_gait_pad_conditions(derivation: UPMDerivation) -> dict:
    """Solve for the pads that keep x and theta at rest on the symmetric shape ``phi1 = phi2``.

    Parameters
    ----------
    derivation : UPMDerivation
        Three-link derivation.

    Returns
    -------
    dict
        ``equations`` (the polynomial conditions on ``d1, d2, d3``),
        ``solutions`` (list of dicts from :func:`sympy.solve`), and
        ``terms`` (the grouped coefficients that must vanish, by name).

    Raises
    ------
    ValueError
        If ``derivation`` is not a three-link derivation.
    """
    if derivation.n_links != 3:
        raise ValueError(f"needs a three-link derivation, got n_links = {derivation.n_links}")
    sub = identical_substitution(derivation, "general")
    pads = [sub[s] for s in derivation.params["d"]]
    ph = sp.Symbol("phi", real=True)
    p1, p2 = derivation.phi
    dp1, dp2 = derivation.dphi
    ddp1, ddp2 = derivation.ddphi
    xi_x, xi_y, omega = derivation.xi
    dph, ddph = sp.symbols("dphi ddphi", real=True)
    shape = {p1: ph, p2: ph, dp1: dph, dp2: dph, ddp1: ddph, ddp2: ddph, xi_x: 0, omega: 0}
    link_syms = sorted({v for k, v in sub.items() if k not in derivation.params["d"]}, key=str)
    equations, terms = [], {}
    for row, eq in ((0, "x"), (2, "theta")):
        # every key is a symbol: xreplace gives what subs(sub).subs(shape, simultaneous=True) gives, ~30x faster
        expr = derivation.accel[row].xreplace(sub).xreplace(shape)
        # Group by the independent velocity monomials xi_y, dphi, ddphi, dphi^2.
        for name, var in (("xi_y", xi_y), ("dphi", dph), ("ddphi", ddph), ("dphi^2", dph**2)):
            coef = _coefficient(expr, var, (xi_y, dph, ddph))
            terms[f"{eq}:{name}"] = coef
            num = sp.fraction(sp.together(coef))[0]
            trig = Trig.from_expr(num, [ph])
            for c, s in trig.terms.values():
                for part in (c, s):
                    if part != 0:
                        equations.extend(sp.Poly(part, *link_syms).coeffs())
    equations = sorted({sp.factor(e) for e in equations if e != 0}, key=str)
    solutions = sp.solve(equations, pads, dict=True)
    return {"equations": equations, "solutions": solutions, "terms": terms, "pads": pads}


def _coefficient(expr: sp.Expr, var: sp.Expr, allvars) -> sp.Expr:
    """Coefficient of monomial ``var`` in ``expr``, which is a polynomial of degree <= 2 in ``allvars``."""
    zero = {v: sp.Integer(0) for v in allvars}  # symbols only: xreplace gives what subs gives, without its matching
    if var.is_Pow:
        base = var.base
        return sp.diff(expr, base, 2).xreplace(zero) / 2
    others = {v: sp.Integer(0) for v in allvars if v != var}
    return sp.diff(expr.xreplace(others), var).xreplace(zero)


def prop1_inputs(p: dict) -> list[gaits.Gait]:
    """The two inputs of the three-link Prop. 1 check: Fig. 3's step on ``phi1``, a later step on ``phi2``.

    ``phi1 = f_{0.5, 5.5, 0, B3, s}``, ``phi2 = f_{2, 7, 0, -B3/2, s}`` with
    ``B3 = joint_amplitude(fig3_B)``, over ``fig3_duration``.  Different
    timings and signs, so no reversal maps one input onto the other.
    """
    B3 = joint_amplitude(p["fig3_B"])
    dur = p["fig3_duration"]
    g1 = gaits.Gait(
        (gaits.sigmoid_step(p["fig3_a"], p["fig3_b"], 0.0, B3, p["slope"], p["sigmoid"]),), dur, "prop1_phi1"
    )
    g2 = gaits.Gait(
        (gaits.sigmoid_step(p["fig3_a"] + 1.5, p["fig3_b"] + 1.5, 0.0, -B3 / 2, p["slope"], p["sigmoid"]),),
        dur,
        "prop1_phi2",
    )
    return [g1, g2]


def prop1_numeric(model: CompiledModel, p: dict, integrator: Integrator) -> pd.DataFrame:
    """Every sign choice of Lemma 2 tested on simulated pairs (input, reverse), three links.

    For each pad case of :data:`PROP1_PADS` and each set of reversed inputs,
    the robot is simulated with the inputs of :func:`prop1_inputs` and with
    those inputs reversed (Definition 4).  A choice ``(s_x, s_y, s_theta)``
    is numerically valid when ``max_t |q(r_bar) - s_q q(r)|`` is below
    ``1e-6`` times ``max_t |q(r)|`` for ``q = x, y, theta``.

    Returns
    -------
    pandas.DataFrame
        Columns ``pads, reversed, choice, residual_x, residual_y,
        residual_theta, scale, numeric_valid``.
    """
    inputs = prop1_inputs(p)
    rows = []
    for pads, unit in PROP1_PADS.items():
        robot = three_link_robot(p, unit)
        fwd = simulate(model, inputs, robot, name=f"prop1_three_link_{pads}", dt=p["dt"], integrator=integrator)
        scale = max(float(np.max(np.abs(fwd[q]))) for q in ("x", "y", "theta"))
        for rev in reversals(model.m):
            rin = [gaits.reverse(g) if str(j + 1) in rev else g for j, g in enumerate(inputs)]
            bwd = simulate(
                model,
                rin,
                robot,
                name=f"prop1_three_link_{pads}_{reversal_label(rev)}",
                dt=p["dt"],
                integrator=integrator,
            )
            for choice in itertools.product((1, -1), repeat=3):
                res = {q: float(np.max(np.abs(bwd[q] - c * fwd[q]))) for q, c in zip(("x", "y", "theta"), choice)}
                rows.append(
                    {
                        "pads": pads,
                        "reversed": reversal_label(rev),
                        "choice": choice_label(choice),
                        "residual_x": res["x"],
                        "residual_y": res["y"],
                        "residual_theta": res["theta"],
                        "scale": scale,
                        "numeric_valid": bool(max(res.values()) <= 1e-6 * scale),
                    }
                )
    return pd.DataFrame(rows)


def symmetry_check(sym: pd.DataFrame, numeric: pd.DataFrame) -> pd.DataFrame:
    """Symbolic validity (Lemma 2, per choice) beside the numeric residuals, three links.

    Parameters
    ----------
    sym : pandas.DataFrame
        :func:`paperrepro.studies.symmetry.symmetry_table` of the three-link derivation.
    numeric : pandas.DataFrame
        :func:`prop1_numeric`.

    Returns
    -------
    pandas.DataFrame
        One row per pad case, reversed inputs and choice: ``symbolic_valid``,
        ``numeric_valid``, ``agree`` and the residuals.
    """
    s = sym[sym.kind == "symbolic"].groupby(["pads", "reversed", "choice"], sort=False).choice_valid.first()
    s = s.astype(str).eq("True").rename("symbolic_valid").reset_index()
    out = s.merge(numeric, on=["pads", "reversed", "choice"], how="outer", validate="one_to_one")
    out["agree"] = out.symbolic_valid == out.numeric_valid
    cols = [
        "pads",
        "reversed",
        "choice",
        "symbolic_valid",
        "numeric_valid",
        "agree",
        "residual_x",
        "residual_y",
        "residual_theta",
        "scale",
    ]
    return out[cols]


def pad_table(derivation: UPMDerivation) -> pd.DataFrame:
    """``three_link_pads.csv``: the conditions of :func:`y_gait_pad_conditions` and their solutions."""
    res = y_gait_pad_conditions(derivation)
    rows = [{"kind": "condition", "expression": f"{e} = 0"} for e in res["equations"]]
    rows += [
        {"kind": "solution", "expression": ", ".join(f"{k} = {v}" for k, v in sol.items())} for sol in res["solutions"]
    ]
    return pd.DataFrame(rows, columns=["kind", "expression"])


def summary(sim: pd.DataFrame, check: pd.DataFrame, pads: pd.DataFrame) -> pd.DataFrame:
    """``three_link_summary.csv``: the three-link findings, each a number with the expectation it tests.

    Columns ``quantity, value, expected, holds, note``.
    """
    last = sim.iloc[-1]
    xt = max(float(np.max(np.abs(sim.x))), float(np.max(np.abs(sim.theta))))
    balance = abs(last.work - last.dissipated - last.kinetic) / max(abs(last.work), 1e-300)
    both = check[check.reversed == "phi1+phi2"]
    single = check[check.reversed != "phi1+phi2"]
    valid_both = sorted(both[both.symbolic_valid].choice.unique())
    n_single = int(single.symbolic_valid.sum())
    sols = pads[pads.kind == "solution"].expression.tolist()
    rows = [
        (
            "pads for a y-gait (x, theta rows vanish on phi1 = phi2)",
            "; ".join(sols),
            "d1 = -d3, d2 = 0",
            sols == ["d1 = -d3, d2 = 0"],
            "sympy solve of the conditions in three_link_pads.csv",
        ),
        (
            "valid sign choices, both inputs reversed",
            "; ".join(valid_both),
            "(+1, -1, -1)",
            valid_both == ["(+1, -1, -1)"],
            "every pad case; the mirror image of the robot, as for two links",
        ),
        (
            "valid sign choices, one input reversed (count over pad cases)",
            n_single,
            0,
            n_single == 0,
            "reversing phi1 or phi2 alone is not a symmetry of the robot",
        ),
        (
            "symbolic and numeric validity agree (rows)",
            f"{int(check.agree.sum())} of {len(check)}",
            "all",
            bool(check.agree.all()),
            "numeric: residual <= 1e-6 of the motion scale",
        ),
        (
            "three_link_y_gait net y (m)",
            float(last.y - sim.y.iloc[0]),
            "non-zero",
            abs(last.y) > 1e-3,
            "phi1 = phi2 = Eq. 27 with amplitude 2B/3 (each joint bends as in the two-link y-gait)",
        ),
        ("three_link_y_gait max |x|, |theta| (m, rad)", xt, "0", xt <= 1e-9, "tolerance 1e-9: integrator error"),
        (
            "three_link_y_gait energy balance |W - E_d - T| / W",
            balance,
            "0",
            balance <= 1e-6,
            "actuator work = dissipated energy + kinetic energy",
        ),
    ]
    return pd.DataFrame(rows, columns=["quantity", "value", "expected", "holds", "note"])


def study_from_files(derivation_path, symmetry_path, sim_path, p: dict, model_path=None) -> dict[str, pd.DataFrame]:
    """Rule study_three_link: symmetry check, pad conditions and summary from rule inputs.

    Parameters
    ----------
    derivation_path, symmetry_path, sim_path : path-like
        ``upm_n3.pkl`` (the pad conditions are solved on it), ``symmetry_table_n3.csv``
        and the ``three_link_y_gait`` simulation.
    p : dict
        The rule's configuration values.
    model_path : path-like, optional
        The generated three-link model (``upm_n3_model.py``, the one the ``three_link_y_gait``
        experiment runs on): the Prop. 1 pairs are simulated on it instead of on the
        derivation compiled here with sympy (about 1 s of lambdify; the same equations, so
        the residuals agree to rounding and the integrator's tolerance).
    """
    derivation = load_derivation(str(derivation_path))
    model = compile_model(derivation if model_path is None else load_numeric(model_path))
    check = symmetry_check(pd.read_csv(symmetry_path), prop1_numeric(model, p, integrator_from(p)))
    pads = pad_table(derivation)
    return {"symmetry": check, "pads": pads, "summary": summary(pd.read_csv(sim_path), check, pads)}
