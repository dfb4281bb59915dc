"""MuJoCo engine (issue 17): conventions, pad forces, shape tracking, energy balance, agreement with Eq. (16)."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.dynamics import gaits
from paperrepro.dynamics.mujoco_engine import EngineError, EngineSettings, MujocoRobot, build_mjcf, simulate_mujoco
from paperrepro.model.kinematics import link_angles, pose
from paperrepro.model.robot import Robot

# Tiny gaits (1 s active sections, 2 s locked): the paper's structure at a fraction of the cost.
TINY = dict(b=1.0, kappa=2.0, s=12.0)


def tiny_x_gait(kind="logistic"):
    return gaits.x_gait(period=4.0, duration=16.0, kind=kind, **TINY)


def random_robot(rng, n=2):
    return Robot(
        tuple(rng.uniform(0.5, 2.0, n)),
        tuple(rng.uniform(0.05, 0.3, n)),
        tuple(rng.uniform(0.5, 1.5, n)),
        tuple(rng.uniform(0.1, 2.0, n)),
        tuple(rng.uniform(0.1, 2.0, n)),
        tuple(rng.uniform(-1.5, 1.5, n)),
    )


def random_state(rng, n):
    return rng.normal(size=3), rng.uniform(-0.8, 0.8, n - 1), rng.normal(size=3), rng.normal(size=n - 1)


@pytest.mark.parametrize("n", [2, 3])
def test_state_round_trip_and_link_poses_follow_our_conventions(n):
    """Eqs. 1-2: MuJoCo's bodies sit where our kinematics puts the links for the same (x, y, theta, phi)."""
    rng = np.random.default_rng(n)
    robot = random_robot(rng, n)
    eng = MujocoRobot(robot)
    for _ in range(4):
        g, phi, dg, dphi = random_state(rng, n)
        eng.set_state(*g, phi, *dg, dphi)
        st = eng.state()
        names = ["phi"] + [f"phi{j}" for j in range(2, n)]
        got = [st[k] for k in ("x", "y", "theta", *names, "dx", "dy", "dtheta")] + [st["d" + k] for k in names]
        assert_allclose(got, np.concatenate([g, phi, dg, dphi]), atol=1e-12)  # exact linear maps: round-off only
        ours = pose(*g, phi, robot)
        poses = eng.link_poses()
        assert_allclose(poses[:, :2], ours.centres, atol=1e-12)
        assert_allclose(poses[:, 2], link_angles(g[2], phi), atol=1e-12)
        assert_allclose(eng.data.site_xpos[eng.sites, :2], ours.pads, atol=1e-12)


def _rayleigh_matrix(der):
    """D~(phi, params) of Eq. (15): the generalised pad forces are -D~ (xi, phi_dot) in the body frame."""
    import sympy as sp

    return sp.lambdify([der.phi, der.param_symbols()], der.damping_matrix, "numpy")


def test_pad_force_equals_our_rayleigh_force(der2):
    """MuJoCo's pad forces, projected on (x, y, theta, phi), equal -dP/dq_dot from the derivation (Eq. 5)."""
    rng = np.random.default_rng(7)
    damping = _rayleigh_matrix(der2)
    for _ in range(5):
        robot = random_robot(rng)
        eng = MujocoRobot(robot)
        g, phi, dg, dphi = random_state(rng, 2)
        eng.set_state(*g, phi, *dg, dphi)
        force, vel, power = eng.pad_forces()
        c, s = np.cos(g[2]), np.sin(g[2])
        rot = np.array([[c, s], [-s, c]])  # Eq. 14: inertial -> body frame
        pads = eng.data.site_xpos[eng.sites, :2]
        arm = pads - g[:2]
        eps = 1e-6  # central difference of our kinematics: error ~eps^2
        dpads = (pose(*g, phi + eps, robot).pads - pose(*g, phi - eps, robot).pads) / (2 * eps)
        generalised = np.array(
            [*(rot @ force.sum(0)), np.sum(arm[:, 0] * force[:, 1] - arm[:, 1] * force[:, 0]), np.sum(force * dpads)]
        )
        xi = np.array([*(rot @ dg[:2]), dg[2]])
        expected = -np.asarray(damping(list(phi), robot.values()), float) @ np.concatenate([xi, dphi])
        assert_allclose(generalised, expected, rtol=1e-7, atol=1e-8)  # finite-difference error ~1e-10
        assert_allclose(power, -expected @ np.concatenate([xi, dphi]), rtol=1e-7)  # 2P = q_dot . D q_dot


@pytest.mark.parametrize("n", [2, 3])
def test_prescribed_angle_tracks_the_input(n):
    """Computed torque holds every phi_j on its input to 1e-7 rad (measured: 1e-9 at h = 2.5e-3 s)."""
    robot = Robot.identical(n, d=np.linspace(-1, 1, n))
    inputs = [gaits.y_gait(duration=4.0, **TINY).scaled(0.7 + 0.2 * j) for j in range(n - 1)]
    df = simulate_mujoco(robot, inputs, h=2.5e-3)
    assert df.tracking.max() < 1e-7
    want = np.column_stack([g(df.t.to_numpy())[0] for g in inputs])
    names = ["phi"] + [f"phi{j}" for j in range(2, n)]
    inside = ~np.isin(df.t.round(9), np.round(np.concatenate([g.breaks for g in inputs]), 9))
    assert_allclose(df.loc[inside, names].to_numpy(), want[inside], atol=1e-7)  # off the logistic's jumps


def test_energy_balance():
    """Input work = dissipated energy + kinetic energy at every sample (smooth quintic input: no jumps).

    Measured residual 4e-9 J of 44 J at h = 1e-3 s; 1e-7 J allows for RK4's error at h = 2.5e-3 s (1.8e-7).
    """
    robot = Robot.two_link(d1=1.0, d2=1.0, mu=0.3, nu=1.7)
    df = simulate_mujoco(robot, tiny_x_gait("quintic"), h=2.5e-3)
    assert df.work.iloc[-1] > 1.0  # the gait does work
    assert_allclose(df.work, df.dissipated + df.kinetic, atol=5e-7)


def test_agreement_with_our_simulation_shrinks_with_the_step(der2):
    """Same robot and gait in both engines: the difference is small and falls ~h^4 (RK4) as h halves."""
    from paperrepro.dynamics.simulation import Integrator, simulate_specialised

    robot = Robot.two_link(d1=1.0, d2=1.0, mu=0.3, nu=1.7)
    gait = gaits.x_gait(period=4.0, duration=8.0, **TINY)  # the first two of the four sections
    ours = simulate_specialised(der2, gait, robot, integrator=Integrator(rtol=1e-12, atol=1e-14))
    errs = []
    for h in (5e-3, 2.5e-3):
        df = simulate_mujoco(robot, gait, h=h)
        errs.append(np.abs(df[["x", "y", "theta"]].to_numpy() - ours[["x", "y", "theta"]].to_numpy()).max())
    assert errs[0] < 1e-5  # measured ~1e-6 (x-gait's full 16 s: 1.7e-6 over a net motion of 1.85 m)
    assert errs[1] < errs[0] / 8  # at least order 3 (measured 16x: order 4)


def test_non_finite_state_raises_with_time_reached():
    """The roller racer (nu = 1e4) is beyond RK4's stability at h = 1e-3 s: a clear error, not garbage."""
    robot = Robot.two_link(d1=1.0, d2=1.0, mu=0.0, nu=1e4)
    with pytest.raises(EngineError, match=r"non-finite before t = \d+\.\d+ s .*h = 0.001 s"):
        simulate_mujoco(robot, tiny_x_gait(), t_end=1.0, name="roller")


def test_implicit_formulation_keeps_the_roller_racer_stable():
    """Pad damping as MuJoCo actuators under implicitfast: stable where RK4 is not, and still tracking."""
    robot = Robot.two_link(d1=1.0, d2=1.0, mu=0.0, nu=1e4)
    df = simulate_mujoco(robot, tiny_x_gait(), t_end=1.0, settings=EngineSettings(h=1e-3, formulation="implicit"))
    assert np.all(np.isfinite(df[["x", "y", "theta"]].to_numpy()))
    assert df.tracking.max() < 1e-3  # first-order integrator: tracking error ~h


def test_inputs_and_steps_are_checked():
    robot = Robot.two_link()
    with pytest.raises(ValueError, match="3 links need 2 shape inputs"):
        MujocoRobot(Robot.identical(3), [gaits.y_gait()])
    with pytest.raises(ValueError, match="whole number of steps"):
        simulate_mujoco(robot, gaits.y_gait(), dt=0.01, h=3e-3)
    with pytest.raises(ValueError, match="formulation must be one of"):
        EngineSettings(formulation="euler")


def test_model_has_the_robot_s_masses_and_inertias():
    """The MJCF sets Eq. 21's masses and z-inertias explicitly (not from the drawing geoms)."""
    import mujoco

    robot = Robot((1.0, 2.0), (0.1, 0.2), (1.0, 0.5), (0.5, 0.5), (1.0, 1.0), (0.3, -0.2))
    m = mujoco.MjModel.from_xml_string(build_mjcf(robot))
    assert_allclose(m.body_mass[1:], robot.M)
    assert_allclose(m.body_inertia[1:, 2], robot.J)
    assert_allclose(m.opt.gravity, 0.0)


class Wrapped:
    """An input that is only callable through ``at`` (no step table): the engine's generic path."""

    def __init__(self, gait):
        self.gait, self.duration = gait, gait.duration

    def at(self, t):
        return self.gait.at(t)


@pytest.mark.parametrize("kind", ["logistic", "logistic_normalised", "quintic"])
def test_compiled_inputs_equal_the_gait(kind):
    """The engine's compiled step table gives n_L (phi, phi_dot, phi_ddot) exactly as Gait.at, at any time."""
    gait = gaits.x_gait(kind=kind, b=3.0, s=3.0)
    fast, generic = MujocoRobot(Robot.two_link(), [gait]), MujocoRobot(Robot.two_link(), [Wrapped(gait)])
    times = np.concatenate([np.random.default_rng(1).uniform(-1.0, 121.0, 300), gait.breaks])
    for t in times:
        want = 2.0 * np.array(gait.at(t))
        assert_allclose(fast.desired(t)[:, 0], want, rtol=1e-14, atol=1e-14)  # same formulas, compiled
        assert_allclose(generic.desired(t)[:, 0], want, rtol=0, atol=0)


def test_generic_inputs_run_like_gaits():
    """Any object with ``at(t)`` and ``duration`` drives the engine the same way (no breakpoints used)."""
    gait = gaits.y_gait(kind="quintic", duration=4.0, **TINY)
    a = simulate_mujoco(Robot.two_link(), gait, h=5e-3)
    b = simulate_mujoco(Robot.two_link(), Wrapped(gait), h=5e-3)
    assert_allclose(b[["x", "y", "theta"]], a[["x", "y", "theta"]], atol=1e-9)  # C^2 input: piecewise = whole


def test_native_callback_gives_the_python_callback_s_run_to_the_bit(monkeypatch):
    """The C control callback runs the same kernels in the same order as MujocoRobot.control: identical tables.

    The tiny x-gait's logistic steps jump at their breakpoints, so the piece switches and the shape jumps
    (``jump_shape``, which calls MuJoCo's forward pass with the callback installed) are exercised too.
    """
    from paperrepro.dynamics import mujoco_engine

    # unequal links and pads: a mix-up of the links' entries in the callback's address table shows
    robot = random_robot(np.random.default_rng(7))
    native = simulate_mujoco(robot, tiny_x_gait(), h=5e-3)
    eng = MujocoRobot(robot, [tiny_x_gait()], EngineSettings(h=5e-3))
    assert eng.native_callback() is not None  # numba and libmujoco are there: the native path ran above
    monkeypatch.setattr(mujoco_engine.MujocoRobot, "native_callback", lambda self: None)
    python = simulate_mujoco(robot, tiny_x_gait(), h=5e-3)
    assert_allclose(native.to_numpy(), python.to_numpy(), rtol=0, atol=0)


@pytest.mark.parametrize("n", [2, 3])
def test_recorded_columns_equal_the_state_methods(n):
    """The table computed for all samples at once equals state(), kinetic(), link_poses() row by row.

    Same operations per sample, so equal to the bit (tolerance 0), also for the n_L = 3 dot products.
    """
    from paperrepro.dynamics import mujoco_engine

    rng = np.random.default_rng(10 + n)
    eng = MujocoRobot(random_robot(rng, n), [gaits.y_gait(duration=4.0, **TINY)] * (n - 1))
    rec = mujoco_engine._Recorder(eng, 5)
    want = []
    for i in range(5):
        g, phi, dg, dphi = random_state(rng, n)
        eng.set_state(*g, phi, *dg, dphi)
        rec.record(i)
        st = eng.state()
        poses = eng.link_poses()
        row = {**st, "kinetic": eng.kinetic(), "work": 0.0, "dissipated": 0.0}
        row["tracking"] = float(np.max(np.abs(eng.data.qpos[eng.hinge_q] / n - eng.desired(0.5 - 1e-12)[0] / n)))
        row.update({f"link{j + 1}_{c}": poses[j, k] for j in range(n) for k, c in enumerate(("x", "y", "angle"))})
        want.append(row)
    cols = rec.columns(np.full(5, 0.5))
    for key in want[0]:
        assert_allclose(cols[key], [row[key] for row in want], rtol=0, atol=0, err_msg=key)


def test_end_samples_are_the_full_run_s_ends():
    """samples='ends' records t = 0 and t_end of the same run (the steps between batched per input piece)."""
    robot = Robot.two_link(d1=1.0, d2=1.0)
    full = simulate_mujoco(robot, tiny_x_gait(), h=5e-3)
    ends = simulate_mujoco(robot, tiny_x_gait(), h=5e-3, samples="ends")
    assert list(ends.columns) == list(full.columns)
    assert_allclose(ends.to_numpy(), full.iloc[[0, -1]].to_numpy(), rtol=0, atol=0)
    with pytest.raises(ValueError, match="samples must be one of"):
        simulate_mujoco(robot, tiny_x_gait(), h=5e-3, samples="some")


def test_a_run_stops_mujoco_s_clock_and_gives_back_its_callbacks(monkeypatch):
    """During a run MuJoCo's profiling timers read a stopped clock; afterwards its own clock and no callbacks.

    The clock never reaches the dynamics: the native run (clock stopped) equals the Python-callback run
    (clock running) to the bit in test_native_callback_gives_the_python_callback_s_run_to_the_bit.
    """
    import mujoco

    from paperrepro.dynamics import mujoco_engine

    robot = Robot.two_link(d1=1.0, d2=1.0)
    seen = {}
    march = mujoco_engine._march

    def spy(eng, *args):
        out = march(eng, *args)
        seen["step_s"] = eng.data.timer[mujoco.mjtTimer.mjTIMER_STEP].duration
        seen["steps"] = eng.data.timer[mujoco.mjtTimer.mjTIMER_STEP].number
        return out

    monkeypatch.setattr(mujoco_engine, "_march", spy)
    simulate_mujoco(robot, tiny_x_gait(), h=5e-3)
    assert seen["steps"] > 0 and seen["step_s"] == 0.0  # steps were timed, by a clock standing still
    assert mujoco.get_mjcb_time() is None and mujoco.get_mjcb_control() is None
    m = mujoco.MjModel.from_xml_string(build_mjcf(robot))
    d = mujoco.MjData(m)
    mujoco.mj_step(m, d, nstep=200)
    assert d.timer[mujoco.mjtTimer.mjTIMER_STEP].duration > 0.0  # MuJoCo's own clock runs again


def test_the_model_skips_only_stages_it_has_nothing_for():
    """Contacts, constraints, springs and dampers are off; the model has no joint limit, damping or stiffness."""
    import mujoco

    m = mujoco.MjModel.from_xml_string(build_mjcf(Robot.two_link(d1=-1.0, d2=1.0)))
    off = mujoco.mjtDisableBit
    for flag in (off.mjDSBL_CONTACT, off.mjDSBL_CONSTRAINT, off.mjDSBL_SPRING, off.mjDSBL_DAMPER):
        assert m.opt.disableflags & flag, flag
    assert not m.jnt_limited.any() and m.neq == 0
    assert_allclose(m.dof_damping, 0.0)
    assert_allclose(m.jnt_stiffness, 0.0)
    assert_allclose(m.dof_frictionloss, 0.0)
