"""How the paper's numeric claims move with the choices the paper leaves open.

Factors (one at a time, everything else at the run's values):

``sigmoid``
    the reading of the garbled Eq. 17 (``logistic``, ``logistic_normalised``, ``quintic``);
``s``
    the logistic slope (1/s) over [2, 20];
``locked_duration``
    the length of each locked section over [5, 30] s (the paper's is 10 s):
    ``kappa = (b - a) + locked`` and ``x_period = 2 kappa`` as in Eqs. 27 and 30.

Quantities: y-gait ``y Delta``; x-gait ``x Delta`` and its residual ``y Delta``,
``theta Delta``; the roller racer's end distances (penalty and exact models,
for the reading factor only); the drift averages, which depend on the robot
alone and so do not move with any of these factors.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from paperrepro.catalogue.claims import PAPER
from paperrepro.dynamics.gaits import SIGMOIDS
from paperrepro.dynamics.roller import exact_ends, exact_roller
from paperrepro.dynamics.simulation import STIFF, final_state, simulate_specialised
from paperrepro.model.numeric import compile_model
from paperrepro.setup import integrator_from, x_gait_from, x_gait_robot, y_gait_from, y_gait_robot
from paperrepro.studies.quantities import drift_averages, net_motion

__all__ = ["sensitivity_study", "S_GRID", "LOCKED_GRID", "grid_subset", "residual_decay_rate"]

S_GRID = (2.0, 3.0, 4.0, 5.0, 7.5, 10.0, 15.0, 20.0)
LOCKED_GRID = (5.0, 7.5, 10.0, 12.5, 15.0, 20.0, 25.0, 30.0)


def grid_subset(grid, n: int) -> tuple:
    """``n`` points taken evenly from ``grid`` (config ``sensitivity_n``), both ends included.

    Raises
    ------
    ValueError
        If ``n < 2`` (the ends) or ``n`` exceeds the grid.
    """
    grid = tuple(grid)
    if not 2 <= n <= len(grid):
        raise ValueError(f"sensitivity_n must be between 2 and {len(grid)}, got {n}")
    return tuple(grid[i] for i in np.unique(np.round(np.linspace(0, len(grid) - 1, n)).astype(int)))


def _paper_number(quantity: str) -> float:
    """The paper's printed value of a sensitivity quantity (nan where it prints none)."""
    v = PAPER.get(quantity)
    return float(v) if isinstance(v, str) else np.nan


def _claims_from(ny: dict, nx: dict) -> dict:
    """The gait quantities from the net motion (x, y, theta) of the y- and the x-gait."""
    return {
        "y_gait_net_y": abs(ny["y"]),
        "x_gait_net_x": nx["x"],
        "x_gait_net_y": nx["y"],
        "x_gait_net_theta": nx["theta"],
    }


def _roller_from(g: str, penalty: dict, exact: dict) -> dict:
    """The roller-racer distances (m) of gait ``g`` from the net motion of the two models."""
    return {
        f"roller_{g}_gait_distance_penalty": float(np.hypot(penalty["x"], penalty["y"])),
        f"roller_{g}_gait_distance_exact": float(np.hypot(exact["x"], exact["y"])),
    }


def _gait_quantities(der, cfg: dict) -> dict:
    """Net motion of the y- and x-gait from rest (final state only: same integration as the experiments)."""
    integ = integrator_from(cfg)
    net = {}
    for name, gait, robot in (("y", y_gait_from(cfg), y_gait_robot(cfg)), ("x", x_gait_from(cfg), x_gait_robot(cfg))):
        end = final_state(compile_model(der, robot), gait, robot, name=f"sensitivity_{name}_gait", integrator=integ)
        net[name] = dict(zip(("x", "y", "theta"), end[:3]))
    return _claims_from(net["y"], net["x"])


def _roller_quantities(der, cfg: dict) -> dict:
    exact = exact_roller(der)
    pen = dict(mu=cfg["roller_mu"], nu=cfg["roller_nu"])
    out = {}
    for gname, gait, robot in (
        ("y", y_gait_from(cfg), y_gait_robot(cfg, **pen)),
        ("x", x_gait_from(cfg), x_gait_robot(cfg, **pen)),
    ):
        p = net_motion(
            simulate_specialised(der, gait, robot, name=f"sensitivity_roller_{gname}", dt=cfg["dt"], integrator=STIFF)
        )
        # net motion needs the ends only: the same integration as simulate_exact, not sampled in between
        e = net_motion(exact_ends(exact, gait, robot.replace(mu=0.0), name=f"sensitivity_exact_{gname}", dt=cfg["dt"]))
        out |= _roller_from(gname, p, e)
    return out


def _baseline_gait_quantities(sims: dict) -> dict:
    return _claims_from(net_motion(sims["y_gait"]), net_motion(sims["x_gait"]))


def _baseline_roller_quantities(sims: dict) -> dict:
    out = {}
    for g in ("y", "x"):
        out |= _roller_from(g, net_motion(sims[f"roller_{g}_gait"]), net_motion(sims[f"roller_exact_{g}_gait"]))
    return out


def sensitivity_study(
    der,
    cfg: dict,
    s_grid=S_GRID,
    locked_grid=LOCKED_GRID,
    roller: bool = True,
    baseline: dict | None = None,
    n: int | None = None,
) -> pd.DataFrame:
    """Every numeric claim under every factor value.

    Parameters
    ----------
    der : UPMDerivation
        Two-link derivation.
    cfg : dict
        Validated configuration of the run (the baseline).
    s_grid, locked_grid : sequence of float
        Values of ``s`` (1/s) and of the locked duration (s).
    roller : bool
        Include the roller racer under the reading factor.
    baseline : dict, optional
        The run's own experiments (``y_gait``, ``x_gait``, ``roller_{y,x}_gait``,
        ``roller_exact_{y,x}_gait`` DataFrames): the rows at the run's setting
        are read from them instead of integrated again (the same integration).
    n : int, optional
        Config ``sensitivity_n``: use :func:`grid_subset` ``(grid, n)`` of both grids
        (default: the grids as given; the workflow passes the config's value, default 8).

    Returns
    -------
    pandas.DataFrame
        ``factor, value, quantity, result, paper_value, baseline`` (``baseline``
        marks the row with the run's own setting).
    """
    if n is not None:
        s_grid, locked_grid = grid_subset(s_grid, n), grid_subset(locked_grid, n)
    gait_q = _GaitQuantities(der, cfg, baseline or {})
    rows = _reading_rows(der, cfg, gait_q, roller, baseline or {})
    if cfg["sigmoid"] != "quintic":
        for s in s_grid:
            same = bool(np.isclose(s, cfg["slope"]))
            rows += _rows("s", s, gait_q(cfg | {"slope": cfg["slope"] if same else s}), same)
    base_locked = cfg["kappa"] - (cfg["active_end"] - cfg["active_start"])
    for locked in locked_grid:
        same = bool(np.isclose(locked, base_locked))
        kappa = (cfg["active_end"] - cfg["active_start"]) + locked
        rows += _rows(
            "locked_duration", locked, gait_q(cfg if same else cfg | {"kappa": kappa, "x_period": 2 * kappa}), same
        )
    return pd.DataFrame(rows + _drift_rows(der, cfg), columns=COLUMNS)


COLUMNS = ["factor", "value", "quantity", "result", "paper_value", "baseline"]


def _rows(factor, value, quantities: dict, baseline: bool) -> list[dict]:
    """One row per quantity at one factor value."""
    return [
        {
            "factor": factor,
            "value": value,
            "quantity": q,
            "result": float(v),
            "paper_value": _paper_number(q),
            "baseline": bool(baseline),
        }
        for q, v in quantities.items()
    ]


class _GaitQuantities:
    """Gait quantities per configuration, integrated once each; the run's own read from its experiments."""

    def __init__(self, der, cfg: dict, baseline: dict):
        self.der, self.cfg, self.baseline, self.memo = der, cfg, baseline, {}

    def __call__(self, c: dict) -> dict:
        key = repr(sorted(c.items()))
        if key not in self.memo:
            same = c == self.cfg and {"y_gait", "x_gait"} <= set(self.baseline)
            self.memo[key] = _baseline_gait_quantities(self.baseline) if same else _gait_quantities(self.der, c)
        return self.memo[key]


def _reading_rows(der, cfg: dict, gait_q, roller: bool, baseline: dict) -> list[dict]:
    """The ``sigmoid`` factor: each reading of Eq. 17, with the roller racer when asked."""
    names = {"roller_y_gait", "roller_x_gait", "roller_exact_y_gait", "roller_exact_x_gait"}
    rows = []
    for kind in SIGMOIDS:
        c = cfg | {"sigmoid": kind}
        q = dict(gait_q(c))
        if roller:
            same = c == cfg and names <= set(baseline)
            q |= _baseline_roller_quantities(baseline) if same else _roller_quantities(der, c)
        rows += _rows("sigmoid", kind, q, kind == cfg["sigmoid"])
    return rows


def _drift_rows(der, cfg: dict) -> list[dict]:
    """The drift averages (robot only: no factor moves them)."""
    avg = drift_averages(compile_model(der, x_gait_robot(cfg)), x_gait_robot(cfg))
    return [
        {
            "factor": "none (robot only)",
            "value": "any",
            "quantity": f"drift_average_{k}",
            "result": abs(v),
            "paper_value": float(PAPER[f"drift_average_{k}"]),
            "baseline": True,
        }
        for k, v in avg.items()
    ]


def residual_decay_rate(sens: pd.DataFrame, quantity: str = "x_gait_net_y") -> float:
    """Exponential decay rate (1/s) of ``|quantity|`` with the locked duration (least squares on log)."""
    d = sens[(sens.factor == "locked_duration") & (sens.quantity == quantity)]
    t = d.value.astype(float).to_numpy()
    v = np.abs(d.result.to_numpy())
    ok = v > 1e-14
    if ok.sum() < 2:
        return float("nan")
    return float(-np.polyfit(t[ok], np.log(v[ok]), 1)[0])
