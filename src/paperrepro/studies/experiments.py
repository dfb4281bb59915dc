"""The paper's simulations, each defined from the validated configuration.

=================  ===========================================  ==================
experiment         input                                         robot
=================  ===========================================  ==================
``fig3_forward``   Fig. 3, ``phi = f_{0.5,5.5,0,0.2,5}(t)``       pads d1 = d2 = d
``fig3_reverse``   Definition 4 reverse of the above              pads d1 = d2 = d
``y_gait``         Eq. 27, ``F_{0,5,0,1,5,15}`` on [0, 30] s      pads d1 = -d, d2 = d
``x_gait``         Eq. 30 on [0, 120] s                           pads d1 = d2 = d
``roller_y_gait``  Eq. 27                                         mu = 0, nu = 1e4
``roller_x_gait``  Eq. 30                                         mu = 0, nu = 1e4
``roller_exact_*`` Eqs. 27 / 30                                   no-slip wheels at the pads
``y_gait_cycles``  ``cycles`` repeats of Eq. 27 (Fig. 7 trace)    as ``y_gait``
``x_gait_cycles``  ``cycles`` repeats of Eq. 30 (Fig. 11 trace)   as ``x_gait``
``three_link_*``   ``phi1 = phi2`` = Eq. 27 scaled to 2B/3        3 links, pads (-d, 0, d)
=================  ===========================================  ==================

:func:`experiment_params` returns only the configuration keys an experiment
uses, so Snakemake reruns an experiment exactly when one of them changes.
"""

from __future__ import annotations

from paperrepro.dynamics import gaits
from paperrepro.dynamics.simulation import STIFF, Integrator
from paperrepro.model.robot import Robot
from paperrepro.setup import (
    ROBOT_KEYS,
    SAMPLING_KEYS,
    STEP_KEYS,
    fig3_from,
    x_gait_from,
    x_gait_robot,
    y_gait_from,
    y_gait_robot,
)

_KEYS = {
    "fig3_forward": ROBOT_KEYS + ("sigmoid", "slope", "fig3_a", "fig3_b", "fig3_B", "fig3_duration") + SAMPLING_KEYS,
    "y_gait": ROBOT_KEYS + STEP_KEYS + SAMPLING_KEYS,
    "x_gait": ROBOT_KEYS + STEP_KEYS + ("x_period",) + SAMPLING_KEYS,
    "roller_y_gait": ("mass", "inertia", "half_length", "pad", "roller_mu", "roller_nu", "dt") + STEP_KEYS,
    "roller_x_gait": ("mass", "inertia", "half_length", "pad", "roller_mu", "roller_nu", "dt")
    + STEP_KEYS
    + ("x_period",),
}


_KEYS["fig3_reverse"] = _KEYS["fig3_forward"]


_KEYS["roller_exact_y_gait"] = ("mass", "inertia", "half_length", "pad", "dt") + STEP_KEYS


_KEYS["roller_exact_x_gait"] = ("mass", "inertia", "half_length", "pad", "dt") + STEP_KEYS + ("x_period",)


_KEYS["y_gait_cycles"] = _KEYS["y_gait"] + ("cycles",)


_KEYS["x_gait_cycles"] = _KEYS["x_gait"] + ("cycles",)


_KEYS["three_link_y_gait"] = _KEYS["y_gait"]


VISCOUS_EXPERIMENTS = ("fig3_forward", "fig3_reverse", "y_gait", "x_gait")


CYCLE_EXPERIMENTS = ("y_gait_cycles", "x_gait_cycles")


ROLLER_EXPERIMENTS = ("roller_y_gait", "roller_x_gait", "roller_exact_y_gait", "roller_exact_x_gait")


THREE_LINK_EXPERIMENTS = ("three_link_y_gait",)


EXPERIMENTS = VISCOUS_EXPERIMENTS + ROLLER_EXPERIMENTS + CYCLE_EXPERIMENTS + THREE_LINK_EXPERIMENTS


def n_links(name: str) -> int:
    """Number of links of experiment ``name`` (which cached derivation it reads)."""
    return 3 if name in THREE_LINK_EXPERIMENTS else 2


def experiment_params(name: str, cfg: dict) -> dict:
    """The configuration keys experiment ``name`` depends on, with their values."""
    if name not in _KEYS:
        raise KeyError(f"unknown experiment {name!r}; known: {', '.join(EXPERIMENTS)}")
    return {k: cfg[k] for k in _KEYS[name]}


def build_experiment(name: str, p: dict) -> tuple[Robot, gaits.Gait, Integrator]:
    """Robot, input and integrator of experiment ``name``.

    Parameters
    ----------
    name : str
        One of :data:`EXPERIMENTS`.
    p : dict
        Values from :func:`experiment_params`.
    """
    if name in ("fig3_forward", "fig3_reverse"):
        gait = fig3_from(p)
        if name == "fig3_reverse":
            gait = gaits.reverse(gait)
        return x_gait_robot(p), gait, Integrator(rtol=p["rtol"], atol=p["atol"])
    if name == "y_gait":
        return y_gait_robot(p), y_gait_from(p), Integrator(rtol=p["rtol"], atol=p["atol"])
    if name == "x_gait":
        return x_gait_robot(p), x_gait_from(p), Integrator(rtol=p["rtol"], atol=p["atol"])
    if name == "y_gait_cycles":
        return y_gait_robot(p), gaits.repeat(y_gait_from(p), p["cycles"]), Integrator(rtol=p["rtol"], atol=p["atol"])
    if name == "x_gait_cycles":
        return x_gait_robot(p), gaits.repeat(x_gait_from(p), p["cycles"]), Integrator(rtol=p["rtol"], atol=p["atol"])
    if name == "three_link_y_gait":
        from paperrepro.studies.three_link import three_link_robot, three_link_y_gait

        return three_link_robot(p), three_link_y_gait(p), Integrator(rtol=p["rtol"], atol=p["atol"])
    if name == "roller_exact_y_gait":
        return y_gait_robot(p, mu=0.0, nu=0.0), y_gait_from(p), None
    if name == "roller_exact_x_gait":
        return x_gait_robot(p, mu=0.0, nu=0.0), x_gait_from(p), None
    roller = dict(mu=p["roller_mu"], nu=p["roller_nu"])
    if name == "roller_y_gait":
        return y_gait_robot(p, **roller), y_gait_from(p), STIFF
    if name == "roller_x_gait":
        return x_gait_robot(p, **roller), x_gait_from(p), STIFF
    raise KeyError(f"unknown experiment {name!r}; known: {', '.join(EXPERIMENTS)}")


def run_experiment(name: str, p: dict, derivation_path: str):
    """Simulate experiment ``name`` with the model compiled from a cached derivation.

    Returns
    -------
    pandas.DataFrame
        The simulation table of :func:`paperrepro.dynamics.simulation.simulate`.
    """
    import logging

    from paperrepro.dynamics.simulation import simulate_specialised
    from paperrepro.model.derivation import load_derivation

    robot, gait, integrator = build_experiment(name, p)
    der = load_derivation(derivation_path)
    if der.n_links != n_links(name):
        raise ValueError(f"{name} needs the {n_links(name)}-link derivation, got {derivation_path}")
    if name.startswith("roller_exact"):
        from paperrepro.dynamics.roller import exact_roller, simulate_exact

        logging.info("simulating %s (exact nonholonomic roller racer) for %.1f s", name, gait.duration)
        return simulate_exact(exact_roller(der), gait, robot, name=name, dt=p["dt"])
    duration = gait[0].duration if isinstance(gait, list) else gait.duration
    logging.info("simulating %s for %.1f s with %s (rtol %g)", name, duration, integrator.method, integrator.rtol)
    df = simulate_specialised(der, gait, robot, name=name, dt=p["dt"], integrator=integrator)
    last = df.iloc[-1]
    logging.info("%s: final x = %.6f, y = %.6f, theta = %.6f", name, last.x, last.y, last.theta)
    return df
