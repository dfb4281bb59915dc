"""Batched integration: many parameter sets of the same gait, integrated together.

Why it is fast and where it is exact
------------------------------------
* **Shared input.** Every parameter set follows the same ``phi(t)``, so all of
  them can share one time grid; each stage evaluates the derived coefficients
  of Eq. 16 once with a scalar ``phi`` and parameter *arrays* (numpy
  broadcasting), i.e. a few array operations per stage for the whole batch.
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
  sections, so those are integrated, with coefficients evaluated once.

Error control: an embedded Dormand-Prince 5(4) pair with one adaptive step for
the whole batch, accepted when the largest scaled error over all parameter
sets is below 1 (``rtol``, ``atol``), so every member meets the tolerance.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .derivation import UPMDerivation, coefficient_table
from .gaits import Gait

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


def dp54(f, t0: float, t1: float, y0: np.ndarray, rtol: float, atol: float, h0: float | None = None,
         max_steps: int = 200_000):
    """Integrate ``y' = f(t, y)`` for a batch (``y`` of shape (n_state, n_batch)) from ``t0`` to ``t1``.

    One step size for the whole batch; a step is accepted when the largest
    RMS-scaled error estimate over the batch is <= 1.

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
    h = h0 or min(0.05, t1 - t0)
    n = 0
    while t < t1:
        if n > max_steps:
            raise RuntimeError(f"batched integration exceeded {max_steps} steps at t = {t:.4f} s")
        h = min(h, t1 - t)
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
        fac = 0.9 * en ** -0.2 if en > 0 else 5.0
        h *= min(5.0, max(0.2, fac))
        if h < 1e-12 * max(1.0, abs(t)):
            raise RuntimeError(f"batched integration step size underflow at t = {t:.4f} s")
    return y, n


class BatchModel:
    """Vectorised coefficients of Eq. 16 (scalar ``phi``, parameter arrays) for two links."""

    def __init__(self, der: UPMDerivation):
        if der.m != 1:
            raise ValueError("batched sweeps are implemented for two links")
        self.der = der
        params = der.param_symbols()
        phi = der.phi[0]
        exprs = list(der.drift) + list(der.push)
        cross = [der.cross.get((2, "dphi1", "omega"), sp.Integer(0)), der.cross.get((2, "dphi1", "dphi1"), sp.Integer(0))]
        self._coef = sp.lambdify([phi, params], exprs + cross, modules="numpy", cse=True)
        # y-gait reduction: verify symbolically that symmetric pads decouple x and theta
        rows = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der, "d1=-d2")}
        needed_zero = [("x", "drift_y"), ("x", "push_dphi1"), ("x", "push_ddphi1"), ("theta", "drift_y"),
                       ("theta", "push_dphi1"), ("theta", "push_ddphi1"), ("y", "cross_dphi1_theta"),
                       ("y", "cross_dphi1_dphi1"), ("x", "cross_dphi1_dphi1"), ("theta", "cross_dphi1_dphi1")]
        self.symmetric_pads_decouple = all(rows[k] == 0 for k in needed_zero)
        self._y_coef = sp.lambdify([phi, params], [der.drift[1, 1], der.push[1, 0], der.push[1, 1]],
                                   modules="numpy", cse=True)

    def coefficients(self, phi: float, P: list):
        """``(A_D (3x3), A_P (3x2), cross_omega, cross_dphi2)``, each entry broadcast to the batch."""
        v = self._coef(phi, P)
        n = np.broadcast(*P).shape
        v = [np.broadcast_to(np.asarray(x, dtype=float), n) for x in v]
        return np.array(v[:9]).reshape(3, 3, -1), np.array(v[9:15]).reshape(3, 2, -1), v[15], v[16]


def _param_arrays(robots: dict) -> list:
    """Flat parameter list (order of ``param_symbols``) of arrays, from per-link arrays."""
    out = []
    for key in ("M", "J", "L", "mu", "nu", "d"):
        out.extend(np.asarray(v, dtype=float) for v in robots[key])
    return out


def batch_net_motion(bm: BatchModel, gait: Gait, robots: dict, rtol: float = 1e-10, atol: float = 1e-12,
                     symmetric_pads: bool = False) -> np.ndarray:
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

        def f(t, Y):
            phi, dphi, ddphi = gait.at(t)
            a, b, c = (np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in bm._y_coef(phi, P))
            return np.array([Y[1], a * Y[1] + b * dphi + c * ddphi])

        for t0, t1 in zip(breaks[:-1], breaks[1:]):
            if is_locked(t0, t1):
                phi = gait.at(t0)[0]
                a = np.broadcast_to(np.asarray(bm._y_coef(phi, P)[0], dtype=float), (n,))
                T = t1 - t0
                growth = np.expm1(a * T)
                ratio = np.where(np.abs(a * T) > 1e-12, growth / np.where(a == 0, 1, a), T)
                Y = np.array([Y[0] + Y[1] * ratio, Y[1] * (1 + growth)])
            else:
                Y, _ = dp54(f, t0, t1, Y, rtol, atol)
        return np.vstack([np.zeros(n), Y[0], np.zeros(n)])

    Y = np.zeros((6, n))  # (x, y, theta, xi_x, xi_y, omega)

    def rates(Y, AD, AP, cw, cpp, dphi, ddphi):
        xi = Y[3:6]
        acc = np.einsum("ijn,jn->in", AD, xi) + AP[:, 0] * dphi + AP[:, 1] * ddphi
        acc[2] = acc[2] + cw * dphi * xi[2] + cpp * dphi * dphi
        c, s = np.cos(Y[2]), np.sin(Y[2])
        return np.array([
            c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2],
            acc[0] + xi[2] * xi[1], acc[1] - xi[2] * xi[0], acc[2],
        ])

    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        if is_locked(t0, t1):
            phi = gait.at(t0)[0]
            coef = bm.coefficients(phi, P)

            def f(t, Y, coef=coef):
                return rates(Y, *coef, 0.0, 0.0)
        else:

            def f(t, Y):
                phi, dphi, ddphi = gait.at(t)
                return rates(Y, *bm.coefficients(phi, P), dphi, ddphi)

        Y, _ = dp54(f, t0, t1, Y, rtol, atol)
    return Y[:3]
