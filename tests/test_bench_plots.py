"""The developer benchmarks' figures by structure: one line per gait and chunking, bars per baseline."""

import numpy as np
import pandas as pd

from paperrepro.present.bench_plots import plot_scaling, plot_speedups


def test_scaling_figure_has_a_line_per_gait_and_chunking():
    rows = [("x_gait", "2-D", c, n, n // c, 1e-3 * n, 1e-3, n / 1e3) for c in (1, 2) for n in (256, 1024)]
    rows += [("y_gait", "2-D", 1, n, n, 1e-5 * n, 1e-5, n / 1e4) for n in (256, 1024)]
    rows += [("x_gait", "3-D", 1, 4096, 4096, 4.1, 1e-3, 4.0)]
    table = pd.DataFrame(
        rows, columns=["gait", "grid", "chunks", "n_points", "points_per_chunk", "wall_s", "per_point_s", "peak_mib"]
    )
    fig = plot_scaling(table)
    cost, memory = fig.axes
    assert len(cost.lines) == len(memory.lines) == 4  # x one chunk, x chunk jobs, y one chunk, x 3-D
    np.testing.assert_allclose(cost.lines[0].get_ydata(), [1e-3, 1e-3], rtol=1e-12)


def test_speedups_bar_per_baseline_coloured_by_kind():
    bench = pd.DataFrame(
        {"case": ["a", "b", "c"], "speedup": [10.0, np.nan, 300.0], "notes": ["careful loop", "", "naive baseline"]}
    )
    ax = plot_speedups(bench).axes[0]
    widths = [p.get_width() for p in ax.patches]
    np.testing.assert_allclose(widths, [10.0, 300.0], rtol=0)  # the row without a speedup is left out
    assert [t.get_text() for t in ax.get_yticklabels()] == ["a (fair)", "c (naive)"]
    assert ax.patches[0].get_facecolor() != ax.patches[1].get_facecolor()
