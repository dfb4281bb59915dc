"""The equations of motion against ``sympy.physics.mechanics``: an independent derivation in the field's tool.

The robot is written as a reader of the paper would write it for ``KanesMethod``: a planar chain
of rigid bodies (Eq. 1's angles, joints at the link ends), the generalized coordinates
``q = (x, y, theta, phi_1..phi_m)`` with ``(x, y)`` the centre of mass, speeds ``u = q_dot``, and
the pads' viscous forces of Eqs. (3)-(5) as loads at the pad points (their generalized forces are
``-dP/dq_dot``, the Rayleigh dissipation of Eq. 5). Of :mod:`paperrepro.model` it takes the
parameter symbols only, none of the kinematics, energies or Euler-Lagrange code. Two links
are compared symbolically with our reduced mass matrix (Eq. 13), drift and push coefficients
(Eq. 16); three links numerically, through the simulated right-hand side, at random states.
Each mutation of our equations below (mu and nu exchanged, pads measured the other way, as in
``tests/test_naive.py``) must make the comparison fail.
"""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from sympy.physics.mechanics import KanesMethod, Point, ReferenceFrame, RigidBody, dynamicsymbols, inertia

from paperrepro.model.robot import PARAMETERS, Robot

# The three-link accelerations of the two formulations differ by rounding only: worst relative
# difference measured 1.3e-15 and 2.2e-15 over the points below, so about 50x that.
RTOL = 1e-13
# The mutations move the worst relative difference to O(1) or more (measured 3.0 and 17).
MUTATION_FLOOR = 1e-2


def link_angles(theta, phi: list) -> list:
    """Absolute link angles ``alpha_i`` from ``theta = mean(alpha)``, ``phi_j = (alpha_{j+1} - alpha_j) / n_L`` (Eq. 1)."""
    n = len(phi) + 1
    alpha = sp.symbols(f"alpha1:{n + 1}")
    eqs = [sp.Eq(theta, sum(alpha) / n)] + [sp.Eq(phi[j], (alpha[j + 1] - alpha[j]) / n) for j in range(n - 1)]
    sol = sp.solve(eqs, alpha, dict=True)[0]
    return [sol[a] for a in alpha]


def mechanics_equations(n: int, par: dict) -> tuple[sp.Matrix, sp.Matrix, list, list]:
    """Equations of motion of the n-link robot with its pads, by ``sympy.physics.mechanics.KanesMethod``.

    The generalized speeds are the coordinates' rates, ``u = q_dot``, so Kane's equations
    ``mass_matrix * u_dot = forcing`` are Lagrange's equations of the system; each pad's force of
    Eqs. (3)-(5) enters through its partial velocities, which is ``-dP/dq_dot`` for the Rayleigh
    function P of Eq. (5).

    Parameters
    ----------
    n : int
        Number of links.
    par : dict
        Per-link symbols or numbers ``M, J, L, mu, nu, d`` (kg, kg m^2, m, N s/m, N s/m, m).

    Returns
    -------
    (sympy.Matrix, sympy.Matrix, list, list)
        Mass matrix, forcing, ``q = (x, y, theta, phi_1..phi_m)`` and ``u``, as functions of time.
    """
    t = dynamicsymbols._t
    x, y, theta = dynamicsymbols("x y theta")
    q = [x, y, theta, *dynamicsymbols(f"phi1:{n}")]
    u = list(dynamicsymbols(f"u1:{n + 3}"))
    rates = {qi.diff(t): ui for qi, ui in zip(q, u)}
    alpha = link_angles(theta, q[3:])
    N = ReferenceFrame("N")
    links = [N.orientnew(f"A{i + 1}", "Axis", (alpha[i], N.z)) for i in range(n)]
    # joint i: the front end of link i (centre + L_i along it) is the back end of link i+1
    centre = [0 * N.x]
    for i in range(n - 1):
        centre.append(centre[i] + par["L"][i] * links[i].x + par["L"][i + 1] * links[i + 1].x)
    com = sum((par["M"][i] * centre[i] for i in range(n)), 0 * N.x) / sum(par["M"])
    origin = Point("O")
    origin.set_vel(N, 0)
    mass_centre = origin.locatenew("C", x * N.x + y * N.y)

    def moving(point):
        point.set_vel(N, point.pos_from(origin).dt(N).xreplace(rates))
        return point

    bodies, loads = [], []
    for i, link in enumerate(links):
        link.set_ang_vel(N, link.ang_vel_in(N).xreplace(rates))
        c = moving(mass_centre.locatenew(f"P{i + 1}", centre[i] - com))
        bodies.append(RigidBody(f"B{i + 1}", c, link, par["M"][i], (inertia(link, 0, 0, par["J"][i]), c)))
        pad = moving(c.locatenew(f"Q{i + 1}", par["d"][i] * link.x))
        v = pad.vel(N)
        loads.append((pad, -par["mu"][i] * v.dot(link.x) * link.x - par["nu"][i] * v.dot(link.y) * link.y))
    kane = KanesMethod(N, q, u, kd_eqs=[qi.diff(t) - ui for qi, ui in zip(q, u)])
    kane.kanes_equations(bodies, loads)
    return kane.mass_matrix, kane.forcing, q, u


class _Circle:
    """Exact zero test for rational functions of the sines and cosines of some angles.

    ``expand_trig`` writes every sine and cosine in those of the single angles, each pair becomes
    two symbols ``(c, s)``, and the numerator is reduced modulo ``c^2 + s^2 - 1`` (a Groebner
    basis: the pairs share no symbol), whose remainder is zero exactly when the expression is.
    """

    def __init__(self, angles):
        self.pairs = {a: (sp.Dummy(f"c_{a}"), sp.Dummy(f"s_{a}")) for a in angles}
        self.relations = [c**2 + s**2 - 1 for c, s in self.pairs.values()]

    def polynomial(self, expr) -> sp.Expr:
        """``expr`` as a rational function of the ``(c, s)`` symbols, not yet reduced."""
        rep = {}
        for a, (c, s) in self.pairs.items():
            rep |= {sp.cos(a): c, sp.sin(a): s}
        return sp.expand_trig(expr).xreplace(rep)

    def reduce(self, expr) -> sp.Expr:
        """The numerator of ``expr`` modulo the circle relations (zero exactly when ``expr`` is)."""
        num = sp.expand(sp.fraction(sp.together(self.polynomial(expr)))[0])
        if num == 0:
            return num
        gens = [g for pair in self.pairs.values() for g in pair]
        rest = sorted(num.free_symbols - set(gens), key=str)
        return sp.reduced(num, self.relations, *gens, *rest)[1]


@pytest.fixture(scope="module")
def reference2(der2):
    """Two links by ``KanesMethod``, in our body velocities: mass matrix, drift and push.

    With ``q_dot = S v``, ``v = (xi_x, xi_y, omega, phi_dot)`` and ``S = diag(R(theta), 1, 1)``
    (Eq. 14), the body-frame mass matrix is ``S^T M_q S`` and the body-frame equations are
    ``S^T (M_q q_ddot - forcing) = 0``. The fiber rows are solved for ``(R^T c_ddot, theta_ddot)``
    (the left side of Eq. 16) with the reference's own mass matrix; drift and push are the
    derivatives of those accelerations at rest.
    """
    mass_q, forcing_q, q, u = mechanics_equations(2, der2.params)
    theta = sp.Symbol("theta", real=True)
    (phi,), (dphi,), (ddphi,) = der2.phi, der2.dphi, der2.ddphi
    xi_x, xi_y, omega = der2.xi
    c, s = sp.cos(theta), sp.sin(theta)
    body = {u[0]: c * xi_x - s * xi_y, u[1]: s * xi_x + c * xi_y, u[2]: omega, u[3]: dphi, q[2]: theta, q[3]: phi}
    S = sp.diag(sp.Matrix([[c, -s], [s, c]]), 1, 1)
    mass = S.T * mass_q.xreplace(body) * S
    forcing = S.T * forcing_q.xreplace(body)
    circle = _Circle([theta, phi])
    fiber_block = [(r, k) for r in range(3) for k in range(3) if r != k]
    assert all(circle.reduce(mass[r, k]) == 0 for r, k in fiber_block), "the fiber block must be diagonal"
    accel = [(forcing[r] - mass[r, 3] * ddphi) / mass[r, r] for r in range(3)]
    rest = {xi_x: 0, xi_y: 0, omega: 0, dphi: 0, ddphi: 0}
    drift = sp.Matrix(3, 3, lambda r, k: sp.diff(accel[r], der2.xi[k]).subs(rest))
    push = sp.Matrix(3, 2, lambda r, k: sp.diff(accel[r], (dphi, ddphi)[k]).subs(rest))
    return {"mass": mass, "drift": drift, "push": push, "circle": circle}


def _mismatch(ours: sp.Matrix, ref: sp.Matrix, circle: _Circle) -> list:
    """Indices ``(row, column)`` where ``ours - ref`` does not vanish identically (stops at the first)."""
    for r in range(ref.rows):
        for k in range(ref.cols):
            if circle.reduce(ours[r, k] - ref[r, k]) != 0:
                return [(r, k)]
    return []


@pytest.mark.parametrize("key", ["mass", "drift", "push"])
def test_two_links_equal_kanes_method(der2, reference2, key):
    """Our reduced mass matrix (Eq. 13), drift and push (Eq. 16) equal the reference's, identically."""
    ours = {"mass": der2.mass_matrix, "drift": der2.drift, "push": der2.push}[key]
    assert _mismatch(ours, reference2[key], reference2["circle"]) == []


def _swap_mu_nu(der):
    return {**dict(zip(der.params["mu"], der.params["nu"])), **dict(zip(der.params["nu"], der.params["mu"]))}


def _pads_reflected(der):
    return {d: -d for d in der.params["d"]}


@pytest.mark.parametrize("mutate", [_swap_mu_nu, _pads_reflected])
def test_comparison_fails_on_a_wrong_model(der2, reference2, mutate):
    """The same comparison on our coefficients with mu and nu exchanged, or d -> -d, finds a difference."""
    wrong = mutate(der2)
    circle = reference2["circle"]
    found = _mismatch(der2.drift.xreplace(wrong), reference2["drift"], circle) or _mismatch(
        der2.push.xreplace(wrong), reference2["push"], circle
    )
    assert found


@pytest.fixture(scope="module")
def reference3():
    """``f(state, phi, dphi, ddphi, params) -> (x_dd, y_dd, theta_dd)`` of three identical links.

    Identical links (shared ``M, J, L, mu, nu``, the pipeline's three-link model) with their own
    pads ``d_1..d_3``; ``params`` in the order of :data:`PARAMETERS`, link by link.
    """
    n = 3
    names = ("M", "J", "L", "mu", "nu")
    shared = dict(zip(names, sp.symbols(names, real=True)))
    par = {key: [shared[key]] * n for key in shared} | {"d": list(sp.symbols(f"d1:{n + 1}", real=True))}
    mass_q, forcing_q, q, u = mechanics_equations(n, par)
    Q, U = list(sp.symbols(f"q0:{len(q)}", real=True)), list(sp.symbols(f"u0:{len(u)}", real=True))
    plain = {**dict(zip(q, Q)), **dict(zip(u, U))}
    args = [Q, U, [*shared.values(), *par["d"]]]
    f = sp.lambdify(args, [mass_q.xreplace(plain), forcing_q.xreplace(plain)], "numpy", cse=True)

    def accel(state, phi, dphi, ddphi, params):
        i_d = PARAMETERS.index("d") * n
        values = [params[PARAMETERS.index(key) * n] for key in shared] + list(params[i_d : i_d + n])
        A, b = (np.array(m, float) for m in f([*state[:3], *phi], [*state[3:6], *dphi], values))
        return np.linalg.solve(A[:3, :3], b.ravel()[:3] - A[:3, 3:] @ np.asarray(ddphi))

    return accel


def _points3(n=20, seed=3):
    """Random states and shapes; identical links (the pipeline's three-link model) with unequal pads."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        robot = Robot.identical(
            3,
            M=rng.uniform(0.3, 3.0),
            J=rng.uniform(0.02, 0.5),
            L=rng.uniform(0.4, 2.0),
            mu=rng.uniform(0.0, 3.0),
            nu=rng.uniform(0.0, 3.0),
            d=rng.uniform(-1.5, 1.5, size=3),
        )
        yield rng.normal(size=8), rng.uniform(-1.0, 1.0, size=2), rng.normal(size=2), rng.normal(size=2), robot.values()


def _discrepancy3(rhs, reference3) -> float:
    """Worst relative difference of the three fiber accelerations over :func:`_points3`."""
    worst = 0.0
    for state, phi, dphi, ddphi, params in _points3():
        ours = np.asarray(rhs(state, list(phi), list(dphi), list(ddphi), params))[3:6]
        ref = reference3(state, phi, dphi, ddphi, params)
        worst = max(worst, float(np.max(np.abs(ours - ref)) / np.max(np.abs(ref))))
    return worst


def test_three_links_equal_kanes_method(model3, reference3):
    """The simulated three-link right-hand side equals the reference's accelerations (rounding only)."""
    assert_allclose(_discrepancy3(model3.rhs, reference3), 0.0, atol=RTOL)


def _swapped(rhs, first: str, second: str | None):
    """``rhs`` with the parameters ``first`` and ``second`` exchanged (``second=None``: ``first`` negated)."""
    n = 3
    i = PARAMETERS.index(first) * n

    def wrong(state, phi, dphi, ddphi, p):
        q = list(p)
        if second is None:
            q[i : i + n] = [-v for v in p[i : i + n]]
        else:
            j = PARAMETERS.index(second) * n
            q[i : i + n], q[j : j + n] = p[j : j + n], p[i : i + n]
        return rhs(state, phi, dphi, ddphi, q)

    return wrong


@pytest.mark.parametrize(("first", "second"), [("mu", "nu"), ("d", None)], ids=["mu_nu", "pads_reflected"])
def test_three_link_comparison_fails_on_a_wrong_model(model3, reference3, first, second):
    assert _discrepancy3(_swapped(model3.rhs, first, second), reference3) > MUTATION_FLOOR
