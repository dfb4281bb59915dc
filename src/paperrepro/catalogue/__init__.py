"""The catalogue: experiments, figures, claims and sweep keys, standard library only.

Together with :mod:`paperrepro.config` and :mod:`paperrepro.runlock` it is all the workflow
imports at parse time: each rule's inputs and params are read from these tables.  The claims
(``CLAIMS``, ``CLAIM_EXPERIMENTS``, ``CLAIM_TABLES``) are imported from
:mod:`paperrepro.catalogue.claims` by their readers only, so that neither a job that needs the
experiments or figures parses their data file nor an edited claim changes that job's code digest.
"""

from paperrepro.catalogue.experiments import (
    EXPERIMENTS,
    ROBOT_KEYS,
    SAMPLING_KEYS,
    STEP_KEYS,
    Experiment,
    experiment_params,
    n_links,
)
from paperrepro.catalogue.figures import (
    DERIVATION,
    FIGURES,
    REPORT_TABLES,
    SYMBOLIC,
    Figure,
    figure_name,
    figure_params,
)
from paperrepro.catalogue.robustness import ROBUSTNESS_KEYS, ROBUSTNESS_PARTS, ROBUSTNESS_PLANNER, ROBUSTNESS_TARGETS
from paperrepro.catalogue.sweeps import SWEEP_GAITS, SWEEP_KEYS

__all__ = [
    "EXPERIMENTS",
    "ROBOT_KEYS",
    "SAMPLING_KEYS",
    "STEP_KEYS",
    "Experiment",
    "experiment_params",
    "n_links",
    "DERIVATION",
    "FIGURES",
    "REPORT_TABLES",
    "SYMBOLIC",
    "Figure",
    "figure_name",
    "figure_params",
    "SWEEP_GAITS",
    "SWEEP_KEYS",
    "ROBUSTNESS_KEYS",
    "ROBUSTNESS_PARTS",
    "ROBUSTNESS_PLANNER",
    "ROBUSTNESS_TARGETS",
]
