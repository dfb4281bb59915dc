"""The shape input (Eq. 1, Eq. 17) and the computed torque that makes the hinges follow it.

``beta_j = n_L phi_j(t)``.  The hinge accelerations respond linearly to the hinge torques,
``beta_ddot = a_0 + G tau`` with ``G`` the hinge block of ``M^-1``; the torque is solved for the
demanded ``beta_ddot = n_L phi_ddot + k_d (n_L phi_dot - beta_dot) + k_p (n_L phi - beta)``
(:func:`torque_kernel`).  A project ``Gait`` is a sum of steps; :func:`step_table` lays them out for
:func:`inputs_kernel`, which evaluates ``(phi, phi_dot, phi_ddot)`` with the same formulas as
``Step.at`` (compiled by numba, so the callback at every RK4 stage stays cheap).
"""

from __future__ import annotations

import numpy as np

from paperrepro.dynamics.numba_cache import njit_cached

__all__ = ["step_table", "inputs_kernel", "inputs_series", "torque_kernel", "track_kernel", "compile_kernels"]

_KINDS = {"logistic": 0, "logistic_normalised": 1, "quintic": 2}
"""Codes of the readings of Eq. (17) (:data:`paperrepro.dynamics.gaits.SIGMOIDS`) in :func:`step_table`."""


def step_table(pieces):
    """Offsets ``(k,)`` and a step table ``(rows, 9)`` of the inputs for :func:`inputs_kernel`, or ``None``.

    A row is ``(input j, a, b, A, B, s, shift, sign, reading code)`` of one :class:`~paperrepro.dynamics.gaits.Step`;
    ``None`` when an input is not a project ``Gait`` of known readings (then ``Gait.at``-like calls are used).
    """
    rows = []
    for j, g in enumerate(pieces):
        if not hasattr(g, "steps") or not all(getattr(st, "kind", None) in _KINDS for st in g.steps):
            return None
        rows += [[j, st.a, st.b, st.A, st.B, st.s, st.shift, st.sign, _KINDS[st.kind]] for st in g.steps]
    offsets = np.array([float(g.offset) for g in pieces])
    return offsets, np.array(rows, dtype=float).reshape(-1, 9)


def inputs_kernel(t, offsets, table, scale, out):
    """``out = scale * (phi, phi_dot, phi_ddot)`` (3, k) at ``t``: the sum of the table's steps, as ``Step.at``."""
    for j in range(out.shape[1]):
        out[0, j] = offsets[j]
        out[1, j] = 0.0
        out[2, j] = 0.0
    for r in range(table.shape[0]):
        j = int(table[r, 0])
        a, b, lo_val, hi_val, s, sign = table[r, 1], table[r, 2], table[r, 3], table[r, 4], table[r, 5], table[r, 7]
        u = t - table[r, 6]
        if u <= a:
            out[0, j] += sign * lo_val
            continue
        if u >= b:
            out[0, j] += sign * hi_val
            continue
        if table[r, 8] == 2.0:  # quintic
            w = b - a
            x = (u - a) / w
            g = x**3 * (10.0 - 15.0 * x + 6.0 * x * x)
            dg = 30.0 * x * x * (1.0 - x) ** 2 / w
            ddg = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (w * w)
        else:
            g = 0.5 * (1.0 + np.tanh(0.5 * s * (u - 0.5 * (a + b))))
            dg = s * g * (1.0 - g)
            ddg = s * s * g * (1.0 - g) * (1.0 - 2.0 * g)
            if table[r, 8] == 1.0:  # logistic_normalised
                edge = 1.0 / (1.0 + np.exp(s * 0.5 * (b - a)))
                span = 1.0 - 2.0 * edge
                g, dg, ddg = (g - edge) / span, dg / span, ddg / span
        k = sign * (hi_val - lo_val)
        out[0, j] += sign * lo_val + k * g
        out[1, j] += k * dg
        out[2, j] += k * ddg
    for j in range(out.shape[1]):
        out[0, j] *= scale
        out[1, j] *= scale
        out[2, j] *= scale


def inputs_series(times, lo, hi, offsets, table, scale, out):
    """``out[i] = scale * (phi, phi_dot, phi_ddot)`` (3, k) at ``times[i]`` clamped to ``[lo, hi]``.

    :func:`inputs_kernel` at every time, as :meth:`MujocoRobot.desired` does for one.
    """
    for i in range(times.size):
        t = min(max(times[i], lo), hi)
        inputs_kernel(t, offsets, table, scale, out[i])


def torque_kernel(a0, gain, qpos, qvel, hinge_q, hinge_v, desired, kp, kd, qfrc, torque):
    """Computed torque: solve ``gain @ tau = demand - a0[hinge]`` (Gaussian elimination, k <= a few).

    ``desired`` rows are ``beta, beta_dot, beta_ddot`` (rad, rad/s, rad/s^2) per hinge.  Writes the
    torques (N m) into ``qfrc`` and ``torque``; returns the input power ``tau . beta_dot`` (W).
    """
    k = hinge_v.size
    a = gain.copy()
    rhs = np.empty(k)
    for j in range(k):
        q, v = qpos[hinge_q[j]], qvel[hinge_v[j]]
        rhs[j] = desired[2, j] + kd * (desired[1, j] - v) + kp * (desired[0, j] - q) - a0[hinge_v[j]]
    for c in range(k):
        for r in range(c + 1, k):
            f = a[r, c] / a[c, c]
            for cc in range(c, k):
                a[r, cc] -= f * a[c, cc]
            rhs[r] -= f * rhs[c]
    power = 0.0
    for c in range(k - 1, -1, -1):
        acc = rhs[c]
        for cc in range(c + 1, k):
            acc -= a[c, cc] * torque[cc]
        torque[c] = acc / a[c, c]
    for j in range(k):
        qfrc[hinge_v[j]] = torque[j]
        power += torque[j] * qvel[hinge_v[j]]
    return power


def track_kernel(
    t, lo, hi, offsets, table, scale, desired, a0, gain, qpos, qvel, hinge_q, hinge_v, kp, kd, qfrc, torque
):
    """:func:`inputs_kernel` at ``t`` clamped to ``[lo, hi]``, then :func:`torque_kernel`: one compiled call.

    The control callback runs at every RK4 stage (~0.4 million times per x-gait) and each call into a
    compiled function costs ~0.9 us of dispatch, so the input and the torque are one call.  Same
    operations in the same order as :meth:`MujocoRobot.desired` followed by :func:`torque_kernel`.
    Returns the input power ``tau . beta_dot`` (W).
    """
    inputs_kernel(min(max(t, lo), hi), offsets, table, scale, desired)
    return torque_kernel(a0, gain, qpos, qvel, hinge_q, hinge_v, desired, kp, kd, qfrc, torque)


_compiled = False


def compile_kernels() -> None:
    """Compile :func:`inputs_kernel`, :func:`inputs_series`, :func:`torque_kernel`, :func:`track_kernel` with numba, once.

    ``cache=True``: loaded from ``__pycache__`` after the first run; without numba the same code runs
    interpreted.
    """
    global inputs_kernel, inputs_series, torque_kernel, track_kernel, _compiled
    if _compiled:
        return
    _compiled = True
    # inputs_series and track_kernel call the other two: numba resolves those globals at their first call
    compiled = njit_cached(inputs_kernel, torque_kernel, inputs_series, track_kernel)
    if compiled is not None:
        inputs_kernel, torque_kernel, inputs_series, track_kernel = compiled
