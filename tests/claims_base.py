"""Shared evidence for the claims tests: the paper's run computed in-process, perturbed copies.

The base evidence is the paper's run computed here (y- and x-gait integrated in-process with the
model module the pipeline generates and compute_claims loads, the symbolic Table 1) with small
constructed study tables.  Each claim is judged on a perturbed copy
built to flip it (a check that cannot fail is a defect): the perturbation is physical where one is
cheap (pads swapped, 30 s locking, a friction coefficient, a time shift of the shape) and otherwise
a constructed input (a scaled trajectory, a study table with one row changed).  Test modules
import the fixtures from here.
"""

import pandas as pd
import pytest

from paperrepro.catalogue import claims as cat
from paperrepro.studies import claims as cl
from paperrepro.studies.claims.sec2_and_3 import ERRATUM_LOCATIONS
from paperrepro.studies.symmetry import prop1_residuals, symmetry_table, symmetry_with_residuals

# --- base evidence: the paper's run ------------------------------------------------------------------


def _sim(model, gait, robot):
    from paperrepro.dynamics.simulation import Integrator, simulate

    return simulate(model, gait, robot, integrator=Integrator(rtol=1e-10, atol=1e-12))


@pytest.fixture(scope="session")
def pipeline_model2(generated2):
    """The two-link model the pipeline's jobs integrate (rule derive_equations' module, as compute_claims loads it)."""
    return generated2.model


@pytest.fixture(scope="session")
def sims(pipeline_model2, paper_cfg):
    from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot

    y = _sim(pipeline_model2, y_gait_from(paper_cfg), y_gait_robot(paper_cfg))
    x = _sim(pipeline_model2, x_gait_from(paper_cfg), x_gait_robot(paper_cfg))
    return {"y_gait": y, "x_gait": x}


@pytest.fixture(scope="session")
def long_rest(pipeline_model2, paper_cfg):
    """The paper's gaits with 30 s locked sections (kappa = 35 s)."""
    from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot

    cfg = paper_cfg | {"kappa": 35.0, "x_period": 70.0}
    model = pipeline_model2
    return cfg, _sim(model, y_gait_from(cfg), y_gait_robot(cfg)), _sim(model, x_gait_from(cfg), x_gait_robot(cfg))


@pytest.fixture(scope="session")
def pads_swapped(pipeline_model2, paper_cfg):
    """The y-gait on the x-gait's pads d1 = d2 = d (experiment ``turning_stroke``)."""
    from paperrepro.setup import x_gait_robot, y_gait_from

    return _sim(pipeline_model2, y_gait_from(paper_cfg), x_gait_robot(paper_cfg))


@pytest.fixture(scope="session")
def sym(der2, sims):
    y = sims["y_gait"]
    return symmetry_with_residuals(symmetry_table(der2), prop1_residuals(y, y.assign(y=-y.y, theta=-y.theta)))


def _engine_table(sims, offsets=None) -> pd.DataFrame:
    """A constructed engine check: 'MuJoCo' = our run + an offset on x, y, theta shrinking 16x per halved step."""
    from paperrepro.studies.engine_check import engine_check

    offsets = offsets or {}
    runs = {}
    for gait, df in sims.items():
        coarse, fine = offsets.get(gait, (16e-9, 1e-9))
        runs[gait] = {
            h: df.assign(x=df.x + e, y=df.y + e, theta=df.theta + e) for h, e in ((1e-2, coarse), (5e-3, fine))
        }
    return engine_check(sims, runs)


def _engine_perturbed(base, **offsets):
    sims = {g: base.sims[g] for g in ("y_gait", "x_gait")}
    return _ev(base, tables={"engine_check": _engine_table(sims, offsets)})


def theta_gait_summary(mujoco_xy=(4e-7, 8e-7), theta=-0.186, ours_xy=(-1e-7, 3e-7)) -> pd.DataFrame:
    """A constructed ``analyse/theta_gait.csv``: a turn in place by ``theta`` (rad), ours and MuJoCo's."""
    row = {"segments": 6, "levels": "0 1 -1 0", "d1": 1.0, "d2": 1.0, "duration": 120.0, "rate": theta / 120}
    return pd.DataFrame(
        [
            row | {"engine": "ours", "x": ours_xy[0], "y": ours_xy[1], "theta": theta},
            row | {"engine": "MuJoCo", "x": mujoco_xy[0], "y": mujoco_xy[1], "theta": theta},
        ]
    )


def roller_convergence(gaps=(6.2e-2, 6.2e-3, 6.2e-4, 6.2e-5)) -> pd.DataFrame:
    """A constructed ``analyse/roller_convergence.csv``: the penalty model's y-gait end distance per nu."""
    nus = (1e2, 1e3, 1e4, 1e5)
    return pd.DataFrame({"gait": ["y_gait"] * 4, "nu": nus, "final_distance": gaps})


def _tables(sym, sims=None) -> dict:
    sens = [
        ("locked_duration", v, q, r)
        for v, r in ((5.0, 4e-2), (10.0, 6.6e-3), (30.0, 3.7e-6))
        for q in ("x_gait_net_y", "x_gait_net_theta")
    ]
    sens += [("s", s, "y_gait_net_y", y) for s, y in ((4.0, 0.356), (5.0, 0.380), (10.0, 0.439))]
    sens += [("s", s, "x_gait_net_x", x) for s, x in ((4.0, -0.413), (5.0, -0.430), (10.0, -0.457))]
    return {
        "symmetry": sym,
        "sensitivity": pd.DataFrame(sens, columns=["factor", "value", "quantity", "result"]),
        "erratum": pd.DataFrame(
            [{"location": loc, "term": "t", "agrees": True, "note": ""} for loc in ERRATUM_LOCATIONS.values()]
            + [{"location": "Eq. 26", "term": "Gamma_d", "agrees": False, "note": "agrees after mu and nu swapped"}]
        ),
        "three_link_summary": pd.DataFrame({"quantity": ["a", "b"], "holds": [True, True]}),
        "theta_gait_summary": theta_gait_summary(),
        **({"engine_check": _engine_table(sims)} if sims else {}),
        "roller_convergence": roller_convergence(),
        "roller_summary": pd.DataFrame(
            {
                "gait": ["x_gait"] * 2,
                "model": ["exact", "exact, s +1%"],
                "end_speed": [15.0, 15.0],
                "at_rest": [False, False],
                "shift_from_baseline": [0.0, 279.0],
            }
        ),
    }


def _roller(y, x) -> dict:
    """Constructed roller runs: no net motion for the y-gait, ten times the x-gait, stopped, models agreeing."""
    still = y.assign(x=0.0 * y.x, y=1e-4 * y.y)
    far = x.assign(x=10 * x.x, y=10 * x.y, dx=0.0 * x.dx, dy=0.0 * x.dy)
    return {
        "roller_y_gait": still,
        "roller_exact_y_gait": y.assign(x=0.0, y=0.0),
        "roller_x_gait": far,
        "roller_exact_x_gait": far,
    }


@pytest.fixture(scope="session")
def base(der2, pipeline_model2, paper_cfg, sims, sym, pads_swapped):
    s = dict(sims) | {"y_gait_cycles": sims["y_gait"], "x_gait_cycles": sims["x_gait"], "turning_stroke": pads_swapped}
    s |= _roller(sims["y_gait"], sims["x_gait"])
    return cl.Evidence(der2, paper_cfg, s, _tables(sym, sims), model=pipeline_model2)


@pytest.fixture(scope="session")
def base_table(base):
    """``claims_table(base)``, judged once per pytest process: (claims, causes) of the paper's run.

    Judging runs every correction on the evidence (seconds each time); the tests only read the tables.
    """
    return cl.claims_table(base)


def _ev(base, cfg=None, **sims):
    tables = sims.pop("tables", {})
    return cl.Evidence(base.der, cfg or base.cfg, base.sims | sims, base.tables | tables, model=base.model)


def _status(ev, claim_id) -> bool:
    return bool(cat.CHECKS[claim_id](ev).holds)


@pytest.fixture(scope="session")
def base_status(base):
    return {c.claim_id: _status(base, c.claim_id) for c in cat.CLAIMS}
