"""One parameter set through a gait with the fixed-step method: final state and dissipated energy (the optimiser).

The sweep kernel's method (:mod:`paperrepro.dynamics.fixed_steps`) for one point and the whole
state ``x, y, theta, xi, E_d``, its step bound chosen for accuracy, on the body-frame rows of
:func:`paperrepro.dynamics.body_frame.body_rows`.
"""

from __future__ import annotations

import math

import numpy as np

from .fixed_steps import LOCKED_STEP, MIN_ACTIVE_STEPS, compiled_kernel, layout, sections, stage_inputs, tableau

__all__ = [
    "FINAL_ACTIVE_STEP",
    "FINAL_HRHO",
    "N_STATE_ROWS",
    "x_final_state",
    "warm_up_final_state",
    "final_state_kernel",
]

FINAL_ACTIVE_STEP = 0.6  # x_final_state: active-section step (units of tau)
FINAL_HRHO = 0.5  # x_final_state: h * rho bound for accuracy, not only stability (decay per step e^{-0.5})
N_STATE_ROWS = 22  # per stage: D (3x3 row-major), F (3), and the 10 coefficients of the dissipation rate


def final_state_kernel():
    """The compiled kernel of :func:`x_final_state`, for callers that lay out their own sections.

    Signature ``(locked, index, lengths, n_active, tab, lock_tab, lock_steps, A, b, out, y0, trace)`` as
    :func:`paperrepro.dynamics.compiled.x_energy_kernel`; :class:`paperrepro.studies.segments.Evaluator`
    keeps its stage tables per segment and calls it directly.
    """
    return _energy_kernel()


def _energy_kernel():
    """The compiled :func:`paperrepro.dynamics.compiled.x_energy_kernel`."""
    return compiled_kernel("energy")


_LAYOUTS: dict = {}  # gait -> its sections and layout, and (gait, n_active) -> stage inputs: a few recent ones


def _remember(key, make):
    if key not in _LAYOUTS:
        if len(_LAYOUTS) > 16:
            _LAYOUTS.clear()
        _LAYOUTS[key] = make()
    return _LAYOUTS[key]


def _gait_layout(gait):
    """Sections of ``gait``, their :func:`_layout`, the locked values of ``phi`` and ``(length, tau)`` per active one.

    Kept for the last few gaits: an optimiser's finite-difference steps in the pads reuse the gait.
    """

    def make():
        secs = sections(gait)
        lock_phi = np.array([seg.offset for _, _, seg, is_locked in secs if is_locked])
        active = [(t1 - t0, min(st.time_scale for st in seg.steps)) for t0, t1, seg, is_locked in secs if not is_locked]
        return secs, layout(secs), lock_phi, active

    return _remember(gait, make)


def _cached_stage_inputs(gait, secs, n_active: int, c: np.ndarray):
    """:func:`stage_inputs` of ``gait`` (its ``secs``), kept for the last few gaits and step counts."""
    return _remember((gait, n_active), lambda: stage_inputs(secs, n_active, c))


def x_final_state(
    rows,
    gait,
    active_step: float = FINAL_ACTIVE_STEP,
    min_steps: int = MIN_ACTIVE_STEPS,
    locked_step: float = LOCKED_STEP,
    hrho: float = FINAL_HRHO,
) -> np.ndarray:
    """Final state and dissipated energy of ONE parameter set after ``gait``, from rest at the origin.

    The sweep kernel's method (fixed DOP853-tableau steps aligned with the gait's breakpoints, repeated
    active sections tabulated once) for one point and the whole state, with the step bound ``h rho <= hrho``
    chosen for accuracy (``rho`` the Frobenius norm of ``D`` at every stage and locked value of ``phi``):
    ``h rho = 3`` is stable but errs by 1e-5 in ``x`` after a fast stroke (the decay across a locked section).

    Parameters
    ----------
    rows : callable
        ``rows(phi, dphi, ddphi)`` -> array ``phi.shape + (22,)``: Eq. 16's body-frame coefficients
        ``D`` (3x3 row-major, 1/s; the ``omega dphi`` cross term included) and ``F`` (3) of ``xi_dot =
        D xi + F + omega (xi_y, -xi_x, 0)``, then the dissipation rate ``2P`` (W) as a quadratic in ``xi``:
        ``c, l_x, l_y, l_w, Q_xx, Q_yy, Q_ww, Q_xy, Q_xw, Q_yw`` (:func:`paperrepro.dynamics.compiled.energy_rates`);
        :func:`paperrepro.dynamics.body_frame.body_rows` reads them off a model.
    gait : paperrepro.dynamics.gaits.Gait
    active_step, min_steps, locked_step : float, int, float
        Step controls (see :func:`paperrepro.dynamics.kernels.x_net_motion`; units of the transition time ``tau``, count, s).
    hrho : float
        Largest ``h rho`` in any section (default :data:`FINAL_HRHO`).

    Returns
    -------
    ndarray, shape (7,)
        ``x, y, theta`` (m, m, rad), body velocities ``xi_x, xi_y, omega`` (m/s, m/s, rad/s), ``E_d`` (J).
    """
    A, b, c = tableau()
    secs, (locked, index, lengths), lock_phi, active = _gait_layout(gait)
    longest = max((length for length, _ in active), default=0.0)
    n_active = max([math.ceil(length / (active_step * tau)) for length, tau in active] + [min_steps])
    n_lock = len(lock_phi)
    for attempt in range(3):  # more steps if h rho > hrho on the stage coefficients (the omega dphi term included)
        (phi, dphi, ddphi), act = _cached_stage_inputs(gait, secs, n_active, c)
        zero = np.zeros(n_lock)
        coef = np.asarray(
            rows(
                np.concatenate([lock_phi, phi.ravel()]),
                np.concatenate([zero, dphi.ravel()]),
                np.concatenate([zero, ddphi.ravel()]),
            ),
            dtype=float,
        )  # (n_lock + n_stage, 22): one call for the locked sections and every stage
        rho = np.sqrt((coef[:, :9] ** 2).sum(axis=1))  # |D|_F (1/s), a bound on the spectral radius
        need = math.ceil(longest * rho[n_lock:].max(initial=0.0) / hrho)
        if need <= n_active or attempt == 2:  # the tables stay those of n_active steps
            break
        n_active = need
    tab = coef[n_lock:].reshape(phi.shape + (N_STATE_ROWS,)) if phi.size else np.zeros((1, 1, len(c), N_STATE_ROWS))
    lock_len = lengths[locked]
    lock_steps = np.maximum(np.ceil(lock_len / locked_step), np.ceil(lock_len * rho[:n_lock] / hrho))
    out = np.empty(7)
    _energy_kernel()(
        locked,
        np.where(locked, index, act),
        lengths,
        n_active,
        np.ascontiguousarray(tab),
        np.ascontiguousarray(coef[:n_lock]),
        np.ascontiguousarray(lock_steps.astype(np.int64)),
        A,
        b,
        out,
        np.zeros(7),
        np.zeros((0, 7)),
    )
    return out


def warm_up_final_state() -> None:
    """Compile (or load from numba's cache) the :func:`x_final_state` kernel on a one-step problem."""
    A, b, _ = tableau()
    _energy_kernel()(
        np.array([False]),
        np.zeros(1, np.int64),
        np.ones(1),
        1,
        np.zeros((1, 1, len(b), N_STATE_ROWS)),
        np.zeros((0, N_STATE_ROWS)),
        np.zeros(0, np.int64),
        A,
        b,
        np.empty(7),
        np.zeros(7),
        np.zeros((0, 7)),
    )
