"""The robot in an independent physics engine (MuJoCo), in place of the paper's Webots (Figs. 7 and 11).

Nothing here uses the symbolic derivation: MuJoCo builds its own equations of motion from the bodies,
joints, masses and inertias of an MJCF model, and the engine only adds the two things MuJoCo has no
element for -- the anisotropic viscous pad forces (Sec. 2.3) and the prescribed shape (Sec. 3.1) --
through MuJoCo's documented control callback.  One concern per module:

* :mod:`.model` -- the MJCF model (bodies, joints, pads), :class:`EngineSettings`, :class:`EngineError`;
* :mod:`.forces` -- the pad forces ``-(mu e e^T + nu n n^T) v`` at each pad (Eqs. 3-5);
* :mod:`.shape` -- the shape input (Eqs. 1, 17) and the computed hinge torque;
* :mod:`.robot` -- :class:`MujocoRobot`: the model with both attached (the control callback), states in
  the paper's coordinates (Eqs. 1-2);
* :mod:`.run` -- :func:`simulate_mujoco`: stepping, sampling, the table of a run;
* :mod:`.frames` -- the rendering model and the offscreen GL renderer, run as its own process
  (``python -m paperrepro.dynamics.mujoco_engine.frames``).

Outputs use the paper's coordinates (Eqs. 1-2): ``(x, y)`` the centre of mass of the whole system
(MuJoCo's subtree centre of mass), ``theta`` the mean absolute link angle, ``phi_j = beta_j / n_L``.

Integration: MuJoCo's own RK4 (``integrator="RK4"``, step ``h``); the callback runs at every Runge-Kutta
stage, so the pad forces and the torque are 4th order in ``h``.  The logistic reading of Eq. (17) jumps
at its breakpoints (:mod:`.run`); the jump does no work in either engine, so with this reading
``work - dissipated - kinetic`` is the same small non-zero number in both; a continuous reading
(``quintic``) balances to the integration error.

Roller racer (``mu = 0, nu = 1e4``, Sec. 4.6).  Explicit RK4 diverges at every step tried down to
``h = 2e-4`` s (the lateral pad damping over the link's effective mass at its end, ``nu / (M/13)``,
needs ``h`` of order 2e-5 s).  ``formulation="implicit"`` moves the pad damping into MuJoCo: each pad
component is a general actuator on a site transmission with velocity bias ``-nu v_perp`` (and ``-mu
v_par``), which MuJoCo's ``implicitfast`` integrator treats implicitly; the computed torque then targets
the implicit velocity update ``(M + h D)^-1``.  It is stable at ``h = 1e-3`` s but first order: the
x-gait's ``x(10 s)`` is 0.12, 0.062 and 0.025 m off our stiff integration at ``h`` = 1e-3, 5e-4 and
2e-4 s, and the roller's ill-conditioned motion multiplies that to metres by ``t = 30`` s.

The names below are loaded on first use (PEP 562), so a job that needs only the MJCF, or the renderer's
own process, does not import pandas.
"""

from __future__ import annotations

import importlib

__all__ = [
    "EngineError",
    "EngineSettings",
    "link_parameters",
    "build_mjcf",
    "MujocoRobot",
    "simulate_mujoco",
    "FORMULATIONS",
]

_HOME = {
    "EngineError": "model",
    "EngineSettings": "model",
    "link_parameters": "model",
    "build_mjcf": "model",
    "FORMULATIONS": "model",
    "MujocoRobot": "robot",
    "simulate_mujoco": "run",
}


def __getattr__(name: str):
    if name not in _HOME:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_HOME[name]}", __name__), name)


def __dir__():
    return sorted(set(globals()) | set(__all__))
