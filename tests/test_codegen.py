"""Generated numeric model: the same numbers as the symbolic model, for any parameters, without sympy."""

import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from paperrepro.dynamics.roller import ExactRoller, exact_roller
from paperrepro.model.codegen import Hoister, model_kernels, model_source
from paperrepro.model.numeric import GeneratedDerivation, GeneratedModel, compile_model, load_model, load_numeric
from paperrepro.model.robot import Robot

# unequal links, pads off centre: no symmetry can hide a wrong term
ROBOT = Robot((1.3, 0.7), (0.11, 0.05), (0.9, 1.2), (0.4, 0.8), (1.1, 1.7), (-0.3, 0.6))


def _robots(n=4, seed=5):
    rng = np.random.default_rng(seed)
    yield ROBOT.values()
    for _ in range(n):
        yield list(rng.uniform(0.2, 2.0, 6)) + list(rng.uniform(0.0, 3.0, 4)) + list(rng.uniform(-1.0, 1.0, 2))


def _states(n=4, seed=7):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield rng.normal(size=8).tolist(), [rng.uniform(-2, 2)], [rng.normal()], [rng.normal()]


def test_hoisted_expressions_equal_the_originals():
    """Substituting the constants back gives the input exactly (sympy identity after expansion)."""
    a, b, x, y = sp.symbols("a b x y")
    exprs = [a * b * x + a * x + sp.sin(a) * y, (a + b) / (x + a * y), a**2 + b, sp.cos(x) * a * b]
    hoist = Hoister([a, b])
    out = hoist(exprs)
    back = [e.xreplace(dict(hoist.defs)) for e in out]
    assert all(sp.expand(o - e) == 0 for o, e in zip(back, exprs))
    # no parameter is left where the state is: the kernels see constants only
    assert all(not (e.free_symbols & {a, b}) for e in out)
    # the two x-terms of the first sum share one constant (a*b + a), not two
    assert len(out[0].args) == 2


def test_generated_equals_symbolic_at_random_states_and_parameters(model2, generated2):
    """RHS, Jacobian, energies and Eq. 16's matrices agree with the lambdified derivation.

    Only the grouping of the same terms differs: measured worst relative differences 2e-15,
    so 1e-12 (x500) leaves room for other platforms' rounding.
    """
    gen = generated2.model
    for p in _robots():
        for state, phi, dphi, ddphi in _states():
            for method in ("rhs", "jac"):
                a = getattr(gen, method)(state, phi, dphi, ddphi, p)
                assert_allclose(a, getattr(model2, method)(state, phi, dphi, ddphi, p), rtol=1e-12, atol=1e-13)
            assert_allclose(gen.drift(phi, p), model2.drift(phi, p), rtol=1e-12, atol=1e-13)
            assert_allclose(gen.push(phi, p), model2.push(phi, p), rtol=1e-12, atol=1e-13)
            kin = gen.kinetic_vectorised(state, phi, dphi, p)
            assert_allclose(kin, model2.kinetic_vectorised(state, phi, dphi, p), rtol=1e-12)


def test_a_wrong_model_is_caught(der2, model2, tmp_path):
    """The comparison above can fail: the same generator fed mu1 and nu1 swapped disagrees."""
    mu1, nu1 = (next(s for s in der2.param_symbols() if str(s) == n) for n in ("mu1", "nu1"))
    swap = {mu1: nu1, nu1: mu1}
    wrong = type(der2)(**{**der2.__dict__, "accel": der2.accel.xreplace(swap), "roller": None})
    path = tmp_path / "wrong_model.py"
    path.write_text(model_source(wrong))
    state, phi, dphi, ddphi = next(_states())
    p = ROBOT.values()
    with pytest.raises(AssertionError, match="Not equal"):
        assert_allclose(load_model(path).model.rhs(state, phi, dphi, ddphi, p), model2.rhs(state, phi, dphi, ddphi, p))


def test_constants_follow_the_parameters(generated2, model2):
    """One model serves every robot: its constants are recomputed when the parameters change."""
    gen = generated2.model
    state, phi, dphi, ddphi = next(_states())
    p, q = ROBOT.values(), ROBOT.replace(d=(0.9, -1.4)).values()
    for params in (p, q, p):  # back and forth: nothing stale
        assert_allclose(
            gen.rhs(state, phi, dphi, ddphi, params), model2.rhs(state, phi, dphi, ddphi, params), rtol=1e-12
        )
    with pytest.raises(ValueError, match="need 12 parameters"):
        gen.rhs(state, phi, dphi, ddphi, p[:-1])


def test_compile_model_returns_the_generated_model_for_any_robot(generated2):
    assert compile_model(generated2, ROBOT) is generated2.model
    assert isinstance(compile_model(generated2), GeneratedModel)


def test_generated_roller_equals_symbolic(der2, generated2):
    """The exact roller racer's kernels match :class:`ExactRoller` compiled from the derivation (rounding)."""
    sym, gen = ExactRoller(der2), exact_roller(generated2)
    rng = np.random.default_rng(3)
    for p in _robots(2):
        s, phi, dphi, ddphi = rng.normal(size=4)
        assert_allclose(gen._ds(s, phi, dphi, ddphi, p), sym._ds(s, phi, dphi, ddphi, p), rtol=1e-12, atol=1e-14)
        assert_allclose(gen._xi(s, phi, dphi, p), sym._xi(s, phi, dphi, p), rtol=1e-12, atol=1e-14)
        xi = [rng.normal(size=3) for _ in range(3)]
        ph, dph = rng.normal(size=3), rng.normal(size=3)
        assert_allclose(gen.side_velocity(xi, ph, dph, p), sym.side_velocity(xi, ph, dph, p), rtol=1e-12, atol=1e-14)
        assert_allclose(gen.kinetic(xi, ph, dph, p), sym.kinetic(xi, ph, dph, p), rtol=1e-12)


def test_three_links_have_no_roller_kernels(der3, generated2):
    """The exact roller racer exists for one shape variable only; a model without its kernels is refused."""
    assert not any(k.name.startswith("roller") for k in model_kernels(der3))
    namespace = {name: generated2.kernels[name] for name in generated2.kernels if not name.startswith("roller")}
    names = tuple(namespace)
    namespace |= {"N_LINKS": 2, "PARAMETERS": generated2.names, "KERNELS": names, "prelude": generated2.prelude}
    with pytest.raises(ValueError, match="two links"):
        exact_roller(GeneratedDerivation(namespace))


def test_load_refuses_a_file_that_is_not_a_model(tmp_path):
    path = tmp_path / "other.py"
    path.write_text("x = 1\n")
    with pytest.raises(ValueError, match="not a generated model"):
        load_model(path)


def test_a_simulation_from_the_generated_model_never_imports_sympy(generated2, paper_cfg):
    """The point of generating code: a simulation job pays neither sympy's import nor lambdify."""
    code = (
        "import sys\n"
        "from paperrepro.catalogue.experiments import experiment_params\n"
        "from paperrepro.config import check_config\n"
        "from paperrepro.studies.experiments import run_experiment\n"
        f"df = run_experiment('y_gait', experiment_params('y_gait', check_config({{}})), {generated2.path!r})\n"
        "print(len(df), 'sympy' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert int(out[0]) > 100 and out[1] == "False"


def test_load_numeric_dispatches_on_the_file(generated2):
    assert load_numeric(generated2.path) is generated2


def test_a_model_without_jacobian_says_so(der2, tmp_path):
    """Jacobians are generated for two links by default; asking a model without one is a clear error."""
    path = tmp_path / "nojac_model.py"
    path.write_text(model_source(der2, jacobian=False))
    gen = load_model(path)
    state, phi, dphi, ddphi = next(_states())
    with pytest.raises(ValueError, match="no Jacobian in this generated 2-link model"):
        gen.model.jac(state, phi, dphi, ddphi, ROBOT.values())
