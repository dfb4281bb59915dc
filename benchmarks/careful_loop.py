"""The careful per-point baseline: the best loop a user would write without paperrepro.

What it is
----------
One parameter set at a time, ``scipy.integrate.solve_ivp`` with ``LSODA``
(``rtol = 1e-8``, ``atol = 1e-10``), integrated section by section between the
gait's breakpoints (``max_step = 1/(2 s)`` in the active sections, so the first
step cannot jump over the logistic transition; unbounded in the locked ones).

The right-hand side is one hand-fused scalar function on Python floats with
``math`` functions, in body-frame coordinates ``(x, y, theta, xi_x, xi_y,
omega)`` (Eq. 13-16: inertial position and heading, body velocities):
no arrays or lists are built inside it, the links' ``M, J, L`` are numbers in
the code and only ``mu, nu, d1, d2`` are arguments (so one function serves a
whole sweep).  The shape input of the section is inlined as
``phi = p0 + amp * g``, ``g = (1 + tanh(s (t - t_c)/2))/2`` (the project's
logistic reading of Eq. 17; ``amp = 0`` in a locked section).

It is generated once from sympy, independently of paperrepro's derivation:
the two-link Lagrangian (kinetic energy only, link centres about the centre of
mass) and the Rayleigh function of the pads (Eq. 5-6) give the Euler-Lagrange
equations for ``x, y, theta``; by rotation invariance the body-frame
acceleration is the inertial one at ``theta = 0`` with ``(x_dot, y_dot) =
(xi_x, xi_y)``, and ``xi_dot = a_body + omega (xi_y, -xi_x)``.  After common
subexpression elimination the expressions are printed to Python source as one
function (:func:`careful_source`) and compiled with ``exec``.  Generation is
not timed (like any one-off coding effort); the loop calls nothing from
paperrepro.

The same right-hand side integrated with ``DOP853`` at ``rtol = 1e-11``
(:func:`reference_net_motion`) is the benchmark's tight reference.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp
from sympy.printing.pycode import PythonCodePrinter

__all__ = ["careful_source", "careful_rhs", "gait_sections", "careful_net_motion", "reference_net_motion"]

_ARGS = "t, s, p0, amp, tc, slope, mu, nu, d1, d2"


def _body_accelerations(M: float, J: float, L: float):
    """Body-frame accelerations of two identical links (symbols: state, phi derivatives, pad parameters)."""
    t = sp.Symbol("t")
    x, y, th, ph = (sp.Function(n)(t) for n in ("x", "y", "th", "ph"))
    mu, nu, d1, d2 = sp.symbols("mu nu d1 d2")
    a1, a2 = th - ph, th + ph
    e1, e2 = sp.Matrix([sp.cos(a1), sp.sin(a1)]), sp.Matrix([sp.cos(a2), sp.sin(a2)])
    c = sp.Matrix([x, y])
    p1, p2 = c - L / 2 * (e1 + e2), c + L / 2 * (e1 + e2)  # equal masses: the joint's offsets are symmetric
    T = (M * (p1.diff(t).dot(p1.diff(t)) + p2.diff(t).dot(p2.diff(t))) + J * (a1.diff(t) ** 2 + a2.diff(t) ** 2)) / 2
    R = 0
    for p, e, dd in ((p1, e1, d1), (p2, e2, d2)):
        v = (p + dd * e).diff(t)
        R += (mu * e.dot(v) ** 2 + nu * sp.Matrix([-e[1], e[0]]).dot(v) ** 2) / 2
    q = [x, y, th]
    eqs = [sp.diff(T, qi.diff(t)).diff(t) - sp.diff(T, qi) + sp.diff(R, qi.diff(t)) for qi in q]
    u, v, w, phi, dphi, ddphi, ax, ay, at = sp.symbols("u v w phi dphi ddphi ax ay at")
    rep = {
        ph.diff(t, 2): ddphi,
        ph.diff(t): dphi,
        x.diff(t, 2): ax,
        y.diff(t, 2): ay,
        th.diff(t, 2): at,
        x.diff(t): u,
        y.diff(t): v,
        th.diff(t): w,
    }
    eqs = [e.subs(rep).subs({th: 0, ph: phi}) for e in eqs]  # theta = 0: body frame (rotation invariance)
    A, b = sp.linear_eq_to_matrix(eqs, [ax, ay, at])
    acc = [sp.simplify(e) for e in A.LUsolve(b)]
    return acc, (u, v, w, phi, dphi, ddphi, mu, nu, d1, d2)


def careful_source(M: float = 1.0, J: float = 1 / 12, L: float = 1.0) -> str:
    """Python source of ``rhs(t, s, p0, amp, tc, slope, mu, nu, d1, d2)`` (one fused function, see module doc)."""
    acc, (u, v, w, phi, dphi, ddphi, *_) = _body_accelerations(*(sp.nsimplify(val) for val in (M, J, L)))
    acc = [acc[0] + w * v, acc[1] - w * u, acc[2]]
    subs, (e0, e1, e2) = sp.cse(acc, symbols=sp.numbered_symbols("c"))
    printer = PythonCodePrinter({"fully_qualified_modules": True})
    lines = [
        f"def rhs({_ARGS}):",
        "    x, y, th, u, v, w = s.tolist()",
        "    g = 0.5 + 0.5 * math.tanh(0.5 * slope * (t - tc))",
        "    phi = p0 + amp * g",
        "    dphi = amp * slope * g * (1.0 - g)",
        "    ddphi = dphi * slope * (1.0 - 2.0 * g)",
        "    ct = math.cos(th)",
        "    st = math.sin(th)",
    ]
    lines += [f"    {name} = {printer.doprint(expr)}" for name, expr in subs]
    lines += [
        f"    a0 = {printer.doprint(e0)}",
        f"    a1 = {printer.doprint(e1)}",
        f"    a2 = {printer.doprint(e2)}",
        "    return (ct * u - st * v, st * u + ct * v, w, a0, a1, a2)",
    ]
    return "\n".join(lines) + "\n"


_CACHE: dict = {}


def careful_rhs(M: float = 1.0, J: float = 1 / 12, L: float = 1.0):
    """The compiled careful right-hand side for links ``M, J, L`` (generated once per process)."""
    key = (float(M), float(J), float(L))
    if key not in _CACHE:
        scope = {"math": math}
        exec(compile(careful_source(*key), "<careful_rhs>", "exec"), scope)  # noqa: S102  our own generated code
        _CACHE[key] = scope["rhs"]
    return _CACHE[key]


def gait_sections(gait) -> list[tuple]:
    """Plain numbers per section: ``(t0, t1, p0, amp, tc, slope, max_step)`` of a logistic paperrepro Gait.

    Done once, outside the loop; the loop itself sees floats only.
    """
    out = []
    for t0, t1 in zip(gait.breaks[:-1], gait.breaks[1:]):
        seg = gait.segment(t0, t1)
        if not seg.steps:
            out.append((float(t0), float(t1), seg.offset, 0.0, 0.0, 1.0, np.inf))
            continue
        (st,) = seg.steps
        if st.kind != "logistic":
            raise ValueError(f"the careful loop implements the logistic reading only, got {st.kind!r}")
        out.append(
            (
                float(t0),
                float(t1),
                seg.offset + st.sign * st.A,
                st.sign * (st.B - st.A),
                st.shift + 0.5 * (st.a + st.b),
                st.s,
                0.5 / st.s,
            )
        )
    return out


def careful_net_motion(rhs, sections, mu, nu, d1, d2, method="LSODA", rtol=1e-8, atol=1e-10) -> np.ndarray:
    """Net ``(x, y, theta)`` at the end of the gait from rest, one parameter set (the careful loop's body)."""
    s = np.zeros(6)
    for t0, t1, p0, amp, tc, slope, hmax in sections:
        sol = solve_ivp(
            rhs,
            (t0, t1),
            s,
            method=method,
            rtol=rtol,
            atol=atol,
            max_step=hmax,
            args=(p0, amp, tc, slope, mu, nu, d1, d2),
        )
        if sol.status != 0:
            raise RuntimeError(f"careful loop failed in section [{t0}, {t1}]: {sol.message}")
        s = sol.y[:, -1]
    return s[:3]


def reference_net_motion(rhs, sections, mu, nu, d1, d2) -> np.ndarray:
    """Tight reference: the same right-hand side with ``DOP853``, ``rtol = 1e-11``, ``atol = 1e-13``."""
    return careful_net_motion(rhs, sections, mu, nu, d1, d2, method="DOP853", rtol=1e-11, atol=1e-13)
