"""The robot's physical parameters (Sec. 2, Eq. 21): one entry per link.

:data:`PARAMETERS` is the one place that fixes their order (mass ``M``, inertia ``J``,
half-length ``L``, friction ``mu`` along and ``nu`` across the link, pad ``d``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Order of the per-link parameters everywhere a flat parameter list is used
#: (:meth:`Robot.values`, :meth:`paperrepro.model.derivation.UPMDerivation.param_symbols`).
PARAMETERS = ("M", "J", "L", "mu", "nu", "d")

#: Fiber coordinates, in the order of the fiber equations of Eq. (16) (also
#: :data:`paperrepro.model.derivation.FIBER`).  Kept here, free of sympy, for the studies that only
#: read simulation tables.
FIBER = ("x", "y", "theta")


@dataclass(frozen=True)
class Robot:
    """Physical parameters of an n_L-link robot, one entry per link.

    Parameters
    ----------
    M : tuple of float
        Link masses (kg), > 0.
    J : tuple of float
        Link inertias about their centres (kg m^2), > 0.
    L : tuple of float
        Link half-lengths (m), > 0 (each link is ``2 L`` long).
    mu : tuple of float
        Viscous coefficient along the link (N s/m), >= 0.
    nu : tuple of float
        Viscous coefficient across the link (N s/m), >= 0.
    d : tuple of float
        Signed pad position along each link from its centre (m).
    """

    M: tuple
    J: tuple
    L: tuple
    mu: tuple
    nu: tuple
    d: tuple

    def __post_init__(self):
        n = len(self.M)
        for key in PARAMETERS[1:]:
            if len(getattr(self, key)) != n:
                raise ValueError(f"Robot.{key} must have {n} entries like Robot.M")
        for key, lo, strict in (("M", 0, True), ("J", 0, True), ("L", 0, True), ("mu", 0, False), ("nu", 0, False)):
            for v in getattr(self, key):
                if not np.isfinite(v) or (v <= lo if strict else v < lo):
                    rng = "> 0" if strict else ">= 0"
                    raise ValueError(f"Robot.{key} must be {rng}, got {v}")

    @property
    def n_links(self) -> int:
        return len(self.M)

    @classmethod
    def two_link(cls, M=1.0, J=1.0 / 12, L=1.0, mu=0.5, nu=1.0, d1=-1.0, d2=1.0) -> Robot:
        """Two identical links (Sec. 4; defaults Eq. 21 with Eq. 25 pads)."""
        return cls((M, M), (J, J), (L, L), (mu, mu), (nu, nu), (d1, d2))

    @classmethod
    def identical(cls, n, M=1.0, J=1.0 / 12, L=1.0, mu=0.5, nu=1.0, d=None) -> Robot:
        """``n`` identical links with pad positions ``d`` (length ``n``)."""
        d = tuple(float(v) for v in (d if d is not None else [0.0] * n))
        return cls((M,) * n, (J,) * n, (L,) * n, (mu,) * n, (nu,) * n, d)

    def values(self) -> list[float]:
        """Flat parameter list in the order of :data:`PARAMETERS`, link by link within each."""
        return [float(v) for key in PARAMETERS for v in getattr(self, key)]

    def replace(self, **kw) -> Robot:
        """Copy with fields replaced (each a tuple, or a scalar broadcast to all links)."""
        vals = {k: getattr(self, k) for k in PARAMETERS}
        for k, v in kw.items():
            vals[k] = tuple(np.broadcast_to(np.asarray(v, dtype=float), (self.n_links,)).tolist())
        return Robot(**vals)
