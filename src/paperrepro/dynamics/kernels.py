"""Fixed-step kernels for batched net motion (sweeps): numba for the x-gait, numpy for the y-gait reduction.

Method
------
* **Fixed steps aligned with the gait.** Every section between two of the
  gait's breakpoints is cut into equal steps of the 12-stage, order-8
  Dormand-Prince method (DOP853's tableau, used as a fixed-step method).  No
  step straddles a breakpoint, where the clamped logistic of Eq. 17 jumps by
  ~3.7e-6; stage times at a section's ends see the one-sided limit inside it.
* **Shared input, precomputed coefficients.** In an active section all
  parameter sets see the same ``phi(t)``, so Eq. 16's coefficients at every
  stage time are tabulated once per batch as ``C(phi(t)) @ B`` (the exact
  factorisation of :class:`paperrepro.dynamics.batch.BatchModel`, in a basis
  ``B`` of the batch's monomials ``m(mu, nu, d) = B w``, :func:`weights`); a
  stage then costs one ``12 x r`` contraction with the point's weights ``w``
  (``r <= 9``; 4 for a sweep at fixed ``mu``).  Active sections that repeat
  (the x-gait has each of its four transitions twice) share one table.
* **Per-point step counts.** ``rho`` = Frobenius norm of ``A_D`` (a bound on
  the drift's spectral radius, 1/s).  Locked sections (``phi`` constant,
  constant coefficients) take ``max(T / LOCKED_STEP, T rho / STABLE_HRHO)``
  steps for each point; active sections ``max(MIN_ACTIVE_STEPS, T / (ACTIVE_STEP
  tau), T rho_max / STABLE_HRHO)`` (``tau``: the step's transition time,
  :attr:`paperrepro.dynamics.gaits.Step.time_scale``), rounded up to a ladder
  so that points of similar stiffness share a table.  ``h rho <= 3`` stays
  well inside the order-8 method's real stability interval (~6.3).
* **Exact structure.** The y-gait's reduction (Eq. 25) is a linear scalar
  ODE: its locked sections are solved in closed form (``xi_y`` decays
  exponentially).  The x-gait's body dynamics keep the transport term
  ``omega (xi_y, -xi_x)`` in locked sections, which is not linear, so those
  are integrated too (with constant coefficients).

Accuracy (net motion, the paper's 32 x 32 grid, against DOP853 at ``rtol =
1e-11`` on an independent right-hand side): x-gait 4e-8, y-gait 1.3e-8;
``tests/test_kernels.py`` checks 1e-7 against the project's LSODA reference.

Numba is optional: :data:`HAVE_NUMBA` says whether the x-gait kernel can be
compiled (``cache=True``: compiled once per machine, about 5-10 s, then loaded
from the cache by every job's process, about 1-3 s with numba's import); without
it :func:`paperrepro.dynamics.batch.batch_net_motion` falls back to its adaptive
numpy integrator.  The y-gait reduction is plain numpy (a linear scalar ODE needs
only a few array operations per stage) and never imports numba.
"""

from __future__ import annotations

import importlib.util
import math

import numpy as np

from .body_frame import body_rows
from .final_state import final_state_kernel, warm_up_final_state, x_final_state
from .fixed_steps import LOCKED_STEP, MIN_ACTIVE_STEPS, compiled_kernel, layout, sections, stage_inputs, tableau

HAVE_NUMBA = importlib.util.find_spec("numba") is not None  # optional: without it sweeps use the adaptive integrator


def _kernel():
    """The compiled sweep kernel (:func:`paperrepro.dynamics.compiled.x_kernel`)."""
    return compiled_kernel("x")


__all__ = [
    "HAVE_NUMBA",
    "ACTIVE_STEP",
    "Y_ACTIVE_STEP",
    "LOCKED_STEP",
    "STABLE_HRHO",
    "tableau",
    "body_rows",
    "sections",
    "weights",
    "x_net_motion",
    "y_net_motion",
    "warm_up",
    "x_final_state",
    "warm_up_final_state",
    "final_state_kernel",
]

ACTIVE_STEP = 0.8  # active-section step of the x-gait kernel, in units of the transition time tau (1/s: logistic)
Y_MIN_ACTIVE_STEPS = 20
Y_ACTIVE_STEP = 1.0  # the same for the linear y-gait reduction (its error is ~1000x smaller at equal steps)
STABLE_HRHO = 3.0  # h * rho bound: well inside DOP853's real stability interval (~6.3), damping like exp(h lambda)


def weights(mono: np.ndarray, rtol: float = 1e-13) -> tuple[np.ndarray, np.ndarray]:
    """A basis of the batch's monomials: ``mono = basis @ w`` with ``basis`` (K, r), ``w`` (r, n).

    The sweep's points differ in ``nu`` and ``d`` only, so the nine monomials
    of :meth:`paperrepro.batch.BatchModel.monomials` span ``r = 4`` dimensions;
    a stage then contracts 4 weights instead of 9.  From the SVD, exact to
    rounding.
    """
    u, s, vt = np.linalg.svd(mono, full_matrices=False)
    r = max(1, int(np.sum(s > rtol * s[0]))) if s.size and s[0] > 0 else 1
    return np.ascontiguousarray(u[:, :r]), np.ascontiguousarray(s[:r, None] * vt[:r])


def _y_steps(locked, index, lengths, n_active, tab, lock_tab, w, A, b):
    """y-gait reduction ``y' = xi``, ``xi' = gamma xi + f`` (Eq. 25), vectorised over the batch with numpy.

    Closed form in locked sections; fixed DOP853-tableau steps in active ones.  ``tab``
    (n_active_sections, n_active, n_stages, 2, r) rows ``(gamma, f)``; ``lock_tab`` (n_locked, r).
    Plain numpy (a linear scalar ODE: a few array operations per stage), so no compile or numba start-up.
    """
    n = w.shape[1]
    ns = A.shape[0]
    y, xi = np.zeros(n), np.zeros(n)
    X = np.empty((ns, n))  # stage values of xi (the stage derivatives of y)
    D = np.empty((ns, n))  # stage derivatives of xi
    for sec in range(len(locked)):
        T, j = lengths[sec], index[sec]
        if locked[sec]:
            a = lock_tab[j] @ w
            aT = a * T
            growth = np.expm1(aT)
            small = np.abs(aT) <= 1e-12
            y += xi * np.where(small, T, growth / np.where(small, 1.0, a))
            xi *= 1.0 + growth
            continue
        h = T / n_active
        for step in range(n_active):
            G = tab[j, step] @ w  # (n_stages, 2, n)
            for i in range(ns):
                X[i] = xi + h * (A[i, :i] @ D[:i]) if i else xi
                D[i] = G[i, 0] * X[i] + G[i, 1]
            y += h * (b @ X)
            xi += h * (b @ D)
    return y


def _active_steps(secs, rho, active_step: float = ACTIVE_STEP, min_steps: int = MIN_ACTIVE_STEPS) -> np.ndarray:
    """Steps per active section for each point: accuracy (``active_step tau``, ``min_steps``) or stability.

    Rounded up to a ladder (1, 1.5, 2, 3, 4, ... times the accuracy count) so that few tables are needed.
    """
    active = [(t1 - t0, min(st.time_scale for st in seg.steps)) for t0, t1, seg, is_locked in secs if not is_locked]
    if not active:
        return np.ones(np.shape(rho), dtype=np.int64)
    base = max(max(math.ceil(length / (active_step * tau)), min_steps) for length, tau in active)
    need = max(length for length, _ in active) * np.asarray(rho) / STABLE_HRHO
    ladder = base * np.array([1, 1.5, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64])
    k = np.searchsorted(ladder, need)  # the first rung >= need
    steps = np.where(k < len(ladder), ladder[np.minimum(k, len(ladder) - 1)], np.ceil(need))
    return np.ceil(steps).astype(np.int64)


def x_net_motion(bm, gait, mono: np.ndarray) -> np.ndarray:
    """Net ``(x, y, theta)`` (m, m, rad) at the end of ``gait`` from rest, for every column of ``mono``.

    Parameters
    ----------
    bm : paperrepro.batch.BatchModel
        Factored Eq. 16 coefficients (its links).
    gait : paperrepro.gaits.Gait
    mono : ndarray, shape (9, n)
        :meth:`BatchModel.monomials` of the batch.

    Returns
    -------
    ndarray, shape (3, n)
    """
    A, b, c = tableau()
    basis, w = weights(mono)
    secs = sections(gait)
    locked, index, lengths = layout(secs)
    lock_phi = np.array([seg.offset for _, _, seg, is_locked in secs if is_locked])
    phis = np.concatenate([lock_phi, np.linspace(*_phi_range(secs), 9)])
    static = bm.kernel_rows(phis, 0 * phis, 0 * phis, basis)  # (n_phi, 12, r): locked coefficients
    rho = np.array([np.sqrt(((rows[:9] @ w) ** 2).sum(axis=0)) for rows in static])  # |A_D|_F: (n_phi, n)
    lock_len = lengths[locked][:, None]
    lock_steps = np.maximum(np.ceil(lock_len / LOCKED_STEP), np.ceil(lock_len * rho[: len(lock_phi)] / STABLE_HRHO))
    lock_steps = np.ascontiguousarray(lock_steps.astype(np.int64))
    lock_tab = np.ascontiguousarray(static[: len(lock_phi)])
    levels = _active_steps(secs, rho[len(lock_phi) :].max(axis=0, initial=0.0))
    out = np.empty((3, w.shape[1]))
    for n_active in np.unique(levels):
        sel = np.flatnonzero(levels == n_active)
        (phi, dphi, ddphi), act = stage_inputs(secs, int(n_active), c)
        tab = bm.kernel_rows(phi, dphi, ddphi, basis) if phi.size else np.zeros((1, 1, 1, 12, 1))
        sub = np.empty((3, len(sel)))
        _kernel()(
            locked,
            np.where(locked, index, act),
            lengths,
            int(n_active),
            tab,
            lock_tab,
            np.ascontiguousarray(lock_steps[:, sel]),
            np.ascontiguousarray(w[:, sel]),
            A,
            b,
            c,
            sub,
        )
        out[:, sel] = sub
    return out


def y_net_motion(bm, gait, mono: np.ndarray) -> np.ndarray:
    """Net ``y`` (m) of the symmetric-pad reduction (Eq. 25) for every column of ``mono`` (``y`` monomials)."""
    A, b, c = tableau()
    basis, w = weights(mono)
    secs = sections(gait)
    locked, index, lengths = layout(secs)
    lock_phi = np.array([seg.offset for _, _, seg, is_locked in secs if is_locked])
    grid = np.linspace(*_phi_range(secs), 9)
    rho = np.abs(bm.y_rows(grid, 0 * grid, 0 * grid, basis)[..., 0, :] @ w).max(axis=0, initial=0.0)
    lock_tab = np.ascontiguousarray(bm.y_rows(lock_phi, 0 * lock_phi, 0 * lock_phi, basis)[..., 0, :])
    levels = _active_steps(secs, rho, Y_ACTIVE_STEP, Y_MIN_ACTIVE_STEPS)
    out = np.empty(w.shape[1])
    for n_active in np.unique(levels):
        sel = np.flatnonzero(levels == n_active)
        (phi, dphi, ddphi), act = stage_inputs(secs, int(n_active), c)
        tab = bm.y_rows(phi, dphi, ddphi, basis) if phi.size else np.zeros((1, 1, 1, 2, 1))
        out[sel] = _y_steps(
            locked,
            np.where(locked, index, act),
            lengths,
            int(n_active),
            tab,
            lock_tab,
            np.ascontiguousarray(w[:, sel]),
            A,
            b,
        )
    return out


def _phi_range(secs) -> tuple[float, float]:
    """Smallest and largest ``phi`` (rad) over the sections (locked values and each active step's ends)."""
    vals = []
    for *_, seg, _locked in secs:
        vals.append(seg.offset)
        vals.extend(seg.offset + st.sign * v for st in seg.steps for v in (st.A, st.B))
    return min(vals), max(vals)


def warm_up() -> None:
    """Compile (or load from numba's cache) the x-gait kernel on a one-step problem."""
    A, b, c = tableau()
    flags, idx, lens = np.array([False]), np.zeros(1, np.int64), np.ones(1)
    _kernel()(
        flags,
        idx,
        lens,
        1,
        np.zeros((1, 1, len(c), 12, 1)),
        np.zeros((0, 12, 1)),
        np.zeros((0, 1), np.int64),
        np.ones((1, 1)),
        A,
        b,
        c,
        np.empty((3, 1)),
    )
