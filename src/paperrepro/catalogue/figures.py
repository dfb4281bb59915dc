"""Every figure of the report: its input files, the config keys it reads, its caption, its function.

Standard library only (the workflow imports it at parse time).  One Snakemake rule,
``plot_figure`` (``workflow/rules/figures.smk``), makes ``results/<run>/figures/<name>.png``
for every ``name`` here: its inputs, params, caption and report category all come from this
table.  Adding a figure: a figure function (``inputs, values -> Figure``), one entry here, one
caption in ``workflow/report/``.

Inputs are ``(stage, filename)``: ``results/<run>/<stage>/<filename>`` for a run's stage
(:data:`STAGES`), or ``results/symbolic/<filename>`` for the shared symbolic cache
(stage :data:`SYMBOLIC`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from paperrepro.catalogue.experiments import ROBOT_KEYS, STEP_KEYS
from paperrepro.paths import STAGES, SYMBOLIC

__all__ = [
    "STAGES",
    "SYMBOLIC",
    "DERIVATION",
    "Figure",
    "FIGURES",
    "REPORT_TABLES",
    "CaptionFile",
    "figure_params",
    "figure_sheets",
    "figure_name",
]


DERIVATION = (SYMBOLIC, "upm_n2.pkl")
"""The two-link derivation of Eq. (16)."""

MODEL = (SYMBOLIC, "upm_n2_model.py")
"""The numeric model generated from it (plain Python, loaded without sympy): for figures of numbers only."""


@dataclass(frozen=True)
class Figure:
    """One figure, ``results/<run>/figures/<name>.png``.

    Attributes
    ----------
    function : str
        Dotted name of ``f(inputs: dict, values: dict) -> matplotlib.figure.Figure``; ``inputs`` maps
        the names of :attr:`inputs` to paths, ``values`` maps :attr:`keys` to config values.
    inputs : dict
        Input name -> ``(stage, filename)``.
    keys : tuple of str
        Config keys the function reads beyond its input files (a change reruns just this figure).
    caption : str
        Caption file in ``workflow/report/``.
    category : str
        Category of ``snakemake --report``.
    report_key : str
        Name of the PNG among the inputs of the report rule.
    section : str
        Report section it appears in.
    sheet : str
        The plotting job that draws it (rule ``plot_<sheet>``): figures of one sheet read the
        same simulations, so one process draws them all and pays matplotlib's import once; a
        change of any of their keys redraws the sheet.  Empty: a job of its own.
    """

    function: str
    inputs: dict = field(default_factory=dict)
    keys: tuple = ()
    caption: str = ""
    category: str = "Figures"
    report_key: str = ""
    section: str = "sweeps"
    sheet: str = ""


def _sim(*names: str) -> dict:
    return {name: ("simulate", f"{name}.csv") for name in names}


_FIG = "paperrepro.present.figures."
_SHAPE = ROBOT_KEYS + ("active_end", "kappa")
_ROLLERS = _sim("y_gait", "x_gait", "roller_y_gait", "roller_x_gait", "roller_exact_y_gait", "roller_exact_x_gait")


def _paper(number: str, sheet: str, inputs: dict, keys: tuple = ()) -> Figure:
    """Paper figure ``number`` ("02" ... "12"): ``figure_NN``, caption ``figNN.rst``."""
    return Figure(_FIG + f"figure_{number}", inputs, keys, f"fig{number}.rst", "Figures", f"fig{number}", sheet=sheet)


FIGURES = {
    "fig02": _paper("02", "inputs", {}, STEP_KEYS),
    "fig03": _paper("03", "inputs", _sim("fig3_forward", "fig3_reverse")),
    "fig04": _paper("04", "inputs", {"model": MODEL}),
    "fig05": _paper("05", "y_gait", _sim("y_gait") | {"model": MODEL}, ROBOT_KEYS),
    "fig06": _paper("06", "y_gait", _sim("y_gait"), _SHAPE),
    "fig07": _paper("07", "y_gait", _sim("mujoco_y_gait", "mujoco_y_gait_cycles"), _SHAPE),
    "fig08": _paper("08", "inputs", {"model": MODEL}, ROBOT_KEYS),
    "fig09": _paper("09", "x_gait", _sim("x_gait")),
    "fig10": _paper("10", "x_gait", _sim("x_gait"), ROBOT_KEYS + STEP_KEYS + ("x_period",)),
    "fig11": _paper(
        "11", "x_gait", _sim("mujoco_x_gait", "mujoco_x_gait_cycles"), ROBOT_KEYS + STEP_KEYS + ("x_period",)
    ),
    "fig12": _paper("12", "roller", _ROLLERS, ("roller_mu", "roller_nu")),
    "roller_convergence": Figure(
        _FIG + "figure_roller_convergence",
        {"convergence": ("analyse", "roller_convergence.csv"), "curves": ("analyse", "roller_convergence_curves.csv")},
        (),
        "roller_convergence.rst",
        "Figures",
        "fig_convergence",
        sheet="roller",
    ),
    "sensitivity": Figure(
        _FIG + "figure_sensitivity",
        {"sensitivity": ("analyse", "sensitivity.csv")},
        (),
        "sensitivity.rst",
        "Figures",
        "fig_sensitivity",
        sheet="studies",
    ),
    "sweep_y_gait": Figure(
        _FIG + "figure_sweep_y_gait",
        {"sweep": ("sweep", "y_gait.csv"), "model": MODEL},
        ("phi_from", "phi_to", "pad", "half_length", "mu", "nu", "slope"),
        "sweep.rst",
        "Sweeps",
        "fig_sweep_y_gait",
        sheet="sweeps",
    ),
    "sweep_x_gait": Figure(
        _FIG + "figure_sweep_x_gait",
        {"sweep": ("sweep", "x_gait.csv")},
        ("pad", "half_length", "mu", "nu", "slope"),
        "sweep.rst",
        "Sweeps",
        "fig_sweep_x_gait",
        sheet="sweeps",
    ),
    "three_link": Figure(
        _FIG + "figure_three_link",
        _sim("three_link_y_gait"),
        _SHAPE,
        "three_link.rst",
        "Three links",
        "fig_three_link",
        sheet="studies",
    ),
    "optimised_x_gait": Figure(
        _FIG + "figure_optimised",
        _sim("x_gait")
        | {"time": ("simulate", "optimised_x_gait.csv"), "energy": ("simulate", "optimised_x_gait_energy.csv")},
        (),
        "optimisation.rst",
        "Gait optimisation",
        "fig_optimised",
        sheet="studies",
    ),
    "engine_difference": Figure(
        _FIG + "figure_engine_difference",
        _sim("y_gait", "x_gait", "mujoco_y_gait", "mujoco_x_gait"),
        (),
        "engine_difference.rst",
        "Independent engine",
        "fig_engine_difference",
        "engine",
        sheet="x_gait",
    ),
    "theta_gait": Figure(
        "paperrepro.present.turning_view.figure_theta_gait",
        _sim("theta_gait", "mujoco_theta_gait", "mujoco_theta_gait_cycles"),
        ROBOT_KEYS + STEP_KEYS,
        "theta_gait.rst",
        "Turning",
        "fig_theta_gait",
        "turning",
        sheet="turning",
    ),
    "turning_pads": Figure(
        "paperrepro.present.turning_view.figure_turning_pads",
        {"pads": ("analyse", "turning_pads.csv")},
        (),
        "turning_pads.rst",
        "Turning",
        "fig_turning_pads",
        "turning",
        sheet="turning",
    ),
    "plan_example": Figure(
        "paperrepro.present.turning_view.figure_plan_example",
        {"plan": ("analyse", "plan_example.csv"), "path": ("analyse", "plan_example_path.csv")},
        ROBOT_KEYS,
        "plan_example.rst",
        "Turning",
        "fig_plan_example",
        "turning",
        sheet="turning",
    ),
}
"""Figure name (its PNG's stem) -> :class:`Figure`."""

REPORT_TABLES = {
    "claims": ("analyse", "claims.csv"),
    "causes": ("analyse", "causes.csv"),
    "symmetry": ("analyse", "symmetry.csv"),
    "erratum": ("derive", "erratum.csv"),
    "erratum_typeset": (SYMBOLIC, "erratum_typeset.csv"),
    "terms": ("derive", "reduced_terms.csv"),
    "terms_typeset": (SYMBOLIC, "reduced_terms_typeset.csv"),
    "roller_summary": ("analyse", "roller_summary.csv"),
    "convergence": ("analyse", "roller_convergence.csv"),
    "sensitivity": ("analyse", "sensitivity.csv"),
    "three_link_summary": ("analyse", "three_link_summary.csv"),
    "three_link_pads": ("analyse", "three_link_pads.csv"),
    "three_link_symmetry": ("analyse", "three_link_symmetry.csv"),
    "optimisation": ("analyse", "optimisation.csv"),
    "engine_check": ("analyse", "engine_check.csv"),
    "environment": ("analyse", "environment.csv"),
    "theta_gait_summary": ("analyse", "theta_gait.csv"),  # "theta_gait" is the experiment's simulation
    "turning_pads": ("analyse", "turning_pads.csv"),
    "plan_example": ("analyse", "plan_example.csv"),
}
"""Tables the HTML report reads besides the figures and the simulations, name -> ``(stage, filename)``."""


class CaptionFile(str):
    """A caption's path (``workflow/report/<file>``) that the report template can read.

    ``snakemake --report`` renders one caption file per rule; the figure rule's
    (``workflow/report/figure.rst``) includes the figure's own through ``params.caption.text()``.
    As a parameter it compares (and reruns) by its path, so editing a caption does not re-plot.
    """

    def text(self) -> str:
        return Path(self).read_text(encoding="utf-8")


def figure_sheets() -> dict:
    """Sheet name -> names of its figures, in catalogue order (a figure without a sheet is one of its own)."""
    sheets: dict = {}
    for name, fig in FIGURES.items():
        sheets.setdefault(fig.sheet or name, []).append(name)
    return {sheet: tuple(names) for sheet, names in sheets.items()}


_PAPER_FIGURE = re.compile(r"(?:fig(?:ure)?)\.?\s*0*(\d+)", re.IGNORECASE)


def figure_name(name: str) -> str:
    """The catalogue name of a figure as a user may type it: the paper's ``Fig. 5`` is ``fig05``.

    ``fig5``, ``fig05``, ``Fig. 5``, ``Figure 5`` and ``fig05.png`` all name ``fig05``; any other
    name (``sweep_y_gait``, ``theta_gait.png``) is returned without its ``.png``, unchanged otherwise.

    Parameters
    ----------
    name : str
        A figure's name as typed.

    Returns
    -------
    str
        A key of :data:`FIGURES` when ``name`` names one; otherwise ``name`` without ``.png``
        (the caller reports it as unknown).
    """
    name = str(name).strip().removesuffix(".png")
    paper = _PAPER_FIGURE.fullmatch(name)
    return f"fig{int(paper.group(1)):02d}" if paper else name


def figure_params(name: str, cfg: dict) -> dict:
    """The config values figure ``name`` reads (its rule's ``params.values``; ``name`` as :func:`figure_name` takes it)."""
    key = figure_name(name)
    if key not in FIGURES:
        raise KeyError(f"unknown figure {name!r}; known: {', '.join(FIGURES)}")
    return {k: cfg[k] for k in FIGURES[key].keys}
