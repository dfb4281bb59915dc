"""The paper's simulations: name -> the config keys it reads, its number of links, its kind.

Standard library only (the workflow imports it at parse time).  The robot, gait and
integrator of each experiment are built from these keys in :mod:`paperrepro.setup`;
:func:`experiment_params` hands a rule exactly the keys its experiment reads, so Snakemake
reruns an experiment when, and only when, one of them changes.

=======================  =========================================  ==========================
experiment               input                                      robot
=======================  =========================================  ==========================
``fig3_forward``         Fig. 3, ``phi = f_{0.5,5.5,0,0.2,5}(t)``    pads d1 = d2 = d
``fig3_reverse``         Definition 4 reverse of the above          pads d1 = d2 = d
``y_gait``               Eq. 27, ``F_{0,5,0,1,5,15}`` on [0, 30] s   pads d1 = -d, d2 = d
``x_gait``               Eq. 30 on [0, 120] s                       pads d1 = d2 = d
``roller_y_gait``        Eq. 27                                     mu = roller_mu, nu = roller_nu
``roller_x_gait``        Eq. 30                                     mu = roller_mu, nu = roller_nu
``roller_exact_*``       Eqs. 27 / 30                               no-slip wheels at the pads
``y_gait_cycles``        ``cycles`` repeats of Eq. 27 (Fig. 7)       as ``y_gait``
``x_gait_cycles``        ``cycles`` repeats of Eq. 30 (Fig. 11)      as ``x_gait``
``three_link_y_gait``    ``phi1 = phi2`` = Eq. 27 scaled to 2B/3     3 links, pads (-d, 0, d)
``mujoco_y_gait``        ``cycles`` repeats of Eq. 27 in MuJoCo      as ``y_gait`` (Fig. 7)
``mujoco_x_gait``        ``cycles`` repeats of Eq. 30 in MuJoCo      as ``x_gait`` (Fig. 11)
``theta_gait``           allowable segments found to turn in place  pads d1 = d2 = d
``mujoco_theta_gait``    ``cycles`` repeats of it in MuJoCo          as ``theta_gait``
=======================  =========================================  ==========================
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "ROBOT_KEYS",
    "STEP_KEYS",
    "SAMPLING_KEYS",
    "FIG3_KEYS",
    "KINDS",
    "Experiment",
    "EXPERIMENTS",
    "experiment_params",
    "n_links",
    "simulation_batches",
]

ROBOT_KEYS = ("mass", "inertia", "half_length", "mu", "nu", "pad")
"""Config keys of the robot (Eq. 21): M, J, L, mu, nu, d."""

LINK_KEYS = ("mass", "inertia", "half_length", "pad")
"""The robot's keys without its friction (the roller racer brings its own)."""

STEP_KEYS = ("sigmoid", "slope", "active_start", "active_end", "phi_from", "phi_to", "kappa")
"""Config keys of the allowable input (Eqs. 17-18): reading, s, a, b, A, B, kappa."""

SAMPLING_KEYS = ("dt", "rtol", "atol")
"""Output sampling (s) and the integrator's tolerances."""

FIG3_KEYS = ("sigmoid", "slope", "fig3_a", "fig3_b", "fig3_B", "fig3_duration")
"""The Fig. 3 input f_{a,b,0,B,s} and its duration."""

KINDS = ("viscous", "roller", "roller_exact", "three_link", "mujoco", "theta")
"""``viscous``: Eq. 16 with the run's mu, nu; ``roller``: Eq. 16 with the penalty friction of
Sec. 4.6; ``roller_exact``: the nonholonomic roller racer; ``three_link``: Eq. 16 for three links; ``mujoco``: the robot in the MuJoCo engine (RK4, step ``mujoco_step``),
one run of ``cycles`` repeats giving ``mujoco_<gait>.csv`` (its first cycle) and ``mujoco_<gait>_cycles.csv``;
``theta``: the theta-gait, searched by the pipeline (:mod:`paperrepro.studies.turning`), then simulated."""


@dataclass(frozen=True)
class Experiment:
    """One simulation of the pipeline (``results/<run>/simulate/<name>.csv``).

    Attributes
    ----------
    keys : tuple of str
        Config keys it reads.
    kind : str
        One of :data:`KINDS`.
    n_links : int
        Which cached derivation it reads (``results/symbolic/upm_n<n_links>.pkl``).
    batch : str
        The simulation job that runs it (rule ``simulate_<batch>``); experiments of one batch
        share their inputs and nearly all their keys, so running them in one process saves a
        start-up and the imports without giving up a rerun anyone needs.  Empty: a job of its own.
    """

    keys: tuple
    kind: str = "viscous"
    n_links: int = 2
    batch: str = ""


_Y = ROBOT_KEYS + STEP_KEYS + SAMPLING_KEYS
_X = ROBOT_KEYS + STEP_KEYS + ("x_period",) + SAMPLING_KEYS
_ROLLER = LINK_KEYS + ("roller_mu", "roller_nu", "dt") + STEP_KEYS
_EXACT = LINK_KEYS + ("dt",) + STEP_KEYS

EXPERIMENTS = {
    "fig3_forward": Experiment(ROBOT_KEYS + FIG3_KEYS + SAMPLING_KEYS, batch="fig3"),
    "fig3_reverse": Experiment(ROBOT_KEYS + FIG3_KEYS + SAMPLING_KEYS, batch="fig3"),
    "y_gait": Experiment(_Y, batch="y_gait"),
    "x_gait": Experiment(_X, batch="x_gait"),
    "roller_y_gait": Experiment(_ROLLER, "roller", batch="roller"),
    "roller_x_gait": Experiment(_ROLLER + ("x_period",), "roller", batch="roller"),
    "roller_exact_y_gait": Experiment(_EXACT, "roller_exact", batch="roller_exact"),
    "roller_exact_x_gait": Experiment(_EXACT + ("x_period",), "roller_exact", batch="roller_exact"),
    "y_gait_cycles": Experiment(_Y + ("cycles",), batch="y_gait"),
    "x_gait_cycles": Experiment(_X + ("cycles",), batch="x_gait"),
    "three_link_y_gait": Experiment(_Y, "three_link", 3),
    "mujoco_y_gait": Experiment(_Y + ("cycles", "mujoco_step"), "mujoco"),
    "mujoco_x_gait": Experiment(_X + ("cycles", "mujoco_step"), "mujoco"),
    # Sec. 1.2 "the system cannot change its orientation": one stroke of the y-gait's input (Eq. 27)
    # on the x-gait's pads d1 = d2 = d; its own batch, no other experiment shares its pair
    "turning_stroke": Experiment(_Y, batch="turning_stroke"),
    "theta_gait": Experiment(_Y, "theta", batch="theta_gait"),
    "mujoco_theta_gait": Experiment(_Y + ("cycles", "mujoco_step"), "mujoco"),
}
"""Experiment name -> :class:`Experiment` (names fixed by the output contract: README, "Where outputs land")."""


def _experiment(name: str) -> Experiment:
    if name not in EXPERIMENTS:
        raise KeyError(f"unknown experiment {name!r}; known: {', '.join(EXPERIMENTS)}")
    return EXPERIMENTS[name]


def n_links(name: str) -> int:
    """Number of links of experiment ``name`` (which cached derivation it reads)."""
    return _experiment(name).n_links


def experiment_params(name: str, cfg: dict) -> dict:
    """The configuration keys experiment ``name`` reads, with their values from ``cfg``."""
    return {k: cfg[k] for k in _experiment(name).keys}


def simulation_batches() -> dict:
    """Batch name -> names of its experiments, for every experiment but the MuJoCo ones (rule
    ``simulate_mujoco``), in catalogue order; an experiment without a batch is a batch of its own."""
    batches: dict = {}
    for name, exp in EXPERIMENTS.items():
        if exp.kind != "mujoco":
            batches.setdefault(exp.batch or name, []).append(name)
    return {batch: tuple(names) for batch, names in batches.items()}


PLAN_EXAMPLE = (0.5, 0.5, 1.5707963267948966)
"""The pose (m, m, rad) the report's planned motion reaches: ``(0.5 m, 0.5 m, pi/2)`` from rest at the origin."""
