"""Analysis: Proposition 1 / Table 1 and the paper's claims, from pipeline outputs.

Nothing here holds a reproduced number: every value is computed from the
symbolic derivation or from simulation tables.  The paper's printed values sit
in :data:`PAPER` (one place, with where they are printed) and are only ever
compared against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from paperrepro.model.derivation import FIBER
from paperrepro.studies.quantities import (
    drift_along,
    drift_averages,
    locked_rest_ratios,
    locked_sections,
    net_motion,
    push_along,
)
from paperrepro.studies.symmetry import choice_label, valid_choices

if TYPE_CHECKING:  # sympy and the derivation are imported where used: plot jobs never load them
    pass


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

    from paperrepro.model.tables import coefficient_table
    from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot

    der, model, cfg, sims, sym = (inputs[k] for k in ("der", "model", "cfg", "sims", "symmetry"))
    claims: list[Claim] = []
    reading = f"Eq. 17 read as '{cfg['sigmoid']}' with s = {cfg['slope']:g} 1/s"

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
            _numeric(
                cid,
                "Prop. 1, Fig. 3",
                f"{what} for the Fig. 3 input and its reverse (max residual)",
                0.0,
                res[key],
                tol_parity,
                f"residual over the whole run; motion scale max|{var}| = {scale[var]:.3g}. Tolerance 1e-9: "
                "integrator error, the symmetry is exact (mirror image of the robot).",
            )
        )

    # --- Table 1 ------------------------------------------------------------------------
    valid = valid_choices(sym, "general")
    paper_choice = choice_label(PAPER["table1_choice"])
    others = {p: valid_choices(sym, p) for p in ("d1=-d2", "d1=d2")}
    claims.append(
        Claim(
            "table1_unique_choice",
            "Sec. 4.3, Table 1",
            "the only sign choice consistent with Eq. 16",
            paper_choice,
            "; ".join(valid),
            "exact",
            "reproduced" if valid == [paper_choice] else "not_reproduced",
            "checked symbolically for general pads (every drift, push and cross coefficient's parity). "
            f"For d1 = -d2 the valid choices are {', '.join(others['d1=-d2'])}; for d1 = d2: "
            f"{', '.join(others['d1=d2'])} (x and theta vanish identically for d1 = -d2, so their sign is free).",
        )
    )

    # --- Pads (Eqs. 25, 29) ---------------------------------------------------------------
    gen = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der, "general")}
    sym_d1, sym_d2 = sp.symbols("d1 d2", real=True)
    conds = [gen[("x", "push_dphi1")], gen[("theta", "drift_y")], gen[("theta", "push_dphi1")]]
    sols = sp.solve([sp.numer(sp.together(c)) for c in conds], [sym_d1, sym_d2], dict=True)
    sols_txt = "; ".join(", ".join(f"{k} = {v}" for k, v in s.items()) for s in sols)
    is_sym = any(sp.simplify(s.get(sym_d1, sym_d1) + s.get(sym_d2, sym_d2)) == 0 for s in sols)
    claims.append(
        Claim(
            "pads_y_gait",
            "Eq. 25",
            "d1 = -d2 nulls the x push, theta push and theta drift_y terms",
            "d1 = -d2",
            sols_txt,
            "exact",
            "reproduced" if is_sym else "not_reproduced",
            "solved x push = theta drift_y = theta push = 0 for (d1, d2) with the derived terms. The theta cross "
            "term (dphi * dtheta) does not vanish, as the paper notes; it is harmless from rest.",
        )
    )
    p = {k: cfg[k] for k in ("mass", "inertia", "half_length", "mu", "nu", "pad")}
    box = np.linspace(-p["pad"], p["pad"], 41)
    xpush = sp.lambdify(
        (sym_d1, sym_d2, der.phi[0]),
        gen[("x", "push_dphi1")].subs(
            {
                sp.Symbol(sym, positive=True): p[key]
                for sym, key in (("M", "mass"), ("J", "inertia"), ("L", "half_length"), ("mu", "mu"), ("nu", "nu"))
            }
        ),
        "numpy",
    )
    D1, D2 = np.meshgrid(box, box, indexing="ij")
    mag = np.abs(xpush(D1, D2, 0.5))
    i, j = np.unravel_index(np.argmax(mag), mag.shape)
    claims.append(
        Claim(
            "pads_x_gait",
            "Eq. 29",
            "d1 = d2 maximises the x push term over |d_i| <= d",
            "d1 = d2",
            f"argmax at d1 = {D1[i, j]:g}, d2 = {D2[i, j]:g}",
            "exact",
            "reproduced" if np.isclose(D1[i, j], D2[i, j]) else "not_reproduced",
            "derived x push is proportional to nu (d1 + d2) sin(phi) (the paper prints mu); maximised on the "
            "box |d_i| <= d at d1 = d2 = +-d, evaluated at phi = 0.5 rad.",
        )
    )

    # --- y-gait ---------------------------------------------------------------------------
    y = sims["y_gait"]
    ny = net_motion(y)
    claims.append(
        _numeric(
            "y_gait_net_y",
            "Sec. 4.4.3",
            "net y of the y-gait (Eq. 27), |y(30) - y(0)|",
            PAPER["y_gait_net_y"],
            ny["y"],
            PRINT_TOL[3],
            f"{reading}. Sign: our y is {ny['y']:+.4f}; the paper's Fig. 1 orientation (which link is link 1, "
            "sense of phi) is not stated, so magnitudes are compared. Tolerance: half a unit of the last printed "
            "digit. See sensitivity.csv (reading of Eq. 17, s) for how this moves.",
            compare_abs=True,
        )
    )
    drift_xt = max(float(np.max(np.abs(y.x))), float(np.max(np.abs(y.theta))))
    claims.append(
        _numeric(
            "y_gait_net_x_theta",
            "Sec. 4.4",
            "x and theta stay 0 during the y-gait (max |x|, |theta|)",
            0.0,
            drift_xt,
            1e-9,
            "pads d1 = -d, d2 = d; exact zero forcing, tolerance = integrator error.",
        )
    )
    ha, hb = net_motion(y, 0, cfg["kappa"]), net_motion(y, cfg["kappa"], 2 * cfg["kappa"])
    claims.append(
        Claim(
            "y_gait_first_half_larger",
            "Sec. 4.4.4",
            "|y Delta_a| > |y Delta_b| (drift higher in the 2nd half)",
            "|yDa| > |yDb|",
            f"|yDa| = {abs(ha['y']):.4f}, |yDb| = {abs(hb['y']):.4f}",
            "exact",
            "reproduced" if abs(ha["y"]) > abs(hb["y"]) else "not_reproduced",
            "halves split at t = kappa (15 s).",
        )
    )
    ry = y_gait_robot(p)
    drift_y = drift_along(model, ry, y.phi.to_numpy())[:, 1, 1]
    gam_d = -drift_y
    tau_max = float(1.0 / gam_d.min())
    claims.append(
        Claim(
            "y_gait_time_constant",
            "Sec. 4.4.3",
            "largest time constant 1/Gamma_d along the y-gait <= 2 s, so 10 s locked sections (5 tau) suffice",
            PAPER["y_gait_tau_max"],
            tau_max,
            "<= 2.0",
            "reproduced" if tau_max <= PAPER["y_gait_tau_max"] else "not_reproduced",
            "paper prints 'Gamma_p <= 2.0' (read as the time-constant bound tau_d <= 2 s, since T >= 5 tau = 10 s); "
            "derived Gamma_d = (mu s^2 + nu c^2)/M.",
        )
    )
    push_y = push_along(model, ry, y.phi.to_numpy())[:, 1, 0]
    act = np.abs(y.dphi.to_numpy()) > 1e-6
    one_sign = bool(np.all(push_y[act] < 0) or np.all(push_y[act] > 0))
    claims.append(
        Claim(
            "y_gait_push_sign",
            "Sec. 4.4.3",
            "Gamma_p keeps one sign and Gamma_d > 0 for the whole y-gait",
            "Gamma_p < 0, Gamma_d > 0",
            f"Gamma_p in [{push_y[act].min():.3f}, {push_y[act].max():.3f}], Gamma_d >= {gam_d.min():.3f}",
            "exact",
            "reproduced" if one_sign and gam_d.min() > 0 else "not_reproduced",
            "derived Gamma_p along the active sections (|dphi| > 1e-6). The paper says negative; the sign depends "
            "on the unstated orientation convention, the one-sign property does not.",
        )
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
        Claim(
            "drift_time_constants",
            "Sec. 4.5.2",
            "averages of the drift terms over |phi| <= pi (x, y, theta)",
            "x: 3.91, y: 0.75, theta: 0.75",
            ", ".join(f"{k}: {abs(v):.3f}" for k, v in avg.items()),
            tol_avg,
            "reproduced" if direct else "not_reproduced",
            "pads d1 = d2 = d; magnitudes of the diagonal drift terms, periodic trapezoid rule. "
            + (
                "The values match the paper's only with the labels permuted: 3.91 is the theta average and 0.75 "
                "the x and y averages."
                if as_set and not direct
                else ""
            ),
        )
    )
    for k in FIBER:
        claims.append(
            _numeric(
                f"drift_average_{k}",
                "Sec. 4.5.2",
                f"average {k} drift term over |phi| <= pi (1/s)",
                paper_avg[k],
                avg[k],
                tol_avg,
                "magnitude compared; the paper's label for this entry. "
                "Tolerance: half a unit of the last printed digit.",
                compare_abs=True,
            )
        )

    # --- locked duration ------------------------------------------------------------------------
    x = sims["x_gait"]
    lr = pd.concat(
        [
            locked_rest_ratios(y, locked_sections(y_gait_from(cfg))).assign(gait="y"),
            locked_rest_ratios(x, locked_sections(x_gait_from(cfg))).assign(gait="x"),
        ]
    )
    worst = float(lr.ratio.max())
    target = math.exp(-5)
    locked_len = cfg["kappa"] - (cfg["active_end"] - cfg["active_start"])
    claims.append(
        Claim(
            "locked_duration",
            "Sec. 4.5.2",
            f"a {locked_len:g} s locked section lets the robot come to rest "
            "(speed falls below exp(-5) of its value at the start of the section)",
            f"at rest after {PAPER['locked_duration']:g} s",
            worst,
            f"ratio <= exp(-5) = {target:.4f}",
            "reproduced" if worst <= target else "not_reproduced",
            f"worst end/start speed ratio over the {len(lr)} locked sections of both gaits "
            f"(y-gait worst {lr[lr.gait == 'y'].ratio.max():.2e}, x-gait worst {lr[lr.gait == 'x'].ratio.max():.2e}). "
            "Five time constants (exp(-5)) is the paper's own criterion (Sec. 4.4.2).",
        )
    )

    # --- x-gait ---------------------------------------------------------------------------------
    nx = net_motion(x)
    interp_x = (
        f"{reading}; pads d1 = d2 = d. Tolerance: half a unit of the last printed digit; a printed 0 is "
        "the paper's exact-cancellation argument, so the residual is compared with 5e-4 as well."
    )
    claims.append(
        _numeric(
            "x_gait_net_x",
            "Sec. 4.5.4",
            "net x of the x-gait (Eq. 30)",
            PAPER["x_gait_net_x"],
            nx["x"],
            PRINT_TOL[3],
            interp_x,
        )
    )
    claims.append(
        _numeric(
            "x_gait_net_y",
            "Sec. 4.5.4",
            "net y of the x-gait",
            PAPER["x_gait_net_y"],
            nx["y"],
            PRINT_TOL[3],
            interp_x + " The residual comes from the robot not being fully at rest at "
            "the section ends; see the locked-duration sensitivity.",
        )
    )
    claims.append(
        _numeric(
            "x_gait_net_theta",
            "Sec. 4.5.4",
            "net theta of the x-gait",
            PAPER["x_gait_net_theta"],
            nx["theta"],
            PRINT_TOL[3],
            interp_x,
        )
    )
    th60 = net_motion(x, 0, 2 * cfg["x_period"])["theta"]
    claims.append(
        _numeric(
            "x_gait_theta_restored_60",
            "Sec. 4.5.4",
            "theta(60 s) - theta(0) = 0 (orientation restored after the first two subsections)",
            0.0,
            th60,
            PRINT_TOL[3],
            interp_x,
        )
    )

    # --- roller racer ------------------------------------------------------------------------------
    if "roller_y_gait" in sims:
        ry_net = net_motion(sims["roller_y_gait"])
        dist = math.hypot(ry_net["x"], ry_net["y"])
        tol = 0.01 * abs(ny["y"])
        claims.append(
            _numeric(
                "roller_y_gait_no_motion",
                "Sec. 4.6, Fig. 12a",
                "roller racer: no net motion for the y-gait (net distance, m)",
                0.0,
                dist,
                tol,
                f"penalty model mu = {cfg['roller_mu']:g}, nu = {cfg['roller_nu']:g}. 'No motion' judged against "
                f"the viscous robot: tolerance 1% of its |y Delta| = {abs(ny['y']):.3f} m.",
            )
        )
    if "roller_x_gait" in sims:
        rx_df = sims["roller_x_gait"]
        rx_net = net_motion(rx_df)
        d_roll, d_visc = math.hypot(rx_net["x"], rx_net["y"]), math.hypot(nx["x"], nx["y"])
        end_speed = float(np.hypot(rx_df.dx.iloc[-1], rx_df.dy.iloc[-1]))
        claims.append(
            Claim(
                "roller_x_gait_larger",
                "Sec. 4.6, Fig. 12b",
                "roller racer moves further than the viscous robot under the x-gait",
                "larger",
                f"{d_roll:.4g} m vs {d_visc:.4g} m",
                "exact",
                "reproduced" if d_roll > d_visc else "not_reproduced",
                f"net distance at t = {rx_df.t.iloc[-1]:g} s. The roller racer is not at rest then (speed "
                f"{end_speed:.3g} m/s: nothing dissipates along its wheels), so its 'net motion' depends on when "
                "it is measured; see the roller-racer section.",
            )
        )
    if "roller_exact_y_gait" in sims:
        e = net_motion(sims["roller_exact_y_gait"])
        claims.append(
            _numeric(
                "roller_exact_y_gait_no_motion",
                "Sec. 4.6, Fig. 12a",
                "exact no-slip roller racer: no net motion for the y-gait (net distance, m)",
                0.0,
                math.hypot(e["x"], e["y"]),
                1e-6,
                "exact nonholonomic model (v_perp = 0 at both pads); tolerance 1e-6 m, integrator level.",
            )
        )
    if "roller_exact_x_gait" in sims and "roller_x_gait" in sims:
        ex, pe = sims["roller_exact_x_gait"], sims["roller_x_gait"]
        gap = math.hypot(ex.x.iloc[-1] - pe.x.iloc[-1], ex.y.iloc[-1] - pe.y.iloc[-1])
        claims.append(
            _numeric(
                "roller_penalty_is_roller_racer_x",
                "Sec. 4.6",
                "the penalty model (nu = "
                f"{cfg['roller_nu']:g}) stands for the roller racer under the x-gait: end-position gap to the "
                "exact no-slip model (m)",
                0.0,
                gap,
                1e-2,
                "implicit in the paper's use of nu = 10000. Tolerance 1e-2 m. See the convergence study: the "
                "gap shrinks as nu grows only on short horizons.",
            )
        )
        speed = float(np.hypot(ex.dx.iloc[-1], ex.dy.iloc[-1]))
        claims.append(
            _numeric(
                "roller_x_gait_at_rest",
                "Sec. 4.6, Fig. 12b",
                "the roller racer is at rest at the end of the "
                "x-gait, so its end position is a net motion (exact model end speed, m/s)",
                0.0,
                speed,
                1e-6,
                "implicit in the paper treating the end position as net motion; the exact roller racer keeps "
                "its kinetic energy in locked sections (no dissipation), so it cannot come to rest.",
            )
        )
    out = pd.DataFrame([c.row() for c in claims], columns=CLAIM_COLUMNS)
    return _mark_parameter_dependence(out, inputs.get("paper_parameters", {}))


# Claims whose paper value holds only for the paper's parameters -> which config keys matter.
DEPENDS_ON = {
    "y_gait_net_y": (
        "mass",
        "inertia",
        "half_length",
        "mu",
        "nu",
        "pad",
        "sigmoid",
        "slope",
        "active_start",
        "active_end",
        "phi_from",
        "phi_to",
        "kappa",
    ),
    "x_gait_net_x": (
        "mass",
        "inertia",
        "half_length",
        "mu",
        "nu",
        "pad",
        "sigmoid",
        "slope",
        "active_start",
        "active_end",
        "phi_from",
        "phi_to",
        "kappa",
        "x_period",
    ),
    "drift_time_constants": ("mass", "inertia", "half_length", "mu", "nu", "pad"),
    "drift_average_x": ("mass", "inertia", "half_length", "mu", "nu", "pad"),
    "drift_average_y": ("mass", "inertia", "half_length", "mu", "nu", "pad"),
    "drift_average_theta": ("mass", "inertia", "half_length", "mu", "nu", "pad"),
    "y_gait_time_constant": ("mass", "mu", "nu", "phi_to"),
    "locked_duration": (
        "mass",
        "inertia",
        "half_length",
        "mu",
        "nu",
        "pad",
        "active_start",
        "active_end",
        "kappa",
        "x_period",
        "phi_to",
    ),
}


def _mark_parameter_dependence(df: pd.DataFrame, differing: dict) -> pd.DataFrame:
    """Claims whose paper value assumes parameters this run changed become ``qualitative``."""
    if not differing:
        return df
    df = df.copy()
    for i, cid in enumerate(df.claim_id):
        keys = [k for k in DEPENDS_ON.get(cid, ()) if k in differing]
        if keys and df.at[i, "status"] != "qualitative":
            changed = ", ".join(
                f"{k} = {differing[k][0]:g} (paper {differing[k][1]:g})"
                if isinstance(differing[k][0], float)
                else f"{k} = {differing[k][0]} (paper {differing[k][1]})"
                for k in keys
            )
            df.at[i, "interpretation"] = (
                f"paper value assumes the paper's parameters; this run changes {changed}, so it is shown for "
                f"comparison, not judged (status without the change: {df.at[i, 'status']}). "
                + df.at[i, "interpretation"]
            )
            df.at[i, "status"] = "qualitative"
    return df


CLAIM_EXPERIMENTS = ("y_gait", "x_gait", "roller_y_gait", "roller_x_gait", "roller_exact_y_gait", "roller_exact_x_gait")


def claim_params(cfg: dict) -> dict:
    """The configuration (and how it differs from the paper's) that the claims depend on."""
    from paperrepro.config import differences

    diff = differences(cfg)
    return {"cfg": {k: v for k, v in cfg.items() if k != "run"}, "differing": {k: list(v) for k, v in diff.items()}}


def claims_from_files(paths: dict, values: dict) -> pd.DataFrame:
    """``claims.csv`` from rule inputs (derivation pickle, symmetry table, simulations)."""
    from paperrepro.model.derivation import load_derivation
    from paperrepro.model.numeric import compile_model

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
