"""Batched integration: many parameter sets of the same gait, integrated together.

Why it is fast and where it is exact
------------------------------------
* **Shared input.** Every parameter set follows the same ``phi(t)``, so all of
  them can share one time grid and one evaluation of ``phi, phi_dot,
  phi_ddot`` per stage.
* **Linearity in the friction parameters.** With the links (``M, J, L``)
  fixed, each coefficient of Eq. 16 is ``M(phi)^-1`` (friction-free) times
  forces polynomial in ``mu_i, nu_i, d_i``; the derivation shows exactly nine
  monomials occur (``1, mu_i, nu_i, nu_i d_i, nu_i d_i^2``).  So the 17
  coefficients factor exactly as ``C(phi) @ m(mu, nu, d)``: ``C`` (17 x 9) is
  compiled scalar code in ``phi`` alone, ``m`` is computed once per batch, and
  a stage costs one scalar evaluation of ``C`` and one small matrix product,
  whatever the size of the expressions.  The factorisation is computed and
  checked symbolically (:func:`_factor` refuses a denominator that depends on
  a free parameter) and tested against the direct expressions.
* **Body frame.** Eq. 16's coefficients depend on ``phi`` only, so the fiber
  dynamics are integrated in body velocities ``xi`` (true time derivative,
  ``xi_dot = a - omega J xi``) with the position reconstructed by
  ``g_dot = R(theta) xi``.  No approximation.
* **Symmetric pads (y-gait, Eq. 25).** The derivation shows that with
  ``d1 = -d2`` every term that could move ``x`` or ``theta`` from rest vanishes
  identically (checked symbolically at run time, not assumed), so ``x = theta
  = 0`` exactly and the y-gait reduces to the *linear scalar* ODE
  ``xi_y' = gamma_yy(phi) xi_y + Gamma_p(phi) phi_dot`` (2 states).
* **Piecewise gait.** In a locked section ``phi_dot = 0`` and the coefficients
  are constant; for the linear y-gait ODE the section is then solved in closed
  form (``xi_y`` decays exponentially and ``y`` gains ``xi_y (e^{a T} - 1)/a``).
  The x-gait's body dynamics stay nonlinear (``omega x xi``) in locked
  sections, so those are integrated, with coefficients evaluated once.  In
  an active section only the gait's one active step is evaluated
  (:meth:`paperrepro.dynamics.gaits.Gait.segment`, exact between breakpoints).

Error control: an embedded Dormand-Prince 5(4) pair with one adaptive step for
the whole batch, accepted when the largest scaled error over all parameter
sets is below 1 (``rtol``, ``atol``), so every member meets the tolerance.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from paperrepro.dynamics.gaits import Gait
from paperrepro.model.derivation import UPMDerivation
from paperrepro.model.robot import Robot
from paperrepro.model.tables import coefficient_table

__all__ = ["BatchModel", "batch_net_motion", "dp54"]

# Dormand-Prince 5(4) tableau
_C = np.array([0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1, 1])
_A = [
    [],
    [1 / 5],
    [3 / 40, 9 / 40],
    [44 / 45, -56 / 15, 32 / 9],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
    [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
]
_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0])
_E = _B - np.array([5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])


def dp54(
    f,
    t0: float,
    t1: float,
    y0: np.ndarray,
    rtol: float,
    atol: float,
    h0: float | None = None,
    max_steps: int = 200_000,
    hmax: float = np.inf,
):
    """Integrate ``y' = f(t, y)`` for a batch (``y`` of shape (n_state, n_batch)) from ``t0`` to ``t1``.

    One step size for the whole batch, at most ``hmax``; a step is accepted
    when the largest RMS-scaled error estimate over the batch is <= 1.

    Returns
    -------
    y1 : ndarray
        State at ``t1``.
    n_steps : int
        Accepted steps.

    Raises
    ------
    RuntimeError
        If the step size underflows or ``max_steps`` is exceeded (with the time reached).
    """
    t, y = float(t0), np.array(y0, dtype=float)
    if t1 <= t0:
        return y, 0
    k1 = f(t, y)
    h = min(h0 or 0.05, hmax, t1 - t0)
    n = 0
    while t < t1:
        if n > max_steps:
            raise RuntimeError(f"batched integration exceeded {max_steps} steps at t = {t:.4f} s")
        h = min(h, hmax, t1 - t)
        ks = [k1]
        for i in range(1, 7):
            yi = y + h * sum(a * k for a, k in zip(_A[i], ks))
            ks.append(f(t + _C[i] * h, yi))
        y_new = y + h * sum(b * k for b, k in zip(_B, ks) if b != 0)
        err = h * sum(e * k for e, k in zip(_E, ks) if e != 0)
        scale = atol + rtol * np.maximum(np.abs(y), np.abs(y_new))
        en = float(np.sqrt(np.mean((err / scale) ** 2, axis=0)).max())
        if not np.isfinite(en):
            raise RuntimeError(f"batched integration produced non-finite values at t = {t:.4f} s")
        if en <= 1.0:
            t += h
            y = y_new
            k1 = ks[-1]  # FSAL
            n += 1
        fac = 0.9 * en**-0.2 if en > 0 else 5.0
        h *= min(5.0, max(0.2, fac))
        if h < 1e-12 * max(1.0, abs(t)):
            raise RuntimeError(f"batched integration step size underflow at t = {t:.4f} s")
    return y, n


_FREE = ("mu1", "mu2", "nu1", "nu2", "d1", "d2")


def _factor(exprs, phi, free, numbers):
    """Write each expression as ``sum_k c_k(phi) m_k(free)`` with monomials ``m_k`` of the free parameters.

    Exact: with the link parameters fixed, Eq. 16's coefficients are
    ``M(phi)^-1`` (no friction) times forces that are polynomial in the pad
    coefficients and positions, so each is a polynomial in ``free`` whose
    coefficients are functions of ``phi`` alone.  Checked, not assumed: a
    denominator that involves a free parameter raises.

    Returns
    -------
    monomials : list of tuple of int
        Exponents of ``free`` per monomial.
    coef : callable
        ``coef(phi)`` -> flat list (row-major, ``len(exprs) x len(monomials)``).
    """
    rows, index = [], {}
    for e in exprs:
        num, den = sp.fraction(sp.together(sp.sympify(e).xreplace(numbers)))
        if den.free_symbols & set(free):
            raise ValueError(f"coefficient is not polynomial in {free}: denominator {den}")
        terms = {}
        for mon, c in sp.Poly(sp.expand(num), *free).terms():
            index.setdefault(mon, len(index))
            terms[mon] = c / den
        rows.append(terms)
    monomials = sorted(index, key=index.get)
    flat = [row.get(m, sp.Integer(0)) for row in rows for m in monomials]
    return monomials, sp.lambdify([phi], flat, modules="math", cse=True)


class BatchModel:
    """Eq. 16's coefficients for many pad/friction parameter sets at once (two links).

    Parameters
    ----------
    der : UPMDerivation
        Two-link derivation.
    links : Robot, optional
        The links' ``M, J, L`` shared by every member of a batch (default: the
        paper's Eq. 21 links); ``mu, nu, d`` vary across the batch.

    Notes
    -----
    Each coefficient is factored (exactly, :func:`_factor`) as
    ``C(phi) @ m(mu, nu, d)``: a ``17 x 9`` matrix of scalar functions of
    ``phi`` times 9 monomials of the friction and pad parameters (``1, mu_i,
    nu_i, nu_i d_i, nu_i d_i^2``).  A stage of the batched integrator then
    costs one scalar evaluation of ``C`` and one small matrix product,
    independent of the expressions' size.
    """

    def __init__(self, der: UPMDerivation, links: Robot | None = None):
        if der.m != 1:
            raise ValueError("batched sweeps are implemented for two links")
        self.der = der
        links = links or Robot.two_link()
        params = der.param_symbols()
        self.links = {k: tuple(float(v) for v in getattr(links, k)) for k in ("M", "J", "L")}
        fixed = dict(zip([str(p) for p in params], links.values()))
        free = [p for p in params if str(p) in _FREE]
        numbers = {p: sp.Float(fixed[str(p)], 17) for p in params if str(p) not in _FREE}
        self.free = [str(p) for p in free]
        phi = der.phi[0]
        exprs = list(der.drift) + list(der.push)
        cross = [
            der.cross.get((2, "dphi1", "omega"), sp.Integer(0)),
            der.cross.get((2, "dphi1", "dphi1"), sp.Integer(0)),
        ]
        self._monomials, self._coef = _factor(exprs + cross, phi, free, numbers)
        self._n_coef = len(exprs) + len(cross)
        # y-gait reduction: verify symbolically that symmetric pads decouple x and theta
        rows = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der, "d1=-d2")}
        needed_zero = [
            ("x", "drift_y"),
            ("x", "push_dphi1"),
            ("x", "push_ddphi1"),
            ("theta", "drift_y"),
            ("theta", "push_dphi1"),
            ("theta", "push_ddphi1"),
            ("y", "cross_dphi1_theta"),
            ("y", "cross_dphi1_dphi1"),
            ("x", "cross_dphi1_dphi1"),
            ("theta", "cross_dphi1_dphi1"),
        ]
        self.symmetric_pads_decouple = all(rows[k] == 0 for k in needed_zero)
        self._y_monomials, self._y_coef = _factor([der.drift[1, 1], der.push[1, 0], der.push[1, 1]], phi, free, numbers)

    def check_links(self, robots: dict) -> None:
        """Raise ValueError unless the batch's ``M, J, L`` are the links this model was built for."""
        for k, want in self.links.items():
            for got, w in zip(robots[k], want):
                if not np.allclose(got, w, rtol=1e-15, atol=0):
                    raise ValueError(f"batch model built for {k} = {want}; the batch has {k} = {got}")

    def monomials(self, P: list, which: str = "full") -> np.ndarray:
        """The monomials ``m(mu, nu, d)`` over the batch, shape (n_monomials, n_batch)."""
        names = [str(p) for p in self.der.param_symbols()]
        vals = [np.asarray(P[names.index(k)], dtype=float) for k in self.free]
        mons = self._monomials if which == "full" else self._y_monomials
        return np.array([np.prod([v**e for v, e in zip(vals, mon)], axis=0) * np.ones_like(vals[0]) for mon in mons])

    def coefficients(self, phi: float, mono: np.ndarray):
        """``(A_D (3x3), A_P (3x2), cross_omega, cross_dphi2)`` over the batch, from :meth:`monomials`."""
        v = np.asarray(self._coef(phi)).reshape(self._n_coef, -1) @ mono
        return v[:9].reshape(3, 3, -1), v[9:15].reshape(3, 2, -1), v[15], v[16]

    def y_coefficients(self, phi: float, mono: np.ndarray):
        """``(gamma_yy, Gamma_p, Gamma_pp)`` of the symmetric-pad reduction over the batch."""
        return np.asarray(self._y_coef(phi)).reshape(3, -1) @ mono


def _param_arrays(robots: dict) -> list:
    """Flat parameter list (order of ``param_symbols``) of arrays, from per-link arrays."""
    out = []
    for key in ("M", "J", "L", "mu", "nu", "d"):
        out.extend(np.asarray(v, dtype=float) for v in robots[key])
    return out


def batch_net_motion(
    bm: BatchModel, gait: Gait, robots: dict, rtol: float = 1e-10, atol: float = 1e-12, symmetric_pads: bool = False
) -> np.ndarray:
    """Net ``(x, y, theta)`` at the end of ``gait`` for every parameter set, from rest at the origin.

    Parameters
    ----------
    bm : BatchModel
    gait : Gait
        Shared input.
    robots : dict
        ``{"M": (M1, M2), "J": ..., "L": ..., "mu": ..., "nu": ..., "d": (d1, d2)}``, each entry an
        array over the batch (or a scalar).
    symmetric_pads : bool
        Use the exact y-gait reduction (requires ``d1 = -d2`` for every member; checked).

    Returns
    -------
    ndarray, shape (3, n_batch)
    """
    bm.check_links(robots)
    P = _param_arrays(robots)
    n = np.broadcast(*P).shape[0] if np.broadcast(*P).shape else 1
    P = [np.broadcast_to(p, (n,)).astype(float) for p in P]
    breaks = gait.breaks
    active = gait.active_intervals()

    def is_locked(t0, t1):
        mid = 0.5 * (t0 + t1)
        return not any(a <= mid <= b for a, b in active)

    if symmetric_pads:
        d1, d2 = P[-2], P[-1]
        if not (bm.symmetric_pads_decouple and np.allclose(d1, -d2)):
            raise ValueError("symmetric_pads needs d1 = -d2 and the derived decoupling")
        Y = np.zeros((2, n))  # (y, xi_y)
        ymono = bm.monomials(P, "y")

        def f(t, Y, g):
            phi, dphi, ddphi = g.at(t)
            a, b, c = bm.y_coefficients(phi, ymono)
            return np.array([Y[1], a * Y[1] + b * dphi + c * ddphi])

        for t0, t1 in zip(breaks[:-1], breaks[1:]):
            if is_locked(t0, t1):
                phi = gait.at(t0)[0]
                a = bm.y_coefficients(phi, ymono)[0]
                T = t1 - t0
                growth = np.expm1(a * T)
                ratio = np.where(np.abs(a * T) > 1e-12, growth / np.where(a == 0, 1, a), T)
                Y = np.array([Y[0] + Y[1] * ratio, Y[1] * (1 + growth)])
            else:
                seg = gait.segment(t0, t1)  # only the steps active here are evaluated (exact)
                Y, _ = dp54(lambda t, Y, g=seg: f(t, Y, g), t0, t1, Y, rtol, atol, hmax=seg.max_step())
        return np.vstack([np.zeros(n), Y[0], np.zeros(n)])

    Y = np.zeros((6, n))  # (x, y, theta, xi_x, xi_y, omega)
    mono = bm.monomials(P)

    def rates(Y, AD, AP, cw, cpp, dphi, ddphi):
        xi = Y[3:6]
        acc = np.einsum("ijn,jn->in", AD, xi) + AP[:, 0] * dphi + AP[:, 1] * ddphi
        acc[2] = acc[2] + cw * dphi * xi[2] + cpp * dphi * dphi
        c, s = np.cos(Y[2]), np.sin(Y[2])
        return np.array(
            [
                c * xi[0] - s * xi[1],
                s * xi[0] + c * xi[1],
                xi[2],
                acc[0] + xi[2] * xi[1],
                acc[1] - xi[2] * xi[0],
                acc[2],
            ]
        )

    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        seg = gait.segment(t0, t1)  # only the steps active here are evaluated (exact)
        if is_locked(t0, t1):
            coef = bm.coefficients(gait.at(t0)[0], mono)

            def f(t, Y, coef=coef):
                return rates(Y, *coef, 0.0, 0.0)
        else:

            def f(t, Y, g=seg):
                phi, dphi, ddphi = g.at(t)
                return rates(Y, *bm.coefficients(phi, mono), dphi, ddphi)

        # a locked segment has no active step: max_step() is inf there
        Y, _ = dp54(f, t0, t1, Y, rtol, atol, hmax=seg.max_step())
    return Y[:3]
