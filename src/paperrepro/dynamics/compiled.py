"""The numba kernels of :mod:`paperrepro.dynamics.kernels`: fixed-step DOP853 over Eq. 16 in the body frame.

Importing this module imports numba (about 1 s): :mod:`paperrepro.dynamics.kernels` does so only when a
kernel is called, after :func:`paperrepro.dynamics.numba_cache.check_cache` has removed any damaged cache
entry of :data:`FUNCTIONS` (``cache=True``: compiled once per machine, then loaded by every process).

Both kernels take the body-frame coefficients of :func:`paperrepro.dynamics.body_frame.body_rows` (the
first 12 of each row: ``D`` row-major, ``F``) and share one right-hand side, :func:`body_rates`, and one Runge-Kutta stage and step (:func:`stage_state`,
:func:`advance`);
:func:`x_energy_kernel` also integrates the dissipation rate (:func:`energy_rates`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = [
    "FUNCTIONS",
    "body_rates",
    "energy_rates",
    "contract",
    "stage_state",
    "advance",
    "x_kernel",
    "x_energy_kernel",
]


@njit(cache=True)
def body_rates(y, coef, out):
    """Eq. 16 in the body frame: ``g_dot = R(theta) xi``, ``xi_dot = D xi + F + omega (xi_y, -xi_x, 0)``.

    ``y = (x, y, theta, xi_x, xi_y, omega, ...)``, ``coef = (D (3x3 row-major), F (3), ...)``; writes
    ``out[0:6]``.
    """
    c = math.cos(y[2])
    s = math.sin(y[2])
    u, v, w = y[3], y[4], y[5]
    out[0] = c * u - s * v
    out[1] = s * u + c * v
    out[2] = w
    out[3] = coef[0] * u + coef[1] * v + coef[2] * w + coef[9] + w * v
    out[4] = coef[3] * u + coef[4] * v + coef[5] * w + coef[10] - w * u
    out[5] = coef[6] * u + coef[7] * v + coef[8] * w + coef[11]


@njit(cache=True)
def energy_rates(y, coef, out):
    """:func:`body_rates` and the dissipation rate ``E_dot = 2 P`` (``out[6]``) from ``coef`` (22).

    ``E_dot = c + l . xi + Q_xx u^2 + Q_yy v^2 + Q_ww w^2 + Q_xy u v + Q_xw u w + Q_yw v w`` with
    ``xi = (u, v, w)`` and ``coef[12:] = (c, l, Q_xx, Q_yy, Q_ww, Q_xy, Q_xw, Q_yw)``.
    """
    body_rates(y, coef, out)
    u, v, w = y[3], y[4], y[5]
    out[6] = (
        coef[12]
        + coef[13] * u
        + coef[14] * v
        + coef[15] * w
        + coef[16] * u * u
        + coef[17] * v * v
        + coef[18] * w * w
        + coef[19] * u * v
        + coef[20] * u * w
        + coef[21] * v * w
    )


@njit(cache=True)
def contract(tab, w, p, out):
    """``out[row] = sum_q tab[row, q] w[q, p]``: one point's coefficients from a table row block."""
    for row in range(tab.shape[0]):
        acc = 0.0
        for q in range(tab.shape[1]):
            acc += tab[row, q] * w[q, p]
        out[row] = acc


@njit(cache=True)
def stage_state(y, k, A, i, h, out):
    """``out = y + h sum_{q < i} A[i, q] k[q]``: the state at stage ``i`` of an explicit Runge-Kutta step."""
    for m in range(y.shape[0]):
        acc = y[m]
        for q in range(i):
            acc += h * A[i, q] * k[q, m]
        out[m] = acc


@njit(cache=True)
def advance(y, k, b, h):
    """``y += h sum_q b[q] k[q]``: the Runge-Kutta step from its stage rates ``k`` (in place)."""
    for m in range(y.shape[0]):
        acc = 0.0
        for q in range(k.shape[0]):
            acc += b[q] * k[q, m]
        y[m] += h * acc


@njit(cache=True)
def x_kernel(locked, index, lengths, n_active, tab, lock_tab, lock_steps, w, A, b, c, out):
    """Net motion of every point of a sweep (fixed-step DOP853 tableau; :mod:`paperrepro.dynamics.kernels`).

    ``tab`` (n_active_sections, n_active, n_stages, 12, r), ``lock_tab`` (n_locked, 12, r),
    ``lock_steps`` (n_locked, n_points), ``w`` (r, n_points), ``out`` (3, n_points).
    """
    ns = A.shape[0]
    y = np.empty(6)
    yi = np.empty(6)
    k = np.empty((ns, 6))
    coef = np.empty(12)
    for p in range(w.shape[1]):
        y[:] = 0.0
        for sec in range(locked.shape[0]):
            j = index[sec]
            if locked[sec]:
                contract(lock_tab[j], w, p, coef)
                n = lock_steps[j, p]
            else:
                n = n_active
            h = lengths[sec] / n
            for step in range(n):
                for i in range(ns):
                    stage_state(y, k, A, i, h, yi)
                    if not locked[sec]:
                        contract(tab[j, step, i], w, p, coef)
                    body_rates(yi, coef, k[i])
                advance(y, k, b, h)
        out[0, p] = y[0]
        out[1, p] = y[1]
        out[2, p] = y[2]


@njit(cache=True)
def x_energy_kernel(locked, index, lengths, n_active, tab, lock_tab, lock_steps, A, b, out, y0, trace):
    """Final ``(x, y, theta, xi_x, xi_y, omega, E_d)`` of one parameter set from ``y0`` (fixed-step DOP853 tableau).

    ``tab`` (n_active_sections, n_active, n_stages, 22) stage coefficients, ``lock_tab``
    (n_locked, 22), ``lock_steps`` (n_locked,), ``out`` (7,), ``y0`` (7,) the state at the start (zeros:
    from rest).  ``trace`` (n_sections, 7) receives the state at the end of every section, or is
    ``(0, 7)`` for none: a later call from one of those states continues with the same numbers.
    """
    ns = A.shape[0]
    y = np.empty(7)
    for m in range(7):
        y[m] = y0[m]
    keep = trace.shape[0] > 0
    yi = np.empty(7)
    k = np.empty((ns, 7))
    for sec in range(locked.shape[0]):
        j = index[sec]
        n = lock_steps[j] if locked[sec] else n_active
        h = lengths[sec] / n
        for step in range(n):
            for i in range(ns):
                stage_state(y, k, A, i, h, yi)
                if locked[sec]:
                    energy_rates(yi, lock_tab[j], k[i])
                else:
                    energy_rates(yi, tab[j, step, i], k[i])
            advance(y, k, b, h)
        if keep:
            for m in range(7):
                trace[sec, m] = y[m]
    for m in range(7):  # not out[:] = y: its shape check would compile numba's string formatting (~3 s)
        out[m] = y[m]


FUNCTIONS = {
    "x": (body_rates, contract, stage_state, advance, x_kernel),
    "energy": (body_rates, energy_rates, stage_state, advance, x_energy_kernel),
}
"""Kernel group -> the compiled functions it calls (callees first), whose cache entries are checked before use."""
