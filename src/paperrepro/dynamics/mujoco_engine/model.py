"""The robot as an MJCF model: bodies, joints, masses, inertias and pad sites (Sec. 2, Eq. 21).

* Link 1 carries the planar base joints (slide x, slide y, hinge z at its centre); link ``i + 1`` is a
  child of link ``i`` joined by a hinge at the front end of link ``i`` = back end of link ``i + 1``
  (the derivation's convention: ``p_i + L_i e_i = p_{i+1} - L_{i+1} e_{i+1}``).  Generalised
  coordinates ``(x_1, y_1, alpha_1, beta_1 .. beta_{n-1})`` with ``beta_j = alpha_{j+1} - alpha_j``.
* Mass ``M_i`` and inertia ``J_i`` (about the link centre, z axis) are set explicitly; gravity off;
  contacts, constraints, joint springs and dampers off (:data:`_FLAGS`).  One site per pad at ``d_i``
  along the link (signed, Eq. 3); the site frame's x axis is the link's ``e_i``, its y axis ``n_i``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["FORMULATIONS", "EngineError", "EngineSettings", "link_parameters", "build_mjcf"]

FORMULATIONS = ("rk4", "implicit")


class EngineError(RuntimeError):
    """The MuJoCo run failed (non-finite state); the message names the run and the time reached."""


@dataclass(frozen=True)
class EngineSettings:
    """Integration and tracking settings of a MuJoCo run.

    Parameters
    ----------
    h : float
        Integrator step (s).
    kp, kd : float
        Proportional (1/s^2) and derivative (1/s) gains of the computed-torque shape tracking.
    formulation : str
        ``"rk4"``: pad forces applied every RK4 stage (default); ``"implicit"``: pad damping as MuJoCo
        actuators integrated by ``implicitfast`` (for the stiff roller racer).
    """

    h: float = 1e-3
    kp: float = 400.0
    kd: float = 40.0
    formulation: str = "rk4"

    def __post_init__(self):
        if not self.h > 0:
            raise ValueError(f"step h must be > 0 s, got {self.h}")
        if self.formulation not in FORMULATIONS:
            raise ValueError(f"formulation must be one of {FORMULATIONS}, got {self.formulation!r}")


def link_parameters(robot) -> dict:
    """Per-link arrays ``M, J, L, mu, nu, d`` of a robot (the project's ``Robot`` or any object with them).

    Accepts the paper's field names (``M, J, L, mu, nu, d``) or the config's (``mass, inertia,
    half_length, mu, nu, pad``).
    """
    names = {"M": "mass", "J": "inertia", "L": "half_length", "mu": "mu", "nu": "nu", "d": "pad"}
    out = {}
    for key, alt in names.items():
        val = getattr(robot, key, None)
        val = getattr(robot, alt) if val is None else val
        out[key] = np.ascontiguousarray(np.atleast_1d(np.asarray(val, dtype=float)), dtype=np.float64)
    n = out["M"].size
    if n < 2 or any(v.size != n for v in out.values()):
        raise ValueError(f"robot needs >= 2 links and one value per link for M, J, L, mu, nu, d, got {out}")
    return out


def _link_xml(i: int, p: dict, inner: str) -> str:
    """MJCF of body ``link{i}`` (0-based) and, nested inside, the links after it."""
    M, J, L, d = (float(p[k][i]) for k in ("M", "J", "L", "d"))
    if i == 0:
        joints = (
            '<joint name="x" type="slide" axis="1 0 0"/><joint name="y" type="slide" axis="0 1 0"/>'
            '<joint name="alpha1" type="hinge" axis="0 0 1"/>'
        )
        pos = "0 0 0"
    else:
        joints = f'<joint name="beta{i}" type="hinge" axis="0 0 1" pos="{-L!r} 0 0"/>'
        pos = f"{float(p['L'][i - 1]) + L!r} 0 0"
    width = 0.04 * float(np.max(p["L"]))
    # x, y inertias only need to be valid (a + b >= c): the links rotate about z only
    return (
        f'<body name="link{i + 1}" pos="{pos}">{joints}'
        f'<inertial pos="0 0 0" mass="{M!r}" diaginertia="{J!r} {J!r} {J!r}"/>'
        f'<geom type="capsule" fromto="{-L!r} 0 0 {L!r} 0 0" size="{width!r}" rgba="0.2 0.4 0.8 1"/>'
        f'<site name="pad{i + 1}" pos="{d!r} 0 0" type="box" size="{2 * width!r} {2 * width!r} {width!r}" '
        f'rgba="0.85 0.3 0.1 1"/>{inner}</body>'
    )


_FLAGS = '<flag contact="disable" constraint="disable" spring="disable" damper="disable"/>'
"""MuJoCo stages the model has nothing for: contacts, constraints (no limits, equalities or friction loss),
joint springs and dampers.  Skipping them changes no number (the states are the same to the bit) and saves
18 % of a step (the pad damping is the control callback's, or actuators')."""


def build_mjcf(robot, h: float = 1e-3, formulation: str = "rk4") -> str:
    """MJCF text of the n_L-link robot (see the module notes).

    Two integrator actuators that apply no force (``work``, ``dissipated``) carry the energy integrals
    as activation states, so MuJoCo's integrator integrates them with the motion.

    Parameters
    ----------
    robot : Robot
        Link parameters (:func:`link_parameters`).
    h : float
        Integrator step (s).
    formulation : str
        One of :data:`FORMULATIONS`; ``"implicit"`` adds the pad-damping actuators: per pad a general
        actuator on the site along ``e_i`` with velocity bias ``-mu v_par`` and one along ``n_i`` with
        ``-nu v_perp`` (Eqs. 3-4), which ``implicitfast`` treats implicitly.
    """
    p = link_parameters(robot)
    n = p["M"].size
    implicit = formulation == "implicit"
    inner = ""
    for i in reversed(range(n)):
        inner = _link_xml(i, p, inner)
    acts = [
        '<general name="work" joint="beta1" dyntype="integrator" gainprm="0" biastype="none"/>',
        '<general name="dissipated" joint="beta1" dyntype="integrator" gainprm="0" biastype="none"/>',
    ]
    if implicit:
        for i in range(n):
            for axis, coef in (("1 0 0 0 0 0", p["mu"][i]), ("0 1 0 0 0 0", p["nu"][i])):
                acts.append(
                    f'<general site="pad{i + 1}" gear="{axis}" gaintype="fixed" gainprm="0" '
                    f'biastype="affine" biasprm="0 0 {-float(coef)!r}"/>'
                )
    integrator = "implicitfast" if implicit else "RK4"
    span = float(np.sum(p["L"]))
    return (
        '<mujoco model="upm_robot"><compiler angle="radian" inertiafromgeom="false" autolimits="true"/>'
        f'<option timestep="{h!r}" integrator="{integrator}" gravity="0 0 0">{_FLAGS}</option>'
        '<visual><global offwidth="640" offheight="480"/></visual>'
        '<worldbody><light pos="0 0 20" dir="0 0 -1" directional="true"/>'
        f'<camera name="top" pos="0 0 {4 * span!r}" xyaxes="1 0 0 0 1 0"/>{inner}</worldbody>'
        f"<actuator>{''.join(acts)}</actuator></mujoco>"
    )
