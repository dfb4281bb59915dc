"""Figure data: the physics of Figs. 4, 5 and 8 from the derivation and its generated model, by invariants."""

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from paperrepro.io import write_csv
from paperrepro.studies import figure_data


@pytest.fixture(scope="module")
def derivation(der2, tmp_path_factory):
    from paperrepro.model.derivation import save_derivation

    path = tmp_path_factory.mktemp("sym") / "upm_n2.pkl"
    save_derivation(der2, str(path))
    return path


def test_fig08_drift_terms_even_in_phi(generated2, paper_cfg):
    d = figure_data.fig08_data({"model": generated2.path}, paper_cfg, n=201)
    assert d["diag"].shape == (201, 3)
    # Prop. 1: the diagonal drift coefficients are even in phi (x even, y and theta odd variables)
    assert_allclose(d["diag"], d["diag"][::-1], atol=1e-12)  # exact symmetry, float round-off only
    # the averages are those of the plotted curves (|phi| <= pi, periodic trapezoid), up to the grid
    means = np.abs(d["diag"][:-1].mean(axis=0))
    assert_allclose(means, [abs(d["averages"][k]) for k in ("x", "y", "theta")], rtol=1e-3)  # 200 vs 4096 points


def test_fig05_push_one_signed_and_drift_positive(derivation, generated2, paper_cfg):
    t = np.linspace(0, 30, 301)
    phi = np.clip(t / 5, 0, 1)
    sim = pd.DataFrame({"t": t, "x": 0 * t, "y": 0 * t, "theta": 0 * t, "phi": phi})
    path = derivation.parent / "y_gait.csv"
    write_csv(sim, path)  # with its sidecar: the figure's reader verifies it
    d = figure_data.fig05_data({"model": generated2.path, "y_gait": path}, paper_cfg)
    assert np.all(d["drift"] > 0)  # Sec. 4.4.2: Gamma_d > 0 for any input
    assert np.all(np.sign(d["push"]) == np.sign(d["push"][0]))  # one-signed for |phi| <= 1 (Sec. 4.4.3)


def test_fig04_printed_and_derived_maps_differ(generated2, paper_cfg):
    d = figure_data.fig04_data({"model": generated2.path}, paper_cfg, n_dL=9, n_ratio=7)
    assert d["derived"].shape == (7, 9) == d["printed"].shape
    assert np.all((d["derived"] >= 0) & (d["derived"] <= np.pi / 2 + 1e-12))
    # with nu = mu the printed (mu<->nu and s^2<->c^2 swapped) and the derived Gamma_p coincide on that row
    row = int(np.argmin(np.abs(np.log(d["ratio"]))))
    assert not np.allclose(d["derived"], d["printed"])
    assert d["example"]["dL"] == pytest.approx(-1 / 3) and d["example"]["ratio"] == 0.5
    assert d["ratio"][row] == pytest.approx(1.0)
    keep = d["dL"] != 0  # at d = 0 and nu = mu, Gamma_p vanishes identically: no sign to keep
    assert_allclose(d["derived"][row, keep], d["printed"][row, keep], atol=0.01)  # phi grid step


def test_the_generated_gamma_p_is_the_lambdified_derivation(der2, generated2):
    """The generated module's Gamma_p (no sympy at use) against lambdify of the same expressions."""
    from paperrepro.studies.quantities import gamma_p_functions

    phi, dL, ratio = np.meshgrid(np.linspace(-1.5, 1.5, 7), np.linspace(-2, 2, 5), np.logspace(-1, 1, 4))
    for generated, lambdified in zip(generated2.gamma_p, gamma_p_functions(der2), strict=True):
        assert_allclose(generated(phi, dL, ratio), lambdified(phi, dL, ratio), rtol=1e-13, atol=1e-15)
