"""Analysis: Proposition 1 / Table 1 and the paper's claims, from pipeline outputs.

Nothing here holds a reproduced number: every value is computed from the
symbolic derivation or from simulation tables.  The paper's printed values sit
in :data:`PAPER` (one place, with where they are printed) and are only ever
compared against.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .numeric import Robot

if TYPE_CHECKING:  # sympy and the derivation are imported where used: plot jobs never load them
    import sympy as sp

    from .derivation import UPMDerivation
    from .numeric import CompiledModel

FIBER = ("x", "y", "theta")
"""Fiber coordinates (same order as :data:`paperrepro.derivation.FIBER`)."""

__all__ = [
    "PAPER",
    "parity",
    "symmetry_table",
    "prop1_residuals",
    "net_motion",
    "drift_averages",
    "locked_rest_ratios",
    "push_sign_boundary",
    "claims_table",
    "CLAIM_COLUMNS",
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
]

# The paper's printed values (DESIGN.md section 5), compared against, never used to compute.
PAPER = {
    "table1_choice": (1, -1, -1),
    "y_gait_net_y": 0.372,
    "x_gait_net_x": -0.452,
    "x_gait_net_y": 0.0,
    "x_gait_net_theta": 0.0,
    "drift_averages": {"x": 3.91, "y": 0.75, "theta": 0.75},
    "locked_duration": 10.0,
    "y_gait_tau_max": 2.0,
}

# Half a unit of the last printed digit: the tightest tolerance the print supports.
PRINT_TOL = {3: 5e-4, 2: 5e-3}


# ----------------------------------------------------------------------------------------
# Proposition 1 and Table 1
# ----------------------------------------------------------------------------------------


def _canon_zero(expr: sp.Expr) -> bool:
    import sympy as sp
    from sympy.simplify.fu import TR8

    num, _ = sp.fraction(sp.together(sp.expand(expr)))
    return sp.expand(TR8(sp.expand(num))) == 0


def parity(expr: sp.Expr, phi, all_phi=None) -> int | None:
    """Parity of a coefficient under ``phi -> -phi``.

    Parameters
    ----------
    expr : sympy.Expr
    phi : sympy.Symbol or sequence of sympy.Symbol
        The shape angle(s) reversed together.
    all_phi : sequence of sympy.Symbol, optional
        All shape angles; if given, the exact trigonometric-polynomial route
        of :func:`paperrepro.derivation.ratio_parity` is tried first.

    Returns
    -------
    int or None
        ``0`` if the coefficient vanishes identically, ``+1`` if even, ``-1``
        if odd, ``None`` if neither.
    """
    import sympy as sp

    from .derivation import ratio_parity

    phis = [phi] if isinstance(phi, sp.Symbol) else list(phi)
    if all_phi is not None:
        try:
            return ratio_parity(expr, list(all_phi), {list(all_phi).index(p) for p in phis})
        except ValueError:
            pass  # not a ratio of trigonometric polynomials: general route below
    if expr == 0 or _canon_zero(expr):
        return 0
    flipped = expr.subs({p: -p for p in phis}, simultaneous=True)
    if _canon_zero(flipped - expr):
        return 1
    if _canon_zero(flipped + expr):
        return -1
    return None


def _variable_sign(term: str, choice: tuple[int, int, int], reversed_inputs=("1",)) -> int:
    """Sign of the variable a coefficient multiplies, for input r and its reverse r_bar.

    ``xi_x, xi_y, omega`` follow the assumed ``choice``; ``dphi_j`` and
    ``ddphi_j`` change sign when input ``j`` is reversed (Definition 4) and
    keep it otherwise; products multiply.
    """
    sx, sy, st = choice
    factors = {"x": sx, "y": sy, "theta": st}

    def shape_sign(var: str) -> int:
        return -1 if var.lstrip("d").removeprefix("phi") in reversed_inputs else 1

    kind, _, rest = term.partition("_")
    if kind == "drift":
        return factors[rest]
    if kind == "push":
        return shape_sign(rest)
    if kind == "cross":
        sign = 1
        for v in rest.split("_"):
            sign *= factors["theta"] if v == "theta" else shape_sign(v)
        return sign
    raise ValueError(term)


def _label(choice) -> str:
    return "(" + ", ".join(f"{c:+d}" for c in choice) + ")"


def reversals(m: int) -> list[tuple[str, ...]]:
    """Every non-empty set of reversed inputs, as tuples of input numbers ``"1"..."m"``."""
    inputs = [str(j + 1) for j in range(m)]
    return [c for k in range(1, m + 1) for c in itertools.combinations(inputs, k)]


def reversal_label(rev: tuple[str, ...]) -> str:
    """``("1", "2")`` -> ``"phi1+phi2"``."""
    return "+".join(f"phi{j}" for j in rev)


def symmetry_table(der: UPMDerivation) -> pd.DataFrame:
    """Lemma 2's 2^3 sign choices checked symbolically against every term of Eq. (16).

    For each pad case, set of reversed inputs (two links: only ``phi1``),
    choice ``(s_x, s_y, s_theta)`` (``xi_k(r_bar) = s_k xi_k(r)``), equation
    and term: the coefficient's parity under reversing those inputs, the
    sign of the variable it multiplies, their product, and the sign the
    equation's left-hand side needs.  A term is consistent when the product
    equals the left-hand-side sign or the coefficient is identically zero;
    a choice is valid when every term of every equation is consistent.

    Returns
    -------
    pandas.DataFrame
        Columns ``kind, n_links, pads, reversed, choice, equation, term,
        coefficient_parity, variable_sign, product, lhs_sign, consistent,
        choice_valid, quantity, residual`` (``kind = "symbolic"``; numeric
        rows are added by :func:`prop1_residuals`).
    """
    from .derivation import coefficient_table, pad_cases

    rows = []
    for pads in pad_cases(der.n_links):
        coefs = coefficient_table(der, pads)
        for rev in reversals(der.m):
            flip = [der.phi[int(j) - 1] for j in rev]
            par = {(c["equation"], c["term"]): parity(c["expr"], flip, der.phi) for c in coefs}
            for choice in itertools.product((1, -1), repeat=3):
                block = []
                for k, eq in enumerate(FIBER):
                    lhs = choice[k]
                    for c in coefs:
                        if c["equation"] != eq:
                            continue
                        p = par[(eq, c["term"])]
                        v = _variable_sign(c["term"], choice, rev)
                        prod = None if p is None else p * v
                        ok = p == 0 or prod == lhs
                        block.append(
                            {
                                "kind": "symbolic",
                                "n_links": der.n_links,
                                "pads": pads,
                                "reversed": reversal_label(rev),
                                "choice": _label(choice),
                                "equation": eq,
                                "term": c["term"],
                                "coefficient_parity": "none" if p is None else p,
                                "variable_sign": v,
                                "product": "none" if prod is None else (0 if p == 0 else prod),
                                "lhs_sign": lhs,
                                "consistent": bool(ok),
                            }
                        )
                valid = all(r["consistent"] for r in block)
                for r in block:
                    r["choice_valid"] = valid
                rows.extend(block)
    df = pd.DataFrame(rows)
    df["quantity"] = ""
    df["residual"] = np.nan
    return df


def valid_choices(sym: pd.DataFrame, pads: str = "general") -> list[str]:
    """Labels of the valid sign choices for one pad case."""
    sel = sym[(sym.kind == "symbolic") & (sym.pads == pads) & (sym.choice_valid.astype(str) == "True")]
    return sorted(sel.choice.unique())


def prop1_residuals(forward: pd.DataFrame, reverse: pd.DataFrame) -> dict[str, float]:
    """Numeric residuals of Prop. 1 (Eq. 20) from a simulation pair r, r_bar.

    Returns
    -------
    dict
        ``max|x(r) - x(r_bar)|``, ``max|y(r) + y(r_bar)|``,
        ``max|theta(r) + theta(r_bar)|`` (m, m, rad) and the scale of the motion.
    """
    if not np.allclose(forward.t, reverse.t):
        raise ValueError("forward and reverse simulations must share their time grid")
    return {
        "max|x(r) - x(r_bar)|": float(np.max(np.abs(forward.x - reverse.x))),
        "max|y(r) + y(r_bar)|": float(np.max(np.abs(forward.y + reverse.y))),
        "max|theta(r) + theta(r_bar)|": float(np.max(np.abs(forward.theta + reverse.theta))),
        "max|x(r)|": float(np.max(np.abs(forward.x))),
        "max|y(r)|": float(np.max(np.abs(forward.y))),
        "max|theta(r)|": float(np.max(np.abs(forward.theta))),
    }


def symmetry_with_residuals(sym: pd.DataFrame, residuals: dict[str, float]) -> pd.DataFrame:
    """Append Prop. 1's numeric residuals to the symbolic table (``kind = "numeric"``)."""
    num = pd.DataFrame(
        [{"kind": "numeric", "pads": "d1=d2", "quantity": k, "residual": v} for k, v in residuals.items()]
    )
    return pd.concat([sym, num], ignore_index=True)[list(sym.columns)]


# ----------------------------------------------------------------------------------------
# Quantities from simulations and from the derived terms
# ----------------------------------------------------------------------------------------


def net_motion(df: pd.DataFrame, t0: float | None = None, t1: float | None = None) -> dict[str, float]:
    """Net change ``g(t1) - g(t0)`` of ``x, y, theta`` (m, m, rad); ends by default."""
    t = df.t.to_numpy()
    i0 = 0 if t0 is None else int(np.argmin(np.abs(t - t0)))
    i1 = len(t) - 1 if t1 is None else int(np.argmin(np.abs(t - t1)))
    return {k: float(df[k].iloc[i1] - df[k].iloc[i0]) for k in ("x", "y", "theta")}


def drift_averages(model: CompiledModel, robot: Robot, n: int = 4096) -> dict[str, float]:
    """Averages of the diagonal drift terms over ``|phi| <= pi`` (Sec. 4.5.2), 1/s.

    The drift terms are smooth and 2 pi-periodic in ``phi``, so the periodic
    trapezoid rule (``n`` points, endpoint excluded) is spectrally accurate.
    """
    phis = np.linspace(-np.pi, np.pi, n, endpoint=False)
    diag = np.array([np.diag(model.drift([p], robot.values())) for p in phis])
    return {k: float(v) for k, v in zip(FIBER, diag.mean(axis=0))}


def drift_along(model: CompiledModel, robot: Robot, phi: np.ndarray) -> np.ndarray:
    """Drift matrices along a shape history, shape (len(phi), 3, 3)."""
    return np.array([model.drift([p], robot.values()) for p in np.asarray(phi)])


def push_along(model: CompiledModel, robot: Robot, phi: np.ndarray) -> np.ndarray:
    """Push matrices along a shape history, shape (len(phi), 3, 2m)."""
    return np.array([model.push([p], robot.values()) for p in np.asarray(phi)])


def locked_rest_ratios(df: pd.DataFrame, locked: list[tuple[float, float]]) -> pd.DataFrame:
    """How far the robot has come to rest at the end of each locked section.

    Parameters
    ----------
    df : pandas.DataFrame
        A simulation table.
    locked : list of (start, end)
        Locked sections (s).

    Returns
    -------
    pandas.DataFrame
        ``start, end, speed_start, speed_end, ratio`` where speed is
        ``sqrt(x_dot^2 + y_dot^2 + (L theta_dot)^2)`` with L = 1 m, and ratio
        the end/start quotient (``exp(-5)`` = five time constants).
    """
    t = df.t.to_numpy()
    speed = np.sqrt(df.dx**2 + df.dy**2 + df.dtheta**2).to_numpy()
    rows = []
    for a, b in locked:
        i0, i1 = int(np.argmin(np.abs(t - a))), int(np.argmin(np.abs(t - b)))
        s0, s1 = float(speed[i0]), float(speed[i1])
        rows.append({"start": a, "end": b, "speed_start": s0, "speed_end": s1, "ratio": s1 / s0 if s0 > 0 else 0.0})
    return pd.DataFrame(rows)


def locked_sections(gait) -> list[tuple[float, float]]:
    """Locked sections of a gait: the gaps between its active intervals, up to its end."""
    active = sorted(gait.active_intervals())
    out = []
    for (_, b0), (a1, _) in zip(active, active[1:] + [(gait.duration, None)]):
        if a1 > b0:
            out.append((b0, a1))
    return out


def push_sign_boundary(gamma_p, dL: np.ndarray, ratio: np.ndarray, n_phi: int = 400) -> np.ndarray:
    """``phi_allowable``: the largest ``phi`` in ``(0, pi/2]`` before ``Gamma_p`` changes sign (Fig. 4).

    Parameters
    ----------
    gamma_p : callable
        ``gamma_p(phi, dL, ratio)`` with ``L = mu = M = 1`` (``Gamma_p``
        scaled by ``mu L / M``), vectorised.
    dL, ratio : ndarray
        Grids of ``d/L`` and ``nu/mu``.
    n_phi : int
        Resolution in ``phi`` (the boundary is located to ``pi / (2 n_phi)`` rad).

    Returns
    -------
    ndarray, shape (len(ratio), len(dL))
        ``phi_allowable`` (rad); ``pi/2`` where the sign does not change.
    """
    phis = np.linspace(1e-6, np.pi / 2, n_phi)
    P, D = np.meshgrid(phis, np.asarray(dL, dtype=float), indexing="ij")
    out = np.empty((len(ratio), len(dL)))
    for k, r in enumerate(np.asarray(ratio, dtype=float)):  # one nu/mu row at a time keeps memory small
        vals = np.broadcast_to(gamma_p(P, D, r), P.shape)
        changed = np.sign(vals) != np.sign(vals[0])
        first = np.where(changed.any(axis=0), changed.argmax(axis=0), n_phi - 1)
        out[k] = phis[first]
    return out


def gamma_p_functions(der: UPMDerivation):
    """Vectorised ``Gamma_p(phi, d/L, nu/mu)`` for the derived and the printed Eq. 26."""
    import sympy as sp

    from .derivation import L, M, coefficient_table, d, mu, nu
    from .erratum import PRINTED
    from .erratum import phi as phi_p

    derived = next(r["expr"] for r in coefficient_table(der, "d1=-d2") if r["equation"] == "y" and r["term"] == "push_dphi1")
    derived = derived.subs(der.phi[0], phi_p)
    printed = next(p.printed for p in PRINTED if p.term == "Gamma_p")
    x, r = sp.symbols("dL ratio")
    out = []
    for e in (derived, printed):
        e = e.subs({L: 1, M: 1, mu: 1}).subs({d: x, nu: r})
        out.append(sp.lambdify((phi_p, x, r), e, "numpy"))
    return tuple(out)


# ----------------------------------------------------------------------------------------
# Claims
# ----------------------------------------------------------------------------------------


@dataclass
class Claim:
    claim_id: str
    section: str
    description: str
    paper_value: object
    reproduced_value: object
    tolerance: float | str
    status: str
    interpretation: str

    def row(self) -> dict:
        pv, rv = self.paper_value, self.reproduced_value
        numeric = isinstance(pv, (int, float)) and isinstance(rv, (int, float)) and not isinstance(pv, bool)
        abs_err = abs(rv - pv) if numeric else np.nan
        rel_err = abs_err / abs(pv) if numeric and pv != 0 else np.nan
        return {
            "claim_id": self.claim_id,
            "section": self.section,
            "description": self.description,
            "paper_value": pv,
            "reproduced_value": rv,
            "abs_error": abs_err,
            "rel_error": rel_err,
            "tolerance": self.tolerance,
            "status": self.status,
            "interpretation": self.interpretation,
        }


def _numeric(cid, section, desc, paper, value, tol, interp, compare_abs=False) -> Claim:
    got = abs(value) if compare_abs else value
    ok = abs(got - paper) <= tol
    return Claim(cid, section, desc, paper, float(got), tol, "reproduced" if ok else "not_reproduced", interp)


def claims_table(inputs: dict) -> pd.DataFrame:
    """Every claim of DESIGN.md section 5 plus our own, computed from pipeline outputs.

    Parameters
    ----------
    inputs : dict
        ``der`` (UPMDerivation), ``model`` (CompiledModel), ``cfg`` (validated
        config), ``sims`` (experiment name -> DataFrame), ``symmetry``
        (symmetry table with residuals), ``paper_parameters`` (dict claim
        group -> bool, whether the run uses the paper's values for it).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`CLAIM_COLUMNS`.
    """
    import sympy as sp

    from .derivation import coefficient_table
    from .experiments import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot

    der, model, cfg, sims, sym = (inputs[k] for k in ("der", "model", "cfg", "sims", "symmetry"))
    claims: list[Claim] = []
    reading = f"Eq. 17 read as '{cfg['sigmoid']}' with s = {cfg['s']:g} 1/s"

    # --- Proposition 1 (Fig. 3) ---------------------------------------------------------
    res = dict(zip(sym.loc[sym.kind == "numeric", "quantity"], sym.loc[sym.kind == "numeric", "residual"]))
    tol_parity = 1e-9
    scale = {"x": res["max|x(r)|"], "y": res["max|y(r)|"], "theta": res["max|theta(r)|"]}
    for cid, key, var, what in [
        ("prop1_x_even", "max|x(r) - x(r_bar)|", "x", "x(r_bar) = x(r)"),
        ("prop1_y_odd", "max|y(r) + y(r_bar)|", "y", "y(r_bar) = -y(r)"),
        ("prop1_theta_odd", "max|theta(r) + theta(r_bar)|", "theta", "theta(r_bar) = -theta(r)"),
    ]:
        claims.append(
            _numeric(cid, "Prop. 1, Fig. 3", f"{what} for the Fig. 3 input and its reverse (max residual)", 0.0,
                     res[key], tol_parity,
                     f"residual over the whole run; motion scale max|{var}| = {scale[var]:.3g}. Tolerance 1e-9: "
                     "integrator error, the symmetry is exact (mirror image of the robot).")
        )

    # --- Table 1 ------------------------------------------------------------------------
    valid = valid_choices(sym, "general")
    paper_choice = _label(PAPER["table1_choice"])
    others = {p: valid_choices(sym, p) for p in ("d1=-d2", "d1=d2")}
    claims.append(
        Claim("table1_unique_choice", "Sec. 4.3, Table 1", "the only sign choice consistent with Eq. 16",
              paper_choice, "; ".join(valid), "exact", "reproduced" if valid == [paper_choice] else "not_reproduced",
              "checked symbolically for general pads (every drift, push and cross coefficient's parity). "
              f"For d1 = -d2 the valid choices are {', '.join(others['d1=-d2'])}; for d1 = d2: "
              f"{', '.join(others['d1=d2'])} (x and theta vanish identically for d1 = -d2, so their sign is free).")
    )

    # --- Pads (Eqs. 25, 29) ---------------------------------------------------------------
    gen = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der, "general")}
    sym_d1, sym_d2 = sp.symbols("d1 d2", real=True)
    conds = [gen[("x", "push_dphi1")], gen[("theta", "drift_y")], gen[("theta", "push_dphi1")]]
    sols = sp.solve([sp.numer(sp.together(c)) for c in conds], [sym_d1, sym_d2], dict=True)
    sols_txt = "; ".join(", ".join(f"{k} = {v}" for k, v in s.items()) for s in sols)
    is_sym = any(sp.simplify(s.get(sym_d1, sym_d1) + s.get(sym_d2, sym_d2)) == 0 for s in sols)
    claims.append(
        Claim("pads_y_gait", "Eq. 25", "d1 = -d2 nulls the x push, theta push and theta drift_y terms",
              "d1 = -d2", sols_txt, "exact", "reproduced" if is_sym else "not_reproduced",
              "solved x push = theta drift_y = theta push = 0 for (d1, d2) with the derived terms. The theta cross "
              "term (dphi * dtheta) does not vanish, as the paper notes; it is harmless from rest.")
    )
    p = {k: cfg[k] for k in ("M", "J", "L", "mu", "nu", "d")}
    box = np.linspace(-p["d"], p["d"], 41)
    xpush = sp.lambdify((sym_d1, sym_d2, der.phi[0]), gen[("x", "push_dphi1")].subs(
        {sp.Symbol(k, positive=True): p[k] for k in ("M", "J", "L", "mu", "nu")}), "numpy")
    D1, D2 = np.meshgrid(box, box, indexing="ij")
    mag = np.abs(xpush(D1, D2, 0.5))
    i, j = np.unravel_index(np.argmax(mag), mag.shape)
    claims.append(
        Claim("pads_x_gait", "Eq. 29", "d1 = d2 maximises the x push term over |d_i| <= d", "d1 = d2",
              f"argmax at d1 = {D1[i, j]:g}, d2 = {D2[i, j]:g}", "exact",
              "reproduced" if np.isclose(D1[i, j], D2[i, j]) else "not_reproduced",
              "derived x push is proportional to nu (d1 + d2) sin(phi) (the paper prints mu); maximised on the "
              "box |d_i| <= d at d1 = d2 = +-d, evaluated at phi = 0.5 rad.")
    )

    # --- y-gait ---------------------------------------------------------------------------
    y = sims["y_gait"]
    ny = net_motion(y)
    claims.append(
        _numeric("y_gait_net_y", "Sec. 4.4.3", "net y of the y-gait (Eq. 27), |y(30) - y(0)|",
                 PAPER["y_gait_net_y"], ny["y"], PRINT_TOL[3],
                 f"{reading}. Sign: our y is {ny['y']:+.4f}; the paper's Fig. 1 orientation (which link is link 1, "
                 "sense of phi) is not stated, so magnitudes are compared. Tolerance: half a unit of the last printed "
                 "digit. See sensitivity.csv (reading of Eq. 17, s) for how this moves.", compare_abs=True)
    )
    drift_xt = max(float(np.max(np.abs(y.x))), float(np.max(np.abs(y.theta))))
    claims.append(
        _numeric("y_gait_net_x_theta", "Sec. 4.4", "x and theta stay 0 during the y-gait (max |x|, |theta|)",
                 0.0, drift_xt, 1e-9, "pads d1 = -d, d2 = d; exact zero forcing, tolerance = integrator error.")
    )
    ha, hb = net_motion(y, 0, cfg["kappa"]), net_motion(y, cfg["kappa"], 2 * cfg["kappa"])
    claims.append(
        Claim("y_gait_first_half_larger", "Sec. 4.4.4", "|y Delta_a| > |y Delta_b| (drift higher in the 2nd half)",
              "|yDa| > |yDb|", f"|yDa| = {abs(ha['y']):.4f}, |yDb| = {abs(hb['y']):.4f}", "exact",
              "reproduced" if abs(ha["y"]) > abs(hb["y"]) else "not_reproduced",
              "halves split at t = kappa (15 s).")
    )
    ry = y_gait_robot(p)
    drift_y = drift_along(model, ry, y.phi.to_numpy())[:, 1, 1]
    gam_d = -drift_y
    tau_max = float(1.0 / gam_d.min())
    claims.append(
        Claim("y_gait_time_constant", "Sec. 4.4.3", "largest time constant 1/Gamma_d along the y-gait <= 2 s, so "
              "10 s locked sections (5 tau) suffice", PAPER["y_gait_tau_max"], tau_max, "<= 2.0",
              "reproduced" if tau_max <= PAPER["y_gait_tau_max"] else "not_reproduced",
              "paper prints 'Gamma_p <= 2.0' (read as the time-constant bound tau_d <= 2 s, since T >= 5 tau = 10 s); "
              "derived Gamma_d = (mu s^2 + nu c^2)/M.")
    )
    push_y = push_along(model, ry, y.phi.to_numpy())[:, 1, 0]
    act = np.abs(y.dphi.to_numpy()) > 1e-6
    one_sign = bool(np.all(push_y[act] < 0) or np.all(push_y[act] > 0))
    claims.append(
        Claim("y_gait_push_sign", "Sec. 4.4.3", "Gamma_p keeps one sign and Gamma_d > 0 for the whole y-gait",
              "Gamma_p < 0, Gamma_d > 0", f"Gamma_p in [{push_y[act].min():.3f}, {push_y[act].max():.3f}], "
              f"Gamma_d >= {gam_d.min():.3f}", "exact",
              "reproduced" if one_sign and gam_d.min() > 0 else "not_reproduced",
              "derived Gamma_p along the active sections (|dphi| > 1e-6). The paper says negative; the sign depends "
              "on the unstated orientation convention, the one-sign property does not.")
    )

    # --- drift time constants (Sec. 4.5.2) ---------------------------------------------------
    rx = x_gait_robot(p)
    avg = drift_averages(model, rx)
    tol_avg = PRINT_TOL[2]
    paper_avg = PAPER["drift_averages"]
    direct = all(abs(abs(avg[k]) - paper_avg[k]) <= tol_avg for k in FIBER)
    perm = sorted(abs(v) for v in avg.values())
    as_set = all(abs(a - b) <= tol_avg for a, b in zip(perm, sorted(paper_avg.values())))
    claims.append(
        Claim("drift_time_constants", "Sec. 4.5.2", "averages of the drift terms over |phi| <= pi (x, y, theta)",
              "x: 3.91, y: 0.75, theta: 0.75",
              ", ".join(f"{k}: {abs(v):.3f}" for k, v in avg.items()), tol_avg,
              "reproduced" if direct else "not_reproduced",
              "pads d1 = d2 = d; magnitudes of the diagonal drift terms, periodic trapezoid rule. "
              + ("The values match the paper's only with the labels permuted: 3.91 is the theta average and 0.75 "
                 "the x and y averages." if as_set and not direct else ""))
    )
    for k in FIBER:
        claims.append(
            _numeric(f"drift_average_{k}", "Sec. 4.5.2", f"average {k} drift term over |phi| <= pi (1/s)",
                     paper_avg[k], avg[k], tol_avg, "magnitude compared; the paper's label for this entry. "
                     "Tolerance: half a unit of the last printed digit.", compare_abs=True)
        )

    # --- locked duration ------------------------------------------------------------------------
    x = sims["x_gait"]
    lr = pd.concat(
        [locked_rest_ratios(y, locked_sections(y_gait_from(cfg))).assign(gait="y"),
         locked_rest_ratios(x, locked_sections(x_gait_from(cfg))).assign(gait="x")]
    )
    worst = float(lr.ratio.max())
    target = math.exp(-5)
    locked_len = cfg["kappa"] - (cfg["b"] - cfg["a"])
    claims.append(
        Claim("locked_duration", "Sec. 4.5.2", f"a {locked_len:g} s locked section lets the robot come to rest "
              "(speed falls below exp(-5) of its value at the start of the section)",
              f"at rest after {PAPER['locked_duration']:g} s", worst, f"ratio <= exp(-5) = {target:.4f}", "reproduced" if worst <= target else "not_reproduced",
              f"worst end/start speed ratio over the {len(lr)} locked sections of both gaits "
              f"(y-gait worst {lr[lr.gait == 'y'].ratio.max():.2e}, x-gait worst {lr[lr.gait == 'x'].ratio.max():.2e}). "
              "Five time constants (exp(-5)) is the paper's own criterion (Sec. 4.4.2).")
    )

    # --- x-gait ---------------------------------------------------------------------------------
    nx = net_motion(x)
    interp_x = (f"{reading}; pads d1 = d2 = d. Tolerance: half a unit of the last printed digit; a printed 0 is "
                "the paper's exact-cancellation argument, so the residual is compared with 5e-4 as well.")
    claims.append(_numeric("x_gait_net_x", "Sec. 4.5.4", "net x of the x-gait (Eq. 30)", PAPER["x_gait_net_x"],
                           nx["x"], PRINT_TOL[3], interp_x))
    claims.append(_numeric("x_gait_net_y", "Sec. 4.5.4", "net y of the x-gait", PAPER["x_gait_net_y"], nx["y"],
                           PRINT_TOL[3], interp_x + " The residual comes from the robot not being fully at rest at "
                           "the section ends; see the locked-duration sensitivity."))
    claims.append(_numeric("x_gait_net_theta", "Sec. 4.5.4", "net theta of the x-gait", PAPER["x_gait_net_theta"],
                           nx["theta"], PRINT_TOL[3], interp_x))
    th60 = net_motion(x, 0, 2 * cfg["x_period"])["theta"]
    claims.append(_numeric("x_gait_theta_restored_60", "Sec. 4.5.4", "theta(60 s) - theta(0) = 0 (orientation "
                           "restored after the first two subsections)", 0.0, th60, PRINT_TOL[3], interp_x))

    # --- roller racer ------------------------------------------------------------------------------
    if "roller_y_gait" in sims:
        ry_net = net_motion(sims["roller_y_gait"])
        dist = math.hypot(ry_net["x"], ry_net["y"])
        tol = 0.01 * abs(ny["y"])
        claims.append(
            _numeric("roller_y_gait_no_motion", "Sec. 4.6, Fig. 12a", "roller racer: no net motion for the y-gait "
                     "(net distance, m)", 0.0, dist, tol,
                     f"penalty model mu = {cfg['roller_mu']:g}, nu = {cfg['roller_nu']:g}. 'No motion' judged against "
                     f"the viscous robot: tolerance 1% of its |y Delta| = {abs(ny['y']):.3f} m.")
        )
    if "roller_x_gait" in sims:
        rx_df = sims["roller_x_gait"]
        rx_net = net_motion(rx_df)
        d_roll, d_visc = math.hypot(rx_net["x"], rx_net["y"]), math.hypot(nx["x"], nx["y"])
        end_speed = float(np.hypot(rx_df.dx.iloc[-1], rx_df.dy.iloc[-1]))
        claims.append(
            Claim("roller_x_gait_larger", "Sec. 4.6, Fig. 12b", "roller racer moves further than the viscous robot "
                  "under the x-gait", "larger", f"{d_roll:.4g} m vs {d_visc:.4g} m", "exact",
                  "reproduced" if d_roll > d_visc else "not_reproduced",
                  f"net distance at t = {rx_df.t.iloc[-1]:g} s. The roller racer is not at rest then (speed "
                  f"{end_speed:.3g} m/s: nothing dissipates along its wheels), so its 'net motion' depends on when "
                  "it is measured; see the roller-racer section.")
        )
    if "roller_exact_y_gait" in sims:
        e = net_motion(sims["roller_exact_y_gait"])
        claims.append(
            _numeric("roller_exact_y_gait_no_motion", "Sec. 4.6, Fig. 12a", "exact no-slip roller racer: no net "
                     "motion for the y-gait (net distance, m)", 0.0, math.hypot(e["x"], e["y"]), 1e-6,
                     "exact nonholonomic model (v_perp = 0 at both pads); tolerance 1e-6 m, integrator level.")
        )
    if "roller_exact_x_gait" in sims and "roller_x_gait" in sims:
        ex, pe = sims["roller_exact_x_gait"], sims["roller_x_gait"]
        gap = math.hypot(ex.x.iloc[-1] - pe.x.iloc[-1], ex.y.iloc[-1] - pe.y.iloc[-1])
        claims.append(
            _numeric("roller_penalty_is_roller_racer_x", "Sec. 4.6", "the penalty model (nu = "
                     f"{cfg['roller_nu']:g}) stands for the roller racer under the x-gait: end-position gap to the "
                     "exact no-slip model (m)", 0.0, gap, 1e-2,
                     "implicit in the paper's use of nu = 10000. Tolerance 1e-2 m. See the convergence study: the "
                     "gap shrinks as nu grows only on short horizons.")
        )
        speed = float(np.hypot(ex.dx.iloc[-1], ex.dy.iloc[-1]))
        claims.append(
            _numeric("roller_x_gait_at_rest", "Sec. 4.6, Fig. 12b", "the roller racer is at rest at the end of the "
                     "x-gait, so its end position is a net motion (exact model end speed, m/s)", 0.0, speed, 1e-6,
                     "implicit in the paper treating the end position as net motion; the exact roller racer keeps "
                     "its kinetic energy in locked sections (no dissipation), so it cannot come to rest.")
        )
    out = pd.DataFrame([c.row() for c in claims], columns=CLAIM_COLUMNS)
    return _mark_parameter_dependence(out, inputs.get("paper_parameters", {}))


# Claims whose paper value holds only for the paper's parameters -> which config keys matter.
DEPENDS_ON = {
    "y_gait_net_y": ("M", "J", "L", "mu", "nu", "d", "sigmoid", "s", "a", "b", "A", "B", "kappa"),
    "x_gait_net_x": ("M", "J", "L", "mu", "nu", "d", "sigmoid", "s", "a", "b", "A", "B", "kappa", "x_period"),
    "drift_time_constants": ("M", "J", "L", "mu", "nu", "d"),
    "drift_average_x": ("M", "J", "L", "mu", "nu", "d"),
    "drift_average_y": ("M", "J", "L", "mu", "nu", "d"),
    "drift_average_theta": ("M", "J", "L", "mu", "nu", "d"),
    "y_gait_time_constant": ("M", "mu", "nu", "B"),
    "locked_duration": ("M", "J", "L", "mu", "nu", "d", "a", "b", "kappa", "x_period", "B"),
}


def _mark_parameter_dependence(df: pd.DataFrame, differing: dict) -> pd.DataFrame:
    """Claims whose paper value assumes parameters this run changed become ``qualitative``."""
    if not differing:
        return df
    df = df.copy()
    for i, cid in enumerate(df.claim_id):
        keys = [k for k in DEPENDS_ON.get(cid, ()) if k in differing]
        if keys and df.at[i, "status"] != "qualitative":
            changed = ", ".join(f"{k} = {differing[k][0]:g} (paper {differing[k][1]:g})" if isinstance(
                differing[k][0], float) else f"{k} = {differing[k][0]} (paper {differing[k][1]})" for k in keys)
            df.at[i, "interpretation"] = (
                f"paper value assumes the paper's parameters; this run changes {changed}, so it is shown for "
                f"comparison, not judged (status without the change: {df.at[i, 'status']}). " + df.at[i, "interpretation"]
            )
            df.at[i, "status"] = "qualitative"
    return df


# ----------------------------------------------------------------------------------------
# File-level entry points (one per rule)
# ----------------------------------------------------------------------------------------

CLAIM_EXPERIMENTS = ("y_gait", "x_gait", "roller_y_gait", "roller_x_gait", "roller_exact_y_gait", "roller_exact_x_gait")


def symmetry_report(table, fig3_forward, fig3_reverse) -> pd.DataFrame:
    """``symmetry.csv``: the shared symbolic Table 1 plus this run's Prop. 1 residuals (Fig. 3 pair)."""
    sym = pd.read_csv(table)
    return symmetry_with_residuals(sym, prop1_residuals(pd.read_csv(fig3_forward), pd.read_csv(fig3_reverse)))


def claim_params(cfg: dict) -> dict:
    """The configuration (and how it differs from the paper's) that the claims depend on."""
    from .config import differences

    diff = differences(cfg)
    return {"cfg": {k: v for k, v in cfg.items() if k != "run"}, "differing": {k: list(v) for k, v in diff.items()}}


def claims_from_files(paths: dict, values: dict) -> pd.DataFrame:
    """``claims.csv`` from rule inputs (derivation pickle, symmetry table, simulations)."""
    from .derivation import load_derivation
    from .numeric import compile_model

    der = load_derivation(str(paths["derivation"]))
    sims = {name: pd.read_csv(paths[name]) for name in CLAIM_EXPERIMENTS if name in paths}
    inputs = {
        "der": der,
        "model": compile_model(der),
        "cfg": dict(values["cfg"]),
        "sims": sims,
        "symmetry": pd.read_csv(paths["symmetry"]),
        "paper_parameters": {k: tuple(v) for k, v in dict(values.get("differing", {})).items()},
    }
    return claims_table(inputs)
