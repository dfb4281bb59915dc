"""A compiled MuJoCo model of the robot with the pad forces and the shape input attached.

MuJoCo builds its own equations of motion from the MJCF (:mod:`.model`); this class adds what MuJoCo
has no element for in the RK4 formulation -- the pad forces (:mod:`.forces`) and the computed hinge
torque (:mod:`.shape`) -- in MuJoCo's control callback (``mujoco.set_mjcb_control`` with a Python
callable: :meth:`MujocoRobot.callback`), which MuJoCo calls inside ``mj_forward`` at every Runge-Kutta
stage, so both are re-evaluated where the integrator needs them (4th order).  The input work
``int tau . beta_dot dt`` and the dissipated energy ``int 2P dt`` (Eq. 5) are written as the rates of
two activation states (``ctrl``), which the same RK4 integrates.  It also maps states between MuJoCo's
coordinates and the paper's (Eqs. 1-2).
"""

from __future__ import annotations

import math

import numpy as np

from . import forces, shape
from .model import EngineSettings, build_mjcf, link_parameters

__all__ = ["MujocoRobot"]


class MujocoRobot:
    """A compiled MuJoCo model of the robot with the pad forces and the shape input attached.

    Parameters
    ----------
    robot : Robot
        Link parameters (:func:`link_parameters`).
    inputs : Gait or list of Gait, optional
        Shape inputs ``phi_j(t)`` (one per joint; :class:`paperrepro.gaits.Gait` or any object with
        ``at(t) -> (phi, dphi, ddphi)``).  Without inputs the hinges are free (no torque).
    settings : EngineSettings, optional
        Default :class:`EngineSettings` ().
    """

    def __init__(self, robot, inputs=None, settings: EngineSettings | None = None):
        import mujoco

        settings = settings or EngineSettings()

        forces.compile_kernels()
        shape.compile_kernels()

        self.mujoco = mujoco
        self.params = link_parameters(robot)
        self.n = self.params["M"].size
        self.settings = settings
        self.model = m = mujoco.MjModel.from_xml_string(build_mjcf(robot, settings.h, settings.formulation))
        self.data = d = mujoco.MjData(m)
        if inputs is not None and not isinstance(inputs, (list, tuple)):
            inputs = [inputs]
        if inputs is not None and len(inputs) != self.n - 1:
            raise ValueError(f"{self.n} links need {self.n - 1} shape inputs, got {len(inputs)}")
        self.inputs = inputs
        self._piece = [None] * 4  # (lo, hi, offsets, table) of the active piece, for :meth:`callback`
        self.set_active(inputs)
        self.bodies = np.array([m.body(f"link{i + 1}").id for i in range(self.n)])
        self.sites = np.array([m.site(f"pad{i + 1}").id for i in range(self.n)])
        self.roots = m.body_rootid[self.bodies].copy()
        self.hinge_q = np.array([m.jnt_qposadr[m.joint(f"beta{j}").id] for j in range(1, self.n)])
        self.hinge_v = np.array([m.jnt_dofadr[m.joint(f"beta{j}").id] for j in range(1, self.n)])
        self._unit = np.zeros((self.n - 1, m.nv))
        self._unit[np.arange(self.n - 1), self.hinge_v] = 1.0
        self._minv = np.zeros_like(self._unit)
        self._desired_buf = np.zeros((3, self.n - 1))
        self._pads = np.zeros((self.n, 4))
        # theta = alpha_1 + sum_j beta_j (n - j) / n  (Eq. 1 with alpha_{i+1} = alpha_i + beta_j)
        self.theta_weights = (self.n - np.arange(1, self.n)) / self.n
        self.torque = np.zeros(self.n - 1)
        # views into MjData's buffers (valid for its lifetime; attribute access costs ~1 us each)
        self._views = (d.site_xpos, d.site_xmat, d.cvel, d.subtree_com, d.xipos)
        self._qpos, self._qvel, self._qfrc, self._qacc, self._ctrl = (
            d.qpos,
            d.qvel,
            d.qfrc_applied,
            d.qacc_smooth,
            d.ctrl,
        )
        self._xfrc = d.xfrc_applied
        first = int(self.hinge_v[0])
        if not np.array_equal(self.hinge_v, np.arange(first, first + self.n - 1)):
            raise RuntimeError("hinge dofs are expected to be contiguous in MuJoCo's dof order")
        self._hinges = slice(first, first + self.n - 1)
        self._hinge_dofs = [int(j) for j in self.hinge_v]
        self._gain = self._minv[:, self._hinges]  # a view: mj_solveM refreshes it in place
        self._mu, self._nu = self.params["mu"], self.params["nu"]
        self._rk4 = settings.formulation == "rk4"

    # -- pad forces -------------------------------------------------------------------------------
    def pad_forces(self):
        """Viscous pad forces ``-mu v_par e - nu v_perp n`` at the current state (no side effects).

        Needs MuJoCo's position and velocity stages (after ``mj_forward``).

        Returns
        -------
        force : ndarray, shape (n, 2)
            World-frame force on each pad (N).
        vel : ndarray, shape (n, 2)
            ``(v_par, v_perp)`` of each pad (m/s, Eqs. 3-4).
        power : float
            Dissipated power ``2P`` (W, Eq. 5).
        """
        scratch = np.zeros_like(self.data.xfrc_applied)
        out = np.zeros((self.n, 4))
        power = forces.pad_kernel(
            *self._views, self.sites, self.bodies, self.roots, self.params["mu"], self.params["nu"], scratch, out
        )
        return out[:, :2].copy(), out[:, 2:].copy(), float(power)

    # -- shape input ------------------------------------------------------------------------------
    def set_active(self, pieces, window=(-math.inf, math.inf)) -> None:
        """Inputs to follow from now on (one piece of each, see ``_Segments``) and the time window they hold in."""
        self.active, self.window = pieces, window
        self._table = None if pieces is None else shape.step_table(pieces)
        # read by the closure of :meth:`callback` at every stage; without a table it hands over to control()
        self._piece[:] = [None] * 4 if self._table is None else [*window, *self._table]

    @property
    def inputs_state(self) -> tuple:
        """``(active, window, table)``: the inputs followed now (:meth:`set_active`), as a recorder keeps them."""
        return self.active, self.window, self._table

    def follow_recorded(self, state: tuple) -> None:
        """Make :meth:`desired` follow recorded inputs ``state`` (an :attr:`inputs_state`).

        The step table is the recorded one, not rebuilt; the control callback's copy is left as it is
        (this is for reading the inputs back after a run, not for stepping).
        """
        self.active, self.window, self._table = state

    def desired(self, t):
        """``(beta, beta_dot, beta_ddot)`` demanded at ``t``: ``n_L`` times each input (Eq. 1), shape (3, k)."""
        buf = self._desired_buf
        t = min(max(t, self.window[0]), self.window[1])
        if self._table is not None:
            shape.inputs_kernel(t, *self._table, float(self.n), buf)
            return buf
        for j, g in enumerate(self.active):
            p, dp, ddp = g.at(t)
            buf[0, j], buf[1, j], buf[2, j] = self.n * p, self.n * dp, self.n * ddp
        return buf

    def _implicit_response(self):
        """``(a_0, G)`` of MuJoCo's ``implicitfast`` update ``(M - h dF/dqvel)^-1 F``.

        The pads' damping is ``dF/dqvel = -sum_k c_k m_k m_k^T`` with actuator moments ``m_k``.
        """
        mj, m, d = self.mujoco, self.model, self.data
        mass = np.zeros((m.nv, m.nv))
        mj.mj_fullM(m, d, mass)
        mom = np.zeros((m.nu, m.nv))
        mj.mju_sparse2dense(mom, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
        mass += m.opt.timestep * (mom[2:].T * -m.actuator_biasprm[2:, 2]) @ mom[2:]
        inv = np.linalg.inv(mass)
        return inv @ d.qfrc_smooth, inv[np.ix_(self.hinge_v, self.hinge_v)]

    def callback(self):
        """The control callback to install with ``mujoco.set_mjcb_control``: :meth:`control`, or its fast form.

        For the RK4 formulation with project gaits (a step table) a closure doing what :meth:`control`
        does, the same calls in the same order (the same numbers to the bit), with every array and
        function bound to a local: it runs at every RK4 stage (~0.4 million times per x-gait), where
        the ~20 attribute look-ups of the method cost ~1 us of the ~6 us a stage spends in Python.
        """
        if not self._rk4 or self._table is None:
            return self.control
        mj, s = self.mujoco, self.settings
        pad, track = forces.pad_kernel, shape.track_kernel
        fwd_acceleration, solve_m = mj.mj_fwdAcceleration, mj.mj_solveM
        site_xpos, site_xmat, cvel, subtree_com, xipos = self._views
        sites, bodies, roots, mu, nu, xfrc, pads = (
            self.sites,
            self.bodies,
            self.roots,
            self._mu,
            self._nu,
            self._xfrc,
            self._pads,
        )
        qpos, qvel, qfrc, qacc, ctrl = self._qpos, self._qvel, self._qfrc, self._qacc, self._ctrl
        minv, unit, gain, buf, torque = self._minv, self._unit, self._gain, self._desired_buf, self.torque
        hinge_q, hinge_v, dofs, piece = self.hinge_q, self.hinge_v, self._hinge_dofs, self._piece
        scale, kp, kd, method = float(self.n), s.kp, s.kd, self.control

        def control(m, d):
            lo, hi, offsets, table = piece
            if table is None:  # inputs without a step table (or none) since: the general method
                return method(m, d)
            for j in dofs:
                qfrc[j] = 0.0
            power = pad(site_xpos, site_xmat, cvel, subtree_com, xipos, sites, bodies, roots, mu, nu, xfrc, pads)
            fwd_acceleration(m, d)
            solve_m(m, d, minv, unit)
            ctrl[0] = track(
                d.time,
                lo,
                hi,
                offsets,
                table,
                scale,
                buf,
                qacc,
                gain,
                qpos,
                qvel,
                hinge_q,
                hinge_v,
                kp,
                kd,
                qfrc,
                torque,
            )
            ctrl[1] = power

        return control

    def control(self, m, d):
        """MuJoCo control callback (every RK4 stage): pad forces, computed hinge torque, energy rates.

        Hinge accelerations respond linearly to hinge torques: with zero torque MuJoCo's smooth
        acceleration gives ``a_0``; the hinge block of ``M^-1`` (``mj_solveM``) gives the response.
        The common case (RK4, project gaits) makes two compiled calls and two MuJoCo calls: this runs
        ~0.4 million times per x-gait, and each Python-level call costs ~0.5-1 us.
        """
        mj = self.mujoco
        qfrc = self._qfrc
        for j in self._hinge_dofs:  # ~0.1 us per hinge; a slice assignment into MuJoCo's buffer costs ~1 us
            qfrc[j] = 0.0
        if self._rk4:
            power = forces.pad_kernel(
                *self._views, self.sites, self.bodies, self.roots, self._mu, self._nu, self._xfrc, self._pads
            )
        else:
            power = float(np.sum(-m.actuator_biasprm[2:, 2] * d.actuator_velocity[2:] ** 2))
        work = 0.0
        if self.active is not None:
            if self._rk4:
                mj.mj_fwdAcceleration(m, d)
                mj.mj_solveM(m, d, self._minv, self._unit)
                a0, gain = self._qacc, self._gain
            else:
                mj.mj_fwdActuation(m, d)
                mj.mj_fwdAcceleration(m, d)
                a0, gain = self._implicit_response()
            s = self.settings
            if self._table is not None:
                work = shape.track_kernel(
                    d.time,
                    *self.window,
                    *self._table,
                    float(self.n),
                    self._desired_buf,
                    a0,
                    gain,
                    self._qpos,
                    self._qvel,
                    self.hinge_q,
                    self.hinge_v,
                    s.kp,
                    s.kd,
                    qfrc,
                    self.torque,
                )
            else:
                work = shape.torque_kernel(
                    a0,
                    gain,
                    self._qpos,
                    self._qvel,
                    self.hinge_q,
                    self.hinge_v,
                    self.desired(d.time),
                    s.kp,
                    s.kd,
                    qfrc,
                    self.torque,
                )
        ctrl = self._ctrl
        ctrl[0] = work
        ctrl[1] = power

    # -- state in the paper's coordinates ---------------------------------------------------------
    def set_state(self, x, y, theta, phi, dx=0.0, dy=0.0, dtheta=0.0, dphi=None) -> None:
        """Place the robot at ``(x, y, theta, phi)`` (Eqs. 1-2) with velocities ``(dx, dy, dtheta, dphi)``.

        Zero energy integrals.  Velocities are mapped to MuJoCo's through its centre-of-mass Jacobian.
        """
        mj, m, d = self.mujoco, self.model, self.data
        phi = np.atleast_1d(np.asarray(phi, dtype=float))
        dphi = np.zeros_like(phi) if dphi is None else np.atleast_1d(np.asarray(dphi, dtype=float))
        mj.mj_resetData(m, d)
        d.qpos[self.hinge_q] = self.n * phi
        d.qpos[2] = theta - self.theta_weights @ d.qpos[self.hinge_q]
        mj.mj_fwdPosition(m, d)
        d.qpos[0:2] = np.array([x, y]) - d.subtree_com[self.bodies[0], :2]
        mj.mj_fwdPosition(m, d)
        d.qvel[:] = np.linalg.solve(self._velocity_map(), np.concatenate([[dx, dy, dtheta], dphi]))
        d.act[:] = 0.0
        mj.mj_forward(m, d)

    def jump_shape(self, phi, dphi) -> None:
        """Set the shape to ``phi, dphi`` keeping ``x, y, theta``, their rates, the time and the energy integrals.

        The logistic reading of Eq. (17) jumps by ``~3.7e-6 (B - A)`` at ``a`` and ``b``; like the
        derivation's integration (which restarts at breakpoints with the fiber state continuous), the
        jump moves no centre of mass and no mean angle.
        """
        mj, d = self.mujoco, self.data
        mj.mj_fwdPosition(self.model, d)
        st = self.state()
        act, now = d.act.copy(), d.time
        self.set_state(st["x"], st["y"], st["theta"], phi, st["dx"], st["dy"], st["dtheta"], dphi)
        d.act[:] = act
        d.time = now

    def _velocity_map(self) -> np.ndarray:
        """Matrix taking MuJoCo's ``qvel`` to ``(x_dot, y_dot, theta_dot, phi_dot_j)`` at the current pose."""
        m, d = self.model, self.data
        jac = np.zeros((3, m.nv))
        self.mujoco.mj_jacSubtreeCom(m, d, jac, self.bodies[0])
        rows = np.zeros((m.nv, m.nv))
        rows[0:2] = jac[0:2]
        rows[2, 2] = 1.0
        rows[2, self.hinge_v] = self.theta_weights
        rows[3 + np.arange(self.n - 1), self.hinge_v] = 1.0 / self.n
        return rows

    def state(self) -> dict:
        """Current ``x, y, theta, phi, phi2..`` and their rates, after ``mj_fwdPosition`` (paper's coordinates)."""
        d = self.data
        beta = d.qpos[self.hinge_q]
        rates = self._velocity_map() @ d.qvel
        out = {
            "x": d.subtree_com[self.bodies[0], 0],
            "y": d.subtree_com[self.bodies[0], 1],
            "theta": d.qpos[2] + self.theta_weights @ beta,
        }
        names = ["phi"] + [f"phi{j}" for j in range(2, self.n)]
        for j, key in enumerate(names):
            out[key] = beta[j] / self.n
        out.update(dx=rates[0], dy=rates[1], dtheta=rates[2])
        for j, key in enumerate(names):
            out["d" + key] = rates[3 + j]
        return out

    def kinetic(self) -> float:
        """Kinetic energy ``T = qvel . M qvel / 2`` (J) from MuJoCo's mass matrix."""
        out = np.zeros(self.model.nv)
        self.mujoco.mj_mulM(self.model, self.data, out, self.data.qvel)
        return 0.5 * float(out @ self.data.qvel)

    def link_poses(self) -> np.ndarray:
        """``(n, 3)``: each link's centre ``x, y`` (m) and absolute angle ``alpha_i`` (rad)."""
        d = self.data
        alpha = d.qpos[2] + np.concatenate([[0.0], np.cumsum(d.qpos[self.hinge_q])])
        return np.column_stack([d.xpos[self.bodies, :2], alpha])

    def warnings(self) -> int:
        """Number of MuJoCo's bad-state warnings (non-finite qpos/qvel/qacc/ctrl) raised so far."""
        mj = self.mujoco
        return sum(
            int(self.data.warning[w].number)
            for w in (
                mj.mjtWarning.mjWARN_BADQPOS,
                mj.mjtWarning.mjWARN_BADQVEL,
                mj.mjtWarning.mjWARN_BADQACC,
                mj.mjtWarning.mjWARN_BADCTRL,
            )
        )
