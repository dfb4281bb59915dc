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

import dataclasses
import importlib.util
import math

import numpy as np

HAVE_NUMBA = importlib.util.find_spec("numba") is not None  # optional: without it sweeps use the adaptive integrator
_COMPILED: dict = {}


def _compiled(group: str):
    """The numba kernel of ``group`` (:data:`paperrepro.dynamics.compiled.FUNCTIONS`), compiled or loaded on first use.

    numba is imported here, not with the module, so code that needs only the y-gait reduction (plain
    numpy) never pays numba's start-up (~1 s).  A damaged cache entry of the kernel or a callee would
    fail every call: it is removed first (:func:`paperrepro.dynamics.numba_cache.check_cache`).
    """
    if group not in _COMPILED:
        from paperrepro.dynamics import compiled  # numba's import (~1 s): only where a kernel runs

        from .numba_cache import check_cache

        functions = compiled.FUNCTIONS[group]
        check_cache(*(f.py_func for f in functions))
        _COMPILED[group] = functions[-1]
    return _COMPILED[group]


def _kernel():
    """The compiled sweep kernel (:func:`paperrepro.dynamics.compiled.x_kernel`)."""
    return _compiled("x")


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
MIN_ACTIVE_STEPS = 32  # per active section: the quintic reading's tau is (b - a)/5, too coarse a step alone
Y_MIN_ACTIVE_STEPS = 20
Y_ACTIVE_STEP = 1.0  # the same for the linear y-gait reduction (its error is ~1000x smaller at equal steps)
LOCKED_STEP = 1.0  # s: largest step in a locked section
STABLE_HRHO = 3.0  # h * rho bound: well inside DOP853's real stability interval (~6.3), damping like exp(h lambda)


def tableau():
    """The 12-stage order-8 Dormand-Prince tableau ``(A, b, c)`` (Hairer, Norsett and Wanner's DOP853).

    Copies of :mod:`paperrepro.dynamics.dop853`'s constants (no ``scipy.integrate`` import).
    """
    from paperrepro.dynamics import dop853

    return np.array(dop853.A), np.array(dop853.B), np.array(dop853.C)


def sections(gait) -> list[tuple]:
    """The gait's sections ``(t0, t1, segment, locked)`` between consecutive breakpoints."""
    out = []
    for t0, t1 in zip(gait.breaks[:-1], gait.breaks[1:]):
        seg = gait.segment(t0, t1)
        out.append((float(t0), float(t1), seg, not seg.steps))
    return out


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


def _layout(secs):
    """Section arrays for the kernels: locked flags, lengths (s), index of each locked section's table."""
    locked = np.array([s[3] for s in secs], dtype=np.bool_)
    index = np.zeros(len(secs), dtype=np.int64)
    index[locked] = np.arange(locked.sum())
    lengths = np.array([s[1] - s[0] for s in secs])
    return locked, index, lengths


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


_INSIDE = 1e-9  # s: stage times at a section's ends are evaluated this far inside it


def _stage_inputs(secs, n_active: int, c: np.ndarray):
    """``phi, dphi, ddphi`` at every stage time of the distinct active sections, and each section's table index.

    Sections that are the same step shifted in time (the x-gait repeats each
    of its four transitions twice) share one table.  Returns arrays of shape
    (n_distinct, n_active, n_stages) and the index (per section, -1 if locked).
    """
    keys, inputs, index = {}, [], []
    for t0, t1, seg, is_locked in secs:
        if is_locked:
            index.append(-1)
            continue
        shift = seg.steps[0].shift
        key = (
            round(t0 - shift, 9),
            round(t1 - shift, 9),
            round(seg.offset, 12),
            tuple(dataclasses.replace(st, shift=round(st.shift - shift, 9)) for st in seg.steps),
        )
        if key not in keys:
            keys[key] = len(inputs)
            h = (t1 - t0) / n_active
            t = t0 + (np.arange(n_active)[:, None] + c[None, :]) * h
            # the one-sided limits inside the section at its ends: the clamped logistic jumps at a breakpoint
            inputs.append(seg(np.clip(t, t0 + _INSIDE, t1 - _INSIDE)))
        index.append(keys[key])
    stacked = np.array(inputs).reshape(len(inputs), 3, n_active, len(c))
    return stacked.transpose(1, 0, 2, 3), np.array(index, dtype=np.int64)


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
    locked, index, lengths = _layout(secs)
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
        (phi, dphi, ddphi), act = _stage_inputs(secs, int(n_active), c)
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
    locked, index, lengths = _layout(secs)
    lock_phi = np.array([seg.offset for _, _, seg, is_locked in secs if is_locked])
    grid = np.linspace(*_phi_range(secs), 9)
    rho = np.abs(bm.y_rows(grid, 0 * grid, 0 * grid, basis)[..., 0, :] @ w).max(axis=0, initial=0.0)
    lock_tab = np.ascontiguousarray(bm.y_rows(lock_phi, 0 * lock_phi, 0 * lock_phi, basis)[..., 0, :])
    levels = _active_steps(secs, rho, Y_ACTIVE_STEP, Y_MIN_ACTIVE_STEPS)
    out = np.empty(w.shape[1])
    for n_active in np.unique(levels):
        sel = np.flatnonzero(levels == n_active)
        (phi, dphi, ddphi), act = _stage_inputs(secs, int(n_active), c)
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


# --- One parameter set, full final state and dissipated energy (the gait optimiser) ---------------------------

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
    return _compiled("energy")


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
        return secs, _layout(secs), lock_phi, active

    return _remember(gait, make)


def _cached_stage_inputs(gait, secs, n_active: int, c: np.ndarray):
    """:func:`_stage_inputs` of ``gait`` (its ``secs``), kept for the last few gaits and step counts."""
    return _remember((gait, n_active), lambda: _stage_inputs(secs, n_active, c))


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
        :func:`body_rows` reads them off a model.
    gait : paperrepro.dynamics.gaits.Gait
    active_step, min_steps, locked_step : float, int, float
        Step controls (see :func:`x_net_motion`; units of the transition time ``tau``, count, s).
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


# --- Eq. 16's body-frame coefficients, read off a model's right-hand side (both kernels' rows) ---------------

# Body velocities xi = (xi_x, xi_y, omega) at which the right-hand side is probed (:func:`body_rows`): rest, the
# unit vectors, their negatives and the pairwise sums fix an affine acceleration (the first four) and a quadratic
# dissipation rate (the first ten) exactly; the last probe checks both.
_PROBES = np.array(
    [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1], [1, 1, 0], [1, 0, 1], [0, 1, 1]]
    + [[0.3, -0.7, 0.45]],
    dtype=float,
)
_AFFINE_PROBES = np.array([0, 1, 2, 3, len(_PROBES) - 1])  # without the dissipation: the affine ones and the check


def _monomials(xi, degree: int) -> list:
    """``1, u, v, w`` (degree 1) and ``u^2, v^2, w^2, u v, u w, v w`` (degree 2) of ``xi = (u, v, w)``."""
    u, v, w = xi
    return [1.0, u, v, w] + ([u * u, v * v, w * w, u * v, u * w, v * w] if degree == 2 else [])


_AFFINE = np.linalg.inv([_monomials(p, 1) for p in _PROBES[:4]])  # probe values -> (F, dA/du, dA/dv, dA/dw)
_QUADRATIC = np.linalg.inv([_monomials(p, 2) for p in _PROBES[:10]])  # probe values -> the 10 coefficients
_STRUCTURE_TOL = 1e-9  # relative: the check probe's reconstruction error (rounding is ~1e-15)
_TWINS: dict = {}


def _numpy_twin(f):
    """``f`` (scalar code on floats through :mod:`math`) with numpy's ufuncs in place of math's: same code, arrays.

    The right-hand side is generated as scalar code (fastest per call for LSODA); re-binding the globals of a
    copy of the function (not of any module) evaluates the very same expressions over many ``phi`` at once.
    """
    import math
    import types

    hit = _TWINS.get(id(f))
    if hit is None or hit[0] is not f:
        g = dict(f.__globals__)
        for name in f.__code__.co_names:
            v = g.get(name)
            if v is math:
                g[name] = np
            elif callable(v) and v is getattr(math, name, None):
                g[name] = getattr(np, name)  # AttributeError: a math function numpy lacks
        hit = _TWINS[id(f)] = (f, types.FunctionType(f.__code__, g, f.__name__, f.__defaults__, f.__closure__))
    return hit[1]


def body_rows(model, robot, dissipation: bool = True):
    """``rows(phi, dphi, ddphi)`` for :func:`x_final_state` and :func:`final_state_kernel`, from the model's rhs.

    Eq. 16 in body velocities ``xi = (xi_x, xi_y, omega)``: the acceleration ``a = R(theta)^T (x_ddot,
    y_ddot), theta_ddot`` is affine in ``xi`` at given ``(phi, dphi, ddphi)``, ``a = D xi + F`` (friction is
    viscous, the ``omega dphi`` cross term is linear in ``omega``), and the dissipation rate ``2P`` is a
    quadratic form in the pad velocities, so quadratic in ``xi``.  Both are read off the model's own
    right-hand side at ``theta = 0`` and the body velocities :data:`_PROBES` (exact up to rounding), and
    checked at one more ``xi``: a model without this structure raises instead of being integrated wrongly.

    Parameters
    ----------
    model : CompiledModel or GeneratedModel
        The two-link model (its ``rhs_kernel``).
    robot : Robot
        Links and pads.
    dissipation : bool
        Read the dissipation rate too; without it (a planner needs no energy) only the four affine probes
        and the check probe are evaluated and the last 10 columns are zero.

    Returns
    -------
    callable
        ``rows(phi, dphi, ddphi)`` -> array ``phi.shape + (22,)``: ``D`` (3x3 row-major, 1/s), ``F`` (3),
        then the dissipation rate's ``c, l_x, l_y, l_w, Q_xx, Q_yy, Q_ww, Q_xy, Q_xw, Q_yw``.

    Raises
    ------
    ValueError
        If the check probe disagrees with the affine/quadratic reconstruction (relative 1e-9).
    """
    f, last = model.rhs_kernel(robot.values())
    f = _numpy_twin(f)
    probes = _PROBES if dissipation else _PROBES[_AFFINE_PROBES]
    n_probe = len(probes)
    zero = np.zeros((n_probe, 1))
    state = [zero, zero, zero, *(probes[:, j : j + 1] for j in range(3)), zero, zero]

    def rows(phi, dphi, ddphi):
        shape = np.shape(phi)
        p, dp, ddp = (np.reshape(np.asarray(v, dtype=float), (1, -1)) for v in (phi, dphi, ddphi))
        n = p.shape[1]
        out = f(state, [p], [dp], [ddp], last)
        acc = np.empty((n_probe, 3, n))  # body-frame accelerations at theta = 0 (R = 1)
        for i in range(3):
            acc[:, i] = out[3 + i]
        lin = (_AFFINE @ acc[:4].reshape(4, -1)).reshape(4, 3, n)  # F, then column j of D
        res = np.zeros((n, N_STATE_ROWS))
        res[:, :9] = lin[1:].transpose(2, 1, 0).reshape(n, 9)  # D[i, j] = d a_i / d xi_j, row-major
        res[:, 9:12] = lin[0].T
        if dissipation:
            diss = np.empty((n_probe, n))
            diss[:] = out[6]
            quad = _QUADRATIC @ diss[:10]
            _check_structure(lin, acc[-1], quad, diss[-1])
            res[:, 12:] = quad.T
        else:
            _check_structure(lin, acc[-1])
        return res.reshape(shape + (N_STATE_ROWS,))

    return rows


def _check_structure(lin: np.ndarray, acc: np.ndarray, quad=None, diss=None) -> None:
    """Raise unless ``lin`` (4, 3, n) reproduces ``acc`` (3, n), and ``quad`` (10, n) ``diss`` (n), at the check probe."""
    xi = _PROBES[-1]
    err = np.abs(np.tensordot(_monomials(xi, 1), lin, 1) - acc).max(axis=0) / (1.0 + np.abs(lin).max(axis=(0, 1)))
    what = "affine in the body velocities (acceleration)"
    if quad is not None:
        err_e = np.abs(np.array(_monomials(xi, 2)) @ quad - diss) / (1.0 + np.abs(quad).max(axis=0))
        err = np.maximum(err, err_e)
        what += " and quadratic (dissipation rate)"
    if err.max(initial=0.0) > _STRUCTURE_TOL:
        raise ValueError(f"the model's right-hand side is not {what}; the fixed-step kernel does not apply")
