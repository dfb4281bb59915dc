"""The fixed-step method shared by the compiled kernels: DOP853's tableau on sections aligned with the gait.

Every section between two of the gait's breakpoints is cut into equal steps of the 12-stage, order-8
Dormand-Prince method; no step straddles a breakpoint (where the clamped logistic of Eq. 17 jumps by
~3.7e-6), and stage times at a section's ends see the one-sided limit inside it.  The sweeps'
kernels (:mod:`paperrepro.dynamics.kernels`) and the optimiser's (:mod:`paperrepro.dynamics.final_state`)
lay their sections out here and load their compiled code through :func:`compiled_kernel`.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import dop853
from .numba_cache import check_cache

__all__ = [
    "MIN_ACTIVE_STEPS",
    "LOCKED_STEP",
    "INSIDE",
    "compiled_kernel",
    "tableau",
    "sections",
    "layout",
    "stage_inputs",
]

MIN_ACTIVE_STEPS = 32  # per active section: the quintic reading's tau is (b - a)/5, too coarse a step alone
LOCKED_STEP = 1.0  # s: largest step in a locked section
_COMPILED: dict = {}


def compiled_kernel(group: str):
    """The numba kernel of ``group`` (:data:`paperrepro.dynamics.compiled.FUNCTIONS`), compiled or loaded on first use.

    numba is imported here, not with the module, so code that needs only the y-gait reduction (plain
    numpy) never pays numba's start-up (~1 s).  A damaged cache entry of the kernel or a callee would
    fail every call: it is removed first (:func:`paperrepro.dynamics.numba_cache.check_cache`).
    """
    if group not in _COMPILED:
        from paperrepro.dynamics import compiled  # numba's import (~1 s): only where a kernel runs

        functions = compiled.FUNCTIONS[group]
        check_cache(*(f.py_func for f in functions))
        _COMPILED[group] = functions[-1]
    return _COMPILED[group]


def tableau():
    """The 12-stage order-8 Dormand-Prince tableau ``(A, b, c)`` (Hairer, Norsett and Wanner's DOP853).

    Copies of :mod:`paperrepro.dynamics.dop853`'s constants (no ``scipy.integrate`` import).
    """
    return np.array(dop853.A), np.array(dop853.B), np.array(dop853.C)


def sections(gait) -> list[tuple]:
    """The gait's sections ``(t0, t1, segment, locked)`` between consecutive breakpoints."""
    out = []
    for t0, t1 in zip(gait.breaks[:-1], gait.breaks[1:]):
        seg = gait.segment(t0, t1)
        out.append((float(t0), float(t1), seg, not seg.steps))
    return out


def layout(secs):
    """Section arrays for the kernels: locked flags, lengths (s), index of each locked section's table."""
    locked = np.array([s[3] for s in secs], dtype=np.bool_)
    index = np.zeros(len(secs), dtype=np.int64)
    index[locked] = np.arange(locked.sum())
    lengths = np.array([s[1] - s[0] for s in secs])
    return locked, index, lengths


INSIDE = 1e-9  # s: stage times at a section's ends are evaluated this far inside it


def stage_inputs(secs, n_active: int, c: np.ndarray):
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
            inputs.append(seg(np.clip(t, t0 + INSIDE, t1 - INSIDE)))
        index.append(keys[key])
    stacked = np.array(inputs).reshape(len(inputs), 3, n_active, len(c))
    return stacked.transpose(1, 0, 2, 3), np.array(index, dtype=np.int64)
