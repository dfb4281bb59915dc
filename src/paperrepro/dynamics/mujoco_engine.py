"""The robot in an independent physics engine (MuJoCo), in place of the paper's Webots (Figs. 7 and 11).

Nothing here uses the symbolic derivation: MuJoCo builds its own equations of motion from the bodies,
joints, masses and inertias of an MJCF model, and this module only adds the two things MuJoCo has no
element for -- the anisotropic viscous pad forces (Sec. 2.3) and the prescribed shape (Sec. 3.1).

Model
-----
* Link 1 carries the planar base joints (slide x, slide y, hinge z at its centre); link ``i + 1`` is a
  child of link ``i`` joined by a hinge at the front end of link ``i`` = back end of link ``i + 1``
  (the derivation's convention: ``p_i + L_i e_i = p_{i+1} - L_{i+1} e_{i+1}``).  Generalised
  coordinates ``(x_1, y_1, alpha_1, beta_1 .. beta_{n-1})`` with ``beta_j = alpha_{j+1} - alpha_j``.
* Mass ``M_i`` and inertia ``J_i`` (about the link centre, z axis) are set explicitly; gravity off;
  contacts, constraints, joint springs and dampers off (:data:`_FLAGS`).  One site per pad at ``d_i``
  along the link (signed, Eq. 3).
* Pad force (Eqs. 3-5): every evaluation of the dynamics reads each pad site's velocity ``v`` from
  MuJoCo's body velocities and applies ``-mu v_par e_i - nu v_perp n_i`` at the site
  (``xfrc_applied``: the force, and its moment about the body's centre of mass).
* Shape input (Eq. 1): ``beta_j = n_L phi_j(t)`` by computed torque.  The hinge accelerations respond
  linearly to the hinge torques, ``beta_ddot = a_0 + G tau`` with ``G`` the hinge block of ``M^-1``;
  the torque is solved for the demanded ``beta_ddot = n_L phi_ddot + k_d (n_L phi_dot - beta_dot) +
  k_p (n_L phi - beta)``.
* Integration: MuJoCo's own RK4 (``integrator="RK4"``, step ``h``).  Forces and torques are computed in
  MuJoCo's control callback, so they are re-evaluated at every Runge-Kutta stage (4th order).  The input
  work ``int tau . beta_dot dt`` and the dissipated energy ``int 2P dt`` (Eq. 5) are integrated by the
  same RK4 as two activation states (integrator actuators that apply no force).
* Cost: the callback is a C function compiled by numba (:func:`_native_control`: the kernels of
  :meth:`MujocoRobot.control` in the same order, so the same numbers to the bit) that MuJoCo calls
  without Python; the samples of each piece of the inputs are stepped and copied (MuJoCo's raw state)
  in C too, and the table's columns are computed for all samples at the end (:class:`_Recorder`).
  During a run MuJoCo's profiling clock is stopped (:func:`_no_clock`) and the stages the model has
  nothing for are off (:data:`_FLAGS`).  The paper's 4-cycle x-gait (96,000 steps, 48,001 samples)
  takes ~1.2 s CPU instead of ~14 s.

Inputs are evaluated piece by piece between their breakpoints (``Gait.segment``), as one-sided limits
inside each piece.  The logistic reading of Eq. (17) jumps by ``3.7e-6 (B - A)`` at ``a`` and ``b``
(``2.5e-3 (B - A)`` for ``s (b - a) = 12``); at a breakpoint the shape is moved onto the jump with the
centre of mass, ``theta`` and their rates unchanged (:meth:`MujocoRobot.jump_shape`), which is what our
integration of Eq. (16) does when it restarts there.  The jump does no work in either engine, so with
this reading ``work - dissipated - kinetic`` is the same small non-zero number in both; a continuous
reading (``quintic``) balances to the integration error.

Outputs use the paper's coordinates (Eqs. 1-2): ``(x, y)`` the centre of mass of the whole system
(MuJoCo's subtree centre of mass), ``theta`` the mean absolute link angle, ``phi_j = beta_j / n_L``.

Roller racer (``mu = 0, nu = 1e4``, Sec. 4.6).  Explicit RK4 diverges at every step tried down to
``h = 2e-4`` s (the lateral pad damping over the link's effective mass at its end, ``nu / (M/13)``,
needs ``h`` of order 2e-5 s).  ``formulation="implicit"`` moves the pad damping into MuJoCo: each pad
component is a general actuator on a site transmission with velocity bias ``-nu v_perp`` (and ``-mu
v_par``), which MuJoCo's ``implicitfast`` integrator treats implicitly; the computed torque then targets
the implicit velocity update ``(M + h D)^-1``.  It is stable at ``h = 1e-3`` s but first order: the
x-gait's ``x(10 s)`` is 0.12, 0.062 and 0.025 m off our stiff integration at ``h`` = 1e-3, 5e-4 and
2e-4 s, and the roller's ill-conditioned motion multiplies that to metres by ``t = 30`` s.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

__all__ = [
    "EngineError",
    "EngineSettings",
    "link_parameters",
    "build_mjcf",
    "MujocoRobot",
    "simulate_mujoco",
    "FORMULATIONS",
]

FORMULATIONS = ("rk4", "implicit")


def _compile_kernels() -> None:
    """Compile :func:`_pad_kernel`, :func:`_inputs_kernel`, :func:`_inputs_series`, :func:`_torque_kernel` with numba, once.

    The per-stage arithmetic runs ~0.5 million times per x-gait, so it is compiled when numba is there
    (``cache=True``: loaded from ``__pycache__`` after the first run); without numba the same code runs
    interpreted.  Called by the first :class:`MujocoRobot` rather than at import: importing numba costs
    ~0.3 s CPU, which jobs that import this module only for :func:`build_mjcf`, :func:`link_parameters`
    or :class:`EngineSettings` (the viscous simulations, the engine-frame figures) never pay.
    """
    global _pad_kernel, _inputs_kernel, _inputs_series, _torque_kernel, _compiled
    if _compiled:
        return
    _compiled = True
    try:
        from numba import njit
    except ImportError:  # pragma: no cover - same code, interpreted
        return
    from .numba_cache import check_cache

    check_cache(_pad_kernel, _inputs_kernel, _inputs_series, _torque_kernel)
    _pad_kernel, _inputs_kernel, _inputs_series, _torque_kernel = (
        njit(cache=True)(f) for f in (_pad_kernel, _inputs_kernel, _inputs_series, _torque_kernel)
    )


_compiled = False


def _pad_kernel(site_xpos, site_xmat, cvel, subtree_com, xipos, sites, bodies, roots, mu, nu, xfrc, out):
    """Pad forces of Eqs. 3-5 into ``xfrc`` (force and moment about each body's centre of mass).

    Each pad's velocity is its body's spatial velocity ``cvel = [omega; v]`` (MuJoCo's, at the root's
    subtree centre of mass) moved to the site; ``e``/``n`` are the site frame's x/y axes.  ``out[i]`` gets
    ``(f_x, f_y, v_par, v_perp)``.  Returns the dissipated power ``2P = sum mu v_par^2 + nu v_perp^2`` (W).
    """
    power = 0.0
    for i in range(sites.size):
        s, b, r = sites[i], bodies[i], roots[i]
        px, py = site_xpos[s, 0], site_xpos[s, 1]
        ex, ey, nx, ny = site_xmat[s, 0], site_xmat[s, 3], site_xmat[s, 1], site_xmat[s, 4]
        w = cvel[b, 2]
        vx = cvel[b, 3] - w * (py - subtree_com[r, 1])
        vy = cvel[b, 4] + w * (px - subtree_com[r, 0])
        vpar = vx * ex + vy * ey
        vperp = vx * nx + vy * ny
        fx = -mu[i] * vpar * ex - nu[i] * vperp * nx
        fy = -mu[i] * vpar * ey - nu[i] * vperp * ny
        xfrc[b, 0] = fx
        xfrc[b, 1] = fy
        xfrc[b, 5] = (px - xipos[b, 0]) * fy - (py - xipos[b, 1]) * fx
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = fx, fy, vpar, vperp
        power += mu[i] * vpar * vpar + nu[i] * vperp * vperp
    return power


_KINDS = {"logistic": 0, "logistic_normalised": 1, "quintic": 2}
"""Codes of the readings of Eq. (17) (:data:`paperrepro.dynamics.gaits.SIGMOIDS`) in :func:`step_table`."""


def step_table(pieces):
    """Offsets ``(k,)`` and a step table ``(rows, 9)`` of the inputs for :func:`_inputs_kernel`, or ``None``.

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


def _inputs_kernel(t, offsets, table, scale, out):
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


def _inputs_series(times, lo, hi, offsets, table, scale, out):
    """``out[i] = scale * (phi, phi_dot, phi_ddot)`` (3, k) at ``times[i]`` clamped to ``[lo, hi]``.

    :func:`_inputs_kernel` at every time, as :meth:`MujocoRobot.desired` does for one.
    """
    for i in range(times.size):
        t = min(max(times[i], lo), hi)
        _inputs_kernel(t, offsets, table, scale, out[i])


def _torque_kernel(a0, gain, qpos, qvel, hinge_q, hinge_v, desired, kp, kd, qfrc, torque):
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


# -- native control callback ----------------------------------------------------------------------------
# MuJoCo calls its control callback at every RK4 stage (4 per step: 384,000 times in the paper's 4-cycle
# x-gait at h = 5 ms).  Through Python each call costs ~25 us of glue (pybind11 wraps m and d, five
# attribute look-ups, two numba dispatches of 11-12 arguments) around ~3 us of arithmetic.  The same
# arithmetic (the kernels above, unchanged, so the results are bit-identical) is compiled into a C
# function (numba ``cfunc``) that MuJoCo calls directly.  A C callback receives only ``(m, d)``; it
# finds the robot's buffers through a table of addresses (:meth:`MujocoRobot.native_table`) whose
# address sits in one process-wide C variable (``_CONTEXT``; MuJoCo's callback is process-wide too).

_N_INTS = 35
"""Length of the int64 address table of :meth:`MujocoRobot.native_table` (layout: ``_I_*`` below)."""
(_I_REALS, _I_TIME, _I_QPOS, _I_QVEL, _I_QFRC, _I_QACC, _I_CTRL, _I_SXPOS, _I_SXMAT, _I_CVEL, _I_COM) = range(11)
(_I_XIPOS, _I_XFRC, _I_SITES, _I_BODIES, _I_ROOTS, _I_HQ, _I_HV, _I_MU, _I_NU, _I_PADS, _I_UNIT) = range(11, 22)
(_I_MINV, _I_DES, _I_TORQUE, _I_OFFSETS, _I_TABLE, _I_N, _I_NQ, _I_NV, _I_NBODY, _I_NSITE) = range(22, 32)
(_I_ROWS, _I_ACTIVE, _I_FIRST) = range(32, 35)
_N_REALS = 5
"""Float table of :meth:`MujocoRobot.native_table`: window ``lo, hi`` (s), ``kp`` (1/s^2), ``kd`` (1/s), ``n_L``."""

_CONTEXT_SYMBOL = "paperrepro_mujoco_context"
_CONTEXT = None  # ctypes.c_int64 holding the address of the running robot's table (set by _march)
_native = None  # None: not built yet; False: unavailable (no numba or no libmujoco found); else the cfunc
_still_clock = None  # the C timer of _march (a cfunc of _no_clock), built with _native


def _no_clock() -> float:
    """MuJoCo's timer callback during a run: a clock that stands still (s).

    MuJoCo's profiling timers (``mjData.timer``, which nothing here reads) read the monotonic clock about
    80 times per RK4 step: 2.3 of the 10.5 us a step of the bare model costs here.  The dynamics never
    read the clock, so the states are the same to the bit with it stopped.
    """
    return 0.0


def _ptr_f64(typingctx, addr):
    """numba intrinsic: an integer address as a ``float64*``."""
    from llvmlite import ir
    from numba import types

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], ir.DoubleType().as_pointer())

    return types.CPointer(types.float64)(types.int64), codegen


def _ptr_i64(typingctx, addr):
    """numba intrinsic: an integer address as an ``int64*``."""
    from llvmlite import ir
    from numba import types

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], ir.IntType(64).as_pointer())

    return types.CPointer(types.int64)(types.int64), codegen


def _address_of(typingctx, ptr):
    """numba intrinsic: a ``void*`` as an integer address."""
    from llvmlite import ir
    from numba import types

    def codegen(context, builder, signature, args):
        return builder.ptrtoint(args[0], ir.IntType(64))

    return types.int64(types.voidptr), codegen


def _as_voidptr(typingctx, addr):
    """numba intrinsic: an integer address as a ``void*``."""
    from numba import types

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], context.get_value_type(types.voidptr))

    return types.voidptr(types.int64), codegen


def _context_table(typingctx):
    """numba intrinsic: the value of the C variable ``_CONTEXT_SYMBOL`` (resolved when the code is loaded)."""
    from llvmlite import ir
    from numba import types
    from numba.core import cgutils

    def codegen(context, builder, signature, args):
        gv = cgutils.add_global_variable(builder.module, ir.IntType(64), _CONTEXT_SYMBOL)
        gv.linkage = "external"
        return builder.load(gv)

    return types.int64(), codegen


def _native_control(mp, dp):
    """MuJoCo control callback in C: :meth:`MujocoRobot.control` (RK4 path, step table) without Python.

    Same operations in the same order as the Python method: zero the hinge torques, pad forces
    (Eqs. 3-5), then ``mj_fwdAcceleration`` and ``mj_solveM`` for ``a_0`` and ``G``, the demanded
    ``n_L (phi, phi_dot, phi_ddot)`` at ``d->time`` clamped to the piece's window (Eq. 1), the computed
    torque, and the energy rates into ``ctrl``.
    """
    ints = carray(_ptr_i64(_context_table()), (_N_INTS,))
    reals = carray(_ptr_f64(ints[_I_REALS]), (_N_REALS,))
    n, nq, nv, first = ints[_I_N], ints[_I_NQ], ints[_I_NV], ints[_I_FIRST]
    nbody, nsite = ints[_I_NBODY], ints[_I_NSITE]
    k = n - 1
    qpos, qvel = carray(_ptr_f64(ints[_I_QPOS]), (nq,)), carray(_ptr_f64(ints[_I_QVEL]), (nv,))
    qfrc, ctrl = carray(_ptr_f64(ints[_I_QFRC]), (nv,)), carray(_ptr_f64(ints[_I_CTRL]), (2,))
    for j in range(k):
        qfrc[first + j] = 0.0
    power = _pad_kernel(
        carray(_ptr_f64(ints[_I_SXPOS]), (nsite, 3)),
        carray(_ptr_f64(ints[_I_SXMAT]), (nsite, 9)),
        carray(_ptr_f64(ints[_I_CVEL]), (nbody, 6)),
        carray(_ptr_f64(ints[_I_COM]), (nbody, 3)),
        carray(_ptr_f64(ints[_I_XIPOS]), (nbody, 3)),
        carray(_ptr_i64(ints[_I_SITES]), (n,)),
        carray(_ptr_i64(ints[_I_BODIES]), (n,)),
        carray(_ptr_i64(ints[_I_ROOTS]), (n,)),
        carray(_ptr_f64(ints[_I_MU]), (n,)),
        carray(_ptr_f64(ints[_I_NU]), (n,)),
        carray(_ptr_f64(ints[_I_XFRC]), (nbody, 6)),
        carray(_ptr_f64(ints[_I_PADS]), (n, 4)),
    )
    work = 0.0
    if ints[_I_ACTIVE]:
        _mj_fwd_acceleration(mp, dp)
        minv = carray(_ptr_f64(ints[_I_MINV]), (k, nv))
        _mj_solve_m(mp, dp, _ptr_f64(ints[_I_MINV]), _ptr_f64(ints[_I_UNIT]), k)
        t = carray(_ptr_f64(_address_of(dp) + ints[_I_TIME]), (1,))[0]
        t = min(max(t, reals[0]), reals[1])
        desired = carray(_ptr_f64(ints[_I_DES]), (3, k))
        offsets = carray(_ptr_f64(ints[_I_OFFSETS]), (k,))
        _inputs_kernel(t, offsets, carray(_ptr_f64(ints[_I_TABLE]), (ints[_I_ROWS], 9)), reals[4], desired)
        work = _torque_kernel(
            carray(_ptr_f64(ints[_I_QACC]), (nv,)),
            minv[:, first : first + k],
            qpos,
            qvel,
            carray(_ptr_i64(ints[_I_HQ]), (k,)),
            carray(_ptr_i64(ints[_I_HV]), (k,)),
            desired,
            reals[2],
            reals[3],
            qfrc,
            carray(_ptr_f64(ints[_I_TORQUE]), (k,)),
        )
    ctrl[0] = work
    ctrl[1] = power


def _sample_kernel(m_addr, d_addr, per, first, last, state, out_state, jac, mq, qvel, root):
    """Rows ``first .. last - 1`` of a :class:`_Recorder`, ``per`` steps before each, all in C.

    Per row: ``per`` times ``mj_step``, then ``mj_fwdPosition``, ``mj_jacSubtreeCom`` into ``jac[i]``,
    ``mj_mulM(qvel)`` into ``mq[i]`` and a copy of each of MuJoCo's arrays ``state[j]`` into
    ``out_state[j][i]`` -- :meth:`_Recorder.record` without a Python call per row.
    """
    mp, dp = _as_voidptr(m_addr), _as_voidptr(d_addr)
    for i in range(first, last):
        for _ in range(per):
            _mj_step(mp, dp)
        _mj_fwd_position(mp, dp)
        _mj_jac_subtree_com(mp, dp, _ptr_f64(jac[i].ctypes.data), root)
        _mj_mul_m(mp, dp, _ptr_f64(mq[i].ctypes.data), _ptr_f64(qvel.ctypes.data))
        for j in range(len(state)):
            src, dst = state[j], out_state[j][i]
            for c in range(src.size):
                dst[c] = src[c]


def _build_native():
    """Compile (or load from ``__pycache__``) :func:`_native_control`; ``None`` where it cannot be built.

    Needs numba and MuJoCo's shared library (its ``mj_fwdAcceleration`` and ``mj_solveM`` are linked by
    name).  Loading the cached callback costs about what loading the cached kernels does (~0.4 s CPU, the
    same once per process).
    """
    global _native, _CONTEXT, carray, _mj_fwd_acceleration, _mj_solve_m, _mj_step, _mj_fwd_position
    global _mj_jac_subtree_com, _mj_mul_m, _ptr_f64, _ptr_i64, _address_of, _as_voidptr, _context_table
    global _sample_kernel, _still_clock
    if _native is not None:
        return _native or None
    _native = False
    _compile_kernels()
    try:
        import ctypes
        import glob
        import os

        import llvmlite.binding as llvm
        import mujoco
        from numba import carray, cfunc, njit, types
        from numba.extending import intrinsic
    except ImportError:  # pragma: no cover - the Python callback
        return None
    libs = sorted(glob.glob(os.path.join(os.path.dirname(mujoco.__file__), "libmujoco.so*")))
    if not libs:  # pragma: no cover - other platforms: the Python callback
        return None
    llvm.load_library_permanently(libs[0])
    _CONTEXT = ctypes.c_int64(0)
    llvm.add_symbol(_CONTEXT_SYMBOL, ctypes.addressof(_CONTEXT))
    vp, f64p = types.voidptr, types.CPointer(types.float64)
    _mj_fwd_acceleration = types.ExternalFunction("mj_fwdAcceleration", types.void(vp, vp))
    _mj_solve_m = types.ExternalFunction("mj_solveM", types.void(vp, vp, f64p, f64p, types.intc))
    _mj_step = types.ExternalFunction("mj_step", types.void(vp, vp))
    _mj_fwd_position = types.ExternalFunction("mj_fwdPosition", types.void(vp, vp))
    _mj_jac_subtree_com = types.ExternalFunction("mj_jacSubtreeCom", types.void(vp, vp, f64p, types.intc))
    _mj_mul_m = types.ExternalFunction("mj_mulM", types.void(vp, vp, f64p, f64p))
    _ptr_f64, _ptr_i64, _address_of, _as_voidptr, _context_table = (
        intrinsic(f) for f in (_ptr_f64, _ptr_i64, _address_of, _as_voidptr, _context_table)
    )
    from .numba_cache import check_cache

    check_cache(_native_control, _sample_kernel, _no_clock)
    _native = cfunc(types.void(vp, vp), cache=True)(_native_control)
    _sample_kernel = njit(cache=True)(_sample_kernel)
    _still_clock = cfunc(types.float64(), cache=True)(_no_clock)
    return _native


def _time_offset(data) -> int:
    """Byte offset of ``time`` in MuJoCo's ``mjData`` struct, found in memory (it precedes the ``qpos`` pointer).

    The struct is read from its start in 1 kB chunks up to the first 8 bytes equal to the ``qpos``
    address (the ``buffer`` or ``qpos`` pointer; hundreds of pointer fields follow, so no read leaves
    the struct); ``time`` is the one double in the 64 bytes before it equal to a value just set
    through the binding, checked again with a second value.

    Raises
    ------
    RuntimeError
        If the layout is not the expected one (then the Python callback is used).
    """
    import ctypes

    base, want = data._address, int(data.qpos.ctypes.data)

    def read(offset, size, dtype):
        return np.frombuffer(ctypes.string_at(base + offset, size), dtype=dtype)

    saved, data.time = data.time, 1234.5678125
    try:
        for chunk in range(0, 1 << 20, 1024):
            hits = np.flatnonzero(read(chunk, 1024, np.int64) == want)
            if hits.size:
                at = chunk + 8 * int(hits[0]) - 64
                found = np.flatnonzero(read(at, 64, np.float64) == 1234.5678125) if at >= 0 else []
                if len(found) == 1:
                    offset = at + 8 * int(found[0])
                    data.time = -0.0009765625
                    if read(offset, 8, np.float64)[0] == -0.0009765625:
                        return offset
                break
    finally:
        data.time = saved
    raise RuntimeError("mjData layout not recognised: time not found before qpos")


class EngineError(RuntimeError):
    """The MuJoCo run failed (non-finite state); the message names the run and the time reached."""


@dataclass(frozen=True)
class EngineSettings:
    """Integration and tracking settings of a MuJoCo run.

    Parameters
    ----------
    h : float
        Integrator step (s).
    kp, kd : float
        Proportional (1/s^2) and derivative (1/s) gains of the computed-torque shape tracking.
    formulation : str
        ``"rk4"``: pad forces applied every RK4 stage (default); ``"implicit"``: pad damping as MuJoCo
        actuators integrated by ``implicitfast`` (for the stiff roller racer).
    """

    h: float = 1e-3
    kp: float = 400.0
    kd: float = 40.0
    formulation: str = "rk4"

    def __post_init__(self):
        if not self.h > 0:
            raise ValueError(f"step h must be > 0 s, got {self.h}")
        if self.formulation not in FORMULATIONS:
            raise ValueError(f"formulation must be one of {FORMULATIONS}, got {self.formulation!r}")


def link_parameters(robot) -> dict:
    """Per-link arrays ``M, J, L, mu, nu, d`` of a robot (the project's ``Robot`` or any object with them).

    Accepts the paper's field names (``M, J, L, mu, nu, d``) or the config's (``mass, inertia,
    half_length, mu, nu, pad``).
    """
    names = {"M": "mass", "J": "inertia", "L": "half_length", "mu": "mu", "nu": "nu", "d": "pad"}
    out = {}
    for key, alt in names.items():
        val = getattr(robot, key, None)
        val = getattr(robot, alt) if val is None else val
        # contiguous float64 copies: the native callback reads them through their addresses
        out[key] = np.ascontiguousarray(np.atleast_1d(np.asarray(val, dtype=float)), dtype=np.float64)
    n = out["M"].size
    if n < 2 or any(v.size != n for v in out.values()):
        raise ValueError(f"robot needs >= 2 links and one value per link for M, J, L, mu, nu, d, got {out}")
    return out


def _link_xml(i: int, p: dict, implicit: bool, inner: str) -> str:
    """MJCF of body ``link{i}`` (0-based) and, nested inside, the links after it."""
    M, J, L, d = (float(p[k][i]) for k in ("M", "J", "L", "d"))
    if i == 0:
        joints = (
            '<joint name="x" type="slide" axis="1 0 0"/><joint name="y" type="slide" axis="0 1 0"/>'
            '<joint name="alpha1" type="hinge" axis="0 0 1"/>'
        )
        pos = "0 0 0"
    else:
        joints = f'<joint name="beta{i}" type="hinge" axis="0 0 1" pos="{-L!r} 0 0"/>'
        pos = f"{float(p['L'][i - 1]) + L!r} 0 0"
    width = 0.04 * float(np.max(p["L"]))
    # x, y inertias only need to be valid (a + b >= c): the links rotate about z only
    return (
        f'<body name="link{i + 1}" pos="{pos}">{joints}'
        f'<inertial pos="0 0 0" mass="{M!r}" diaginertia="{J!r} {J!r} {J!r}"/>'
        f'<geom type="capsule" fromto="{-L!r} 0 0 {L!r} 0 0" size="{width!r}" rgba="0.2 0.4 0.8 1"/>'
        f'<site name="pad{i + 1}" pos="{d!r} 0 0" type="box" size="{2 * width!r} {2 * width!r} {width!r}" '
        f'rgba="0.85 0.3 0.1 1"/>{inner}</body>'
    )


_FLAGS = '<flag contact="disable" constraint="disable" spring="disable" damper="disable"/>'
"""MuJoCo stages the model has nothing for: contacts, constraints (no limits, equalities or friction loss),
joint springs and dampers.  Skipping them changes no number (the states are the same to the bit) and saves
18 % of a step (6.8 instead of 8.2 us; the pad damping is the control callback's, or actuators')."""


def build_mjcf(robot, h: float = 1e-3, formulation: str = "rk4") -> str:
    """MJCF text of the n_L-link robot (see the module notes).

    Parameters
    ----------
    robot : Robot
        Link parameters (:func:`link_parameters`).
    h : float
        Integrator step (s).
    formulation : str
        One of :data:`FORMULATIONS`; ``"implicit"`` adds the pad-damping actuators.
    """
    p = link_parameters(robot)
    n = p["M"].size
    implicit = formulation == "implicit"
    inner = ""
    for i in reversed(range(n)):
        inner = _link_xml(i, p, implicit, inner)
    acts = [
        '<general name="work" joint="beta1" dyntype="integrator" gainprm="0" biastype="none"/>',
        '<general name="dissipated" joint="beta1" dyntype="integrator" gainprm="0" biastype="none"/>',
    ]
    if implicit:
        for i in range(n):
            for axis, coef in (("1 0 0 0 0 0", p["mu"][i]), ("0 1 0 0 0 0", p["nu"][i])):
                acts.append(
                    f'<general site="pad{i + 1}" gear="{axis}" gaintype="fixed" gainprm="0" '
                    f'biastype="affine" biasprm="0 0 {-float(coef)!r}"/>'
                )
    integrator = "implicitfast" if implicit else "RK4"
    span = float(np.sum(p["L"]))
    return (
        '<mujoco model="upm_robot"><compiler angle="radian" inertiafromgeom="false" autolimits="true"/>'
        f'<option timestep="{h!r}" integrator="{integrator}" gravity="0 0 0">{_FLAGS}</option>'
        '<visual><global offwidth="640" offheight="480"/></visual>'
        '<worldbody><light pos="0 0 20" dir="0 0 -1" directional="true"/>'
        f'<camera name="top" pos="0 0 {4 * span!r}" xyaxes="1 0 0 0 1 0"/>{inner}</worldbody>'
        f"<actuator>{''.join(acts)}</actuator></mujoco>"
    )


class MujocoRobot:
    """A compiled MuJoCo model of the robot with the pad forces and the shape input attached.

    Parameters
    ----------
    robot : Robot
        Link parameters (:func:`link_parameters`).
    inputs : Gait or list of Gait, optional
        Shape inputs ``phi_j(t)`` (one per joint; :class:`paperrepro.gaits.Gait` or any object with
        ``at(t) -> (phi, dphi, ddphi)``).  Without inputs the hinges are free (no torque).
    settings : EngineSettings
    """

    def __init__(self, robot, inputs=None, settings: EngineSettings = EngineSettings()):
        import mujoco

        _compile_kernels()

        self.mujoco = mujoco
        self.params = link_parameters(robot)
        self.n = self.params["M"].size
        self.settings = settings
        self.model = m = mujoco.MjModel.from_xml_string(build_mjcf(robot, settings.h, settings.formulation))
        self.data = d = mujoco.MjData(m)
        if inputs is not None and not isinstance(inputs, (list, tuple)):
            inputs = [inputs]
        if inputs is not None and len(inputs) != self.n - 1:
            raise ValueError(f"{self.n} links need {self.n - 1} shape inputs, got {len(inputs)}")
        self.inputs = inputs
        self.set_active(inputs)
        self.bodies = np.array([m.body(f"link{i + 1}").id for i in range(self.n)])
        self.sites = np.array([m.site(f"pad{i + 1}").id for i in range(self.n)])
        self.roots = m.body_rootid[self.bodies].copy()
        self.hinge_q = np.array([m.jnt_qposadr[m.joint(f"beta{j}").id] for j in range(1, self.n)])
        self.hinge_v = np.array([m.jnt_dofadr[m.joint(f"beta{j}").id] for j in range(1, self.n)])
        self._unit = np.zeros((self.n - 1, m.nv))
        self._unit[np.arange(self.n - 1), self.hinge_v] = 1.0
        self._minv = np.zeros_like(self._unit)
        self._desired_buf = np.zeros((3, self.n - 1))
        self._pads = np.zeros((self.n, 4))
        # theta = alpha_1 + sum_j beta_j (n - j) / n  (Eq. 1 with alpha_{i+1} = alpha_i + beta_j)
        self.theta_weights = (self.n - np.arange(1, self.n)) / self.n
        self.torque = np.zeros(self.n - 1)
        # views into MjData's buffers (valid for its lifetime; attribute access costs ~1 us each)
        self._views = (d.site_xpos, d.site_xmat, d.cvel, d.subtree_com, d.xipos)
        self._qpos, self._qvel, self._qfrc, self._qacc, self._ctrl = (
            d.qpos,
            d.qvel,
            d.qfrc_applied,
            d.qacc_smooth,
            d.ctrl,
        )
        self._xfrc = d.xfrc_applied
        first = int(self.hinge_v[0])
        if not np.array_equal(self.hinge_v, np.arange(first, first + self.n - 1)):
            raise RuntimeError("hinge dofs are expected to be contiguous in MuJoCo's dof order")
        self._hinges = slice(first, first + self.n - 1)
        self._gain = self._minv[:, self._hinges]  # a view: mj_solveM refreshes it in place
        self._mu, self._nu = self.params["mu"], self.params["nu"]
        self._rk4 = settings.formulation == "rk4"

    # -- pad forces -------------------------------------------------------------------------------
    def pad_forces(self):
        """Viscous pad forces ``-mu v_par e - nu v_perp n`` at the current state (no side effects).

        Needs MuJoCo's position and velocity stages (after ``mj_forward``).

        Returns
        -------
        force : ndarray, shape (n, 2)
            World-frame force on each pad (N).
        vel : ndarray, shape (n, 2)
            ``(v_par, v_perp)`` of each pad (m/s, Eqs. 3-4).
        power : float
            Dissipated power ``2P`` (W, Eq. 5).
        """
        scratch = np.zeros_like(self.data.xfrc_applied)
        out = np.zeros((self.n, 4))
        power = _pad_kernel(
            *self._views, self.sites, self.bodies, self.roots, self.params["mu"], self.params["nu"], scratch, out
        )
        return out[:, :2].copy(), out[:, 2:].copy(), float(power)

    # -- shape input ------------------------------------------------------------------------------
    def set_active(self, pieces, window=(-math.inf, math.inf)) -> None:
        """Inputs to follow from now on (one piece of each, see ``_Segments``) and the time window they hold in."""
        self.active, self.window = pieces, window
        self._table = None if pieces is None else step_table(pieces)
        if getattr(self, "_ints", None) is not None:
            self._point_table()

    def native_callback(self):
        """The C control callback (a ctypes function pointer) for this robot, or ``None`` to use :meth:`control`.

        Native for the RK4 formulation with step-table inputs (project ``Gait`` objects) when numba and
        MuJoCo's shared library are there.  Builds the address table the callback reads (``_I_*``
        layout): MuJoCo's buffers (fixed for the ``MjData``'s lifetime), the robot's index and parameter
        arrays, the scratch buffers of :meth:`control` and the active piece's step table.  Install it
        with :meth:`use_native` before ``mj_step``.
        """
        if not self._rk4 or (self.inputs is not None and self._table is None) or _build_native() is None:
            return None
        if getattr(self, "_ints", None) is None:
            try:
                offset = _time_offset(self.data)
            except RuntimeError:  # pragma: no cover - another mjData layout: the Python callback
                return None
            self._native_arrays = [np.ascontiguousarray(a, dtype=np.int64) for a in self._index_arrays()]
            m, d = self.model, self.data
            buffers = (d.qpos, d.qvel, d.qfrc_applied, d.qacc_smooth, d.ctrl, *self._views, d.xfrc_applied)
            ints = np.zeros(_N_INTS, dtype=np.int64)
            ints[_I_QPOS : _I_XFRC + 1] = [b.ctypes.data for b in buffers]
            ints[_I_SITES : _I_HV + 1] = [a.ctypes.data for a in self._native_arrays]
            scratch = (self._mu, self._nu, self._pads, self._unit, self._minv, self._desired_buf, self.torque)
            ints[_I_MU : _I_TORQUE + 1] = [a.ctypes.data for a in scratch]
            ints[_I_TIME], ints[_I_N], ints[_I_NQ], ints[_I_NV] = offset, self.n, m.nq, m.nv
            ints[_I_NBODY], ints[_I_NSITE], ints[_I_FIRST] = m.nbody, m.nsite, self._hinges.start
            self._reals = np.zeros(_N_REALS)
            ints[_I_REALS] = self._reals.ctypes.data
            self._ints = ints
            self._point_table()
        return _native.ctypes

    def _index_arrays(self):
        """Index arrays of the pad kernel and the torque kernel, in the table's order (``_I_SITES .. _I_HV``)."""
        return self.sites, self.bodies, self.roots, self.hinge_q, self.hinge_v

    def _point_table(self) -> None:
        """Point the native table at the active piece (step table, time window) and the gains."""
        ints, reals = self._ints, self._reals
        ints[_I_ACTIVE] = self.active is not None
        if self.active is not None:
            offsets, table = self._table
            ints[_I_OFFSETS], ints[_I_TABLE], ints[_I_ROWS] = offsets.ctypes.data, table.ctypes.data, table.shape[0]
        reals[:] = (self.window[0], self.window[1], self.settings.kp, self.settings.kd, float(self.n))

    def use_native(self) -> None:
        """Make this robot the one the C callback (:meth:`native_callback`) reads."""
        _CONTEXT.value = int(self._ints.ctypes.data)

    def desired(self, t):
        """``(beta, beta_dot, beta_ddot)`` demanded at ``t``: ``n_L`` times each input (Eq. 1), shape (3, k)."""
        buf = self._desired_buf
        t = min(max(t, self.window[0]), self.window[1])
        if self._table is not None:
            _inputs_kernel(t, *self._table, float(self.n), buf)
            return buf
        for j, g in enumerate(self.active):
            p, dp, ddp = g.at(t)
            buf[0, j], buf[1, j], buf[2, j] = self.n * p, self.n * dp, self.n * ddp
        return buf

    def _implicit_response(self):
        """``(a_0, G)`` of MuJoCo's ``implicitfast`` update ``(M - h dF/dqvel)^-1 F``.

        The pads' damping is ``dF/dqvel = -sum_k c_k m_k m_k^T`` with actuator moments ``m_k``.
        """
        mj, m, d = self.mujoco, self.model, self.data
        mass = np.zeros((m.nv, m.nv))
        mj.mj_fullM(m, d, mass)
        mom = np.zeros((m.nu, m.nv))
        mj.mju_sparse2dense(mom, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
        mass += m.opt.timestep * (mom[2:].T * -m.actuator_biasprm[2:, 2]) @ mom[2:]
        inv = np.linalg.inv(mass)
        return inv @ d.qfrc_smooth, inv[np.ix_(self.hinge_v, self.hinge_v)]

    def control(self, m, d):
        """MuJoCo control callback (every RK4 stage): pad forces, computed hinge torque, energy rates.

        Hinge accelerations respond linearly to hinge torques: with zero torque MuJoCo's smooth
        acceleration gives ``a_0``; the hinge block of ``M^-1`` (``mj_solveM``) gives the response.
        """
        mj = self.mujoco
        qfrc = self._qfrc
        qfrc[self._hinges] = 0.0
        if self._rk4:
            power = _pad_kernel(
                *self._views, self.sites, self.bodies, self.roots, self._mu, self._nu, self._xfrc, self._pads
            )
        else:
            power = float(np.sum(-m.actuator_biasprm[2:, 2] * d.actuator_velocity[2:] ** 2))
        work = 0.0
        if self.active is not None:
            if self._rk4:
                mj.mj_fwdAcceleration(m, d)
                mj.mj_solveM(m, d, self._minv, self._unit)
                a0, gain = self._qacc, self._gain
            else:
                mj.mj_fwdActuation(m, d)
                mj.mj_fwdAcceleration(m, d)
                a0, gain = self._implicit_response()
            s = self.settings
            work = _torque_kernel(
                a0,
                gain,
                self._qpos,
                self._qvel,
                self.hinge_q,
                self.hinge_v,
                self.desired(d.time),
                s.kp,
                s.kd,
                qfrc,
                self.torque,
            )
        ctrl = self._ctrl
        ctrl[0] = work
        ctrl[1] = power

    # -- state in the paper's coordinates ---------------------------------------------------------
    def set_state(self, x, y, theta, phi, dx=0.0, dy=0.0, dtheta=0.0, dphi=None) -> None:
        """Place the robot at ``(x, y, theta, phi)`` (Eqs. 1-2) with velocities ``(dx, dy, dtheta, dphi)``.

        Zero energy integrals.  Velocities are mapped to MuJoCo's through its centre-of-mass Jacobian.
        """
        mj, m, d = self.mujoco, self.model, self.data
        phi = np.atleast_1d(np.asarray(phi, dtype=float))
        dphi = np.zeros_like(phi) if dphi is None else np.atleast_1d(np.asarray(dphi, dtype=float))
        mj.mj_resetData(m, d)
        d.qpos[self.hinge_q] = self.n * phi
        d.qpos[2] = theta - self.theta_weights @ d.qpos[self.hinge_q]
        mj.mj_fwdPosition(m, d)
        d.qpos[0:2] = np.array([x, y]) - d.subtree_com[self.bodies[0], :2]
        mj.mj_fwdPosition(m, d)
        d.qvel[:] = np.linalg.solve(self._velocity_map(), np.concatenate([[dx, dy, dtheta], dphi]))
        d.act[:] = 0.0
        mj.mj_forward(m, d)

    def jump_shape(self, phi, dphi) -> None:
        """Set the shape to ``phi, dphi`` keeping ``x, y, theta``, their rates, the time and the energy integrals.

        The logistic reading of Eq. (17) jumps by ``~3.7e-6 (B - A)`` at ``a`` and ``b``; like the
        derivation's integration (which restarts at breakpoints with the fiber state continuous), the
        jump moves no centre of mass and no mean angle.
        """
        mj, d = self.mujoco, self.data
        mj.mj_fwdPosition(self.model, d)
        st = self.state()
        act, now = d.act.copy(), d.time
        self.set_state(st["x"], st["y"], st["theta"], phi, st["dx"], st["dy"], st["dtheta"], dphi)
        d.act[:] = act
        d.time = now

    def _velocity_map(self) -> np.ndarray:
        """Matrix taking MuJoCo's ``qvel`` to ``(x_dot, y_dot, theta_dot, phi_dot_j)`` at the current pose."""
        m, d = self.model, self.data
        jac = np.zeros((3, m.nv))
        self.mujoco.mj_jacSubtreeCom(m, d, jac, self.bodies[0])
        rows = np.zeros((m.nv, m.nv))
        rows[0:2] = jac[0:2]
        rows[2, 2] = 1.0
        rows[2, self.hinge_v] = self.theta_weights
        rows[3 + np.arange(self.n - 1), self.hinge_v] = 1.0 / self.n
        return rows

    def state(self) -> dict:
        """Current ``x, y, theta, phi, phi2..`` and their rates, after ``mj_fwdPosition`` (paper's coordinates)."""
        d = self.data
        beta = d.qpos[self.hinge_q]
        rates = self._velocity_map() @ d.qvel
        out = {
            "x": d.subtree_com[self.bodies[0], 0],
            "y": d.subtree_com[self.bodies[0], 1],
            "theta": d.qpos[2] + self.theta_weights @ beta,
        }
        names = ["phi"] + [f"phi{j}" for j in range(2, self.n)]
        for j, key in enumerate(names):
            out[key] = beta[j] / self.n
        out.update(dx=rates[0], dy=rates[1], dtheta=rates[2])
        for j, key in enumerate(names):
            out["d" + key] = rates[3 + j]
        return out

    def kinetic(self) -> float:
        """Kinetic energy ``T = qvel . M qvel / 2`` (J) from MuJoCo's mass matrix."""
        out = np.zeros(self.model.nv)
        self.mujoco.mj_mulM(self.model, self.data, out, self.data.qvel)
        return 0.5 * float(out @ self.data.qvel)

    def link_poses(self) -> np.ndarray:
        """``(n, 3)``: each link's centre ``x, y`` (m) and absolute angle ``alpha_i`` (rad)."""
        d = self.data
        alpha = d.qpos[2] + np.concatenate([[0.0], np.cumsum(d.qpos[self.hinge_q])])
        return np.column_stack([d.xpos[self.bodies, :2], alpha])

    def warnings(self) -> int:
        """Number of MuJoCo's bad-state warnings (non-finite qpos/qvel/qacc/ctrl) raised so far."""
        mj = self.mujoco
        return sum(
            int(self.data.warning[w].number)
            for w in (
                mj.mjtWarning.mjWARN_BADQPOS,
                mj.mjtWarning.mjWARN_BADQVEL,
                mj.mjtWarning.mjWARN_BADQACC,
                mj.mjtWarning.mjWARN_BADCTRL,
            )
        )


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
    results to the bit).  It replaced ~100 us of per-sample Python (dicts, small arrays).  With the C
    callback the rows of a whole piece of the inputs are stepped and recorded in C (:meth:`record_run`).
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
            self.pieces.append((eng.active, eng.window, eng._table))
        self.piece[i] = len(self.pieces) - 1

    def record_run(self, first: int, last: int, per: int) -> None:
        """Rows ``first .. last`` (one piece of the inputs), ``per`` steps before each, in C (:func:`_sample_kernel`)."""
        eng = self.eng
        if not self.pieces or self.pieces[-1][0] is not eng.active:
            self.pieces.append((eng.active, eng.window, eng._table))
        self.piece[first : last + 1] = len(self.pieces) - 1
        qpos, qvel, act, com, xpos = self._views
        state = (qpos, qvel, act, com.reshape(-1), xpos.reshape(-1))
        out = (self.qpos, self.qvel, self.act, self.com.reshape(self.n_rows, -1), self.xpos.reshape(self.n_rows, -1))
        _sample_kernel(
            eng.model._address, eng.data._address, per, first, last + 1, state, out, self.jac, self.mq, qvel, self._root
        )
        self.filled = last + 1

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
        last = eng.active, eng.window, eng._table
        for p, (active, window, table) in enumerate(self.pieces):
            rows = np.flatnonzero(self.piece == p)
            if table is not None:
                out = np.empty((rows.size, 3, beta.shape[1]))
                _inputs_series(np.maximum(times[rows] - 1e-12, 0.0), *window, *table, float(eng.n), out)
                want[rows] = out[:, 0] / eng.n
                continue
            eng.active, eng.window, eng._table = active, window, table
            for i in rows:
                want[i] = eng.desired(max(times[i] - 1e-12, 0.0))[0] / eng.n
        eng.active, eng.window, eng._table = last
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
    """Step ``per`` RK4 steps per sample, ``n_out`` samples; MuJoCo's callbacks set only for the run.

    The control callback (and, with it, the timer of :func:`_no_clock`) is process-wide in MuJoCo, so it is
    installed here and always removed; MuJoCo's warnings (its default handler writes MUJOCO_LOG.TXT into
    the working directory) are collected and end the run with an :class:`EngineError`.  Only the samples ``keep`` (indices, ascending, from 0)
    are recorded; between them the steps of one piece of the inputs go to MuJoCo in one call.  Returns
    the table's columns (:meth:`_Recorder.columns`).
    """
    mj, settings = eng.mujoco, eng.settings
    rec, row_of = _Recorder(eng, len(keep)), np.full(n_out + 1, -1)
    row_of[keep] = np.arange(len(keep))
    rec.record(0)
    messages = []
    previous, clock = mj.get_mju_user_warning(), mj.get_mjcb_time()
    mj.set_mju_user_warning(messages.append)
    native = eng.native_callback()
    if native is not None:
        eng.use_native()
        mj.set_mjcb_time(_still_clock.ctypes)  # MuJoCo's profiling timers: ~20 % of a step (_no_clock)
    mj.set_mjcb_control(eng.control if native is None else native)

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
        in_c = native is not None and len(keep) == n_out + 1  # every sample: the rows of a piece in C
        for first, last, (active, lo, hi) in _runs(_Segments(inputs).schedule(n_out, dt)):
            if active is not eng.active:
                check(first - 1)
                eng.set_active(active, (lo, hi))
                _follow_jump(eng, (first - 1) * dt)
            if in_c:
                rec.record_run(first, last, per)
                if messages:
                    check(last)
                continue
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
        mj.set_mjcb_time(clock)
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
) -> pd.DataFrame:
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
    df = pd.DataFrame(_march(eng, inputs, dt, per, n_out, name, t_end, keep))
    df["t"] = np.round(keep * dt, 10)
    df.attrs.update(
        runtime_s=time.perf_counter() - start,
        cpu_s=time.process_time() - cpu,
        h=settings.h,
        formulation=settings.formulation,
    )
    return df
