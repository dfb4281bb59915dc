"""The physics the figures show, computed here (a study), never in a plot function.

Each ``fig*_data(inputs, values) -> dict`` takes the figure's named input files
(``inputs``: paths, as a Snakemake rule passes them) and the configuration
values it depends on (``values``), and returns the arrays its plot function
takes as keyword arguments (:mod:`paperrepro.present.figures`).  Figures whose
data are simulation CSVs read them directly and need no function here.
"""

from __future__ import annotations

import numpy as np

from paperrepro.io import read_csv
from paperrepro.model.numeric import compile_model, load_model, load_numeric
from paperrepro.setup import x_gait_robot, y_gait_robot
from paperrepro.studies.quantities import (
    drift_along,
    drift_averages,
    push_along,
    push_sign_boundary,
)

__all__ = ["FIG4_EXAMPLE", "fig04_data", "fig05_data", "fig08_data", "sweep_boundary_data"]

FIG4_EXAMPLE = {"dL": -1 / 3, "ratio": 0.5}
"""The paper's worked example of Sec. 4.4.2: d/L = -1/3, nu/mu = 1/2."""


def _gamma_p(inputs: dict) -> tuple:
    """Eq. 26's ``Gamma_p(phi1, dL, ratio)``, derived and printed, from the generated model (``model``; no sympy)."""
    return load_model(inputs["model"]).gamma_p


def _model(inputs: dict):
    """The generated numeric model (``model``: ``results/symbolic/upm_n2_model.py``; no sympy)."""
    return compile_model(load_numeric(inputs["model"]))


def fig04_data(inputs: dict, values: dict, n_dL: int = 161, n_ratio: int = 121) -> dict:
    """Fig. 4: phi_allowable (rad) over (d/L, nu/mu) for the derived and the printed Gamma_p (Eq. 26).

    Parameters
    ----------
    inputs : dict
        ``model``: the generated two-link model (``results/symbolic/upm_n2_model.py``).
    values : dict
        Unused (the map is over dimensionless d/L and nu/mu).

    Returns
    -------
    dict
        ``dL`` (n_dL,), ``ratio`` (n_ratio,), ``derived`` and ``printed`` (n_ratio, n_dL): the largest
        phi_1 <= pi/2 before Gamma_p changes sign; ``example``: the paper's point with both values.
    """
    derived_fn, printed_fn = _gamma_p(inputs)
    dL = np.linspace(-2, 2, n_dL)
    ratio = np.logspace(-1, 1, n_ratio)
    example = dict(FIG4_EXAMPLE)
    for key, f in (("derived", derived_fn), ("printed", printed_fn)):
        example[key] = float(push_sign_boundary(f, np.array([example["dL"]]), np.array([example["ratio"]]))[0, 0])
    return {
        "dL": dL,
        "ratio": ratio,
        "derived": push_sign_boundary(derived_fn, dL, ratio),
        "printed": push_sign_boundary(printed_fn, dL, ratio),
        "example": example,
    }


def fig05_data(inputs: dict, values: dict) -> dict:
    """Fig. 5: push term Gamma_p (m/(rad s), Eq. 26) and drift term Gamma_d (1/s) along the y-gait.

    Parameters
    ----------
    inputs : dict
        ``y_gait`` (simulation CSV) and ``model`` (the generated model).
    values : dict
        The robot keys of the configuration (the y-gait robot, pads d1 = -d, d2 = d).

    Returns
    -------
    dict
        ``df`` (the simulation), ``push`` = y-row push coefficient, ``drift`` = -(y-row drift_y).
    """
    df = read_csv(inputs["y_gait"])
    model, robot = _model(inputs), y_gait_robot(values)
    phi = df.phi.to_numpy()
    return {"df": df, "push": push_along(model, robot, phi)[:, 1, 0], "drift": -drift_along(model, robot, phi)[:, 1, 1]}


def fig08_data(inputs: dict, values: dict, n: int = 721) -> dict:
    """Fig. 8: the diagonal drift terms (1/s) over |phi_1| <= pi for pads d1 = d2 = d, with their averages.

    Returns
    -------
    dict
        ``phis`` (n,), ``diag`` (n, 3) for x, y, theta, ``averages`` {x, y, theta} (Sec. 4.5.2).
    """
    model, robot = _model(inputs), x_gait_robot(values)
    phis = np.linspace(-np.pi, np.pi, n)
    diag = np.array([np.diag(m) for m in drift_along(model, robot, phis)])
    return {"phis": phis, "diag": diag, "averages": drift_averages(model, robot)}


def sweep_boundary_data(inputs: dict, values: dict) -> dict:
    """The y-gait sweep with the derived Gamma_p sign boundary at the gait's amplitude |B - A| (Fig. 4's line).

    Returns
    -------
    dict
        ``df`` (the sweep table) and ``boundary`` = (dL, ratio, phi_allowable grid, amplitude).
    """
    df = read_csv(inputs["sweep"])
    derived_fn, _ = _gamma_p(inputs)
    bdL = np.linspace(df.dL.min(), df.dL.max(), 161)
    bratio = np.logspace(np.log10(df.ratio.min()), np.log10(df.ratio.max()), 121)
    return {
        "df": df,
        "boundary": (bdL, bratio, push_sign_boundary(derived_fn, bdL, bratio), values["phi_to"] - values["phi_from"]),
    }
