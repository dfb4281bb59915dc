"""Figures 2-12 of the paper and the report's other figures, from the files a figure rule reads.

Each ``figure_<name>(inputs, values)`` is the adapter its catalogue entry
(:mod:`paperrepro.catalogue.figures`) names: ``inputs`` maps names to the rule's input files,
``values`` holds the config keys the figure depends on.  It reads the tables (:func:`_read`),
gathers the data (from :mod:`paperrepro.setup` and :mod:`paperrepro.studies.figure_data`) and
calls one plot function of :mod:`paperrepro.present.plots`, :mod:`paperrepro.present.robot_plots`
or :mod:`paperrepro.present.engine_frames`, which draw and compute nothing physical.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from paperrepro.io import read_csv
from paperrepro.present.engine_frames import frame_times_x, frame_times_y, plot_engine_frames
from paperrepro.present.plots import (
    plot_convergence,
    plot_drift_terms,
    plot_engine_difference,
    plot_forward_reverse,
    plot_input,
    plot_optimised,
    plot_push_regions,
    plot_roller_comparison,
    plot_sensitivity,
    plot_states,
    plot_sweep,
    plot_y_gait_terms,
    styled,
)
from paperrepro.present.robot_plots import plot_frames_and_trace, plot_snapshots, plot_three_link
from paperrepro.setup import three_link_robot, x_gait_from, x_gait_robot, y_gait_from, y_gait_robot
from paperrepro.studies.figure_data import fig04_data, fig05_data, fig08_data, sweep_boundary_data


def _read(path) -> pd.DataFrame:
    """One input table of a figure, verified against its sidecar: a damaged file never reaches a figure."""
    return read_csv(path)


def figure_02(inputs: dict, values: dict) -> Figure:
    g = y_gait_from(values)
    t = np.linspace(0, g.duration, 3001)
    phi, dphi, ddphi = g(t)
    return plot_input(
        t, phi, dphi, ddphi, f"Allowable input (Eqs. 17-18, reading '{values['sigmoid']}', s = {values['slope']:g} 1/s)"
    )


def figure_03(inputs: dict, values: dict) -> Figure:
    return plot_forward_reverse(_read(inputs["fig3_forward"]), _read(inputs["fig3_reverse"]))


def figure_04(inputs: dict, values: dict) -> Figure:
    """Fig. 4 from :func:`paperrepro.studies.figure_data.fig04_data` (input ``derivation``)."""
    return plot_push_regions(**fig04_data(inputs, values))


def figure_05(inputs: dict, values: dict) -> Figure:
    """Fig. 5 from :func:`paperrepro.studies.figure_data.fig05_data` (inputs ``y_gait``, ``derivation``)."""
    return plot_y_gait_terms(**fig05_data(inputs, values))


def figure_06(inputs: dict, values: dict) -> Figure:
    k, b = values["kappa"], values["active_end"]
    times = [0.0, b, k, k + b, 2 * k]
    return plot_snapshots(_read(inputs["y_gait"]), times, y_gait_robot(values), "Net motion along y (Fig. 6)")


def figure_07(inputs: dict, values: dict) -> Figure:
    """Fig. 7 from the MuJoCo y-gait run: frames over one cycle and the CoM over ``cycles``."""
    return styled(plot_engine_frames)(
        _read(inputs["mujoco_y_gait"]),
        _read(inputs["mujoco_y_gait_cycles"]),
        y_gait_robot(values),
        frame_times_y(values["active_end"], values["kappa"]),
        "y-gait (Eq. 27) in MuJoCo: shape changes over one cycle and the centre of mass over several (Fig. 7)",
    )


def figure_08(inputs: dict, values: dict) -> Figure:
    """Fig. 8 from :func:`paperrepro.studies.figure_data.fig08_data` (input ``derivation``)."""
    return plot_drift_terms(**fig08_data(inputs, values))


def figure_09(inputs: dict, values: dict) -> Figure:
    return plot_states(_read(inputs["x_gait"]), "x-gait (Eq. 30): degrees of freedom (Fig. 9)")


def figure_10(inputs: dict, values: dict) -> Figure:
    times = [float(t) for t in x_gait_from(values).breaks]
    return plot_frames_and_trace(
        _read(inputs["x_gait"]),
        None,
        x_gait_robot(values),
        times,
        "Net motion along x: the robot at the end of each section, CoM path so far (Fig. 10)",
        ncol=6,
    )


def figure_11(inputs: dict, values: dict) -> Figure:
    """Fig. 11 from the MuJoCo x-gait run: frames over one cycle and the CoM over ``cycles``."""
    return styled(plot_engine_frames)(
        _read(inputs["mujoco_x_gait"]),
        _read(inputs["mujoco_x_gait_cycles"]),
        x_gait_robot(values),
        frame_times_x(x_gait_from(values).breaks),
        "x-gait (Eq. 30) in MuJoCo: shape changes over one cycle and the centre of mass over several (Fig. 11)",
    )


def figure_12(inputs: dict, values: dict) -> Figure:
    lab = f"roller racer, penalty (mu = {values['roller_mu']:g}, nu = {values['roller_nu']:g})"
    panels = {
        "a": {
            "viscous": _read(inputs["y_gait"]),
            "exact": _read(inputs["roller_exact_y_gait"]),
            "penalty": _read(inputs["roller_y_gait"]),
            "title": "(a) y-gait (Eq. 27)",
            "penalty_label": lab,
        },
        "b": {
            "viscous": _read(inputs["x_gait"]),
            "exact": _read(inputs["roller_exact_x_gait"]),
            "penalty": _read(inputs["roller_x_gait"]),
            "title": "(b) x-gait (Eq. 30)",
            "penalty_label": lab,
        },
    }
    return plot_roller_comparison(panels)


def _paper_point(values: dict) -> tuple | None:
    try:
        return (values["pad"] / values["half_length"], values["nu"] / values["mu"])
    except (KeyError, ZeroDivisionError, TypeError):
        return None


def figure_sweep_y_gait(inputs: dict, values: dict) -> Figure:
    """y-gait sweep with the Gamma_p boundary (:func:`paperrepro.studies.figure_data.sweep_boundary_data`)."""
    return plot_sweep(
        gait="y_gait",
        paper_point=_paper_point(values),
        slope=values.get("slope"),
        **sweep_boundary_data(inputs, values),
    )


def figure_sweep_x_gait(inputs: dict, values: dict) -> Figure:
    """x-gait sweep (input ``sweep``)."""
    return plot_sweep(_read(inputs["sweep"]), "x_gait", paper_point=_paper_point(values), slope=values.get("slope"))


def figure_sensitivity(inputs: dict, values: dict) -> Figure:
    return plot_sensitivity(_read(inputs["sensitivity"]))


def figure_roller_convergence(inputs: dict, values: dict) -> Figure:
    return plot_convergence(_read(inputs["curves"]), _read(inputs["convergence"]))


def figure_three_link(inputs: dict, values: dict) -> Figure:
    df = _read(inputs["three_link_y_gait"])
    k = values["kappa"]
    return plot_three_link(
        df, three_link_robot(values), [0.0, values["active_end"], k, k + values["active_end"], 2 * k]
    )


def figure_optimised(inputs: dict, values: dict) -> Figure:
    return plot_optimised(
        _read(inputs["x_gait"]),
        {"optimum per unit time": _read(inputs["time"]), "optimum per unit energy": _read(inputs["energy"])},
    )


def figure_engine_difference(inputs: dict, values: dict) -> Figure:
    """The MuJoCo runs against ours over time (the engine check of ``analyse/engine_check.csv`` at every sample)."""
    return plot_engine_difference(
        {
            "y-gait (Eq. 27)": (_read(inputs["y_gait"]), _read(inputs["mujoco_y_gait"])),
            "x-gait (Eq. 30)": (_read(inputs["x_gait"]), _read(inputs["mujoco_x_gait"])),
        }
    )
