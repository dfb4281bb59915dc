"""The experiments: each built from its own config keys, run from a cached derivation."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from paperrepro.catalogue import experiment_params
from paperrepro.studies.experiments import build_experiment, run_experiment


def built(name, cfg):
    return build_experiment(name, experiment_params(name, cfg))


def test_reverse_input_is_the_negated_forward_input(paper_cfg):
    _, fwd, _ = built("fig3_forward", paper_cfg)
    _, rev, _ = built("fig3_reverse", paper_cfg)
    t = np.linspace(0, fwd.duration, 301)
    assert_allclose(rev(t)[0], -fwd(t)[0], rtol=0, atol=1e-15)  # Definition 4, exact negation


def test_cycles_repeat_the_gait(paper_cfg):
    _, one, _ = built("y_gait", paper_cfg)
    _, many, _ = built("y_gait_cycles", paper_cfg)
    assert many.duration == pytest.approx(paper_cfg["cycles"] * one.duration, rel=1e-12)
    t = np.linspace(0, one.duration, 97)
    assert_allclose(many(t + one.duration)[0], one(t)[0], atol=1e-12)  # second cycle = first


def test_roller_racers_take_their_own_friction(paper_cfg):
    robot, _, integ = built("roller_x_gait", paper_cfg)
    assert robot.mu == (paper_cfg["roller_mu"],) * 2 and robot.d == (paper_cfg["pad"],) * 2
    assert integ.use_jacobian  # stiff penalty model (nu = 1e4)
    exact, _, none = built("roller_exact_y_gait", paper_cfg)
    assert exact.mu == exact.nu == (0.0, 0.0) and none is None


def test_unknown_experiment_is_refused(paper_cfg):
    with pytest.raises(KeyError, match="unknown experiment 'z_gait'"):
        build_experiment("z_gait", paper_cfg)


def test_wrong_derivation_is_refused(paper_cfg, der2, tmp_path):
    from paperrepro.model.derivation import save_derivation

    path = tmp_path / "upm_n2.pkl"
    save_derivation(der2, path)
    with pytest.raises(ValueError, match="three_link_y_gait needs the 3-link derivation"):
        run_experiment("three_link_y_gait", experiment_params("three_link_y_gait", paper_cfg), str(path))
