"""Three links: the n-link derivation's invariants, the y-gait pads and Prop. 1 with two inputs."""

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from paperrepro.dynamics import gaits
from paperrepro.dynamics.simulation import VISCOUS, simulate
from paperrepro.model.derivation import derive_upm
from paperrepro.model.kinematics import pose
from paperrepro.model.robot import Robot
from paperrepro.model.tables import identical_substitution
from paperrepro.model.trig import Trig
from paperrepro.studies.symmetry import symmetry_table
from paperrepro.studies.three_link import (
    joint_amplitude,
    prop1_numeric,
    symmetry_check,
    three_link_robot,
    three_link_y_gait,
    y_gait_pad_conditions,
)

PADS = (0.4, -0.7, 0.9)  # unequal, so no symmetry hides a wrong index
ROBOT = Robot.identical(3, M=1.3, J=0.11, L=0.9, mu=0.4, nu=1.7, d=PADS)


def _inputs(seed=0):
    """Two different C^2 (quintic) steps: no jumps of phi_dot, so the energy balance is exact."""
    rng = np.random.default_rng(seed)
    g1 = gaits.Gait((gaits.sigmoid_step(0.2, 2.0, 0.0, rng.uniform(0.2, 0.5), 6.0, "quintic"),), 4.0)
    g2 = gaits.Gait((gaits.sigmoid_step(1.0, 3.0, 0.0, -rng.uniform(0.2, 0.5), 6.0, "quintic"),), 4.0)
    return [g1, g2]


@pytest.mark.parametrize("seed", [0, 1])
def test_pad_velocities_match_finite_differences_of_kinematics(der3, seed):
    """v_par, v_perp of every pad (Eqs. 3-4) against central differences of kinematics.pose (independent code)."""
    rng = np.random.default_rng(seed)
    q, qd = rng.normal(size=5), rng.normal(size=5)  # x, y, theta, phi1, phi2
    h = 1e-6

    def pads(state):
        return pose(state[0], state[1], state[2], state[3:], ROBOT).pads

    rates = (pads(q + h * qd) - pads(q - h * qd)) / (2 * h)
    alpha = np.array([q[2] - 2 * q[3] - q[4], q[2] + q[3] - q[4], q[2] + q[3] + 2 * q[4]])  # Eq. 1, n_L = 3
    R = np.array([[np.cos(q[2]), -np.sin(q[2])], [np.sin(q[2]), np.cos(q[2])]])
    xi = R.T @ qd[:2]
    sub = identical_substitution(der3, "general")
    vals = {
        sp.Symbol("M", positive=True): 1.3,
        sp.Symbol("J", positive=True): 0.11,
        sp.Symbol("L", positive=True): 0.9,
        sp.Symbol("mu", positive=True): 0.4,
        sp.Symbol("nu", positive=True): 1.7,
    }
    point = {
        der3.xi[0]: xi[0],
        der3.xi[1]: xi[1],
        der3.xi[2]: qd[2],
        der3.phi[0]: q[3],
        der3.phi[1]: q[4],
        der3.dphi[0]: qd[3],
        der3.dphi[1]: qd[4],
        **dict(zip(der3.params["d"], PADS)),
    }
    for i in range(3):
        e = np.array([np.cos(alpha[i]), np.sin(alpha[i])])
        n = np.array([-e[1], e[0]])
        for kind, axis in (("par", e), ("perp", n)):
            expr = der3.pad_velocity[kind][i].subs(sub).subs(vals).subs(point)
            assert_allclose(float(expr), rates[i] @ axis, rtol=1e-6, atol=1e-8)


def test_energy_balance_three_links(model3):
    """Actuator work = dissipated energy + kinetic energy, at every sample (tolerance 1e-7 of the work)."""
    df = simulate(model3, _inputs(), ROBOT, name="three_link_energy")
    balance = df.work - df.dissipated - df.kinetic
    assert df.work.iloc[-1] > 0.1
    assert np.max(np.abs(balance)) <= 1e-7 * df.work.iloc[-1]


def test_rest_when_shape_constant(model3):
    """Constant phi: from rest nothing moves; from a push the kinetic energy only decays (Rayleigh > 0)."""
    still = [gaits.Gait((), 3.0, offset=0.3), gaits.Gait((), 3.0, offset=-0.2)]
    df = simulate(model3, still, ROBOT, name="rest")
    assert np.max(np.abs(df[["x", "y", "theta"]].to_numpy())) == 0.0
    pushed = simulate(model3, still, ROBOT, name="coast", state0=[0, 0, 0, 0.3, -0.2, 0.5])
    k = pushed.kinetic.to_numpy()
    assert np.all(np.diff(k) <= 1e-15)
    assert k[-1] < 0.05 * k[0]


def test_identical_links_flag_gives_the_substituted_general_equations():
    """derive_upm(2, identical=True) equals the general derivation with identical links substituted."""
    gen, ide = derive_upm(2), derive_upm(2, identical=True)
    sub = identical_substitution(gen, "general")
    rng = np.random.default_rng(3)
    for a, b in zip(list(gen.drift) + list(gen.push), list(ide.drift) + list(ide.push)):
        diff = a.subs(sub) - b
        syms = sorted(diff.free_symbols, key=str)
        f = sp.lambdify(syms, diff, "numpy")
        for _ in range(3):
            assert abs(f(*rng.uniform(0.2, 1.5, len(syms)))) < 1e-12


def test_trig_algebra_products_and_flips():
    """Trig products and phi-flips agree with direct evaluation."""
    p1, p2 = sp.symbols("p1 p2", real=True)
    a = sp.Symbol("a")
    e1 = 3 * sp.cos(p1 - 2 * p2) + a * sp.sin(p1) - 2
    e2 = sp.sin(2 * p1 + p2) - a * sp.cos(p2)
    A, B = Trig.from_expr(e1, [p1, p2]), Trig.from_expr(e2, [p1, p2])
    prod = (A * B).expr([p1, p2])
    flip = A.flipped({1}).expr([p1, p2])
    rng = np.random.default_rng(0)
    for _ in range(5):
        v = dict(zip((p1, p2, a), rng.normal(size=3)))
        assert_allclose(float(prod.subs(v)), float((e1 * e2).subs(v)), rtol=1e-12)
        assert_allclose(float(flip.subs(v)), float(e1.subs(p2, -p2).subs(v)), rtol=1e-12)
    with pytest.raises(ValueError, match="not linear"):
        Trig.from_expr(sp.cos(p1) * sp.sin(p2), [p1, p2])


def test_y_gait_pads_are_the_mirror_symmetric_ones(der3):
    res = y_gait_pad_conditions(der3)
    d1, d2, d3 = res["pads"]
    assert res["solutions"] == [{d1: -d3, d2: 0}]
    with pytest.raises(ValueError, match="three-link"):
        y_gait_pad_conditions(derive_upm(2, identical=True))


def test_three_link_y_gait_moves_along_y_only_with_derived_pads(model3, paper_cfg):
    """With d1 = -d3, d2 = 0 the x and theta motion vanish; moving the middle pad breaks it."""
    df = simulate(model3, three_link_y_gait(paper_cfg), three_link_robot(paper_cfg), name="three_link_y_gait")
    assert max(np.max(np.abs(df.x)), np.max(np.abs(df.theta))) <= 1e-9
    assert abs(df.y.iloc[-1]) > 1e-2
    assert_allclose(df.phi.max(), joint_amplitude(paper_cfg["phi_to"]), rtol=1e-3)
    off = three_link_robot(paper_cfg, pads=(-1.0, 0.3, 1.0))
    bad = simulate(model3, three_link_y_gait(paper_cfg), off, name="three_link_off_pads")
    assert max(np.max(np.abs(bad.x)), np.max(np.abs(bad.theta))) > 1e-4


def test_prop1_three_links_symbolic_matches_numeric(der3, model3, paper_cfg):
    """Every (pads, reversed inputs, choice): the symbolic verdict equals the simulated one."""
    p = dict(paper_cfg, fig3_duration=6.0)
    sym = symmetry_table(der3)
    check = symmetry_check(sym, prop1_numeric(model3, p, VISCOUS))
    assert len(check) == 3 * 3 * 8
    assert check.agree.all(), check[~check.agree]
    valid = check[check.symbolic_valid]
    assert set(valid.reversed) == {"phi1+phi2"}
    assert set(valid.choice) == {"(+1, -1, -1)"}


def test_pad_conditions_by_xreplace_are_those_by_subs(der3):
    """The x and theta rows on the symmetric shape: xreplace (used) gives exactly what subs gives."""
    sub = identical_substitution(der3, "general")
    (p1, p2), (dp1, dp2), (ddp1, ddp2) = der3.phi, der3.dphi, der3.ddphi
    ph, dph, ddph = sp.symbols("phi dphi ddphi", real=True)
    shape = {p1: ph, p2: ph, dp1: dph, dp2: dph, ddp1: ddph, ddp2: ddph, der3.xi[0]: 0, der3.xi[2]: 0}
    for row in (0, 2):
        by_subs = der3.accel[row].subs(sub).subs(shape, simultaneous=True)
        assert der3.accel[row].xreplace(sub).xreplace(shape) == by_subs


def test_study_on_the_generated_model_agrees_with_the_compiled_one(der3, paper_cfg, tmp_path):
    """study_from_files with the generated model: the same tables, residuals equal to 1e-10 of the motion scale."""
    from paperrepro.model.codegen import model_source
    from paperrepro.model.derivation import save_derivation
    from paperrepro.model.numeric import load_model
    from paperrepro.studies.three_link import study_from_files

    p = dict(paper_cfg, fig3_duration=6.0)
    save_derivation(der3, tmp_path / "upm_n3.pkl")
    (tmp_path / "upm_n3_model.py").write_text(model_source(der3))
    symmetry_table(der3).to_csv(tmp_path / "symmetry.csv", index=False)
    generated = load_model(tmp_path / "upm_n3_model.py").model
    sim = simulate(generated, three_link_y_gait(p), three_link_robot(p), dt=0.05)
    sim.to_csv(tmp_path / "sim.csv", index=False)
    args = (tmp_path / "upm_n3.pkl", tmp_path / "symmetry.csv", tmp_path / "sim.csv", p)
    old, new = study_from_files(*args), study_from_files(*args, model_path=tmp_path / "upm_n3_model.py")
    for key in ("pads", "summary"):
        assert old[key].astype(str).equals(new[key].astype(str)), key
    a, b = old["symmetry"], new["symmetry"]
    assert a.drop(columns=[c for c in a if c.startswith("residual") or c == "scale"]).equals(
        b.drop(columns=[c for c in b if c.startswith("residual") or c == "scale"])
    )
    for col in ("residual_x", "residual_y", "residual_theta", "scale"):
        assert_allclose(b[col], a[col], rtol=0, atol=1e-10 * a.scale.min())
