"""What the claim checks read: the run's outputs (:class:`Evidence`) and what a check finds (:class:`Outcome`).

Besides the pipeline's tables, :class:`Evidence` computes, once each, the few quantities several
checks share and that no simulation file holds: the drift averages (Sec. 4.5.2), the slow mode of
the drift matrix at the gait's held shapes, states continued to rest with the shape locked (a
zero the paper argues at rest is judged there, :mod:`.at_rest`) and the turning stroke (Sec. 1.2).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from paperrepro.catalogue.claims import PAPER
from paperrepro.model.numeric import compile_model, compiled
from paperrepro.setup import x_gait_robot, y_gait_robot
from paperrepro.studies.quantities import drift_averages, gamma_functions, net_motion

from .at_rest import continue_to_rest, slowest_rate

__all__ = ["Evidence", "Outcome", "DRIFT_AVERAGES", "printed_drift"]

DRIFT_AVERAGES = {"x": "drift_average_x", "y": "drift_average_y", "theta": "drift_average_theta"}
"""Fiber variable -> the claim whose ``value`` is the paper's average of its drift term (Sec. 4.5.2)."""


def printed_drift(paper: dict) -> dict[str, str]:
    """The paper's drift averages by fiber variable, as printed (``x: "3.91"``), from claim id -> printed value."""
    return {k: paper[claim_id] for k, claim_id in DRIFT_AVERAGES.items()}


@dataclass
class Outcome:
    """What a check found: values, whether the claim holds, and the causes that could explain a failure."""

    paper_value: object
    reproduced_value: object
    holds: bool
    tolerance: object
    interpretation: str
    causes: tuple = ()
    meaningful: bool = True
    """False when a cause makes the measured value meaningless (status ``not_meaningful``)."""


class Evidence:
    """The pipeline outputs the checks read, with the quantities several checks share.

    Parameters
    ----------
    der : UPMDerivation
        Two-link derivation.
    cfg : dict
        Validated configuration of the run.
    sims : dict
        Experiment name -> simulation DataFrame (any of :data:`CLAIM_EXPERIMENTS`).
    tables : dict
        ``symmetry``, ``sensitivity``, ``roller_summary``, ``three_link_summary``, ``erratum``,
        ``engine_check`` -> DataFrame (any subset).
    model : CompiledModel, optional
        Compiled from ``der`` when not given.
    """

    def __init__(self, der, cfg: dict, sims: dict, tables: dict, model=None, paper: dict | None = None):
        self.der, self.cfg, self.sims, self.tables = der, dict(cfg), dict(sims), dict(tables)
        self._model = model
        self._rest: dict = {}
        # claim id -> the paper's printed value the checks compare with (a correction may permute or re-sign them)
        self.paper = copy.deepcopy(PAPER if paper is None else paper)
        # pads of experiment turning_stroke: the x-gait's ("x", d1 = d2) or the y-gait's ("y", d1 = -d2)
        self.turning_pads = "x"
        # config key -> (value, paper value) of the run's overrides; set by the claims table, read by
        # the cause detectors whose sizes compare with numbers the paper printed for its parameters
        self.differing: dict = {}

    def corrected(self, cfg: dict | None = None, sims: dict | None = None, tables: dict | None = None) -> Evidence:
        """A copy with ``cfg`` updated and ``sims``/``tables`` replaced where given (shares the compiled model).

        The copy keeps the shared quantities (drift averages, slow mode, states at rest) only when
        neither the configuration nor the simulations change.
        """
        new = Evidence(
            self.der,
            self.cfg | (cfg or {}),
            self.sims if sims is None else sims,
            self.tables if tables is None else tables,
            model=self.model,
            paper=self.paper,
        )
        new.turning_pads, new.differing = self.turning_pads, dict(self.differing)
        if not cfg and sims is None:
            new._rest = self._rest
            for k in ("gammas", "drift_avg", "slow_mode"):
                if k in self.__dict__:
                    new.__dict__[k] = self.__dict__[k]
        return new

    def has(self, name: str) -> bool:
        return name == "derivation" or name in self.sims or name in self.tables

    @cached_property
    def model(self):
        return self._model if self._model is not None else compile_model(self.der)

    @cached_property
    def gammas(self) -> dict:
        return gamma_functions(self.der, self.cfg)

    @cached_property
    def drift_avg(self) -> dict:
        # the averages depend on the model and the robot only: a correction that changes the gait's
        # timing (kappa, x_period) reads the ones already computed
        return dict(compiled(drift_averages, self.model, robot=x_gait_robot(self.cfg)))

    @property
    def locked(self) -> float:
        """Length of a locked section (s): ``kappa - (b - a)``."""
        return self.cfg["kappa"] - (self.cfg["active_end"] - self.cfg["active_start"])

    def robot(self, name: str):
        """The robot of an experiment: the x-gait's pads d1 = d2 = d (x-gait, turning stroke), else d1 = -d, d2 = d."""
        x_pads = name.startswith("x_gait") or (name == "turning_stroke" and self.turning_pads == "x")
        return x_gait_robot(self.cfg) if x_pads else y_gait_robot(self.cfg)

    def x_segments(self) -> list[dict]:
        """Net motion of the x-gait's four composite sections a, b, c, d (Sec. 4.5.3), between samples."""
        P = self.cfg["x_period"]
        return [net_motion(self.sims["x_gait"], k * P, (k + 1) * P) for k in range(4)]

    def at_rest(self, name: str, t: float | None = None) -> dict:
        """The state of experiment ``name`` at ``t`` (default: its end) continued to rest, shape locked.

        Returns
        -------
        dict
            ``x, y, theta`` at rest (m, rad), ``t_rest`` (s of continued locking it took) and
            ``speed`` (largest velocity at ``t``, m/s or rad/s); see :func:`.at_rest.continue_to_rest`.
        """
        df = self.sims[name]
        i = len(df) - 1 if t is None else int(np.argmin(np.abs(df.t.to_numpy() - t)))
        key = (name, i)
        if key not in self._rest:
            self._rest[key] = continue_to_rest(self.model, self.robot(name), df.iloc[i], name=f"{name}_at_rest")
        return self._rest[key]

    def x_segments_at_rest(self) -> list[dict]:
        """The x-gait's composite sections a, b, c, d between states continued to rest (Sec. 4.5.4).

        The paper's identities are about states at rest at 0, 30, 60, 90 and 120 s; each boundary
        state is continued with the shape locked until at rest, and the sections' net motions are
        the differences of those rest positions.
        """
        P = self.cfg["x_period"]
        ends = [{"x": 0.0, "y": 0.0, "theta": 0.0}] + [self.at_rest("x_gait", k * P) for k in range(1, 5)]
        return [{k: b[k] - a[k] for k in ("x", "y", "theta")} for a, b in zip(ends, ends[1:])]

    @cached_property
    def slow_mode(self) -> dict:
        """Slowest decay rate (1/s) of the x-gait's drift matrix ``A_D`` (Sec. 4.5.2) at each held shape.

        Returns
        -------
        dict
            ``rates``: held shape ``phi`` (rad) -> slowest rate; ``phi`` and ``rate``: those of the
            last locked section (the gait ends straight, ``phi = phi_from``), the one whose residual
            the gait's end shows; ``slowest``: the smallest rate over all held shapes.
        """
        held = sorted({abs(self.cfg["phi_from"]), abs(self.cfg["phi_to"] - self.cfg["phi_from"])})
        rates = {ph: slowest_rate(self.model, x_gait_robot(self.cfg), ph) for ph in held}
        phi = abs(self.cfg["phi_from"])
        return {"rates": rates, "phi": phi, "rate": rates[phi], "slowest": min(rates.values())}

    @cached_property
    def turning_stroke(self) -> dict:
        """Experiment ``turning_stroke`` (the y-gait's input, Eq. 27, on the x-gait's pads d1 = d2 = d) at rest.

        Returns
        -------
        dict
            ``x, y, theta`` at rest (m, rad), ``t_rest`` (s of continued locking), ``theta_end``
            (rad) at the stroke's last sample and ``t_end`` (s).
        """
        df = self.sims["turning_stroke"]
        rest = self.at_rest("turning_stroke")
        return rest | {"theta_end": float(df.theta.iloc[-1]), "t_end": float(df.t.iloc[-1])}
