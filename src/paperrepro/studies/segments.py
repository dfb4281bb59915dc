"""Allowable inputs as level sequences, and their net motion from rest by the compiled kernel.

A level sequence ``phi_0, ..., phi_n`` (rad) is the input of Eqs. 17-18 with one active section per
segment, in which ``phi`` goes monotonically from one level to the next (``phi_dot`` keeps its sign,
Sec. 3.1), followed by a locked section (``phi_dot = 0``); the last lock is longer by a settling time
so the input ends at rest (:func:`levels_gait`).  :class:`Evaluator` integrates such an input from rest
with the numba kernel of :func:`paperrepro.dynamics.final_state.x_final_state`; :func:`primitive_table`
gives every single segment's SE(2) motion, :func:`compose` and :func:`relative` the group's product
and quotient.  Used by :mod:`paperrepro.studies.planning` and :mod:`paperrepro.studies.turning`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from paperrepro.dynamics import gaits, kernels
from paperrepro.dynamics.kernels import final_state_kernel
from paperrepro.model.robot import Robot

__all__ = [
    "PHI_MAX",
    "GRID",
    "SETTLE_LOCKS",
    "SETTLE_MIN",
    "KERNEL_STEPS",
    "Timing",
    "timing_from",
    "levels_gait",
    "wrap",
    "compose",
    "relative",
    "Evaluator",
    "primitive_table",
]

PHI_MAX = 1.4  # rad: |phi| bound of a level (joint angle 2 phi < pi with margin)
GRID = np.round(np.linspace(-1.4, 1.4, 15), 10)  # rad: levels of the primitives (0 included)
SETTLE_LOCKS = 3.0  # extra locked sections at the end of a plan: residual speed ~1e-6 m/s
SETTLE_MIN = 30.0  # s: and at least this long (about 8 of the slowest drift time constant, 3.91 s, Sec. 4.5.2)


@dataclass(frozen=True)
class Timing:
    """Timing of one segment: active section ``active`` s (slope ``slope`` 1/s, Eq. 17 reading ``kind``),
    then locked section ``locked`` s; the last segment's lock is longer by ``settle`` s so the input ends at rest."""

    active: float
    locked: float
    slope: float
    kind: str = "logistic"
    settle: float = 0.0

    @property
    def period(self) -> float:
        """Duration of one segment (s)."""
        return self.active + self.locked


def timing_from(cfg: dict, settle: float | None = None) -> Timing:
    """The run's segment timing: the y-gait's active section ``b - a`` and lock ``kappa - (b - a)`` (Eq. 27).

    ``settle`` (s, default :data:`SETTLE_LOCKS` locked sections, at least :data:`SETTLE_MIN`)
    lengthens the last lock: after one locked section of the paper's 10 s the robot still drifts at
    ~2e-3 m/s (the slowest drift time constant is 3.91 s, Sec. 4.5.2), which would carry it ~8e-3 m
    further, more than the tolerance.
    """
    active = float(cfg["active_end"]) - float(cfg["active_start"])
    locked = float(cfg["kappa"]) - active
    if settle is None:
        settle = max(SETTLE_LOCKS * locked, SETTLE_MIN)
    return Timing(active, locked, float(cfg["slope"]), cfg["sigmoid"], settle)


def levels_gait(levels, timing: Timing, name: str = "plan") -> gaits.Gait:
    """The input visiting ``levels`` (rad): one monotone active section per change of level, each then locked.

    Parameters
    ----------
    levels : sequence of float
        ``phi_0, ..., phi_n`` (rad); ``phi(0) = phi_0``.
    timing : Timing

    Returns
    -------
    Gait
        ``n`` segments of ``timing.period`` s; a segment with equal levels is a locked section only.
    """
    levels = [float(v) for v in levels]
    steps = []
    for k, (lo, hi) in enumerate(zip(levels[:-1], levels[1:])):
        if hi != lo:
            t0 = k * timing.period
            steps.append(gaits.sigmoid_step(t0, t0 + timing.active, 0.0, hi - lo, timing.slope, timing.kind))
    duration = max(1, len(levels) - 1) * timing.period + timing.settle
    return gaits.Gait(tuple(steps), duration, name, offset=levels[0], meta={"levels": tuple(levels)})


def wrap(angle):
    """``angle`` (rad) wrapped to ``(-pi, pi]``."""
    return np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2 * np.pi)


def compose(pose: np.ndarray, g: np.ndarray) -> np.ndarray:
    """SE(2) product: the pose after motion ``g`` (given in the body frame of ``pose``); shapes (..., 3)."""
    c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
    return np.stack(
        [
            pose[..., 0] + c * g[..., 0] - s * g[..., 1],
            pose[..., 1] + s * g[..., 0] + c * g[..., 1],
            pose[..., 2] + g[..., 2],
        ],
        axis=-1,
    )


class Evaluator:
    """Final state of a level sequence from rest with the compiled kernel (Eq. 16 of ``model`` for ``robot``).

    The input of :func:`levels_gait` is integrated with the fixed-step order-8 kernel of
    :func:`paperrepro.dynamics.final_state.x_final_state` (the same numba kernel, called on a layout built
    here): every segment is an active section of ``n_active`` steps and a locked section.  Eq. 16's
    coefficients at a segment's stage times depend only on its two levels, so they are computed once per
    pair of levels and kept (an optimiser's finite differences change one level, so two segments).

    Parameters
    ----------
    model : CompiledModel or GeneratedModel
        The two-link model.
    robot : Robot
        Links and pads.
    timing : Timing
    """

    def __init__(self, model, robot: Robot, timing: Timing):
        self.model, self.robot, self.timing = model, robot, timing
        self.rows = kernels.body_rows(model, robot, dissipation=False)  # no energy: the dissipation columns are zero
        self.calls = 0
        self._A, self._b, c = kernels.tableau()
        unit = gaits.sigmoid_step(0.0, timing.active, 0.0, 1.0, timing.slope, timing.kind)
        rho = self._rho(np.linspace(-PHI_MAX, PHI_MAX, 15))
        self.n_active = max(
            KERNEL_STEPS["min_steps"],
            math.ceil(timing.active / (KERNEL_STEPS["active_step"] * unit.time_scale)),
            # 1.25: margin for the phi_dot terms of D in active sections
            math.ceil(1.25 * timing.active * float(rho.max()) / KERNEL_STEPS["hrho"]),
        )
        h = timing.active / self.n_active
        t = (np.arange(self.n_active)[:, None] + c[None, :]) * h
        self._g = unit(np.clip(t, 1e-9, timing.active - 1e-9))  # unit step and its derivatives at the stage times
        self._active: dict = {}
        self._locked: dict = {}
        self._tab, self._keys = None, []  # the last input's stage tables, updated in place segment by segment

    def _rho(self, phi) -> np.ndarray:
        """``|D|_F`` (1/s) at rest at shapes ``phi``."""
        phi = np.asarray(phi, dtype=float)
        return np.sqrt((self.rows(phi, 0 * phi, 0 * phi)[..., :9] ** 2).sum(axis=-1))

    def _segment(self, lo: float, hi: float) -> np.ndarray:
        key = (lo, hi)
        if key not in self._active:
            if len(self._active) > 4096:
                self._active.clear()
            g, dg, ddg = self._g
            d = hi - lo
            self._active[key] = self.rows(lo + d * g, d * dg, d * ddg)
        return self._active[key]

    def _lock(self, phi: float, length: float):
        key = (phi, length)
        if key not in self._locked:
            if len(self._locked) > 4096:
                self._locked.clear()
            row = self.rows(np.array([phi]), np.zeros(1), np.zeros(1))[0]
            rho = float(np.sqrt((row[:9] ** 2).sum()))
            steps = max(math.ceil(length / KERNEL_STEPS["locked_step"]), math.ceil(length * rho / KERNEL_STEPS["hrho"]))
            self._locked[key] = (row, steps)
        return self._locked[key]

    def _fill(self, keys, lock_keys) -> None:
        """Stage tables of the new segments ``keys`` and rows of the new locks ``lock_keys``, a few per call of ``rows``.

        ``rows`` works point by point (elementwise), so one call over several segments' points gives each
        the numbers a call of its own gives (:meth:`_segment`, :meth:`_lock`); its fixed cost (the model's
        right-hand side is a long sequence of small array operations) is then paid once for up to
        :data:`_FILL_SEGMENTS` segments and as many locks (the two segments and the lock a change of one
        level makes: once).  More per call would be slower: the arrays no longer fit the processor's caches.
        """
        new = [k for k in dict.fromkeys(keys) if k not in self._active]
        new_locks = [k for k in dict.fromkeys(lock_keys) if k not in self._locked]
        if len(new) + len(new_locks) < 2:
            return
        if len(self._active) + len(new) > 4096:
            self._active.clear()
        if len(self._locked) + len(new_locks) > 4096:
            self._locked.clear()
        g, dg, ddg = self._g
        for first in range(0, max(len(new), len(new_locks)), _FILL_SEGMENTS):
            segs, locks = new[first : first + _FILL_SEGMENTS], new_locks[first : first + _FILL_SEGMENTS]
            size = len(segs) * g.size
            phi, dphi, ddphi = np.zeros((3, size + len(locks)))
            for i, (lo, hi) in enumerate(segs):
                d = hi - lo
                part = slice(i * g.size, (i + 1) * g.size)
                phi[part], dphi[part], ddphi[part] = (lo + d * g).ravel(), (d * dg).ravel(), (d * ddg).ravel()
            phi[size:] = [k[0] for k in locks]
            out = self.rows(phi, dphi, ddphi)
            for i, k in enumerate(segs):
                self._active[k] = out[i * g.size : (i + 1) * g.size].reshape(g.shape + out.shape[-1:])
            for row, (phi_k, length) in zip(out[size:], locks):
                rho = float(np.sqrt((row[:9] ** 2).sum()))
                steps = max(
                    math.ceil(length / KERNEL_STEPS["locked_step"]), math.ceil(length * rho / KERNEL_STEPS["hrho"])
                )
                self._locked[(phi_k, length)] = (row, steps)

    def final(self, levels, start: int = 0, state=None, trace=None) -> np.ndarray:
        """``(x, y, theta, xi_x, xi_y, omega, 0)`` at the end of :func:`levels_gait` of ``levels`` (m, rad, m/s, rad/s).

        Parameters
        ----------
        levels : sequence of float
            ``phi_0, ..., phi_n`` (rad).
        start : int
            First segment integrated; the segments before it are not.
        state : (7,) array, optional
            The state at the start of segment ``start``: row ``start - 1`` of the ``trace`` of an
            earlier call whose first ``start`` segments had these levels (the segments are integrated
            one after another, so the result is the same to the bit).  Rest (zeros) by default.
        trace : ndarray (n, 7), optional
            Filled with the state at the end of each segment ``start .. n - 1`` (rows ``start`` on).
        """
        self.calls += 1
        levels = [float(v) for v in levels]
        n = len(levels) - 1
        tm = self.timing
        keys = list(zip(levels[:-1], levels[1:]))
        lock_len = [tm.locked] * (n - 1) + [tm.locked + tm.settle]
        self._fill(keys, list(zip(levels[1:], lock_len)))
        if self._tab is None or len(keys) != len(self._keys):
            self._tab, self._keys = np.stack([self._segment(*k) for k in keys]), keys
        else:
            for i, k in enumerate(keys):
                if k != self._keys[i]:
                    self._tab[i] = self._segment(*k)
            self._keys = keys
        tab = self._tab[start:]
        lock_len = lock_len[start:]
        locks = [self._lock(phi, length) for phi, length in zip(levels[1 + start :], lock_len)]
        m = n - start
        locked = np.tile(np.array([False, True]), m)
        index = np.repeat(np.arange(m, dtype=np.int64), 2)
        lengths = np.ravel(np.column_stack([np.full(m, tm.active), lock_len]))
        sections = np.zeros((2 * m if trace is not None else 0, 7))
        out = np.empty(7)
        final_state_kernel()(
            locked,
            index,
            lengths,
            self.n_active,
            tab,
            np.ascontiguousarray([r for r, _ in locks]),
            np.array([k for _, k in locks], dtype=np.int64),
            self._A,
            self._b,
            out,
            np.zeros(7) if state is None else np.ascontiguousarray(state, dtype=float),
            sections,
        )
        if trace is not None:
            trace[start:] = sections[1::2]
        return out


_FILL_SEGMENTS = 4  # most new segments whose stage tables are computed in one call (Evaluator._fill)

# Step controls of the planner's kernel: coarser than the optimiser's (0.6 tau, h rho <= 0.5), which resolve
# 1e-9; these err by ~1e-8 against LSODA, far below the 1e-3 tolerance, at half the cost.
KERNEL_STEPS = {"active_step": 1.0, "min_steps": 32, "locked_step": 1.0, "hrho": 1.0}


def primitive_table(ev: Evaluator, grid=GRID) -> np.ndarray:
    """Net motion ``(x, y, theta)`` of one segment from level ``grid[i]`` to ``grid[j]``, from rest: (G, G, 3).

    The diagonal (no change of level) is zero: a locked section from rest does not move.  Each segment
    is followed by ``timing.settle`` s of lock, so the entry is its whole motion, drift included.
    """
    n = len(grid)
    table = np.zeros((n, n, 3))
    for i in range(n):
        for j in range(n):
            if i != j:
                table[i, j] = ev.final([grid[i], grid[j]])[:3]
    return table


def relative(pose: np.ndarray, target: np.ndarray) -> np.ndarray:
    """``pose^-1 target`` in SE(2): the target seen from ``pose`` (shapes (..., 3) and (3,))."""
    d = target[:2] - pose[..., :2]
    c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1], target[2] - pose[..., 2]], axis=-1)
