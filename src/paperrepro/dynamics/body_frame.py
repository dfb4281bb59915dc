"""Eq. 16's body-frame coefficients read off a model's right-hand side: the rows the fixed-step kernels integrate.

In body velocities ``xi = (xi_x, xi_y, omega)`` the acceleration is affine and the dissipation rate
quadratic at given ``(phi, dphi, ddphi)``; :func:`body_rows` reads both off the generated right-hand
side at a few probe velocities and checks them at one more.
"""

from __future__ import annotations

import math
import types

import numpy as np

from .final_state import N_STATE_ROWS

__all__ = ["body_rows", "numpy_twin"]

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


def numpy_twin(f):
    """``f`` (scalar code on floats through :mod:`math`) with numpy's ufuncs in place of math's: same code, arrays.

    The right-hand side is generated as scalar code (fastest per call for LSODA); re-binding the globals of a
    copy of the function (not of any module) evaluates the very same expressions over many ``phi`` at once.
    """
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
    """``rows(phi, dphi, ddphi)`` for :func:`~paperrepro.dynamics.final_state.x_final_state` and its kernel, from the model's rhs.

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
    f = numpy_twin(f)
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
