"""Quantities the claims are judged on, computed from simulations and the derivation:
net motion, drift averages (Sec. 4.5.2), locked-section rest ratios, the push-term sign
boundary of Fig. 4 (Eq. 26).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from paperrepro.model.numeric import compiled
from paperrepro.model.robot import FIBER, Robot

if TYPE_CHECKING:  # sympy and the derivation are imported where used: plot jobs never load them
    from paperrepro.model.derivation import UPMDerivation
    from paperrepro.model.numeric import CompiledModel


"""Fiber coordinates (same order as :data:`paperrepro.model.derivation.FIBER`)."""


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
    """Vectorised ``Gamma_p(phi, d/L, nu/mu)`` for the derived and the printed Eq. 26.

    Compiled once per derivation object and process (:func:`paperrepro.model.numeric.compiled`): the
    claims read them for every worked example and every correction tried.
    """
    return compiled(_lambdify_gamma_p, der)


def _lambdify_gamma_p(der: UPMDerivation) -> tuple:
    import sympy as sp

    from paperrepro.model.codegen import gamma_p_expressions  # reason: sympy, only the symbolic claims pay it

    args, exprs = gamma_p_expressions(der)
    return tuple(sp.lambdify(args, e, "numpy") for e in exprs)


def _params(p: dict) -> dict:
    """The derivation's link symbols -> the run's values (Eq. 21 keys of the config)."""
    from paperrepro.model.derivation import J, L, M, d, mu, nu  # reason: sympy, never loaded by plot jobs

    return {M: p["mass"], J: p["inertia"], L: p["half_length"], mu: p["mu"], nu: p["nu"], d: p["pad"]}


def gamma_functions(der: UPMDerivation, p: dict) -> dict:
    """``Gamma_d(phi)``, ``Gamma_p(phi)`` of Eq. 26 (pads ``d = -d1 = d2``) at the run's parameters.

    Returns
    -------
    dict
        ``"derived"`` and ``"printed"`` -> ``(Gamma_d, Gamma_p)``, vectorised callables of
        ``phi`` (rad) in 1/s and m/s per rad/s; the printed pair is the paper's Eq. 26 as
        transcribed in :data:`paperrepro.model.erratum.PRINTED`.
    """
    import sympy as sp

    from paperrepro.model.erratum import PRINTED, derived_expression  # reason: sympy, never loaded by plot jobs
    from paperrepro.model.erratum import phi as phi_p

    sub = _params(p)
    printed = {e.term: e.printed for e in PRINTED if e.location == "Eq. 26"}
    out = {}
    for label, exprs in (
        ("derived", [derived_expression(der, t, "d1=-d2") for t in ("Gamma_d", "Gamma_p")]),
        ("printed", [printed["Gamma_d"], printed["Gamma_p"]]),
    ):
        fns = [sp.lambdify(phi_p, e.subs(sub), "numpy") for e in exprs]
        out[label] = tuple(lambda ph, f=f: np.broadcast_to(f(np.asarray(ph, float)), np.shape(ph)) for f in fns)
    return out


def printed_drift_averages(p: dict, n: int = 4096) -> dict[str, float]:
    """Averages over ``|phi| <= pi`` of the diagonal of the *printed* A_D of Sec. 4.5.2 (1/s)."""
    import sympy as sp

    from paperrepro.model.erratum import PRINTED  # reason: sympy, never loaded by plot jobs
    from paperrepro.model.erratum import phi as phi_p

    phis = np.linspace(-np.pi, np.pi, n, endpoint=False)
    terms = {e.term: e.printed for e in PRINTED if e.location.startswith("Sec. 4.5.2")}
    sub = _params(p)
    out = {}
    for k in FIBER:
        f = sp.lambdify(phi_p, terms[f"{k}:drift_{k}"].subs(sub), "numpy")
        out[k] = float(np.mean(np.broadcast_to(f(phis), phis.shape)))
    return out


def sign_boundary(f, phi_max: float = np.pi, n: int = 20001) -> float:
    """First ``phi`` in ``(0, phi_max]`` where ``f(phi)`` leaves the sign it has just above 0 (rad).

    Returns ``nan`` if the sign never changes; located to ``phi_max / (n - 1)``.
    """
    phis = np.linspace(phi_max / (n - 1), phi_max, n - 1)
    vals = np.sign(f(phis))
    ref = vals[np.nonzero(vals)[0][0]] if np.any(vals) else 0.0
    changed = np.nonzero((vals != ref) & (vals != 0))[0]
    return float(phis[changed[0]]) if len(changed) else float("nan")


def pad_solutions(der: UPMDerivation, terms) -> list[dict]:
    """Pads ``(d1, d2)`` making every listed coefficient vanish identically in ``phi`` (sympy).

    Parameters
    ----------
    der : UPMDerivation
        Two-link derivation.
    terms : sequence of (equation, term)
        Rows of the general-pads coefficient table (e.g. ``("x", "push_dphi1")``).

    Returns
    -------
    list of dict
        :func:`sympy.solve` solutions for ``d1, d2`` of the equations "every harmonic
        ``cos(k phi)``, ``sin(k phi)`` of each numerator vanishes" (link parameters
        stay symbols, positive, and anisotropic, ``mu != nu``); empty when no placement
        satisfies them all, including when a condition involves the link parameters only.
    """
    import sympy as sp
    from sympy.simplify.fu import TR8

    from paperrepro.model.derivation import d1, d2  # reason: sympy, never loaded by plot jobs
    from paperrepro.model.tables import coefficient_table  # reason: sympy, never loaded by plot jobs

    gen = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der, "general")}
    eqs = []
    for key in terms:
        num = sp.expand(TR8(sp.expand(sp.numer(sp.together(gen[tuple(key)])))))
        atoms = sorted((a for a in num.atoms(sp.sin, sp.cos) if der.phi[0] in a.free_symbols), key=str)
        eqs += [num.coeff(a) for a in atoms] + [num.subs({a: 0 for a in atoms})]
    eqs = [sp.factor(e) for e in eqs if sp.expand(e) != 0]
    if any(not e.free_symbols & {d1, d2} for e in eqs):
        return []  # a condition on the link parameters alone (e.g. L (mu - nu) = 0): no pad placement helps
    return sp.solve(eqs, [d1, d2], dict=True) if eqs else [{}]


def y_equation_net(gait, gamma_d, gamma_p, rtol: float = 1e-10) -> float:
    """Net ``y`` of ``y_dd + Gamma_d y_d = Gamma_p phi_d`` (Eq. 26) from rest over the gait (m)."""
    from scipy.integrate import solve_ivp

    def rhs(t, z):
        ph, dph, _ = gait.at(t)
        return [z[1], -float(gamma_d(ph)) * z[1] + float(gamma_p(ph)) * dph]

    z = np.zeros(2)
    br = gait.breaks
    for t0, t1 in zip(br[:-1], br[1:]):
        z = solve_ivp(rhs, (t0, t1), z, rtol=rtol, atol=1e-12, max_step=gait.max_step()).y[:, -1]
    return float(z[0])


def exponential_rate(t: np.ndarray, v: np.ndarray, floor: float = 1e-6) -> float:
    """Decay rate (1/s) of ``|v|`` fitted as ``exp(-rate t)`` where ``|v| > floor max|v|`` (least squares)."""
    a = np.abs(np.asarray(v, float))
    ok = a > floor * a.max() if a.size and a.max() > 0 else np.zeros(a.shape, bool)
    if ok.sum() < 3:
        return float("nan")
    return float(-np.polyfit(np.asarray(t, float)[ok], np.log(a[ok]), 1)[0])
