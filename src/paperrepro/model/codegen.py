"""Plain-Python source of the numeric model, generated once from the symbolic derivation.

Why
---
Importing sympy, unpickling the derivation and ``lambdify``-ing the right-hand side for a
robot would cost about 1.5 s of a 2 s simulation job, paid by ~25 jobs of a run.  So the
derivation is turned into one Python module (``results/symbolic/
upm_n2_model.py``) that needs only :mod:`math` and :mod:`numpy`;
:func:`paperrepro.model.numeric.load_model` reads it in milliseconds.

Two stages (partial evaluation by hand)
---------------------------------------
The equations of Eq. (16) are rational in the state and shape but carry long
polynomials in the link and pad parameters ``M_i, J_i, L_i, mu_i, nu_i, d_i``.
:class:`Hoister` pulls every subexpression that depends on the parameters only out
of the expressions, and groups the terms of a sum that share the same state factor
(``k1 x + k2 x -> (k1 + k2) x``).  The generated ``prelude(params)`` computes those
constants once per robot; each kernel (``rhs``, ``jac``, ...) then only does the
state-dependent arithmetic, at about the cost of code specialised to numbers
(7 us per right-hand side against 5.5 us specialised and 33 us general on this
machine).  The expressions are unchanged, only regrouped: the values agree with the
lambdified derivation to round-off (tested in ``tests/test_codegen.py``).

Kernels
-------
``rhs(state, phi, dphi, ddphi, k)``
    the 8 state derivatives of :class:`paperrepro.model.numeric.CompiledModel`;
``jac(...)``
    their 64 derivatives by the state (row-major), differentiated from the hoisted
    right-hand side;
``kinetic(state, phi, dphi, k)``
    kinetic energy ``T`` (Eq. 6), numpy, over many samples;
``drift(phi, k)``, ``push(phi, k)``
    ``A~_D`` (3 x 3) and ``A~_P`` (3 x 2m) of Eq. (16), numpy, nested lists;
``roller_ds``, ``roller_xi``, ``roller_vperp``, ``roller_kinetic`` (two links)
    the exact roller racer of :mod:`paperrepro.model.roller_constraint`.
``gamma_p(phi1, dL, ratio)``, ``gamma_p_printed(phi1, dL, ratio)`` (two links)
    Eq. 26's push term, derived and as printed (:func:`gamma_p_expressions`), listed in
    ``GAMMA_P``: Figs. 4 and the y-gait sweep's boundary read them without sympy.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from paperrepro.io import atomic_path
from paperrepro.model.derivation import L, M, d, load_derivation, mu, nu
from paperrepro.model.erratum import PRINTED
from paperrepro.model.erratum import phi as phi_p
from paperrepro.model.numeric import CompiledModel
from paperrepro.model.roller_constraint import roller_constraint
from paperrepro.model.tables import coefficient_table

__all__ = ["Hoister", "Kernel", "gamma_p_expressions", "model_kernels", "model_source", "write_model"]


class Hoister:
    """Replace parameter-only subexpressions by constants ``_k0, _k1, ...`` (shared by all calls).

    Parameters
    ----------
    params : sequence of sympy.Symbol
        The symbols that are constant during a simulation.
    prefix : str
        Name prefix of the constants.

    Notes
    -----
    A maximal parameter-only subtree becomes one constant; in a product the
    parameter-only factors are merged into one constant; in a sum the terms are
    grouped by their non-constant factor and the constants of a group added.
    Numbers stay in place.  ``defs`` lists ``(constant, expression)`` in creation order.
    """

    def __init__(self, params, prefix: str = "_k"):
        self.params = set(params)
        self.prefix = prefix
        self.defs: list[tuple[sp.Symbol, sp.Expr]] = []
        self._by_expr: dict = {}
        self._expr_of: dict = {}
        self._memo: dict = {}

    def __call__(self, exprs) -> list:
        """The hoisted expressions, in the order given."""
        out = []
        for e in exprs:
            new, const = self._visit(sp.sympify(e))
            out.append(self._wrap(new) if const else new)
        return out

    def _const(self, e):
        if e.is_Number:
            return e
        k = self._by_expr.get(e)
        if k is None:
            k = sp.Symbol(f"{self.prefix}{len(self.defs)}", real=True)
            self._by_expr[e] = k
            self._expr_of[k] = e
            self.defs.append((k, e))
        return k

    def _wrap(self, e):
        return e if (e.is_Atom and not e.is_Symbol) else self._const(e)

    def _split(self, term):
        """``(constant, rest)`` of a hoisted product (constants are this hoister's symbols or numbers)."""
        if term in self._expr_of:
            return self._expr_of[term], sp.S.One
        if not isinstance(term, sp.Mul):
            return sp.S.One, term
        c, rest = sp.S.One, sp.S.One
        for f in term.args:
            if f.is_Number:
                c = c * f
            elif f in self._expr_of:
                c = c * self._expr_of[f]
            else:
                rest = rest * f
        return c, rest

    def _visit(self, e):
        """``(new expression, is parameter-only)``."""
        hit = self._memo.get(e)
        if hit is not None:
            return hit
        if e.is_Atom:
            res = (e, e.free_symbols <= self.params)
        else:
            parts = [self._visit(a) for a in e.args]
            if all(const for _, const in parts):
                res = (e, True)
            elif isinstance(e, sp.Mul):
                c = sp.Mul(*[a for a, const in parts if const])
                rest = sp.Mul(*[a for a, const in parts if not const])
                res = (rest if c == 1 else self._wrap(c) * rest, False)
            elif isinstance(e, sp.Add):
                groups: dict = {}
                for a, const in parts:
                    c, rest = (a, sp.S.One) if const else self._split(a)
                    groups[rest] = groups.get(rest, sp.S.Zero) + c
                res = (sp.Add(*[self._wrap(c) * rest for rest, c in groups.items()]), False)
            else:
                res = (e.func(*[self._wrap(a) if const else a for a, const in parts]), False)
        self._memo[e] = res
        return res


@dataclass
class Kernel:
    """One generated function: ``name(*args, k)`` returning ``exprs`` (flat) in ``shape``.

    ``args`` are ``(argument name, symbols)`` pairs: a list of symbols is unpacked from a
    sequence argument, a single symbol is the argument itself.  ``numpy`` kernels
    evaluate on arrays (``numpy.sin``); the others on Python floats (``math.sin``).
    """

    name: str
    args: list
    exprs: list
    shape: tuple = ()
    numpy: bool = False


def _system(derivation):
    """State symbols and the inertial-frame first-order system of Eq. (16) (as CompiledModel)."""
    _, rhs, state, body = CompiledModel(derivation)._source
    kinetic = derivation.kinetic.xreplace(body)
    return state, rhs, kinetic


def model_kernels(derivation) -> list[Kernel]:
    """The kernels of a derivation (roller-racer kernels for two links only)."""
    state, rhs, kinetic = _system(derivation)
    shape_args = [("phi", list(derivation.phi)), ("dphi", list(derivation.dphi)), ("ddphi", list(derivation.ddphi))]
    kernels = [
        Kernel("rhs", [("state", state)] + shape_args, rhs, (8,)),
        Kernel("kinetic", [("state", state)] + shape_args[:2], [kinetic], (), numpy=True),
        Kernel("drift", [("phi", list(derivation.phi))], list(derivation.drift), (3, 3), numpy=True),
        Kernel("push", [("phi", list(derivation.phi))], list(derivation.push), (3, 2 * derivation.m), numpy=True),
    ]
    if derivation.m == 1:
        rc = roller_constraint(derivation)
        phi, dphi, ddphi = derivation.phi[0], derivation.dphi[0], derivation.ddphi[0]
        scalar = [("phi", phi), ("dphi", dphi)]
        kernels += [
            Kernel("roller_ds", [("s", rc.s)] + scalar + [("ddphi", ddphi)], [rc.ds_expr], ()),
            Kernel("roller_xi", [("s", rc.s)] + scalar, list(rc.xi), (3,)),
            Kernel(
                "roller_vperp",
                [("xi", list(derivation.xi))] + scalar,
                list(derivation.pad_velocity["perp"]),
                (2,),
                numpy=True,
            ),
            Kernel("roller_kinetic", [("xi", list(derivation.xi))] + scalar, [derivation.kinetic], (), numpy=True),
        ]
    return kernels


def _nest(items: list, shape: tuple) -> str:
    if len(shape) <= 1:
        return "[" + ", ".join(items) + "]" if shape else items[0]
    n = len(items) // shape[0]
    return "[" + ", ".join(_nest(items[i * n : (i + 1) * n], shape[1:]) for i in range(shape[0])) + "]"


def _unpack(name: str, syms) -> list[str]:
    if isinstance(syms, sp.Symbol):
        return [] if str(syms) == name else [f"    {syms} = {name}"]
    return [f"    [{', '.join(map(str, syms))},] = {name}"]


def _function(kernel: Kernel, exprs: list, consts: list, printer) -> str:
    """Source of one kernel: unpack the arguments and the constants, cse, return."""
    temps, outs = sp.cse(exprs, symbols=sp.numbered_symbols("_t"), order="none")
    head = ", ".join([a for a, _ in kernel.args] + ["k"])
    lines = [f"def {kernel.name}({head}):"]
    for arg, syms in kernel.args:
        lines += _unpack(arg, syms)
    if consts:
        lines.append(f"    ({', '.join(map(str, consts))},) = k")
    lines += [f"    {t} = {printer.doprint(e)}" for t, e in temps]
    lines.append("    return " + _nest([printer.doprint(e) for e in outs], kernel.shape))
    return "\n".join(lines)


def _used(exprs, consts: set) -> list:
    found = set().union(*(sp.sympify(e).free_symbols for e in exprs)) & consts
    return sorted(found, key=lambda s: (len(str(s)), str(s)))


def _prelude(param_syms, stages: list, uses: dict) -> str:
    """``prelude(params)``: every stage's constants, then a dict kernel -> tuple of its constants."""
    printer = PythonCodePrinter({"standard": "python3"})
    lines = ["def prelude(params):", f"    [{', '.join(map(str, param_syms))},] = params"]
    for i, defs in enumerate(stages):
        temps, outs = sp.cse([e for _, e in defs], symbols=sp.numbered_symbols(f"_p{i}_"), order="none")
        lines += [f"    {t} = {printer.doprint(e)}" for t, e in temps]
        lines += [f"    {k} = {printer.doprint(e)}" for (k, _), e in zip(defs, outs)]
    items = ", ".join(f"{name!r}: ({''.join(f'{k}, ' for k in ks)})" for name, ks in uses.items())
    lines.append(f"    return {{{items}}}")
    return "\n".join(lines)


def gamma_p_expressions(derivation) -> tuple[tuple, tuple]:
    """Eq. 26's push term ``Gamma_p(phi1, d/L, nu/mu)`` (pads ``d1 = -d2``; ``L = M = mu = 1``), derived and printed.

    Returns
    -------
    tuple
        ``(phi1, dL, ratio)`` (the symbols) and ``(derived, printed)`` (sympy expressions in them).
    """
    derived = next(
        r["expr"] for r in coefficient_table(derivation, "d1=-d2") if r["equation"] == "y" and r["term"] == "push_dphi1"
    )
    derived = derived.subs(derivation.phi[0], phi_p)
    printed = next(p.printed for p in PRINTED if p.term == "Gamma_p")
    x, r = sp.symbols("dL ratio")
    exprs = tuple(e.subs({L: 1, M: 1, mu: 1}).subs({d: x, nu: r}) for e in (derived, printed))
    return (phi_p, x, r), exprs


def _gamma_p_source(derivation) -> str:
    """``gamma_p`` and ``gamma_p_printed`` of :func:`gamma_p_expressions`, numpy, as lambdify prints them."""
    args, exprs = gamma_p_expressions(derivation)
    head = ", ".join(map(str, args))
    out = []
    for name, what, e in zip(("gamma_p", "gamma_p_printed"), ("derived", "printed"), exprs):
        body = NumPyPrinter().doprint(e)
        out.append(
            f'def {name}({head}):\n    """Eq. 26\'s Gamma_p ({what}), pads d1 = -d2, L = M = mu = 1."""\n    return {body}'
        )
    return "\n\n\n".join(out)


def model_source(derivation, origin: str = "the symbolic derivation", jacobian: bool | None = None) -> str:
    """Python source of the numeric model of ``derivation`` (see the module docstring).

    Parameters
    ----------
    derivation : UPMDerivation
    origin : str
        Where the derivation came from, for the generated module's docstring.
    jacobian : bool, optional
        Generate ``jac``; default: for two links only.  The stiff integrator (the roller
        racer's penalty model) is its only user, and the roller racer has two links; for
        three links the Jacobian is over half of the generation time.

    Returns
    -------
    str
        A module defining ``N_LINKS``, ``PARAMETERS``, ``STATE``, ``KERNELS``, ``prelude`` and the kernels.
    """
    params = derivation.param_symbols()
    hoist = Hoister(params, "_k")
    kernels = model_kernels(derivation)
    hoisted = {kn.name: hoist(kn.exprs) for kn in kernels}
    consts = {k for k, _ in hoist.defs}
    # the Jacobian of the hoisted right-hand side (its constants are constants), hoisted again
    state = kernels[0].args[0][1]
    jac_hoist = Hoister(sorted(consts, key=str), "_j")
    if (derivation.m == 1) if jacobian is None else jacobian:
        hoisted["jac"] = jac_hoist(list(sp.Matrix(hoisted["rhs"]).jacobian(sp.Matrix(state))))
        kernels.append(Kernel("jac", kernels[0].args, hoisted["jac"], (8, 8)))
    all_consts = consts | {k for k, _ in jac_hoist.defs}
    bodies, uses = [], {}
    for kn in kernels:
        exprs = hoisted[kn.name]
        uses[kn.name] = [str(k) for k in _used(exprs, all_consts)]
        printer = NumPyPrinter() if kn.numpy else PythonCodePrinter({"standard": "python3"})
        bodies.append(_function(kn, exprs, uses[kn.name], printer))
    names = tuple(str(p) for p in params)
    header = [
        f'"""Numeric model of the {derivation.n_links}-link robot, generated by paperrepro.model.codegen from {origin}.',
        "",
        "Do not edit: the pipeline writes this file from the derivation (rule derive_equations).",
        '"""',
        "",
        "import math",
        "",
        "import numpy",
        "",
        f"N_LINKS = {derivation.n_links}",
        f"PARAMETERS = {names!r}",
        f"STATE = {tuple(str(s) for s in state)!r}",
        f"KERNELS = {tuple(uses)!r}",
    ]
    if derivation.n_links == 2:
        header.append('GAMMA_P = ("gamma_p", "gamma_p_printed")')
        bodies.append(_gamma_p_source(derivation))
    prelude = _prelude(params, [hoist.defs, jac_hoist.defs], uses)
    return "\n".join(header) + "\n\n\n" + "\n\n\n".join([prelude] + bodies) + "\n"


def write_model(derivation_path, path) -> None:
    """Write :func:`model_source` of the pickled derivation at ``derivation_path`` to ``path``."""
    from pathlib import Path

    source = model_source(load_derivation(derivation_path), origin=Path(derivation_path).name)

    with atomic_path(path) as tmp:  # a full disk: one line, no partial module
        tmp.write_text(source)
