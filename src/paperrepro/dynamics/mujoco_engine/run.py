"""Running the MuJoCo model through a shape input: stepping, sampling, and the table of a run.

``simulate_mujoco`` steps MuJoCo's RK4 with ``mj_step`` and records MuJoCo's raw state every ``dt``
(:class:`_Recorder`); the table's columns in the paper's coordinates are computed for all samples at the
end.  Inputs are evaluated piece by piece between their breakpoints (``Gait.segment``), as one-sided
limits inside each piece.  The logistic reading of Eq. (17) jumps by ``3.7e-6 (B - A)`` at ``a`` and ``b``
(``2.5e-3 (B - A)`` for ``s (b - a) = 12``); at a breakpoint the shape is moved onto the jump with the
centre of mass, ``theta`` and their rates unchanged (:meth:`MujocoRobot.jump_shape`), which is what our
integration of Eq. (16) does when it restarts there.
"""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING

import numpy as np

from . import shape
from .model import EngineError, EngineSettings
from .robot import MujocoRobot

if TYPE_CHECKING:  # for the annotation only: simulate_mujoco imports pandas when it makes the table
    import pandas

__all__ = ["simulate_mujoco"]

_EDGE = 1e-12  # s: inputs are evaluated this far inside their piece, i.e. as one-sided limits at its ends


class _Segments:
    """The inputs restricted to the piece between breakpoints that holds ``[t0, t1]`` (``Gait.segment``).

    Exact there (inactive steps are constant) and cheaper per call.  Returns the pieces and the piece's
    time window: the RK4 stages at a piece's ends see the input's one-sided limits from inside the piece
    (the logistic reading of Eq. 17 jumps at ``a`` and ``b``, and a stage sitting on the jump would see
    the other side).  Without breakpoints (or with one inside ``(t0, t1)``) the full inputs, unbounded.
    """

    def __init__(self, inputs):
        self.inputs = inputs
        ok = all(hasattr(g, "segment") and hasattr(g, "breaks") for g in inputs)
        self.breaks = np.unique(np.concatenate([np.asarray(g.breaks, float) for g in inputs])) if ok else None
        self.cache = {}

    def at(self, t0: float, t1: float):
        whole = (self.inputs, -math.inf, math.inf)
        if self.breaks is None:
            return whole
        k = int(np.searchsorted(self.breaks, t0 + 1e-9, side="right")) - 1
        if k < 0 or k + 1 >= self.breaks.size or self.breaks[k + 1] < t1 - 1e-9:
            return whole
        return self._piece(k)

    def _piece(self, k: int):
        if k not in self.cache:
            lo, hi = float(self.breaks[k]), float(self.breaks[k + 1])
            self.cache[k] = ([g.segment(lo, hi) for g in self.inputs], lo + _EDGE, hi - _EDGE)
        return self.cache[k]

    def schedule(self, n_out: int, dt: float) -> list:
        """``[at((k - 1) dt, k dt) for k = 1 .. n_out]`` (the same objects), the search done for all ``k`` at once."""
        t0, t1 = np.arange(n_out) * dt, np.arange(1, n_out + 1) * dt
        if self.breaks is None:
            return [self.at(0.0, 0.0)] * n_out
        k = np.searchsorted(self.breaks, t0 + 1e-9, side="right") - 1
        inside = (k >= 0) & (k + 1 < self.breaks.size)
        inside[inside] = self.breaks[k[inside] + 1] >= t1[inside] - 1e-9
        whole = (self.inputs, -math.inf, math.inf)
        return [self._piece(int(j)) if ok else whole for j, ok in zip(k, inside)]


def _follow_jump(eng: MujocoRobot, t: float, tol: float = 1e-12) -> None:
    """At a breakpoint ``t`` where an input jumps (:meth:`MujocoRobot.jump_shape`), move the shape onto it."""
    eng.mujoco.mj_fwdPosition(eng.model, eng.data)
    want = eng.desired(t + 1e-12) / eng.n
    have = eng.data.qpos[eng.hinge_q] / eng.n
    if np.max(np.abs(want[0] - have)) > tol:
        eng.jump_shape(want[0].copy(), want[1].copy())


class _Recorder:
    """MuJoCo's raw state at every sample, turned into the table's columns once at the end (:meth:`columns`).

    A sample costs three MuJoCo calls (``mj_fwdPosition``, ``mj_jacSubtreeCom``, ``mj_mulM``) and five
    copies into preallocated arrays; the paper's coordinates, rates, energies, tracking error and link
    poses are then computed for all samples at once, with the same operations per sample as
    :meth:`MujocoRobot.state`, :meth:`MujocoRobot.kinetic` and :meth:`MujocoRobot.link_poses` (same
    results to the bit), instead of ~100 us of per-sample Python (dicts, small arrays).
    """

    def __init__(self, eng: MujocoRobot, n_rows: int):
        m, d = eng.model, eng.data
        self.eng, self.n_rows = eng, n_rows
        self.qpos, self.qvel = np.empty((n_rows, m.nq)), np.empty((n_rows, m.nv))
        self.act, self.mq = np.empty((n_rows, m.na)), np.empty((n_rows, m.nv))
        self.com, self.xpos = np.empty((n_rows, m.nbody, 3)), np.empty((n_rows, m.nbody, 3))
        self.jac = np.zeros((n_rows, 3, m.nv))
        self.piece = np.zeros(n_rows, dtype=np.int64)  # index into self.pieces of the inputs active in the row
        self.filled, self.checked = 0, 0  # rows recorded so far, rows found finite
        self.pieces = []
        self._views = (d.qpos, d.qvel, d.act, d.subtree_com, d.xpos)
        self._root = int(eng.bodies[0])

    def record(self, i: int) -> None:
        """Row ``i``: the current state, after MuJoCo's position stage."""
        eng = self.eng
        mj, m, d = eng.mujoco, eng.model, eng.data
        mj.mj_fwdPosition(m, d)
        mj.mj_jacSubtreeCom(m, d, self.jac[i], self._root)
        qpos, qvel, act, com, xpos = self._views
        mj.mj_mulM(m, d, self.mq[i], qvel)
        self.qpos[i], self.qvel[i], self.act[i], self.com[i], self.xpos[i] = qpos, qvel, act, com, xpos
        self.filled = i + 1
        if not self.pieces or self.pieces[-1][0] is not eng.active:
            self.pieces.append(eng.inputs_state)
        self.piece[i] = len(self.pieces) - 1

    def first_bad_row(self, upto: int) -> int | None:
        """First of rows ``< upto`` with a non-finite ``qpos`` or ``qvel``, or ``None`` (rows found good are not read again)."""
        lo = self.checked
        bad = ~(np.isfinite(self.qpos[lo:upto]).all(axis=1) & np.isfinite(self.qvel[lo:upto]).all(axis=1))
        if bad.any():
            return lo + int(np.argmax(bad))
        self.checked = max(lo, upto)
        return None

    def _rates(self) -> np.ndarray:
        """``(x_dot, y_dot, theta_dot, phi_dot_j)`` per row: :meth:`MujocoRobot._velocity_map` @ ``qvel``."""
        eng, nv = self.eng, self.qvel.shape[1]
        rows = np.zeros((self.n_rows, nv, nv))
        rows[:, 0:2] = self.jac[:, 0:2]
        rows[:, 2, 2] = 1.0
        rows[:, 2, eng.hinge_v] = eng.theta_weights
        rows[:, 3 + np.arange(eng.n - 1), eng.hinge_v] = 1.0 / eng.n
        return np.matmul(rows, self.qvel[:, :, None])[:, :, 0]

    def _tracking(self, beta: np.ndarray, times: np.ndarray) -> np.ndarray:
        """``max_j |phi_j - phi_j,input|`` (rad) per row, with the row's piece of the inputs.

        The input is taken at the left limit ``t - 1e-12``: a jump at a breakpoint is followed on the
        next step.
        """
        eng = self.eng
        want = np.empty_like(beta)
        last = eng.inputs_state
        for p, (active, window, table) in enumerate(self.pieces):
            rows = np.flatnonzero(self.piece == p)
            if table is not None:
                out = np.empty((rows.size, 3, beta.shape[1]))
                shape.inputs_series(np.maximum(times[rows] - 1e-12, 0.0), *window, *table, float(eng.n), out)
                want[rows] = out[:, 0] / eng.n
                continue
            eng.follow_recorded((active, window, table))
            for i in rows:
                want[i] = eng.desired(max(times[i] - 1e-12, 0.0))[0] / eng.n
        eng.follow_recorded(last)
        return np.max(np.abs(beta / eng.n - want), axis=1)

    def columns(self, times: np.ndarray) -> dict:
        """The table's columns (:func:`simulate_mujoco`), in its order."""
        eng = self.eng
        n, names = eng.n, ["phi"] + [f"phi{j}" for j in range(2, eng.n)]
        beta = self.qpos[:, eng.hinge_q]
        theta = self.qpos[:, 2] + _weighted_sum(beta, eng.theta_weights)
        cols = {"t": times, "x": self.com[:, self._root, 0], "y": self.com[:, self._root, 1], "theta": theta}
        cols.update({key: beta[:, j] / n for j, key in enumerate(names)})
        rates = self._rates()
        cols.update(dx=rates[:, 0], dy=rates[:, 1], dtheta=rates[:, 2])
        cols.update({"d" + key: rates[:, 3 + j] for j, key in enumerate(names)})
        cols.update(kinetic=0.5 * _weighted_sum(self.mq, self.qvel), work=self.act[:, 0], dissipated=self.act[:, 1])
        if eng.inputs is not None:
            cols["tracking"] = self._tracking(beta, times)
        zeros = np.zeros((self.n_rows, 1))
        alpha = self.qpos[:, 2:3] + np.concatenate([zeros, np.cumsum(beta, axis=1)], axis=1)
        for i, b in enumerate(eng.bodies):
            cols.update({f"link{i + 1}_x": self.xpos[:, b, 0], f"link{i + 1}_y": self.xpos[:, b, 1]})
            cols[f"link{i + 1}_angle"] = alpha[:, i]
        return cols


def _weighted_sum(a: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``sum_j a[:, j] w[..., j]`` accumulated left to right, as numpy's small dot products do."""
    w = np.broadcast_to(w, a.shape)
    out = a[:, 0] * w[:, 0]
    for j in range(1, a.shape[1]):
        out = out + a[:, j] * w[:, j]
    return out


def _runs(schedule: list):
    """``(first, last, piece)`` for each run of samples ``k = first .. last`` (from 1) that share one piece."""
    first = 1
    for k in range(1, len(schedule) + 1):
        if k == len(schedule) or schedule[k][0] is not schedule[first - 1][0]:
            yield first, k, schedule[first - 1]
            first = k + 1


def _march(eng: MujocoRobot, inputs, dt: float, per: int, n_out: int, name: str, t_end: float, keep) -> dict:
    """Step ``per`` RK4 steps per sample, ``n_out`` samples; MuJoCo's control callback set only for the run.

    The control callback is process-wide in MuJoCo, so it is installed here and always removed; MuJoCo's warnings (its default handler writes MUJOCO_LOG.TXT into
    the working directory) are collected and end the run with an :class:`EngineError`.  Only the samples ``keep`` (indices, ascending, from 0)
    are recorded; between them the steps of one piece of the inputs go to MuJoCo in one call.  Returns
    the table's columns (:meth:`_Recorder.columns`).
    """
    mj, settings = eng.mujoco, eng.settings
    rec, row_of = _Recorder(eng, len(keep)), np.full(n_out + 1, -1)
    row_of[keep] = np.arange(len(keep))
    rec.record(0)
    messages = []
    previous = mj.get_mju_user_warning()
    mj.set_mju_user_warning(messages.append)
    mj.set_mjcb_control(eng.callback())

    def check(k):
        """Raise if MuJoCo warned, or a recorded row is not finite, by sample ``k``."""
        bad = rec.first_bad_row(rec.filled)
        if messages or eng.warnings() or bad is not None:
            t = k * dt if bad is None else keep[bad] * dt
            raise EngineError(
                f"MuJoCo run '{name}' became non-finite before t = {t:.4f} s "
                f"(of {t_end} s; step h = {settings.h} s, formulation {settings.formulation})"
                + (f": {messages[0].strip()}" if messages else "")
            )

    try:
        model, data, step = eng.model, eng.data, mj.mj_step
        for first, last, (active, lo, hi) in _runs(_Segments(inputs).schedule(n_out, dt)):
            if active is not eng.active:
                check(first - 1)
                eng.set_active(active, (lo, hi))
                _follow_jump(eng, (first - 1) * dt)
            pending = 0
            for k in range(first, last + 1):
                pending += 1
                if row_of[k] >= 0:
                    step(model, data, nstep=pending * per)
                    pending = 0
                    if messages:
                        check(k)
                    rec.record(int(row_of[k]))
            if pending:
                step(model, data, nstep=pending * per)
        check(n_out)
    finally:
        mj.set_mjcb_control(None)
        mj.set_mju_user_warning(previous)
    return rec.columns(np.asarray(keep) * dt)


_SAMPLES = {"all": lambda n_out: np.arange(n_out + 1), "ends": lambda n_out: np.array([0, n_out])}
"""Sample sets of :func:`simulate_mujoco`: indices ``k`` of the recorded ``t = k dt``."""


def simulate_mujoco(
    robot,
    inputs,
    t_end: float | None = None,
    dt: float = 0.01,
    h: float = 1e-3,
    name: str = "mujoco",
    settings: EngineSettings | None = None,
    samples: str = "all",
) -> pandas.DataFrame:
    """Run the shape input on the MuJoCo model from rest at the origin (Sec. 3.2).

    Parameters
    ----------
    robot : Robot
        Link parameters (:func:`link_parameters`); two or more links.
    inputs : Gait or list of Gait
        Shape inputs ``phi_j(t)`` (rad), one per joint.
    t_end : float, optional
        End time (s); default the first input's ``duration``.
    dt : float
        Sampling interval (s); a whole number of steps ``h``.
    h : float
        Integrator step (s); ignored if ``settings`` is given.
    name : str
        Run name for error messages.
    settings : EngineSettings, optional
        Step, tracking gains and formulation.
    samples : str
        ``"all"``: every ``dt``; ``"ends"``: only ``t = 0`` and ``t = t_end`` (same run, same values: for
        a caller that needs the final state only, e.g. :func:`paperrepro.studies.engine_check.check_engine`).

    Returns
    -------
    pandas.DataFrame
        Every ``dt``: ``t`` (s); ``x, y`` (m) centre of mass; ``theta`` (rad) mean link angle; ``phi``
        (and ``phi2``.. for more links) (rad); their rates ``dx, dy, dtheta, dphi..``; ``kinetic`` (J);
        ``work`` (J) input work ``int tau . beta_dot dt``; ``dissipated`` (J) ``int 2P dt``;
        ``tracking`` (rad) ``max_j |phi_j - phi_j,input|``; ``link{i}_x, link{i}_y`` (m) and
        ``link{i}_angle`` (rad) for drawing.  ``attrs``: ``runtime_s`` (wall) and ``cpu_s`` (this process's CPU time), ``h``, ``formulation``.

    Raises
    ------
    EngineError
        If the state becomes non-finite; the message names ``name`` and the time reached.
    """
    if samples not in _SAMPLES:
        raise ValueError(f"samples must be one of {tuple(_SAMPLES)}, got {samples!r}")
    settings = settings or EngineSettings(h=h)
    inputs = list(inputs) if isinstance(inputs, (list, tuple)) else [inputs]
    t_end = float(inputs[0].duration if t_end is None else t_end)
    per = int(round(dt / settings.h))
    n_out = int(round(t_end / dt))
    if (
        per < 1
        or not math.isclose(per * settings.h, dt, rel_tol=1e-9)
        or not math.isclose(n_out * dt, t_end, rel_tol=1e-9)
    ):
        raise ValueError(f"dt = {dt} s must be a whole number of steps h = {settings.h} s and divide t_end = {t_end} s")
    eng = MujocoRobot(robot, inputs, settings)
    start, cpu = time.perf_counter(), time.process_time()
    phi0 = [g.at(0.0) for g in inputs]
    eng.set_state(0.0, 0.0, 0.0, [p[0] for p in phi0], dphi=[p[1] for p in phi0])
    keep = _SAMPLES[samples](n_out)
    import pandas as pd

    df = pd.DataFrame(_march(eng, inputs, dt, per, n_out, name, t_end, keep))
    df["t"] = np.round(keep * dt, 10)
    df.attrs.update(
        runtime_s=time.perf_counter() - start,
        cpu_s=time.process_time() - cpu,
        h=settings.h,
        formulation=settings.formulation,
    )
    return df
