"""Symbolic derivation: conventions against Eqs. 1-5 and the printed kinetic energy (Sec. 4.1)."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from paperrepro.model.derivation import derive_upm, shape_map
from paperrepro.model.erratum import PRINTED, derived_expression
from paperrepro.model.tables import coefficient_table

# Pad and centre rates come from central differences (h = 1e-6: truncation ~1e-12, rounding ~1e-10);
# measured relative errors 4.4e-10 (Rayleigh) and 1.2e-10 (kinetic), so about 10x those.
FD_RTOL = 5e-9

# per-link values deliberately unequal so no symmetry hides a wrong index
VALS = {"M": (1.3, 0.7), "J": (0.11, 0.05), "L": (0.9, 1.2), "mu": (0.4, 0.8), "nu": (1.1, 1.7), "d": (-0.3, 0.6)}


def _subs(der, q):
    sub = {}
    for key, syms in der.params.items():
        sub.update(dict(zip(syms, VALS[key])))
    sub[der.phi[0]] = q[3]
    return sub


def _pads_inertial(q):
    """Independent kinematics (Eqs. 1-2): pad and link-centre positions of the two-link robot."""
    x, y, th, ph = q
    a1, a2 = th - ph, th + ph  # Eq. 1: phi = (alpha2 - alpha1)/2, theta = mean
    e1, e2 = np.array([np.cos(a1), np.sin(a1)]), np.array([np.cos(a2), np.sin(a2)])
    M1, M2 = VALS["M"]
    L1, L2 = VALS["L"]
    c = np.array([x, y])
    p1 = c - M2 / (M1 + M2) * (L1 * e1 + L2 * e2)  # joint: p1 + L1 e1 = p2 - L2 e2
    p2 = p1 + L1 * e1 + L2 * e2
    d1, d2 = VALS["d"]
    return (p1, p2), (p1 + d1 * e1, p2 + d2 * e2), (e1, e2), (a1, a2)


def _body_velocities(der, q, qd):
    th = q[2]
    R = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    xi = R.T @ qd[:2]
    return {der.xi[0]: xi[0], der.xi[1]: xi[1], der.xi[2]: qd[2], der.dphi[0]: qd[3]}


def _random_motion(seed, h=1e-6):
    """A random configuration and velocity; central-difference rates of centres, pads and angles."""
    rng = np.random.default_rng(seed)
    q, qd = rng.normal(size=4), rng.normal(size=4)
    plus, minus, now = _pads_inertial(q + h * qd), _pads_inertial(q - h * qd), _pads_inertial(q)
    rates = [[(np.asarray(a) - np.asarray(b)) / (2 * h) for a, b in zip(p, m)] for p, m in zip(plus, minus)]
    return q, qd, rates, now


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_rayleigh_equals_pad_velocity_sum(der2, seed):
    """Eq. 5 from pad velocities obtained by differentiating pad positions numerically."""
    q, qd, (_, pad_rates, _, _), (_, _, es, _) = _random_motion(seed)
    P = 0.0
    for i in range(2):
        v = pad_rates[i]
        e = es[i]
        v_par, v_perp = e @ v, np.array([-e[1], e[0]]) @ v  # Eqs. 3-4
        P += 0.5 * (VALS["mu"][i] * v_par**2 + VALS["nu"][i] * v_perp**2)
    sub = _subs(der2, q) | _body_velocities(der2, q, qd)
    assert_allclose(float(der2.rayleigh.subs(sub)), P, rtol=FD_RTOL)


@pytest.mark.parametrize("seed", [3, 4])
def test_kinetic_energy_equals_link_sum(der2, seed):
    q, qd, (centre_rates, _, _, angle_rates), _ = _random_motion(seed)
    T = 0.0
    for i in range(2):
        v, w = centre_rates[i], angle_rates[i]
        T += 0.5 * (VALS["M"][i] * v @ v + VALS["J"][i] * w**2)
    sub = _subs(der2, q) | _body_velocities(der2, q, qd)
    assert_allclose(float(der2.kinetic.subs(sub)), T, rtol=FD_RTOL)


def test_mass_matrix_equals_printed_kinetic_energy(der2):
    """Sec. 4.1 prints L = M(x'^2 + y'^2) + (J + M L^2 c^2) theta'^2 + (J + M L^2 s^2) phi'^2."""
    printed = next(p for p in PRINTED if p.term == "kinetic_energy").printed
    derived = derived_expression(der2, "kinetic_energy", "general")
    assert sp.simplify(sp.expand_trig(printed - derived)) == 0


def test_mass_matrix_block_diagonal(der2):
    Mred = der2.mass_matrix
    Mtot = sum(der2.params["M"])
    assert Mred[0, 0] - Mtot == 0 and Mred[1, 1] - Mtot == 0
    assert all(Mred[r, c] == 0 for r in (0, 1) for c in range(4) if c != r)


def test_shape_map_inverts_eq1():
    assert shape_map(2) == sp.Matrix([[-1], [1]])
    B = shape_map(3)
    th, p1, p2 = sp.symbols("th p1 p2")
    alpha = [th + B[i, 0] * p1 + B[i, 1] * p2 for i in range(3)]
    assert sp.simplify(sum(alpha) / 3 - th) == 0
    assert sp.simplify((alpha[1] - alpha[0]) / 3 - p1) == 0
    assert sp.simplify((alpha[2] - alpha[1]) / 3 - p2) == 0


def test_mu_acts_along_the_links(der2):
    """Straight robot (phi = 0) sliding along its links feels only mu: drift_x = -mu/M."""
    rows = {(r["equation"], r["term"]): r["expr"] for r in coefficient_table(der2, "general")}
    mu, nu, M = sp.symbols("mu nu M", positive=True)
    phi = der2.phi[0]
    assert sp.simplify(rows[("x", "drift_x")].subs(phi, 0) + mu / M) == 0
    assert sp.simplify(rows[("y", "drift_y")].subs(phi, 0) + nu / M) == 0


def test_n_links_validated():
    with pytest.raises(ValueError, match="n_links must be an integer >= 2"):
        derive_upm(1)


def test_hessian_equals_second_derivatives():
    """The matrices read off the quadratic forms are the second derivatives (Eqs. 13, 15), exactly."""
    from paperrepro.model.body_kinematics import BodyKinematics, energies

    ctx = BodyKinematics.build(2, False)
    energies = energies(ctx)
    vel = [*ctx.xi, *ctx.dphi]
    for form in ("kinetic_t", "rayleigh_t"):
        fast = ctx.hessian(energies[form], vel)
        for r in range(len(vel)):
            for c in range(len(vel)):
                assert fast[r, c] == ctx.second(energies[form], vel[r], vel[c]), (form, r, c)


def test_link_masses_restored_as_cancel_of_the_substitution():
    """Mass fractions back to link masses: the same reduced form as ``cancel(c.subs(...))``, tree for tree."""
    from paperrepro.model.body_kinematics import BodyKinematics, energies

    ctx = BodyKinematics.build(2, False)
    energies = energies(ctx)
    coefficients = [c for form in ("kinetic_t", "rayleigh_t") for pair in energies[form].terms.values() for c in pair]
    checked = 0
    for c in coefficients:
        if c.has(*ctx.to_masses):
            assert sp.srepr(ctx._to_masses(c)) == sp.srepr(sp.cancel(c.subs(ctx.to_masses)))
            checked += 1
    assert checked >= 5


def test_pickle_loads_the_roller_constraint_on_use(der2, tmp_path):
    """The roller racer's constraint rides in the pickle as a nested pickle, unpickled when first used."""
    import pickle

    from paperrepro.model.derivation import save_derivation

    save_derivation(der2, tmp_path / "d.pkl")
    back = pickle.loads((tmp_path / "d.pkl").read_bytes())
    assert "roller" not in back.__dict__  # not unpickled yet
    assert back.roller == der2.roller and back.roller.ds_expr == der2.roller.ds_expr
    assert back == der2
    # a pickle written before (roller in the state itself) loads as it did
    old = object.__new__(type(der2))
    old.__setstate__(dict(der2.__dict__))
    assert old.roller == der2.roller
    with pytest.raises(AttributeError):
        back.no_such_field  # noqa: B018
