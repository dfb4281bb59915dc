"""The anisotropic viscous pad forces (Sec. 2.3, Eqs. 3-5) as MuJoCo applies them.

Each pad ``i`` moving with velocity ``v`` gets the force ``F = -(mu_i e_i e_i^T + nu_i n_i n_i^T) v``
(``e_i`` along the link, ``n_i`` normal to it), applied at the pad: MuJoCo's ``xfrc_applied`` of the
link's body holds ``F`` and its moment ``r x F`` about the body's centre of mass (the link centre),
``r`` the arm from the centre to the pad.  The force is recomputed from the state at every evaluation
of the dynamics (every RK4 stage), by the control callback (:meth:`MujocoRobot.control`).
"""

from __future__ import annotations

from paperrepro.dynamics.numba_cache import njit_cached

__all__ = ["pad_kernel", "compile_kernels"]


def pad_kernel(site_xpos, site_xmat, cvel, subtree_com, xipos, sites, bodies, roots, mu, nu, xfrc, out):
    """Pad forces of Eqs. 3-5 into ``xfrc`` (force and moment about each body's centre of mass).

    Each pad's velocity is its body's spatial velocity ``cvel = [omega; v]`` (MuJoCo's, at the root's
    subtree centre of mass) moved to the site; ``e``/``n`` are the site frame's x/y axes.

    Parameters
    ----------
    site_xpos, site_xmat, cvel, subtree_com, xipos : ndarray
        MuJoCo's ``mjData`` arrays of the same names (after the position and velocity stages).
    sites, bodies, roots : ndarray of int
        Per pad: its site, its link's body and that body's root body.
    mu, nu : ndarray
        Per pad: tangential and normal viscous coefficients (N s/m).
    xfrc : ndarray, shape (nbody, 6)
        MuJoCo's ``xfrc_applied``; rows ``bodies`` get ``(F_x, F_y, 0, 0, 0, (r x F)_z)``.
    out : ndarray, shape (n, 4)
        Gets ``(F_x, F_y, v_par, v_perp)`` per pad (N, m/s).

    Returns
    -------
    float
        Dissipated power ``2P = sum mu v_par^2 + nu v_perp^2`` (W, Eq. 5).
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


_compiled = False


def compile_kernels() -> None:
    """Compile :func:`pad_kernel` with numba, once (``cache=True``); without numba it runs interpreted.

    Called by the first :class:`MujocoRobot` rather than at import: jobs that import the engine only for
    its MJCF (the engine-frame figures) never pay numba's import.
    """
    global pad_kernel, _compiled
    if _compiled:
        return
    _compiled = True
    compiled = njit_cached(pad_kernel)
    if compiled is not None:
        (pad_kernel,) = compiled
