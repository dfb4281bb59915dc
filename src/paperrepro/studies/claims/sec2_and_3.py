"""Checks of Secs. 2-3 and 4.1-4.2: the mass matrix (Lemma 1), the allowable inputs (Eqs. 17-18,
Definition 3), the structure of Eq. 16 and the printed expressions of Secs. 4.1-4.5."""

from __future__ import annotations

import numpy as np

from paperrepro.catalogue.claims import check
from paperrepro.model.robot import FIBER
from paperrepro.setup import y_gait_from

from .evidence import Outcome
from .judging import EQ17, GARBLED, SWAP, exact, reading, zero

__all__ = ["interface_jumps", "mirror_residual", "ERRATUM_LOCATIONS"]


@check
def lemma1_mass_nonsingular(ev):
    import sympy as sp

    p, der = ev.cfg, ev.der
    values = {"M": p["mass"], "J": p["inertia"], "L": p["half_length"]}
    subs = {s: values[k] for k, syms in der.params.items() if k in values for s in syms}
    mass = sp.lambdify(der.phi, der.mass_matrix.subs(subs), "numpy")
    phis = np.linspace(-np.pi, np.pi, 721)
    minors = [min(np.linalg.det(np.asarray(mass(ph), float)[:k, :k]) for ph in phis) for k in range(1, 5)]
    return exact(
        "det > 0 for every top-left block",
        "smallest leading minors " + ", ".join(f"{m:.3g}" for m in minors),
        min(minors) > 0,
        "reduced mass matrix of Eq. (13) at the run's M, J, L over |phi| <= pi (721 shapes): every leading "
        "principal minor is positive, so the matrix is positive definite and each top-left block invertible.",
    )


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


@check
def input_interfaces_smooth(ev):
    return zero(
        "symmetry",
        interface_jumps(y_gait_from(ev.cfg)),
        f"{reading(ev)}; largest jump of phi/(B-A), phi' (b-a)/(B-A), phi'' (b-a)^2/(B-A) at the interfaces.",
        (EQ17,),
    )


@check
def gait_cyclic(ev):
    y, x, P = ev.sims["y_gait"], ev.sims["x_gait"], ev.cfg["x_period"]
    ends = [float(y.phi.iloc[-1] - y.phi.iloc[0])]
    # the last sample at or before k P: the next subsegment's active section starts at k P
    at = [int(np.searchsorted(x.t.to_numpy(), k * P + 1e-9 * P, side="right")) - 1 for k in range(1, 5)]
    ends += [float(x.phi.iloc[i] - x.phi.iloc[0]) for i in at]
    worst = max(abs(v) for v in ends)
    return zero("symmetry", worst, "phi at the end of the y-gait and of each x-gait subsegment minus phi(0) (rad).")


def _coefficient_symbols(der) -> set:
    # sympy: the checks run in compute_claims; build_report imports this package for the headline
    from paperrepro.model.tables import coefficient_table

    return {str(v) for r in coefficient_table(der, "general") for v in r["expr"].free_symbols}


@check
def terms_shape_only(ev):
    found = sorted(_coefficient_symbols(ev.der) & set(FIBER))
    return exact(
        "functions of phi only",
        "fiber symbols in the terms: " + (", ".join(found) or "none"),
        not found,
        "free symbols of every drift, push and cross coefficient (general pads).",
    )


ERRATUM_LOCATIONS = {
    "printed_terms_sec4_1": "Sec. 4.1",
    "printed_terms_eq22": "Sec. 4.2 (Eq. 22)",
    "printed_terms_sec4_4_1": "Sec. 4.4.1",
    "printed_terms_eq26": "Eq. 26",
    "printed_terms_a_d": "Sec. 4.5.2 (A_D)",
}


def _printed_terms(ev, claim_id: str) -> Outcome:
    err = ev.tables["erratum"]
    rows = err[err.location == ERRATUM_LOCATIONS[claim_id]]
    bad = rows[~rows.agrees.astype(str).eq("True")]
    swap = bad.note.fillna("").str.contains("mu and nu swapped")
    return exact(
        f"{len(rows)} expressions as printed",
        f"{len(rows) - len(bad)} of {len(rows)} agree with the derivation",
        bad.empty,
        f"derive/erratum.csv; differing: {', '.join(bad.term) or 'none'} ({int(swap.sum())} explained by mu <-> nu "
        "swapped, alone or with one more correction).",
        (SWAP,) if swap.all() else (GARBLED,),
    )


@check
def printed_terms_sec4_1(ev):
    return _printed_terms(ev, "printed_terms_sec4_1")


@check
def printed_terms_eq22(ev):
    return _printed_terms(ev, "printed_terms_eq22")


@check
def printed_terms_sec4_4_1(ev):
    return _printed_terms(ev, "printed_terms_sec4_4_1")


@check
def printed_terms_eq26(ev):
    return _printed_terms(ev, "printed_terms_eq26")


@check
def printed_terms_a_d(ev):
    return _printed_terms(ev, "printed_terms_a_d")


def mirror_residual(df, a: float, b: float, kappa: float) -> float:
    """Largest ``|phi(c + u) - phi(c - u)|`` (rad) of a simulated shape about ``c``, the middle locked section's middle.

    Definition 3: the two active sections, ``[a, b]`` and ``[a + kappa, b + kappa]``, are mirror
    images about ``c = (b + a + kappa) / 2``; ``phi`` is interpolated between samples.
    """
    c = 0.5 * (b + a + kappa)
    u = np.linspace(0.0, c - a, 2001)
    t, phi = df.t.to_numpy(), df.phi.to_numpy()
    return float(np.max(np.abs(np.interp(c + u, t, phi) - np.interp(c - u, t, phi))))


@check
def gait_mirrored(ev):
    p = ev.cfg
    res = mirror_residual(ev.sims["y_gait"], p["active_start"], p["active_end"], p["kappa"])
    return zero(
        "symmetry",
        res,
        f"{reading(ev)}; largest |phi(c + u) - phi(c - u)| (rad) of the simulated y-gait about c = "
        f"{0.5 * (p['active_end'] + p['active_start'] + p['kappa']):g} s.",
        (EQ17,),
    )


def _equal_links(der) -> dict:
    """Substitution of the two-link example's identical links (Sec. 4): M1 = M2 = M, J1 = J2 = J, L1 = L2 = L."""
    import sympy as sp

    return {s: sp.Symbol(k, positive=True) for k in ("M", "J", "L") for s in der.params[k]}


@check
def matrices_symmetric(ev):
    import sympy as sp

    der = ev.der
    asym = [sp.simplify(m - m.T) != sp.zeros(*m.shape) for m in (der.mass_matrix, der.damping_matrix)]
    return exact(
        "M = M^T, D = D^T",
        f"mass matrix {'not ' if asym[0] else ''}symmetric, Rayleigh matrix {'not ' if asym[1] else ''}symmetric",
        not any(asym),
        "simplify(A - A^T) = 0 for the reduced mass matrix (Eq. 13) and the Rayleigh matrix (Eq. 15) of the derivation.",
    )


@check
def kinetic_energy_sec4_1(ev):
    import sympy as sp

    der = ev.der
    sub = _equal_links(der)
    M, J, L = (sp.Symbol(k, positive=True) for k in ("M", "J", "L"))
    v = sp.Matrix([*der.xi, *der.dphi])
    derived = (v.T * der.mass_matrix.subs(sub) * v)[0] / 2
    (phi,), (vx, vy, w), (dphi,) = der.phi, der.xi, der.dphi
    printed = M * (vx**2 + vy**2) + (J + M * (L * sp.cos(phi)) ** 2) * w**2 + (J + M * (L * sp.sin(phi)) ** 2) * dphi**2
    diff = sp.simplify(sp.expand_trig(derived - printed))
    return exact(
        "printed L(q, q')",
        "equal" if diff == 0 else f"differs by {diff}",
        diff == 0,
        "kinetic energy 1/2 v^T M v of the derivation (body velocities, which leave the translational part "
        "unchanged) with identical links, against the printed expression of Sec. 4.1.",
    )
