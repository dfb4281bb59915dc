"""The exact roller racer's null-space form (Sec. 4.6), built once by the derivation and carried in its pickle."""

import dataclasses
import pickle
import types

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from paperrepro.dynamics.roller import ExactRoller
from paperrepro.model.roller_constraint import RollerConstraint, constrain, roller_constraint

RNG = np.random.default_rng(7)


def _points(der, rc, n=5):
    """Random states and parameters: unequal links, pads anywhere on them."""
    symbols = [rc.s, der.phi[0], der.dphi[0], *der.param_symbols()]
    for _ in range(n):
        values = {sym: RNG.uniform(0.3, 1.5) for sym in symbols}
        values |= {sym: RNG.uniform(-1.0, 1.0) for sym in der.params["d"]}
        yield values


def test_constrained_velocities_do_not_slip(der2):
    """Every velocity xi = N s + xi_p dphi meets both constraints C xi + c dphi = 0 (Eq. 4: v_perp_i = 0)."""
    rc = der2.roller
    assert isinstance(rc, RollerConstraint)
    for point in _points(der2, rc):
        C, c, xi = (np.array(m.subs(point).evalf(), dtype=float) for m in (rc.C, rc.c, rc.xi))
        dphi = point[der2.dphi[0]]
        assert_allclose(C @ xi + c * dphi, 0.0, atol=1e-12)  # an identity: rounding only
        assert np.linalg.norm(np.array(rc.N.subs(point).evalf(), dtype=float)) > 1e-3  # a real direction


def test_older_pickle_without_it_gives_the_same_model(der2):
    """A derivation pickled before it carried the constraint builds it on load: the same rates."""
    older = dataclasses.replace(der2, roller=None)
    assert older.roller is None and roller_constraint(older) is not der2.roller
    new, old = ExactRoller(der2), ExactRoller(older)
    params = [1.0, 1.2, 0.08, 0.1, 1.0, 1.3, 0.5, 0.4, 1.0, 2.0, 0.3, -0.7]
    for s, phi, dphi, ddphi in RNG.uniform(-1, 1, size=(4, 4)):
        assert_allclose(
            np.ravel(new.rates(s, phi, dphi, ddphi, params)[0]),
            np.ravel(old.rates(s, phi, dphi, ddphi, params)[0]),
            rtol=1e-13,
        )
        assert_allclose(
            new.rates(s, phi, dphi, ddphi, params)[1], old.rates(s, phi, dphi, ddphi, params)[1], rtol=1e-12
        )


def test_it_survives_the_pickle(der2):
    back = pickle.loads(pickle.dumps(der2)).roller
    assert sp.simplify(back.ds_expr - der2.roller.ds_expr) == 0 and back.N == der2.roller.N


def test_only_two_links():
    """More than one shape variable is refused before any algebra (no three-link derivation needed)."""
    with pytest.raises(ValueError, match="implemented for two links"):
        constrain(types.SimpleNamespace(m=2))
