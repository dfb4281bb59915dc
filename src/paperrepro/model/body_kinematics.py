"""The n links' symbols and body-frame kinematics (Eqs. 1-6): the ingredients of :func:`paperrepro.model.derivation.derive_upm`.

Link centres about the system's centre of mass, body-frame velocities of points fixed in a link
(Eqs. 3-4), the pad velocities, kinetic energy (Eq. 6) and Rayleigh function (Eq. 5) as
trigonometric polynomials in the shape angles (:class:`paperrepro.model.trig.Trig`), and their
Hessians in the velocities (the reduced matrices of Eqs. 13 and 15).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from paperrepro.model.trig import Trig, TrigVec

__all__ = ["M", "J", "L", "mu", "nu", "d", "d1", "d2", "link_symbols", "shape_map", "BodyKinematics", "energies"]

# Two-link, identical links (Sec. 4): symbols as in the paper.
M, J, L, mu, nu, d = sp.symbols("M J L mu nu d", positive=True)


d1, d2 = sp.symbols("d1 d2", real=True)


def link_symbols(n: int) -> dict:
    """Per-link symbols ``M_i, J_i, L_i, mu_i, nu_i, d_i`` of ``n`` links (masses positive, pads signed)."""
    pos = dict(positive=True)
    return {
        "M": list(sp.symbols(f"M1:{n + 1}", **pos)),
        "J": list(sp.symbols(f"J1:{n + 1}", **pos)),
        "L": list(sp.symbols(f"L1:{n + 1}", **pos)),
        "mu": list(sp.symbols(f"mu1:{n + 1}", nonnegative=True)),
        "nu": list(sp.symbols(f"nu1:{n + 1}", nonnegative=True)),
        "d": list(sp.symbols(f"d1:{n + 1}", real=True)),
    }


def shape_map(n: int) -> sp.Matrix:
    """Matrix ``B`` with ``alpha - theta = B phi`` (inverse of Eq. 1).

    Parameters
    ----------
    n : int
        Number of links.

    Returns
    -------
    sympy.Matrix
        ``n x (n-1)`` rational matrix.
    """
    a = sp.symbols(f"a1:{n + 1}")
    th = sp.Symbol("th")
    ph = sp.symbols(f"p1:{n}")
    eqs = [sp.Eq(th, sum(a) / n)] + [sp.Eq(ph[i], (a[i + 1] - a[i]) / n) for i in range(n - 1)]
    sol = sp.solve(eqs, a, dict=True)[0]
    B = sp.zeros(n, n - 1)
    for i in range(n):
        rel = sp.expand(sol[a[i]] - th)
        for j in range(n - 1):
            B[i, j] = rel.coeff(ph[j])
    return B


@dataclass
class BodyKinematics:
    """Symbols and body-frame kinematics shared by the steps of :func:`paperrepro.model.derivation.derive_upm`."""

    n: int
    identical: bool
    P: dict
    phi: list
    dphi: list
    ddphi: list
    xi: list
    B: sp.Matrix
    beta: list
    u: list
    rho: list
    masses: list
    to_masses: dict

    @property
    def m(self) -> int:
        return self.n - 1

    @classmethod
    def build(cls, n: int, identical: bool) -> BodyKinematics:
        m = n - 1
        P = link_symbols(n)
        if identical:
            for key, sym in (("M", M), ("J", J), ("L", L), ("mu", mu), ("nu", nu)):
                P[key] = [sym] * n
        phi = list(sp.symbols(f"phi1:{n}", real=True))
        B = shape_map(n)
        # Integer wave vectors: alpha_i - theta = k_i . phi with k_i integer (Eq. 1).
        u = [TrigVec.unit(tuple(int(B[i, j]) for j in range(m))) for i in range(n)]
        # Link centres in the body frame, relative to the centre of mass.
        q = [TrigVec.zero(m)]
        for i in range(n - 1):
            q.append(q[i] + u[i] * P["L"][i] + u[i + 1] * P["L"][i + 1])
        # Masses as total mass times fractions, the last fraction eliminated, so every
        # coefficient stays a polynomial and sum_i M_i rho_i = 0 cancels exactly under expand.
        Mtot = sum(P["M"])
        if identical:
            frac, masses, to_masses = [sp.Rational(1, n)] * n, list(P["M"]), {}
        else:
            m_total = sp.Symbol("M_total", positive=True)
            frac = list(sp.symbols(f"f1:{n}", positive=True))
            frac.append(1 - sum(frac))
            masses = [f * m_total for f in frac]
            to_masses = {m_total: Mtot, **{f: P["M"][i] / Mtot for i, f in enumerate(frac[:-1])}}
        com = TrigVec.zero(m)
        for i in range(n):
            com = com + q[i] * frac[i]
        return cls(
            n=n,
            identical=identical,
            P=P,
            phi=phi,
            dphi=list(sp.symbols(f"dphi1:{n}", real=True)),
            ddphi=list(sp.symbols(f"ddphi1:{n}", real=True)),
            xi=list(sp.symbols("xi_x xi_y omega", real=True)),
            B=B,
            beta=[sum(B[i, j] * phi[j] for j in range(m)) for i in range(n)],  # alpha_i - theta
            u=u,
            rho=[qi - com for qi in q],
            masses=masses,
            to_masses=to_masses,
        )

    def physical(self, trig: Trig) -> Trig:
        """Mass fractions back to link masses, coefficient by coefficient."""
        if self.identical:
            return trig
        keys = tuple(self.to_masses)
        return trig.map(lambda c: self._to_masses(c) if c.has(*keys) else c)

    def _to_masses(self, c: sp.Expr) -> sp.Expr:
        """``cancel(c.subs(to_masses))`` for a polynomial ``c`` in ``M_total`` and the fractions ``f_i``.

        With ``f_i = M_i / M`` and ``M_total = M`` (``M`` the sum of the masses) a term
        ``r M_total^b prod f_i^a_i`` is ``r prod M_i^a_i M^(b - sum a_i)``: numerator and
        denominator (a power of ``M``) are built directly and handed to ``cancel`` as a
        pair, which skips its ``signsimp``/``factor_terms`` pass over the whole expression
        (half of the cost of this step); ``cancel``'s reduced form of a rational function
        does not depend on how it was written.  Falls back to the substitution for a
        coefficient that is not such a polynomial.
        """
        m_total, *fracs = self.to_masses  # built as {M_total: M, f_1: M_1 / M, ...}
        total = self.to_masses[m_total]
        link_mass = {f: self.to_masses[f] * total for f in fracs}  # M_i
        parts = []
        for term in sp.Add.make_args(c):
            rest, dep = term.as_independent(*self.to_masses, as_Add=False)
            powers = dict(dep.as_powers_dict())
            if rest.has(*self.to_masses) or any(not (e.is_Integer and e > 0) for e in powers.values()):
                return sp.cancel(c.subs(self.to_masses))
            num = rest * sp.Mul(*[link_mass[f] ** powers.get(f, 0) for f in fracs])
            parts.append((num, powers.get(m_total, 0) - sum(powers.get(f, 0) for f in fracs)))
        shift = max(0, -min(e for _, e in parts))
        _, P, Q = sp.cancel((sp.Add(*[num * total ** (e + shift) for num, e in parts]), total**shift))
        return P / Q

    def body_velocity(self, point: TrigVec) -> TrigVec:
        """Body-frame velocity of a point fixed in a link (Eq. 3-4 before projection)."""
        xi_x, xi_y, omega = self.xi
        v = TrigVec(Trig.const(self.m, xi_x), Trig.const(self.m, xi_y)) + point.perp() * omega
        for j in range(self.m):
            v = v + point.diff(j) * self.dphi[j]
        return v

    def second(self, trig: Trig, a, b) -> sp.Expr:
        """Second derivative of a quadratic form in the velocities, as an expression in phi."""
        return self.physical(trig.map(lambda c: sp.diff(c, a, b))).expr(self.phi)

    def hessian(self, trig: Trig, vel: list) -> sp.Matrix:
        """Matrix of :meth:`second` over ``vel`` (the reduced M~ of Eq. 13, D~ of Eq. 15).

        The quadratic form's coefficients are expanded polynomials, so the second
        derivative with respect to ``v_r, v_c`` is read off term by term: the factor
        of the monomial ``v_r v_c`` (twice that of ``v_r^2``).  One pass over the terms
        instead of a ``diff`` per entry and coefficient (2 s of a two-link derivation);
        a form that is not homogeneous quadratic falls back to :meth:`second`.
        """
        groups = {key: _monomial_groups(c, vel) for key, c in _trig_items(trig)}
        if any(g is None for g in groups.values()):
            return sp.Matrix(len(vel), len(vel), lambda r, c: self.second(trig, vel[r], vel[c]))
        out = sp.zeros(len(vel), len(vel))
        for r in range(len(vel)):
            for c in range(r, len(vel)):
                mono, factor = (vel[r] ** 2, 2) if r == c else (vel[r] * vel[c], 1)
                entry = Trig(self.m)
                for k in trig.terms:
                    cs = [factor * sp.Add(*groups[(k, i)].get(mono, ())) for i in (0, 1)]
                    entry._add(k, cs[0], cs[1])
                out[r, c] = out[c, r] = self.physical(entry).expr(self.phi)
        return out


def _trig_items(trig: Trig):
    """``((k, 0), cos coefficient)`` and ``((k, 1), sin coefficient)`` of every wave vector."""
    for k, (c, s) in trig.terms.items():
        yield (k, 0), c
        yield (k, 1), s


def _monomial_groups(expr: sp.Expr, vel: list) -> dict | None:
    """Terms of an expanded polynomial grouped by their velocity monomial, or None if one is not quadratic."""
    groups: dict = {}
    vel_set = set(vel)
    for term in sp.Add.make_args(expr):
        if term == 0:
            continue
        rest, mono = term.as_independent(*vel, as_Add=False)
        powers = mono.as_powers_dict()
        if set(powers) - vel_set or sum(powers.values()) != 2 or rest.has(*vel):
            return None
        groups.setdefault(mono, []).append(rest)
    return groups


def energies(ctx: BodyKinematics) -> dict:
    """Pad velocities (Eqs. 3-4), kinetic energy (Eq. 6) and Rayleigh function (Eq. 5)."""
    P, m, omega = ctx.P, ctx.m, ctx.xi[2]
    v_par, v_perp = [], []
    kinetic_t, rayleigh_t = Trig(m), Trig(m)
    for i in range(ctx.n):
        w = ctx.body_velocity(ctx.rho[i] + ctx.u[i] * P["d"][i])
        vp, vq = ctx.u[i].dot(w), ctx.u[i].perp().dot(w)
        v_par.append(ctx.physical(vp).expr(ctx.phi))
        v_perp.append(ctx.physical(vq).expr(ctx.phi))
        rayleigh_t = rayleigh_t + (vp * vp) * (P["mu"][i] / 2) + (vq * vq) * (P["nu"][i] / 2)
        vc = ctx.body_velocity(ctx.rho[i])
        link_rate = omega + sum(ctx.B[i, j] * ctx.dphi[j] for j in range(m))
        kinetic_t = kinetic_t + vc.dot(vc) * (ctx.masses[i] / 2) + Trig.const(m, P["J"][i] * link_rate**2 / 2)
    return {
        "v_par": v_par,
        "v_perp": v_perp,
        "kinetic_t": kinetic_t,
        "rayleigh_t": rayleigh_t,
        "kinetic": ctx.physical(kinetic_t).expr(ctx.phi),
        "rayleigh": ctx.physical(rayleigh_t).expr(ctx.phi),
        "rho": [TrigVec(ctx.physical(r.x), ctx.physical(r.y)).matrix(ctx.phi) for r in ctx.rho],
    }
