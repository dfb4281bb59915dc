"""The drawings of time series, coefficients and maps by structure: axes, labels, and line data equal to the data they were given."""

import numpy as np
import pandas as pd
from numpy.testing import assert_allclose

from paperrepro.present import plots

from .plot_cases import synthetic_simulation


def test_forward_reverse_lines_are_the_data():
    fwd = synthetic_simulation()
    rev = fwd.assign(y=-fwd.y, theta=-fwd.theta, phi=-fwd.phi)
    fig = plots.plot_forward_reverse(fwd, rev)
    axes = fig.axes
    assert [a.get_ylabel() for a in axes] == ["$\\phi_1$ (rad)", "x (m)", "y (m)", "$\\theta$ (rad)"]
    for ax, col in zip(axes, ("phi", "x", "y", "theta")):
        lines = ax.get_lines()
        assert_allclose(lines[0].get_ydata(), fwd[col])
        assert_allclose(lines[1].get_ydata(), rev[col])
        assert_allclose(lines[0].get_xdata(), fwd.t)
    assert axes[2].get_xlabel() == "t (s)"


def test_states_plot_has_legend_and_data():
    df = synthetic_simulation()
    fig = plots.plot_states(df, "x-gait")
    ax = fig.axes[0]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["$\\phi_1$ (rad)", "x (m)", "y (m)", "$\\theta$ (rad)"]
    assert_allclose(ax.get_lines()[1].get_ydata(), df.x)


def _roller_panels(scale_b=100.0):
    vis = synthetic_simulation()
    t = vis.t
    exact = vis.assign(x=scale_b * np.sin(t / 10), y=-scale_b * t / 30)
    return {
        k: {"viscous": vis, "exact": exact, "penalty": exact.assign(x=exact.x * 1.1), "title": f"({k})"}
        for k in ("a", "b")
    }


def test_roller_figure_keeps_the_viscous_robot_visible():
    fig = plots.plot_roller_comparison(_roller_panels())
    a, b, zoom = fig.axes
    assert a.get_xlabel() == "t (s)" and a.get_ylabel() == "y (m)"
    vis = [ln for ln in a.get_lines() if ln.get_label() == "viscous robot"][0]
    assert vis.get_zorder() > max(ln.get_zorder() for ln in a.get_lines() if ln.get_label().startswith("roller"))
    assert_allclose(
        zoom.get_lines()[0].get_xdata(), synthetic_simulation().x
    )  # its own panel, no inset over the others
    assert b.child_axes == [] and fig.legends  # one legend, below the panels
    small = plots.plot_roller_comparison(_roller_panels(scale_b=0.01))
    assert len(small.axes) == 2  # comparable scales: no zoom panel


def test_sweep_marks_the_paper_robot():
    grid = pd.DataFrame(
        [(d, r, d * r, -d, r) for d in (-1.0, 0.0, 1.0) for r in (0.5, 1.0, 2.0)],
        columns=["dL", "ratio", "x", "y", "theta"],
    )
    fig = plots.plot_sweep(grid, "x_gait", paper_point=(1.0, 2.0))
    panels = [ax for ax in fig.axes if ax.get_xlabel() == "pad position d / L"]
    assert len(panels) == 3
    for ax in panels:
        star = [ln for ln in ax.get_lines() if ln.get_label() == "the paper's robot"][0]
        assert_allclose(np.ravel(star.get_data()), [1.0, 2.0])
    assert fig.get_size_inches()[0] <= 12  # legible when shown at the report's width


def test_a_two_point_log_grid_keeps_both_rows():
    """nu/mu = (0.1, 10): cells meet at the geometric midpoint 1 and both rows stay on the log axis."""
    grid = pd.DataFrame(
        [(d, r, d, r, 0.0) for d in (-1.0, 0.0, 1.0) for r in (0.1, 10.0)], columns=["dL", "ratio", "x", "y", "theta"]
    )
    ax = [a for a in plots.plot_sweep(grid, "y_gait").axes if a.get_xlabel() == "pad position d / L"][0]
    y_edges = np.unique(ax.collections[0].get_coordinates()[..., 1])
    assert_allclose(y_edges, [0.01, 1.0, 100.0], rtol=1e-12)  # exp of log-midpoints: exact up to rounding
    assert_allclose(plots.cell_edges([-1.0, 0.0, 1.0]), [-1.5, -0.5, 0.5, 1.5])


def test_three_dimensional_sweep_is_drawn_at_the_run_slope():
    """A sweep with a slope axis (sweep_n_slope > 1) is drawn at the swept slope closest to the run's."""
    grid = pd.DataFrame(
        [(d, r, s, s * d, -s * d, r) for s in (3.0, 5.0, 7.0) for d in (-1.0, 0.0, 1.0) for r in (0.5, 1.0, 2.0)],
        columns=["dL", "ratio", "slope", "x", "y", "theta"],
    )
    fig = plots.plot_sweep(grid, "x_gait", slope=5.2)
    panels = [ax for ax in fig.axes if ax.get_xlabel() == "pad position d / L"]
    assert len(panels) == 3 and all("s = 5 1/s (of 3 swept)" in ax.get_title() for ax in panels)
    mesh = panels[0].collections[0].get_array()  # net x = s d at s = 5: -5, 0, 5 across d/L
    assert_allclose(np.unique(np.asarray(mesh)), [-5.0, 0.0, 5.0])


def test_drift_plot_averages_drawn():
    phis = np.linspace(-np.pi, np.pi, 50)
    diag = np.stack([np.cos(phis), np.sin(phis), phis], axis=1)
    fig = plots.plot_drift_terms(phis, diag, {"x": 0.1, "y": 0.2, "theta": 0.3})
    lines = fig.axes[0].get_lines()
    assert_allclose(lines[0].get_ydata(), diag[:, 0])
    assert_allclose(lines[1].get_ydata(), [0.1, 0.1])
    assert fig.axes[0].get_xlabel() == "$\\phi_1$ (rad)"


def test_push_regions_panels():
    dL = np.linspace(-2, 2, 5)
    ratio = np.logspace(-1, 1, 4)
    grid = np.full((4, 5), 1.0)
    fig = plots.plot_push_regions(
        dL, ratio, grid, grid * 0.5, {"dL": -1 / 3, "ratio": 0.5, "derived": 1.0, "printed": 0.5}
    )
    assert fig.axes[0].get_yscale() == "log"
    assert fig.axes[0].get_xlabel() == "d / L"


def test_engine_difference_shows_the_gap_between_the_engines():
    t = np.linspace(0.0, 1.0, 11)
    ours = pd.DataFrame({"t": t, "x": t, "y": 0 * t, "theta": 0 * t})
    engine = ours.assign(x=t + 1e-6)
    fig = plots.plot_engine_difference({"y": (ours, engine), "x": (ours, ours)})
    x_line = fig.axes[0].get_lines()[0].get_ydata()
    assert_allclose(x_line, 1e-6, rtol=1e-6)  # rtol: the difference of two floats near 1
    assert fig.axes[1].get_lines()[0].get_ydata().max() <= 1e-16  # identical runs sit at the plot's floor


def test_plots_are_drawn_in_the_style():
    fig = plots.plot_states(synthetic_simulation(), "x-gait")
    assert fig.dpi == plots.STYLE["figure.dpi"]
    ax = fig.axes[0]
    assert ax.xaxis.get_major_ticks()[0].gridline.get_visible()
    assert ax.title.get_fontsize() == 1.2 * plots.STYLE["font.size"]  # axes.titlesize "large"
