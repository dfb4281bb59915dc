"""Numeric code generated from the symbolic derivation.

The reduced fiber equations (Eq. 16) are turned into an inertial-frame
first-order system and compiled with :func:`sympy.lambdify` using common
subexpression elimination.  The state is

``(x, y, theta, x_dot, y_dot, theta_dot, E_diss, W_act)``

where ``E_diss = int 2P dt`` is the energy dissipated by the pads (J) and
``W_act = int sum_j tau_j phi_dot_j dt`` is the work done by the shape
actuators (J).  The Jacobian with respect to the state is differentiated
symbolically, for the implicit (stiff) integrator used by the roller racer.

A model can be *specialised* to fixed parameter values (``fixed=``): the
numbers are substituted before common subexpression elimination, so the
generated right-hand side only carries the free parameters and the products
of fixed numbers are folded once at compile time instead of at every call.
A specialised model refuses parameter vectors that disagree with its fixed values.

:class:`GeneratedModel` has the same interface without sympy: it runs the module that
:func:`paperrepro.model.codegen.model_source` wrote beside the derivation
(``results/symbolic/upm_n2_model.py``), loaded by :func:`load_model`.  Its constants
(the parameter-only subexpressions) are computed once per parameter vector, so one model
serves every robot of a job.
"""

from __future__ import annotations

from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from paperrepro.model.robot import Robot

if TYPE_CHECKING:  # sympy is imported where code is generated, so Robot stays a light import
    from paperrepro.model.derivation import UPMDerivation


STATE = ("x", "y", "theta", "dx", "dy", "dtheta", "dissipated", "work")


class CompiledModel:
    """Right-hand side, Jacobian and energies of Eq. (16), compiled with cse.

    Parameters
    ----------
    derivation : UPMDerivation
        The symbolic derivation.

    Notes
    -----
    Call signatures: ``rhs(state, phi, dphi, ddphi, params)`` returns the
    8-vector of state derivatives; ``jac(...)`` the 8x8 Jacobian;
    ``kinetic_vectorised(state_rows, phi, dphi, params)`` the kinetic energy ``T`` (J) over many samples.
    ``phi, dphi, ddphi`` are length-m sequences.
    """

    def __init__(self, derivation: UPMDerivation, fixed: dict | None = None):
        import sympy as sp

        self.der = derivation
        self.n_links = derivation.n_links
        m = derivation.m
        names = [str(p) for p in derivation.param_symbols()]
        self.fixed = {str(k): float(v) for k, v in (fixed or {}).items()}
        unknown = sorted(set(self.fixed) - set(names))
        if unknown:
            raise ValueError(f"unknown parameters to fix: {', '.join(unknown)}; known: {', '.join(names)}")
        self._fixed_index = [(names.index(k), v) for k, v in self.fixed.items()]
        self._numbers = {
            p: sp.Float(self.fixed[str(p)], 17) for p in derivation.param_symbols() if str(p) in self.fixed
        }
        self._jac = None  # compiled on first use: only the stiff (roller racer) runs need it
        self._drift = self._push = None  # body-frame coefficients for plots (Figs. 5, 8), compiled on first use
        self.m = m

    @cached_property
    def _source(self):
        """Symbolic first-order system: ``(args, rhs, state, body)`` (built on first use)."""
        import sympy as sp

        derivation, numbers = self.der, self._numbers
        xs = sp.symbols("x y theta dx dy dtheta E_d W_a", real=True)
        X, Y, TH, VX, VY, W = xs[:6]
        xi_x, xi_y, omega = derivation.xi
        c, s = sp.cos(TH), sp.sin(TH)
        body = {xi_x: c * VX + s * VY, xi_y: -s * VX + c * VY, omega: W}
        a = [e.xreplace(numbers).xreplace(body) for e in derivation.accel]
        ax = c * a[0] - s * a[1]
        ay = s * a[0] + c * a[1]
        diss = (2 * derivation.rayleigh).xreplace(numbers).xreplace(body)
        # derivation.torque already has theta_ddot replaced by the fiber equation
        power = sum(tq * dp for tq, dp in zip(derivation.torque, derivation.dphi)).xreplace(numbers).xreplace(body)
        rhs = [VX, VY, W, ax, ay, a[2], diss, power]
        state = list(xs)
        args = [state, derivation.phi, derivation.dphi, derivation.ddphi, derivation.param_symbols()]
        return args, rhs, state, body

    @cached_property
    def _rhs(self):
        """Compiled right-hand side on Python floats (compiled on first use)."""
        import sympy as sp

        args, rhs, _, _ = self._source
        # Scalar code on Python floats ("math") is several times faster per call than numpy scalars.
        return sp.lambdify(args, rhs, modules="math", cse=True)

    @cached_property
    def kinetic_vectorised(self):
        """``T(state_rows, phi, dphi, params)`` (J) over many samples (compiled on first use)."""
        import sympy as sp

        _, _, state, body = self._source
        kin = self.der.kinetic.xreplace(self._numbers).xreplace(body)
        return sp.lambdify(
            [state, self.der.phi, self.der.dphi, self.der.param_symbols()], kin, modules="numpy", cse=True
        )

    def check_params(self, params, name: str = "model") -> None:
        """Raise ValueError if ``params`` disagree with the values this model was specialised to."""
        for i, v in self._fixed_index:
            if not np.isclose(params[i], v, rtol=1e-15, atol=0):
                key = str(self.der.param_symbols()[i])
                raise ValueError(f"{name}: the model is specialised to {key} = {v}, got {key} = {params[i]}")

    def bound_rhs(self, params):
        """``f(state, phi, dphi, ddphi)`` (list of 8 floats) with ``params`` bound: the integrators' hot loop."""
        f = self._rhs
        return lambda state, phi, dphi, ddphi: f(state, phi, dphi, ddphi, params)

    def rhs_kernel(self, params) -> tuple:
        """``(f, last)``: the plain right-hand side ``f(state, phi, dphi, ddphi, last)`` and its last argument.

        For code that re-binds ``f`` (e.g. to numpy arrays: the optimiser's coefficient probe).
        """
        return self._rhs, params

    def rhs(self, state, phi, dphi, ddphi, params) -> np.ndarray:
        """State derivative (8,) at one instant."""
        return np.array(self._rhs(_floats(state), phi, dphi, ddphi, params))

    def jac(self, state, phi, dphi, ddphi, params) -> np.ndarray:
        """Jacobian d(rhs)/d(state), shape (8, 8)."""
        if self._jac is None:
            import sympy as sp

            args, rhs, state_syms, _ = self._source
            jac = sp.Matrix(rhs).jacobian(sp.Matrix(state_syms)).tolist()  # nested lists: "math" code on floats
            self._jac = sp.lambdify(args, jac, modules="math", cse=True)
        return np.array(self._jac(_floats(state), phi, dphi, ddphi, params))

    def drift(self, phi, params) -> np.ndarray:
        """Drift matrix A~_D(phi) (1/s), shape (3, 3)."""
        if self._drift is None:
            import sympy as sp

            self._drift = sp.lambdify(
                [self.der.phi, self.der.param_symbols()], self.der.drift, modules="numpy", cse=True
            )
        return np.asarray(self._drift(phi, params), dtype=float)

    def push(self, phi, params) -> np.ndarray:
        """Push matrix A~_P(phi), shape (3, 2m): columns dphi then ddphi."""
        if self._push is None:
            import sympy as sp

            self._push = sp.lambdify([self.der.phi, self.der.param_symbols()], self.der.push, modules="numpy", cse=True)
        return np.asarray(self._push(phi, params), dtype=float)


def _floats(v) -> list:
    return v.tolist() if isinstance(v, np.ndarray) else [float(x) for x in v]


_COMPILED: dict[tuple, tuple[UPMDerivation, object]] = {}


def compiled(cls, derivation: UPMDerivation, **kw):
    """``cls(derivation, **kw)``, built once per process, derivation object and keywords (lambdify is the costly part).

    ``cls`` is any callable (a model class, or a function of a derivation or a model); the first
    argument is kept with the result, so its ``id`` is not reused while the entry stands.
    """
    key = (cls, id(derivation), repr(sorted(kw.items())))
    hit = _COMPILED.get(key)
    if hit is None or hit[0] is not derivation:
        hit = (derivation, cls(derivation, **kw))
        _COMPILED[key] = hit
    return hit[1]


def compile_model(derivation, robot: Robot | None = None, free=()):
    """Compile (once per process, derivation object and specialisation) the numeric model.

    Parameters
    ----------
    derivation : UPMDerivation
    robot : Robot, optional
        Specialise to this robot's parameter values ...
    free : sequence of str
        ... except these (names of :meth:`UPMDerivation.param_symbols`, e.g. ``("d1", "d2")``),
        which stay arguments of the generated code.

    Returns
    -------
    CompiledModel or GeneratedModel
        For a :class:`GeneratedDerivation` (from :func:`load_model`) its one
        :class:`GeneratedModel`, which takes any parameters (``robot`` and ``free`` do not apply).
    """
    if isinstance(derivation, GeneratedDerivation):
        return derivation.model
    if robot is None:
        return compiled(CompiledModel, derivation)
    names = [str(p) for p in derivation.param_symbols()]
    fixed = {k: v for k, v in zip(names, robot.values()) if k not in set(free)}
    return compiled(CompiledModel, derivation, fixed=fixed)


class GeneratedDerivation:
    """A generated numeric model module (:func:`paperrepro.model.codegen.model_source`), loaded.

    Stands in for the pickled :class:`~paperrepro.model.derivation.UPMDerivation` wherever
    only numbers are needed: :func:`compile_model` and
    :func:`paperrepro.dynamics.roller.exact_roller` accept it.

    Attributes
    ----------
    n_links, m : int
        Number of links and of shape variables.
    names : tuple of str
        Parameter names in the order of :data:`paperrepro.model.robot.PARAMETERS` (per link).
    kernels : dict
        The generated functions by name, and ``prelude``.
    gamma_p : tuple
        ``(derived, printed)`` Eq. 26's ``Gamma_p(phi1, dL, ratio)`` (two links), else empty.
    """

    def __init__(self, namespace: dict, path: str = "<generated>"):
        self.path = path
        self.n_links = int(namespace["N_LINKS"])
        self.m = self.n_links - 1
        self.names = tuple(namespace["PARAMETERS"])
        self.kernels = {name: namespace[name] for name in namespace["KERNELS"]}
        self.prelude = namespace["prelude"]
        # Eq. 26's Gamma_p, derived and printed (two links; empty for a module without them)
        self.gamma_p = tuple(namespace[name] for name in namespace.get("GAMMA_P", ()))
        self.model = GeneratedModel(self)

    def has(self, kernel: str) -> bool:
        """True if the module defines ``kernel`` (the roller kernels exist for two links only)."""
        return kernel in self.kernels


def load_model(path) -> GeneratedDerivation:
    """Load a generated model module (no sympy): compiled and run in a namespace of its own.

    Raises
    ------
    ValueError
        If the file is not a generated model (no ``KERNELS``/``prelude``).
    """
    from pathlib import Path

    where = str(Path(path).resolve())
    st = Path(path).stat()
    key = (where, st.st_mtime_ns, st.st_size)  # a file rewritten in the same process is read again
    hit = _LOADED.get(key)
    if hit is None:
        source = Path(path).read_text()
        namespace: dict = {}
        exec(compile(source, where, "exec"), namespace)  # noqa: S102 - our own generated module
        if "KERNELS" not in namespace or "prelude" not in namespace:
            raise ValueError(f"{path} is not a generated model (rule derive_equations writes one)")
        hit = _LOADED[key] = GeneratedDerivation(namespace, where)
    return hit


_LOADED: dict[tuple, GeneratedDerivation] = {}


class GeneratedModel:
    """:class:`CompiledModel`'s interface on a :class:`GeneratedDerivation`, for any parameters.

    The constants of a parameter vector are computed on its first call and reused while
    the same values come in (one simulation, one robot).
    """

    fixed: dict = {}

    def __init__(self, gen: GeneratedDerivation):
        self.gen = gen
        self.n_links, self.m = gen.n_links, gen.m
        self._key = None
        self._k: dict = {}
        k = gen.kernels
        self._f_rhs, self._f_jac, self._f_kin = k["rhs"], k.get("jac"), k["kinetic"]

    def constants(self, params) -> dict:
        """Parameter-only constants of every kernel for ``params`` (one prelude call per new vector)."""
        key = tuple(params)
        if key != self._key:
            self.check_params(key)
            self._k, self._key = self.gen.prelude([float(v) for v in key]), key
        return self._k

    def check_params(self, params, name: str = "model") -> None:
        """Raise ValueError unless ``params`` has one value per parameter (any values are accepted)."""
        if len(params) != len(self.gen.names):
            raise ValueError(
                f"{name}: need {len(self.gen.names)} parameters ({', '.join(self.gen.names)}), got {len(params)}"
            )

    def _rhs(self, state, phi, dphi, ddphi, params) -> list:
        return self._f_rhs(state, phi, dphi, ddphi, self.constants(params)["rhs"])

    def bound_rhs(self, params):
        """``f(state, phi, dphi, ddphi)`` (list of 8 floats) with the constants of ``params`` bound once."""
        f, k = self._f_rhs, self.constants(params)["rhs"]
        return lambda state, phi, dphi, ddphi: f(state, phi, dphi, ddphi, k)

    def rhs_kernel(self, params) -> tuple:
        """``(f, last)``: the generated ``rhs(state, phi, dphi, ddphi, constants)`` and the constants of ``params``."""
        return self._f_rhs, self.constants(params)["rhs"]

    def rhs(self, state, phi, dphi, ddphi, params) -> np.ndarray:
        """State derivative (8,) at one instant."""
        return np.array(self._rhs(_floats(state), phi, dphi, ddphi, params))

    def jac(self, state, phi, dphi, ddphi, params) -> np.ndarray:
        """Jacobian d(rhs)/d(state), shape (8, 8).

        Raises
        ------
        ValueError
            If the module has no ``jac`` (generated for two links only: the stiff runs').
        """
        if self._f_jac is None:
            raise ValueError(
                f"{self.gen.path}: no Jacobian in this generated {self.n_links}-link model; "
                "stiff integration needs the two-link model or the pickled derivation"
            )
        return np.array(self._f_jac(_floats(state), phi, dphi, ddphi, self.constants(params)["jac"]))

    def kinetic_vectorised(self, state_rows, phi, dphi, params):
        """Kinetic energy ``T`` (J) over many samples."""
        return self._f_kin(state_rows, phi, dphi, self.constants(params)["kinetic"])

    def drift(self, phi, params) -> np.ndarray:
        """Drift matrix A~_D(phi) (1/s), shape (3, 3)."""
        return np.asarray(self.gen.kernels["drift"](phi, self.constants(params)["drift"]), dtype=float)

    def push(self, phi, params) -> np.ndarray:
        """Push matrix A~_P(phi), shape (3, 2m): columns dphi then ddphi."""
        return np.asarray(self.gen.kernels["push"](phi, self.constants(params)["push"]), dtype=float)


def load_numeric(path):
    """The model behind ``path`` for numeric work: a generated module (``*_model.py``, no sympy)
    through :func:`load_model`, or a pickled derivation (compiled with sympy on use)."""
    if str(path).endswith(".py"):
        return load_model(path)
    from paperrepro.model.derivation import (
        load_derivation,
    )  # sympy (~1 s): a job reading the generated module pays none

    return load_derivation(str(path))
