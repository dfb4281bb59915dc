"""The catalogue: experiments, figures, claims and sweep keys, standard library only.

Together with :mod:`paperrepro.config` and :mod:`paperrepro.runlock` it is all the workflow
imports at parse time: each rule's inputs and params are read from these tables.  The claims
(:data:`CLAIMS`, :data:`CLAIM_EXPERIMENTS`, :data:`CLAIM_TABLES`) are read from their data file
(:mod:`paperrepro.catalogue.claims`) when first asked for, so that a job that needs only the
experiments or figures does not parse it.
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
from paperrepro.catalogue.robustness import ROBUSTNESS_KEYS, ROBUSTNESS_PLANNER
from paperrepro.catalogue.sweeps import SWEEP_GAITS, SWEEP_KEYS

__all__ = [
    "CLAIM_EXPERIMENTS",
    "CLAIM_TABLES",
    "CLAIMS",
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
    "ROBUSTNESS_PLANNER",
]

_CLAIM_NAMES = ("CLAIM_EXPERIMENTS", "CLAIM_TABLES", "CLAIMS")


def __getattr__(name: str):
    """The claims' names of :mod:`paperrepro.catalogue.claims`, loaded on first use (PEP 562)."""
    if name in _CLAIM_NAMES:
        from paperrepro.catalogue import claims  # reason: parses the claims' TOML file (~20 ms), only for its readers

        return getattr(claims, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
