"""Batched integration: many parameter sets of the same gait, integrated together.

Why it is fast and where it is exact
------------------------------------
* **Shared input.** Every parameter set follows the same ``phi(t)``, so all of
  them can share one time grid and one evaluation of ``phi, phi_dot,
  phi_ddot`` per stage.
* **Linearity in the friction parameters.** With the links (``M, J, L``)
  fixed, each coefficient of Eq. 16 is ``M(phi)^-1`` (friction-free) times
  forces polynomial in ``mu_i, nu_i, d_i``; the derivation shows exactly nine
  monomials occur (``1, mu_i, nu_i, nu_i d_i, nu_i d_i^2``).  So the 17
  coefficients factor exactly as ``C(phi) @ m(mu, nu, d)``: ``C`` (17 x 9) is
  compiled scalar code in ``phi`` alone, ``m`` is computed once per batch, and
  a stage costs one scalar evaluation of ``C`` and one small matrix product,
  whatever the size of the expressions.  The factorisation is computed and
  checked symbolically (:func:`_factor` refuses a denominator that depends on
  a free parameter) and tested against the direct expressions.
* **Body frame.** Eq. 16's coefficients depend on ``phi`` only, so the fiber
  dynamics are integrated in body velocities ``xi`` (true time derivative,
  ``xi_dot = a - omega J xi``) with the position reconstructed by
  ``g_dot = R(theta) xi``.  No approximation.
* **Symmetric pads (y-gait, Eq. 25).** The derivation shows that with
  ``d1 = -d2`` every term that could move ``x`` or ``theta`` from rest vanishes
  identically (checked symbolically at run time, not assumed), so ``x = theta
  = 0`` exactly and the y-gait reduces to the *linear scalar* ODE
  ``xi_y' = gamma_yy(phi) xi_y + Gamma_p(phi) phi_dot`` (2 states).
* **Piecewise gait.** In a locked section ``phi_dot = 0`` and the coefficients
  are constant; for the linear y-gait ODE the section is then solved in closed
  form (``xi_y`` decays exponentially and ``y`` gains ``xi_y (e^{a T} - 1)/a``).
  The x-gait's body dynamics stay nonlinear (``omega x xi``) in locked
  sections, so those are integrated, with coefficients evaluated once.  In
  an active section only the gait's one active step is evaluated
  (:meth:`paperrepro.dynamics.gaits.Gait.segment`, exact between breakpoints).

Error control: an embedded Dormand-Prince 5(4) pair with one adaptive step for
the whole batch, accepted when the largest scaled error over all parameter
sets is below 1 (``rtol``, ``atol``), so every member meets the tolerance.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import sympy as sp

from paperrepro.dynamics import kernels
from paperrepro.dynamics.gaits import Gait
from paperrepro.model.derivation import UPMDerivation
from paperrepro.model.robot import Robot
from paperrepro.model.tables import coefficient_table

__all__ = ["BatchModel", "batch_net_motion", "dp54", "param_arrays"]

# Dormand-Prince 5(4) tableau
_C = np.array([0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1, 1])
_A = [
    [],
    [1 / 5],
    [3 / 40, 9 / 40],
    [44 / 45, -56 / 15, 32 / 9],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
    [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
]
_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0])
_E = _B - np.array([5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])


def dp54(
    f,
    t0: float,
    t1: float,
    y0: np.ndarray,
    rtol: float,
    atol: float,
    h0: float | None = None,
    max_steps: int = 200_000,
    hmax: float = np.inf,
):
    """Integrate ``y' = f(t, y)`` for a batch (``y`` of shape (n_state, n_batch)) from ``t0`` to ``t1``.

    One step size for the whole batch, at most ``hmax``; a step is accepted
    when the largest RMS-scaled error estimate over the batch is <= 1.

    Returns
    -------
    y1 : ndarray
        State at ``t1``.
    n_steps : int
        Accepted steps.

    Raises
    ------
    RuntimeError
        If the step size underflows or ``max_steps`` is exceeded (with the time reached).
    """
    t, y = float(t0), np.array(y0, dtype=float)
    if t1 <= t0:
        return y, 0
    k1 = f(t, y)
    h = min(h0 or 0.05, hmax, t1 - t0)
    n = 0
    while t < t1:
        if n > max_steps:
            raise RuntimeError(f"batched integration exceeded {max_steps} steps at t = {t:.4f} s")
        h = min(h, hmax, t1 - t)
        ks = [k1]
        for i in range(1, 7):
            yi = y + h * sum(a * k for a, k in zip(_A[i], ks))
            ks.append(f(t + _C[i] * h, yi))
        y_new = y + h * sum(b * k for b, k in zip(_B, ks) if b != 0)
        err = h * sum(e * k for e, k in zip(_E, ks) if e != 0)
        scale = atol + rtol * np.maximum(np.abs(y), np.abs(y_new))
        en = float(np.sqrt(np.mean((err / scale) ** 2, axis=0)).max())
        if not np.isfinite(en):
            raise RuntimeError(f"batched integration produced non-finite values at t = {t:.4f} s")
        if en <= 1.0:
            t += h
            y = y_new
            k1 = ks[-1]  # FSAL
            n += 1
        fac = 0.9 * en**-0.2 if en > 0 else 5.0
        h *= min(5.0, max(0.2, fac))
        if h < 1e-12 * max(1.0, abs(t)):
            raise RuntimeError(f"batched integration step size underflow at t = {t:.4f} s")
    return y, n


_FREE = ("mu1", "mu2", "nu1", "nu2", "d1", "d2")


def _factor(exprs, phi, free, numbers):
    """Write each expression as ``sum_k c_k(phi) m_k(free)`` with monomials ``m_k`` of the free parameters.

    Exact: with the link parameters fixed, Eq. 16's coefficients are
    ``M(phi)^-1`` (no friction) times forces that are polynomial in the pad
    coefficients and positions, so each is a polynomial in ``free`` whose
    coefficients are functions of ``phi`` alone.  Checked, not assumed: a
    denominator that involves a free parameter raises.

    Returns
    -------
    monomials : list of tuple of int
        Exponents of ``free`` per monomial.
    coef : callable
        ``coef(phi)`` -> flat list (row-major, ``len(exprs) x len(monomials)``), scalar code on floats.
    flat : list of sympy.Expr
        The same coefficients as expressions (for vectorised code).
    """
    rows, index = [], {}
    for e in exprs:
        num, den = sp.fraction(sp.together(sp.sympify(e).xreplace(numbers)))
        if den.free_symbols & set(free):
            raise ValueError(f"coefficient is not polynomial in {free}: denominator {den}")
        terms = {}
        for mon, c in sp.Poly(sp.expand(num), *free).terms():
            index.setdefault(mon, len(index))
            terms[mon] = c / den
        rows.append(terms)
    monomials = sorted(index, key=index.get)
    flat = [row.get(m, sp.Integer(0)) for row in rows for m in monomials]
    return monomials, sp.lambdify([phi], flat, modules="math", cse=True), flat


class BatchModel:
    """Eq. 16's coefficients for many pad/friction parameter sets at once (two links).

    Parameters
    ----------
    der : UPMDerivation
        Two-link derivation.
    links : Robot, optional
        The links' ``M, J, L`` shared by every member of a batch (default: the
        paper's Eq. 21 links); ``mu, nu, d`` vary across the batch.

    Notes
    -----
    Each coefficient is factored (exactly, :func:`_factor`) as
    ``C(phi) @ m(mu, nu, d)``: a ``17 x 9`` matrix of scalar functions of
    ``phi`` times 9 monomials of the friction and pad parameters (``1, mu_i,
    nu_i, nu_i d_i, nu_i d_i^2``).  A stage of the batched integrator then
    costs one scalar evaluation of ``C`` and one small matrix product,
    independent of the expressions' size.
    """

    def __init__(self, der: UPMDerivation, links: Robot | None = None):
        if der.m != 1:
            raise ValueError("batched sweeps are implemented for two links")
        self.der = der
        links = links or Robot.two_link()
        params = der.param_symbols()
        self.links = {k: tuple(float(v) for v in getattr(links, k)) for k in ("M", "J", "L")}
        fixed = dict(zip([str(p) for p in params], links.values()))
        free = [p for p in params if str(p) in _FREE]
        numbers = {p: sp.Float(fixed[str(p)], 17) for p in params if str(p) not in _FREE}
        self.free = [str(p) for p in free]
        self._free_index = [[str(p) for p in params].index(k) for k in self.free]
        self._phi = der.phi[0]
        self._free_syms, self._numbers = free, numbers
        self._vectorised = {}  # numpy versions of the factored coefficients, compiled on first use
        self._n_coef = len(der.drift) + len(der.push) + 2  # and the two cross terms of the theta row

    # The full factorisation (x-gait) and the symmetric-pad one (y-gait) are each built on first
    # use: a sweep job needs one of them (~0.6 s of sympy each).
    @cached_property
    def _full(self):
        der = self.der
        exprs = list(der.drift) + list(der.push)
        cross = [
            der.cross.get((2, "dphi1", "omega"), sp.Integer(0)),
            der.cross.get((2, "dphi1", "dphi1"), sp.Integer(0)),
        ]
        return _factor(exprs + cross, self._phi, self._free_syms, self._numbers)

    @cached_property
    def _y(self):
        der = self.der
        return _factor([der.drift[1, 1], der.push[1, 0], der.push[1, 1]], self._phi, self._free_syms, self._numbers)

    _monomials = property(lambda self: self._full[0])
    _coef = property(lambda self: self._full[1])
    _flat = property(lambda self: self._full[2])
    _y_monomials = property(lambda self: self._y[0])
    _y_coef = property(lambda self: self._y[1])
    _y_flat = property(lambda self: self._y[2])

    @cached_property
    def symmetric_pads_decouple(self) -> bool:
        """True if the derivation shows that pads d1 = -d2 decouple x and theta (checked symbolically)."""
        der = self.der
        rows = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der, "d1=-d2")}
        needed_zero = [
            ("x", "drift_y"),
            ("x", "push_dphi1"),
            ("x", "push_ddphi1"),
            ("theta", "drift_y"),
            ("theta", "push_dphi1"),
            ("theta", "push_ddphi1"),
            ("y", "cross_dphi1_theta"),
            ("y", "cross_dphi1_dphi1"),
            ("x", "cross_dphi1_dphi1"),
            ("theta", "cross_dphi1_dphi1"),
        ]
        return all(rows[k] == 0 for k in needed_zero)

    def check_links(self, robots: dict) -> None:
        """Raise ValueError unless the batch's ``M, J, L`` are the links this model was built for."""
        for k, want in self.links.items():
            for got, w in zip(robots[k], want):
                if not np.allclose(got, w, rtol=1e-15, atol=0):
                    raise ValueError(f"batch model built for {k} = {want}; the batch has {k} = {got}")

    def monomials(self, P: list, which: str = "full") -> np.ndarray:
        """The monomials ``m(mu, nu, d)`` over the batch, shape (n_monomials, n_batch)."""
        vals = [np.asarray(P[i], dtype=float) for i in self._free_index]
        out = np.ones((len(self._monomials if which == "full" else self._y_monomials),) + vals[0].shape)
        for row, mon in zip(out, self._monomials if which == "full" else self._y_monomials):
            for v, e in zip(vals, mon):
                if e:
                    row *= v**e
        return out

    def coefficients(self, phi: float, mono: np.ndarray):
        """``(A_D (3x3), A_P (3x2), cross_omega, cross_dphi2)`` over the batch, from :meth:`monomials`."""
        v = np.asarray(self._coef(phi)).reshape(self._n_coef, -1) @ mono
        return v[:9].reshape(3, 3, -1), v[9:15].reshape(3, 2, -1), v[15], v[16]

    def y_coefficients(self, phi: float, mono: np.ndarray):
        """``(gamma_yy, Gamma_p, Gamma_pp)`` of the symmetric-pad reduction over the batch."""
        return np.asarray(self._y_coef(phi)).reshape(3, -1) @ mono

    def _table(self, which: str, phi: np.ndarray, basis: np.ndarray | None = None) -> np.ndarray:
        """Factored coefficients at many ``phi``: shape ``phi.shape + (n_coef, n_monomials)``.

        With ``basis`` (n_monomials, r) the monomial axis is contracted with it: ``... + (n_coef, r)``.
        """
        flat = self._flat if which == "full" else self._y_flat
        if which not in self._vectorised:
            nonzero = [i for i, e in enumerate(flat) if e != 0]  # about half the factored entries vanish
            self._vectorised[which] = (
                nonzero,
                sp.lambdify([self._phi], [flat[i] for i in nonzero], modules="numpy", cse=True),
            )
        nonzero, fn = self._vectorised[which]
        phi = np.asarray(phi, dtype=float)
        n_mono = len(self._monomials if which == "full" else self._y_monomials)
        rows = np.zeros((len(flat),) + phi.shape)
        for i, v in zip(nonzero, fn(phi)):
            rows[i] = v  # constants broadcast
        rows = rows.reshape((-1, n_mono, phi.size)).transpose(0, 2, 1)  # (n_coef, n_phi, n_mono)
        if basis is not None:
            rows = rows @ basis  # n_coef matrix products (n_phi x n_mono) @ (n_mono x r)
        return np.moveaxis(rows, 0, 1).reshape(phi.shape + rows.shape[:1] + rows.shape[2:])

    def kernel_rows(self, phi, dphi, ddphi, basis: np.ndarray | None = None) -> np.ndarray:
        """Rows ``(D (3x3 row-major), F (3))`` of ``xi_dot = D xi + F``, shape ``phi.shape + (12, r)``.

        ``D`` is the drift ``A_D`` with the cross term ``cross_omega dphi`` on
        the ``theta`` diagonal, ``F = A_P (dphi, ddphi) + cross_dphi2 dphi^2``
        (Eq. 16).  Per monomial (``r = 9``), or per column of ``basis`` (9, r)
        when given; contract with the weights of :meth:`monomials` for a
        point's coefficients.
        """
        C = self._table("full", phi, basis)
        dphi, ddphi = np.asarray(dphi, dtype=float)[..., None], np.asarray(ddphi, dtype=float)[..., None]
        rows = np.empty(C.shape[:-2] + (12, C.shape[-1]))
        rows[..., :9, :] = C[..., :9, :]
        rows[..., 8, :] += C[..., 15, :] * dphi
        rows[..., 9, :] = C[..., 9, :] * dphi + C[..., 10, :] * ddphi
        rows[..., 10, :] = C[..., 11, :] * dphi + C[..., 12, :] * ddphi
        rows[..., 11, :] = C[..., 13, :] * dphi + C[..., 14, :] * ddphi + C[..., 16, :] * dphi**2
        return rows

    def y_rows(self, phi, dphi, ddphi, basis: np.ndarray | None = None) -> np.ndarray:
        """Rows ``(gamma_yy, Gamma_p dphi + Gamma_pp ddphi)`` of the y reduction, shape ``phi.shape + (2, r)``."""
        C = self._table("y", phi, basis)
        dphi, ddphi = np.asarray(dphi, dtype=float)[..., None], np.asarray(ddphi, dtype=float)[..., None]
        rows = np.empty(C.shape[:-2] + (2, C.shape[-1]))
        rows[..., 0, :] = C[..., 0, :]
        rows[..., 1, :] = C[..., 1, :] * dphi + C[..., 2, :] * ddphi
        return rows


def param_arrays(robots: dict) -> list:
    """Flat parameter list (order of ``param_symbols``) of arrays, from per-link arrays."""
    out = []
    for key in ("M", "J", "L", "mu", "nu", "d"):
        out.extend(np.asarray(v, dtype=float) for v in robots[key])
    return out


def batch_net_motion(
    bm: BatchModel,
    gait: Gait,
    robots: dict,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    symmetric_pads: bool = False,
    method: str = "auto",
) -> np.ndarray:
    """Net ``(x, y, theta)`` at the end of ``gait`` for every parameter set, from rest at the origin.

    Parameters
    ----------
    bm : BatchModel
    gait : Gait
        Shared input.
    robots : dict
        ``{"M": (M1, M2), "J": ..., "L": ..., "mu": ..., "nu": ..., "d": (d1, d2)}``, each entry an
        array over the batch (or a scalar).
    rtol, atol : float
        Tolerances of the ``adaptive`` method (the ``kernel`` method's fixed steps are ~1e-8 accurate).
    symmetric_pads : bool
        Use the exact y-gait reduction (requires ``d1 = -d2`` for every member; checked).
    method : {"auto", "kernel", "adaptive"}
        ``kernel``: numba-compiled fixed-step order-8 kernels aligned with the gait's breakpoints
        (:mod:`paperrepro.dynamics.kernels`); ``adaptive``: the numpy Dormand-Prince 5(4) batch
        integrator (:func:`dp54`); ``auto``: the kernels when numba is installed.

    Returns
    -------
    ndarray, shape (3, n_batch)
    """
    if method not in ("auto", "kernel", "adaptive"):
        raise ValueError(f"method must be auto, kernel or adaptive, got {method!r}")
    bm.check_links(robots)
    P = param_arrays(robots)
    n = np.broadcast(*P).shape[0] if np.broadcast(*P).shape else 1
    P = [np.broadcast_to(p, (n,)).astype(float) for p in P]
    use_kernel = method == "kernel" or (method == "auto" and kernels.HAVE_NUMBA)
    if symmetric_pads:
        if not (bm.symmetric_pads_decouple and np.allclose(P[-2], -P[-1])):
            raise ValueError("symmetric_pads needs d1 = -d2 and the derived decoupling")
        ymono = bm.monomials(P, "y")
        y = kernels.y_net_motion(bm, gait, ymono) if use_kernel else _adaptive_y(bm, gait, ymono, rtol, atol)
        return np.vstack([np.zeros(n), y, np.zeros(n)])
    mono = bm.monomials(P)
    return kernels.x_net_motion(bm, gait, mono) if use_kernel else _adaptive_full(bm, gait, mono, rtol, atol)


def _is_locked(gait: Gait, t0: float, t1: float) -> bool:
    mid = 0.5 * (t0 + t1)
    return not any(a <= mid <= b for a, b in gait.active_intervals())


def _adaptive_y(bm: BatchModel, gait: Gait, ymono: np.ndarray, rtol: float, atol: float) -> np.ndarray:
    """Net ``y`` of the symmetric-pad reduction with :func:`dp54` (closed form in locked sections)."""
    Y = np.zeros((2, ymono.shape[1]))  # (y, xi_y)

    def f(t, Y, g):
        phi, dphi, ddphi = g.at(t)
        a, b, c = bm.y_coefficients(phi, ymono)
        return np.array([Y[1], a * Y[1] + b * dphi + c * ddphi])

    breaks = gait.breaks
    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        if _is_locked(gait, t0, t1):
            a = bm.y_coefficients(gait.at(t0)[0], ymono)[0]
            T = t1 - t0
            growth = np.expm1(a * T)
            ratio = np.where(np.abs(a * T) > 1e-12, growth / np.where(a == 0, 1, a), T)
            Y = np.array([Y[0] + Y[1] * ratio, Y[1] * (1 + growth)])
        else:
            seg = gait.segment(t0, t1)  # only the steps active here are evaluated (exact)
            Y, _ = dp54(lambda t, Y, g=seg: f(t, Y, g), t0, t1, Y, rtol, atol, hmax=seg.max_step())
    return Y[0]


def _adaptive_full(bm: BatchModel, gait: Gait, mono: np.ndarray, rtol: float, atol: float) -> np.ndarray:
    """Net ``(x, y, theta)`` of the full body-frame fiber equations with :func:`dp54`."""
    Y = np.zeros((6, mono.shape[1]))  # (x, y, theta, xi_x, xi_y, omega)

    def rates(Y, AD, AP, cw, cpp, dphi, ddphi):
        xi = Y[3:6]
        acc = np.einsum("ijn,jn->in", AD, xi) + AP[:, 0] * dphi + AP[:, 1] * ddphi
        acc[2] = acc[2] + cw * dphi * xi[2] + cpp * dphi * dphi
        c, s = np.cos(Y[2]), np.sin(Y[2])
        return np.array(
            [
                c * xi[0] - s * xi[1],
                s * xi[0] + c * xi[1],
                xi[2],
                acc[0] + xi[2] * xi[1],
                acc[1] - xi[2] * xi[0],
                acc[2],
            ]
        )

    breaks = gait.breaks
    for t0, t1 in zip(breaks[:-1], breaks[1:]):
        seg = gait.segment(t0, t1)  # only the steps active here are evaluated (exact)
        if _is_locked(gait, t0, t1):
            coef = bm.coefficients(gait.at(t0)[0], mono)

            def f(t, Y, coef=coef):
                return rates(Y, *coef, 0.0, 0.0)
        else:

            def f(t, Y, g=seg):
                phi, dphi, ddphi = g.at(t)
                return rates(Y, *bm.coefficients(phi, mono), dphi, ddphi)

        # a locked segment has no active step: max_step() is inf there
        Y, _ = dp54(f, t0, t1, Y, rtol, atol, hmax=seg.max_step())
    return Y[:3]
