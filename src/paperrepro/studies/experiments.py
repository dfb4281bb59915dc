"""The paper's simulations, each built from the validated configuration and run.

The table of experiments (names, config keys, links, kind) is
:data:`paperrepro.catalogue.experiments.EXPERIMENTS`; their robots, inputs and
integrators come from :mod:`paperrepro.setup`.  This module puts the two together
(:func:`build_experiment`) and integrates one experiment (:func:`run_experiment`, or
:func:`run_mujoco_experiment` for the MuJoCo runs of Figs. 7 and 11).
"""

from __future__ import annotations

import logging

import pandas as pd

from paperrepro.catalogue.experiments import EXPERIMENTS, experiment_params, n_links
from paperrepro.dynamics import gaits
from paperrepro.dynamics.mujoco_engine import EngineSettings, simulate_mujoco
from paperrepro.dynamics.roller import exact_roller, simulate_exact
from paperrepro.dynamics.simulation import STIFF, Integrator, first_cycle, simulate_specialised
from paperrepro.model.numeric import load_numeric
from paperrepro.model.robot import Robot
from paperrepro.setup import (
    fig3_from,
    integrator_from,
    three_link_robot,
    three_link_y_gait,
    x_gait_from,
    x_gait_robot,
    y_gait_from,
    y_gait_robot,
)

# sympy (the derivation, the exact roller racer) and scipy.integrate (the exact
# roller racer) are imported in the functions that use them: the MuJoCo runs need neither (~0.9 s CPU
# of imports per simulate_mujoco job).

__all__ = [
    "EXPERIMENTS",
    "experiment_params",
    "n_links",
    "build_experiment",
    "run_experiment",
    "run_mujoco_experiment",
    "first_cycle",
]


def _viscous(name: str, p: dict) -> tuple[Robot, gaits.Gait]:
    """Robot and input of the experiments of kind ``viscous`` (the run's mu and nu)."""
    if name in ("fig3_forward", "fig3_reverse"):
        gait = fig3_from(p)
        return x_gait_robot(p), gaits.reverse(gait) if name == "fig3_reverse" else gait
    if name == "turning_stroke":  # the y-gait's input on the x-gait's pads (Sec. 1.2's orientation claim)
        return x_gait_robot(p), y_gait_from(p)
    if name.startswith("y_gait"):
        robot, gait = y_gait_robot(p), y_gait_from(p)
    else:
        robot, gait = x_gait_robot(p), x_gait_from(p)
    return robot, gaits.repeat(gait, p["cycles"]) if name.endswith("_cycles") else gait


def build_experiment(name: str, p: dict) -> tuple[Robot, gaits.Gait | list, Integrator | EngineSettings | None]:
    """Robot, input and integrator of experiment ``name``.

    Parameters
    ----------
    name : str
        One of :data:`EXPERIMENTS`.
    p : dict
        Values from :func:`experiment_params`.

    Returns
    -------
    tuple
        ``(robot, gait, integrator)``; the gait is a list (one per joint) for three links, the
        integrator ``None`` for the exact roller racer (it has its own, see
        :func:`paperrepro.dynamics.roller.simulate_exact`) and the MuJoCo settings (RK4, step
        ``mujoco_step``) for kind ``mujoco``, whose gait is ``cycles`` repeats of Eq. 27 or 30.

    Raises
    ------
    ValueError
        For the theta-gait's experiments, whose input a search finds (:mod:`paperrepro.studies.turning`).
    """
    kind = EXPERIMENTS[name].kind if name in EXPERIMENTS else None
    if kind == "theta" or name == "mujoco_theta_gait":
        raise ValueError(
            f"experiment {name!r}: its input is found by a search, not built from its keys; "
            "see paperrepro.studies.turning (theta_gait_experiment, run_mujoco_theta_gait)"
        )
    if kind == "viscous":
        return *_viscous(name, p), integrator_from(p)
    if kind == "three_link":
        return three_link_robot(p), three_link_y_gait(p), integrator_from(p)
    if kind == "mujoco":
        robot, gait = _viscous(name.removeprefix("mujoco_") + "_cycles", p)
        return robot, gait, EngineSettings(h=p["mujoco_step"])
    gait = y_gait_from(p) if name.endswith("y_gait") else x_gait_from(p)
    make_robot = y_gait_robot if name.endswith("y_gait") else x_gait_robot
    if kind == "roller_exact":
        return make_robot(p, mu=0.0, nu=0.0), gait, None
    if kind == "roller":
        return make_robot(p, mu=p["roller_mu"], nu=p["roller_nu"]), gait, STIFF
    raise KeyError(f"unknown experiment {name!r}; known: {', '.join(EXPERIMENTS)}")


def run_experiment(name: str, p: dict, derivation_path: str) -> pd.DataFrame:
    """Simulate experiment ``name`` with the model compiled from a cached derivation.

    Returns
    -------
    pandas.DataFrame
        The simulation table of :func:`paperrepro.dynamics.simulation.simulate` (``t, x, y, theta,
        phi, ...`` every ``dt`` s).
    """
    if EXPERIMENTS.get(name) is not None and EXPERIMENTS[name].kind == "theta":
        # the planner and its kernels (~40 ms CPU in each of the 13 jobs importing this): only the theta-gait
        from paperrepro.studies.turning import theta_gait_experiment

        return theta_gait_experiment(p, derivation_path)
    robot, gait, integrator = build_experiment(name, p)
    der = load_numeric(derivation_path)
    if der.n_links != n_links(name):
        raise ValueError(f"{name} needs the {n_links(name)}-link derivation, got {derivation_path}")
    if EXPERIMENTS[name].kind == "roller_exact":
        logging.info("simulating %s (exact nonholonomic roller racer) for %.1f s", name, gait.duration)
        return simulate_exact(exact_roller(der), gait, robot, name=name, dt=p["dt"])
    duration = gait[0].duration if isinstance(gait, list) else gait.duration
    logging.info("simulating %s for %.1f s with %s (rtol %g)", name, duration, integrator.method, integrator.rtol)
    df = simulate_specialised(der, gait, robot, name=name, dt=p["dt"], integrator=integrator)
    last = df.iloc[-1]
    logging.info("%s: final x = %.6f, y = %.6f, theta = %.6f", name, last.x, last.y, last.theta)
    return df


def run_mujoco_experiment(name: str, p: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """One MuJoCo run of ``cycles`` repeats of the gait: ``(one cycle, all cycles)``.

    Returns
    -------
    tuple of pandas.DataFrame
        Tables of :func:`paperrepro.dynamics.mujoco_engine.simulate_mujoco` (``t, x, y, theta, phi, ...``,
        link poses) every ``dt`` s: the first cycle (``mujoco_<gait>.csv``) and the whole run
        (``mujoco_<gait>_cycles.csv``).
    """
    if EXPERIMENTS.get(name) is None or EXPERIMENTS[name].kind != "mujoco":
        raise KeyError(
            f"{name!r} is not a MuJoCo experiment; known: {', '.join(k for k, e in EXPERIMENTS.items() if e.kind == 'mujoco')}"
        )
    robot, gait, settings = build_experiment(name, p)
    logging.info("MuJoCo %s: %d cycles, %.1f s, RK4 h = %g s", name, p["cycles"], gait.duration, settings.h)
    df = simulate_mujoco(robot, gait, dt=p["dt"], name=name, settings=settings)
    last = df.iloc[-1]
    logging.info(
        "%s: %.2f s CPU; final x = %.6f, y = %.6f, theta = %.6f", name, df.attrs["cpu_s"], last.x, last.y, last.theta
    )
    return first_cycle(df, gait.duration / p["cycles"]), df
