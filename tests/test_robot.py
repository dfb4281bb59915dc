"""Robot parameters: one order (PARAMETERS) for values and symbols, validation, replacement."""

import pytest

from paperrepro.model.robot import PARAMETERS, Robot

ROBOT = Robot((1.3, 0.7), (0.11, 0.05), (0.9, 1.2), (0.4, 0.8), (1.1, 1.7), (-0.3, 0.6))


def test_values_follow_parameters_and_the_derivation_symbols(der2):
    names = [str(s) for s in der2.param_symbols()]
    assert names == [f"{key}{i}" for key in PARAMETERS for i in (1, 2)]
    assert ROBOT.values() == [v for key in PARAMETERS for v in getattr(ROBOT, key)]


def test_replace_broadcasts_a_scalar_and_keeps_the_rest():
    r = ROBOT.replace(nu=3.0, d=(0.1, 0.2))
    assert r.nu == (3.0, 3.0) and r.d == (0.1, 0.2)
    assert (r.M, r.J, r.L, r.mu) == (ROBOT.M, ROBOT.J, ROBOT.L, ROBOT.mu)


def test_constructors_are_eq21():
    r = Robot.two_link()
    assert (r.M, r.J, r.L, r.mu, r.nu, r.d) == (
        (1.0, 1.0),
        (1 / 12, 1 / 12),
        (1.0, 1.0),
        (0.5, 0.5),
        (1.0, 1.0),
        (-1.0, 1.0),
    )
    assert Robot.identical(3, d=(1, 0, -1)).n_links == 3


def test_validation():
    with pytest.raises(ValueError, match=r"Robot.M must be > 0, got -1.0"):
        Robot.two_link(M=-1.0)
    with pytest.raises(ValueError, match=r"Robot.nu must be >= 0, got -0.1"):
        Robot.two_link(nu=-0.1)
    with pytest.raises(ValueError, match=r"Robot.J must have 2 entries like Robot.M"):
        Robot((1.0, 1.0), (0.1,), (1.0, 1.0), (0.5, 0.5), (1.0, 1.0), (0.0, 0.0))
    with pytest.raises(ValueError, match=r"Robot.L must be > 0, got nan"):
        Robot.two_link(L=float("nan"))
