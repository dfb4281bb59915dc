"""Compiled model: specialisation to fixed parameters is exact and guarded; the Jacobian is the RHS's derivative."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.model.numeric import CompiledModel, compile_model
from paperrepro.model.robot import Robot

ROBOT = Robot((1.3, 0.7), (0.11, 0.05), (0.9, 1.2), (0.4, 0.8), (1.1, 1.7), (-0.3, 0.6))


def _samples(n=5, seed=2):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield rng.normal(size=8).tolist(), [rng.uniform(-2, 2)], [rng.normal()], [rng.normal()]


@pytest.mark.parametrize("free", [(), ("d1", "d2"), ("mu1", "mu2", "nu1", "nu2", "d1", "d2")])
def test_specialised_equals_generic(der2, model2, free):
    """Substituting the numbers before cse changes only rounding, in the RHS and the Jacobian.

    Measured worst relative differences 1.5e-14 (RHS) and 4.8e-13 (Jacobian), so about 10x those.
    """
    spec = compile_model(der2, ROBOT, free=free)
    p = ROBOT.values()
    for state, phi, dphi, ddphi in _samples():
        assert_allclose(
            spec.rhs(state, phi, dphi, ddphi, p), model2.rhs(state, phi, dphi, ddphi, p), rtol=2e-13, atol=1e-14
        )
        assert_allclose(
            spec.jac(state, phi, dphi, ddphi, p), model2.jac(state, phi, dphi, ddphi, p), rtol=5e-12, atol=1e-13
        )


def test_free_parameters_stay_arguments(der2, model2):
    spec = compile_model(der2, ROBOT, free=("d1", "d2"))
    other = ROBOT.replace(d=(0.9, -1.4)).values()
    state, phi, dphi, ddphi = next(_samples())
    assert_allclose(  # rounding only, as above
        spec.rhs(state, phi, dphi, ddphi, other), model2.rhs(state, phi, dphi, ddphi, other), rtol=2e-13, atol=1e-14
    )


def test_specialised_model_refuses_other_robots(der2):
    from paperrepro.dynamics import gaits
    from paperrepro.dynamics.simulation import simulate

    spec = compile_model(der2, ROBOT)
    with pytest.raises(ValueError, match=r"mismatch: the model is specialised to nu2 = 1.7, got nu2 = 2.0"):
        simulate(spec, gaits.y_gait(), ROBOT.replace(nu=(1.1, 2.0)), name="mismatch")


def test_unknown_fixed_parameter(der2):
    with pytest.raises(ValueError, match="unknown parameters to fix: rho"):
        CompiledModel(der2, fixed={"rho": 1.0})


def test_jacobian_is_derivative_of_rhs(model2):
    """Central differences of the RHS agree with the symbolic Jacobian.

    Step 1e-6: truncation ~1e-12, rounding ~1e-10 of the RHS; measured worst 9.3e-9, so 1e-7.
    """
    p = ROBOT.values()
    for state, phi, dphi, ddphi in _samples(3):
        J = model2.jac(state, phi, dphi, ddphi, p)
        for j in range(8):
            e = np.zeros(8)
            e[j] = 1e-6
            fd = (
                model2.rhs(np.add(state, e), phi, dphi, ddphi, p)
                - model2.rhs(np.subtract(state, e), phi, dphi, ddphi, p)
            ) / 2e-6
            assert_allclose(J[:, j], fd, rtol=0, atol=1e-7)


@pytest.mark.parametrize(
    "robot",
    [Robot.two_link(), ROBOT, Robot.two_link(mu=2.0, nu=0.1, d1=0.5, d2=0.5)],
    ids=["eq21", "unequal", "identical-pads"],
)
def test_translation_drift_averages_are_closed_form(model2, robot):
    """Sec. 4.5.2: over |phi| <= pi the x and y drift terms average to -(sum mu + sum nu)/(2 sum M).

    Each pad resists a body-frame translation with mu along and nu across its link, and cos^2 and
    sin^2 of the link angle average to 1/2; for identical links that is -(mu + nu)/(2M) with M one
    link's mass. The pads' positions do not enter. The periodic trapezoid rule is exact here up to
    rounding: measured 2.3e-15 relative, so 3e-14.
    """
    from paperrepro.studies.quantities import drift_averages

    want = -(sum(robot.mu) + sum(robot.nu)) / (2 * sum(robot.M))
    got = drift_averages(model2, robot)
    assert_allclose([got["x"], got["y"]], [want, want], rtol=3e-14)
