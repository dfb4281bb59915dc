"""The figure adapters: the rule's files in, the drawing of their data out, no global matplotlib state."""

import json
import subprocess
import sys

import numpy as np
import pandas as pd
from numpy.testing import assert_allclose

from paperrepro.io import read_csv, write_csv
from paperrepro.present import figures, plots


def _table(path, seed):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 10.0, 51)
    df = pd.DataFrame({"t": t, "x": rng.normal(size=t.size), "y": rng.normal(size=t.size)})
    df = df.assign(theta=0.1 * df.x, phi=np.sin(t))
    write_csv(df, path)  # with its sidecar: the figures read through the verified reader
    return read_csv(path)


def test_figure_03_draws_the_two_files_it_is_given(tmp_path):
    fwd, rev = _table(tmp_path / "f.csv", 1), _table(tmp_path / "r.csv", 2)
    fig = figures.figure_03({"fig3_forward": tmp_path / "f.csv", "fig3_reverse": tmp_path / "r.csv"}, {})
    x_panel = fig.axes[1]
    assert x_panel.get_ylabel() == "x (m)"
    assert_allclose(x_panel.get_lines()[0].get_ydata(), fwd.x, rtol=1e-15)  # CSV round trip of a float
    assert_allclose(x_panel.get_lines()[1].get_ydata(), rev.x, rtol=1e-15)


def test_figure_09_draws_the_x_gait_file(tmp_path):
    df = _table(tmp_path / "x.csv", 3)
    ax = figures.figure_09({"x_gait": tmp_path / "x.csv"}, {}).axes[0]
    assert "Fig. 9" in ax.get_title()
    assert_allclose(ax.get_lines()[1].get_ydata(), df.x, rtol=1e-15)


def test_importing_the_figures_sets_no_matplotlib_setting():
    """The style applies inside the plot functions (matplotlib.rc_context), not to the importing process."""
    keys = list(plots.STYLE)
    code = (
        f"import json, matplotlib; keys = {keys!r}; before = [str(matplotlib.rcParams[k]) for k in keys]; "
        "import paperrepro.present.figures; "
        "print(json.dumps([k for k, v in zip(keys, before) if str(matplotlib.rcParams[k]) != v]))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout) == []
