"""Gait optimisation (the paper's future work): a faster, or cheaper, rest-to-rest x-gait.

Family searched
---------------
The x-gait of Eq. (30), ``phi = F(t) - F(t - P) - F(t - 2P) + F(t - 3P)`` with
``F = F_{0, T_a, 0, B, s, kappa}`` (Eq. 18), ``kappa = T_a + T_l`` and
``P = 2 kappa`` as in the paper (one cycle lasts ``8 kappa``), on the robot of
Eq. 21 with pads ``d1, d2`` free.  Decision variables and bounds
(:data:`BOUNDS`):

==========  =====================  ===========================================
variable    bounds                 meaning
==========  =====================  ===========================================
``B``       [0.2, 1.5] rad         amplitude of phi (joint angle 2B < pi)
``s``       [2, 20] 1/s            slope of the step (Eq. 17)
``active``  [1, 10] s              active duration ``T_a = b - a``
``locked``  [2, 30] s              locked duration ``T_l = kappa - (b - a)``
``d1, d2``  [-L, L] m              pad positions (on the links)
==========  =====================  ===========================================

Constraints: ``|y Delta| <= 1e-3`` m and ``|theta Delta| <= 1e-3`` rad at the end
of the cycle; the robot at rest at the end (``sqrt(x_dot^2 + y_dot^2 +
(L theta_dot)^2) <= 1e-3`` m/s, the "rest-to-rest" requirement); and
``s T_a / 2 >= 10`` so the logistic reading's jump at the ends of an active
section stays below ``e^-10 B`` (the paper's gait has 12.5).  The optimiser
works to 99 % of each tolerance so the independent re-simulation, whose
integrator differs by ~1e-8, cannot land just outside.

Objectives (minimised): ``x Delta / T`` (net x per unit time, T = 8 kappa) and
``x Delta / E_d`` (net x per joule dissipated); the paper's x-gait moves
towards -x, so "maximise the displacement" means minimise these.  Per unit
energy alone is degenerate (vanishingly small, slow strokes win, at the
bounds), so the energy objective also requires the cycle to go at least as
far as the paper's x-gait: ``x Delta <= x Delta_paper``.

Method: SLSQP (``scipy.optimize.minimize``) on variables scaled to [0, 1],
finite-difference gradients, started from the paper's x-gait.  Each of the
search's evaluations integrates one cycle (final state and dissipated energy
only) with the compiled fixed-step order-8 kernel
:func:`paperrepro.dynamics.final_state.x_final_state` (:func:`evaluate_kernel`;
numba, about 3 ms against 50 ms for LSODA at rtol 1e-8, and more accurate:
within 2e-9 of LSODA at rtol 1e-12 over the bounds, where LSODA at rtol 1e-8
errs by up to 5e-8).  Eq. 16's body-frame coefficients at every stage of the
kernel are read off the model's own right-hand side (:func:`body_rows`), so it
integrates the same equations.  Without numba (or ``method="lsoda"``) each
evaluation is LSODA at rtol 1e-8 (:func:`evaluate`).  The paper's gait and the
optimum are always evaluated by :func:`evaluate` (LSODA) for the result table
and the feasibility verdict.  SLSQP finds a local optimum; the result is
re-simulated independently with the reference integrator
(:func:`paperrepro.dynamics.simulation.simulate`) before it is reported.

The search path is sensitive to the integrator's last digits: the 1e-4
difference steps turn an evaluation error of 1e-8 into a gradient error of
1e-4 (1 in the y constraint's gradient at the paper's gait), so LSODA's and
the kernel's searches take different paths to the same optimum (per unit
time: 7e-5 apart, per unit energy: 2e-6, the same spread as LSODA's own under
a change of BLAS threads).
"""

from __future__ import annotations

import warnings
from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd
from scipy.optimize import minimize

from paperrepro.dynamics import gaits, kernels
from paperrepro.dynamics.kernels import body_rows, x_final_state
from paperrepro.dynamics.simulation import Integrator, final_state, simulate
from paperrepro.model.numeric import CompiledModel, compile_model, load_numeric
from paperrepro.model.robot import Robot
from paperrepro.setup import integrator_from, robot_from

__all__ = [
    "BOUNDS",
    "Design",
    "paper_design",
    "design_gait",
    "design_robot",
    "evaluate",
    "evaluate_kernel",
    "body_rows",
    "optimise_x_gait",
    "OBJECTIVES",
    "TOL_Y",
    "TOL_THETA",
    "TOL_REST",
]

BOUNDS = {
    "B": (0.2, 1.5),
    "s": (2.0, 20.0),
    "active": (1.0, 10.0),
    "locked": (2.0, 30.0),
    "d1": (-1.0, 1.0),  # in units of L
    "d2": (-1.0, 1.0),
}
TOL_Y = 1e-3
TOL_THETA = 1e-3
TOL_REST = 1e-3
EDGE = 10.0
OBJECTIVES = ("time", "energy")
# step controls of the search's kernel (:func:`paperrepro.dynamics.final_state.x_final_state`): active steps of 0.6 tau
# (at least 32), locked steps of at most 1 s, and h rho <= 0.5 everywhere (the decay across a locked section is
# resolved, not only stable: h rho = 3 errs by 1e-5 after a fast stroke)
KERNEL_STEPS = {"active_step": 0.6, "min_steps": 32, "locked_step": 1.0, "hrho": 0.5}


@dataclass(frozen=True)
class Design:
    """One point of the searched gait family (see module docstring; units rad, 1/s, s, s, m, m)."""

    B: float
    s: float
    active: float
    locked: float
    d1: float
    d2: float

    @property
    def kappa(self) -> float:
        return self.active + self.locked

    @property
    def duration(self) -> float:
        """One cycle of the x-gait structure, ``8 kappa`` (s)."""
        return 8.0 * self.kappa

    def snapped(self, dt: float) -> Design:
        """The design with ``locked`` moved (by at most ``dt / 16``) so the cycle is a whole number of ``dt``.

        Simulation tables are sampled every ``dt`` from 0 to the end of the gait.
        """
        n = max(1, round(self.duration / dt))
        locked = n * dt / 8.0 - self.active
        return Design(float(self.B), float(self.s), float(self.active), float(locked), float(self.d1), float(self.d2))


def paper_design(cfg: dict) -> Design:
    """The paper's x-gait (Eq. 30, pads d1 = d2 = d) as a :class:`Design`."""
    return Design(
        cfg["phi_to"] - cfg["phi_from"],
        cfg["slope"],
        cfg["active_end"] - cfg["active_start"],
        cfg["kappa"] - (cfg["active_end"] - cfg["active_start"]),
        cfg["pad"],
        cfg["pad"],
    )


def design_gait(x: Design, kind: str = "logistic") -> gaits.Gait:
    """Eq. (30) with the design's timing and amplitude."""
    g = gaits.x_gait(0.0, x.active, 0.0, x.B, x.s, x.kappa, 2 * x.kappa, x.duration, kind)
    return gaits.Gait(g.steps, g.duration, "optimised_x_gait")


def design_robot(x: Design, cfg: dict) -> Robot:
    """Eq. 21 links with the design's pads."""
    return robot_from(cfg, (x.d1, x.d2))


def evaluate(model: CompiledModel, x: Design, cfg: dict, rtol: float = 1e-8, atol: float = 1e-10) -> dict:
    """Net motion, dissipated energy and end speed of one cycle of design ``x``.

    Returns
    -------
    dict
        ``x, y, theta`` (m, m, rad), ``duration`` (s), ``dissipated`` (J),
        ``end_speed`` (m/s), ``per_time`` (m/s), ``per_energy`` (m/J).
    """
    y = final_state(
        model,
        design_gait(x, cfg["sigmoid"]),
        design_robot(x, cfg),
        name="optimised_x_gait evaluation",
        integrator=Integrator("LSODA", rtol, atol),
    )
    return _cycle_result(y, x, cfg)


def _cycle_result(y, x: Design, cfg: dict) -> dict:
    """:func:`evaluate`'s dict from the end of one cycle of ``x``: ``(x, y, theta)``, three velocities, ``E_d``.

    The velocities are ``(x_dot, y_dot, theta_dot)`` (LSODA) or the body-frame ``(xi_x, xi_y, omega)``
    (kernel); the end speed ``|(v_x, v_y, L omega)|`` is the same in both, since ``|R xi| = |xi|``.
    """
    speed = float(np.sqrt(y[3] ** 2 + y[4] ** 2 + (cfg["half_length"] * y[5]) ** 2))
    return {
        "x": float(y[0]),
        "y": float(y[1]),
        "theta": float(y[2]),
        "duration": x.duration,
        "dissipated": float(y[6]),
        "end_speed": speed,
        "per_time": float(y[0]) / x.duration,
        "per_energy": float(y[0]) / float(y[6]),
    }


def evaluate_kernel(model: CompiledModel, x: Design, cfg: dict) -> dict:
    """:func:`evaluate` with the compiled fixed-step kernel (:func:`paperrepro.dynamics.final_state.x_final_state`).

    Same quantities from the same model (:func:`body_rows`); the kernel's fixed order-8 steps are aligned
    with the gait's breakpoints (:data:`KERNEL_STEPS`).  Against LSODA at rtol 1e-12 over the bounds: within
    2e-9 in ``x, y, theta`` and the end speed (1e-10 at most designs), 2e-10 relative in the dissipated energy
    (``tests/test_optimise.py``).  Between changes of the step counts the result varies smoothly with the
    design, which the finite-difference gradients need.
    """
    s = x_final_state(body_rows(model, design_robot(x, cfg)), design_gait(x, cfg["sigmoid"]), **KERNEL_STEPS)
    return _cycle_result(s, x, cfg)


def _have_numba() -> bool:
    return kernels.HAVE_NUMBA


def meets_constraints(x: Design, e: dict) -> bool:
    """The constraints of the module docstring at tolerance (not the optimiser's 99 % margin)."""
    return bool(
        abs(e["y"]) <= TOL_Y
        and abs(e["theta"]) <= TOL_THETA
        and e["end_speed"] <= TOL_REST
        and x.s * x.active / 2 >= EDGE * (1 - 1e-9)
    )


def _bounds(cfg: dict) -> dict:
    b = dict(BOUNDS)
    b["d1"] = (BOUNDS["d1"][0] * cfg["half_length"], BOUNDS["d1"][1] * cfg["half_length"])
    b["d2"] = (BOUNDS["d2"][0] * cfg["half_length"], BOUNDS["d2"][1] * cfg["half_length"])
    return b


def _search_integrator(method: str, trial=None):
    """The search's evaluation: :func:`evaluate_kernel` (``kernel``, or ``auto`` with numba) or :func:`evaluate`.

    With ``auto``, ``trial(evaluate_kernel)`` is run first (an evaluation of the start): a model the kernel cannot
    take (:func:`body_rows` raises, or its code uses a function numpy lacks) falls back to LSODA with a warning.
    """
    if method not in ("auto", "kernel", "lsoda"):
        raise ValueError(f"method must be auto, kernel or lsoda, got {method!r}")
    if method == "lsoda" or (method == "auto" and not _have_numba()):
        return evaluate
    if method == "auto" and trial is not None:
        try:
            trial(evaluate_kernel)
        except (ValueError, AttributeError, TypeError) as exc:
            warnings.warn(f"optimiser: the compiled kernel does not apply ({exc}); searching with LSODA", stacklevel=3)
            return evaluate
    return evaluate_kernel


def _constraints(evaluation, design, objective: str, start_eval: dict, margin: float = 0.99) -> list:
    """SLSQP's inequality constraints (module docstring) at ``margin`` of each tolerance, on scaled variables."""
    cons = [
        {"type": "ineq", "fun": lambda z: 1.0 - (evaluation(z)["y"] / (margin * TOL_Y)) ** 2},
        {"type": "ineq", "fun": lambda z: 1.0 - (evaluation(z)["theta"] / (margin * TOL_THETA)) ** 2},
        {"type": "ineq", "fun": lambda z: 1.0 - evaluation(z)["end_speed"] / (margin * TOL_REST)},
        {"type": "ineq", "fun": lambda z: design(z).s * design(z).active / 2 / EDGE - 1.0},
    ]
    if objective == "energy":
        cons.append({"type": "ineq", "fun": lambda z: evaluation(z)["x"] / start_eval["x"] - 1.0})
    return cons


def _on_edge(x: Design, slack: float = 1e-6) -> Design:
    """``x`` with ``active`` raised onto the edge condition ``s * active / 2 >= EDGE`` if it misses by < ``slack``.

    SLSQP meets its constraints only to ~1e-7 (relative); without this, round-off in the
    right-hand side decided whether an optimum on the edge counted as feasible.  A design
    further off stays as it is (and is reported infeasible).
    """
    edge = x.s * x.active / 2
    if EDGE * (1 - slack) <= edge < EDGE:
        return replace(x, active=2 * EDGE / x.s)
    return x


def optimise_x_gait(
    model: CompiledModel,
    cfg: dict,
    objective: str = "time",
    maxiter: int = 40,
    start: Design | None = None,
    method: str = "auto",
) -> dict:
    """Optimise the x-gait family for ``objective`` ("time" or "energy") under the constraints.

    Parameters
    ----------
    model, cfg : CompiledModel or GeneratedModel, dict
        Eq. 16 for two links; the run's configuration.
    objective, maxiter, start : str, int, Design
        What to minimise (module docstring), SLSQP's iteration budget, the start (default: the paper's x-gait).
    method : {"auto", "kernel", "lsoda"}
        The search's cycle integrations: the compiled kernel (:func:`evaluate_kernel`), LSODA at rtol 1e-8
        (:func:`evaluate`), or ``auto``: the kernel when numba is installed.

    Returns
    -------
    dict
        ``design`` (:class:`Design`), ``evaluation`` (:func:`evaluate` of it),
        ``start`` and ``start_evaluation``, ``success``, ``message``,
        ``feasible`` (constraints met at the returned design), ``evaluations``
        (number of cycle integrations) and ``history`` (DataFrame, one row per
        evaluation of the search, with its integrator's values).

    Raises
    ------
    ValueError
        If ``objective`` or ``method`` is unknown.
    """
    if objective not in OBJECTIVES:
        raise ValueError(f"objective must be one of {', '.join(OBJECTIVES)}, got {objective!r}")
    x0 = start or paper_design(cfg)
    integrate = _search_integrator(method, lambda f: f(model, x0, cfg))
    bounds = _bounds(cfg)
    names = list(BOUNDS)
    lo = np.array([bounds[k][0] for k in names])
    hi = np.array([bounds[k][1] for k in names])
    z0 = np.clip((np.array([getattr(x0, k) for k in names]) - lo) / (hi - lo), 0, 1)
    cache: dict[bytes, dict] = {}
    history = []

    def design(z) -> Design:
        return Design(*(lo + np.clip(z, 0, 1) * (hi - lo)))

    def evaluation(z) -> dict:
        key = np.asarray(z, float).tobytes()
        if key not in cache:
            d = design(z)
            cache[key] = integrate(model, d, cfg)
            history.append(asdict(d) | cache[key])
        return cache[key]

    key = "per_time" if objective == "time" else "per_energy"
    start_eval = evaluate(model, x0, cfg)
    cons = _constraints(evaluation, design, objective, start_eval)
    base = abs(start_eval[key]) or 1.0
    res = minimize(
        lambda z: evaluation(z)[key] / base,
        z0,
        method="SLSQP",
        bounds=[(0, 1)] * len(names),
        constraints=cons,
        options={"maxiter": maxiter, "ftol": 1e-6, "eps": 1e-4},
    )
    return _outcome(model, cfg, objective, res, design(res.x), (x0, start_eval), history)


def _outcome(model, cfg: dict, objective: str, res, found: Design, start: tuple, history: list) -> dict:
    """:func:`optimise_x_gait`'s result: SLSQP's design on the edge and snapped to ``dt``, evaluated by LSODA."""
    x0, start_eval = start
    best = _on_edge(found).snapped(cfg["dt"])
    out = evaluate(model, best, cfg)
    feasible = meets_constraints(best, out)
    if objective == "energy":
        feasible = feasible and out["x"] <= start_eval["x"] * (1 - 1e-6)
    return {
        "design": best,
        "evaluation": out,
        "start": x0,
        "start_evaluation": start_eval,
        "success": bool(res.success),
        "message": str(res.message),
        "feasible": feasible,
        "evaluations": len(history),
        "history": pd.DataFrame(history),
    }


def result_table(result: dict, objective: str) -> pd.DataFrame:
    """One row per design (the paper's x-gait and the optimum): variables, motion, objectives."""
    rows = []
    for label, d, e in (
        ("paper x-gait", result["start"], result["start_evaluation"]),
        (f"optimum ({objective})", result["design"], result["evaluation"]),
    ):
        rows.append(
            {
                "design": label,
                "objective": objective,
                **asdict(d),
                **e,
                "success": result["success"] if label != "paper x-gait" else "",
                "feasible": result["feasible"] if label != "paper x-gait" else "",
                "evaluations": result["evaluations"] if label != "paper x-gait" else "",
                "message": result["message"] if label != "paper x-gait" else "",
            }
        )
    return pd.DataFrame(rows)


def design_from_row(row) -> Design:
    """The :class:`Design` stored in a row of :func:`result_table`."""
    return Design(*(float(row[k]) for k in BOUNDS))


def resimulate(model: CompiledModel, x: Design, cfg: dict):
    """Independent re-simulation of a design with the reference integrator (dense, every ``dt``)."""
    return simulate(
        model,
        design_gait(x, cfg["sigmoid"]),
        design_robot(x, cfg),
        name="optimised_x_gait",
        dt=cfg["dt"],
        integrator=integrator_from(cfg),
    )


def comparison_table(paper_sim: pd.DataFrame, optimised: dict, cfg: dict) -> pd.DataFrame:
    """``optimisation.csv``: the paper's x-gait beside each optimum, all from re-simulated tables.

    Parameters
    ----------
    paper_sim : pandas.DataFrame
        The ``x_gait`` simulation.
    optimised : dict
        objective -> (result-table row of the optimum, its re-simulation DataFrame).
    cfg : dict
        The run's configuration.

    Returns
    -------
    pandas.DataFrame
        One row per gait: design variables, ``x, y, theta`` (net, m, m, rad),
        ``duration`` (s), ``dissipated`` (J), ``end_speed`` (m/s),
        ``per_time`` (m/s), ``per_energy`` (m/J), the improvement factors over
        the paper's gait, and ``meets_constraints`` judged on the re-simulation.
    """

    def summary(label, d: Design, df: pd.DataFrame, extra: dict) -> dict:
        last = df.iloc[-1]
        e = {
            "x": float(last.x - df.x.iloc[0]),
            "y": float(last.y - df.y.iloc[0]),
            "theta": float(last.theta - df.theta.iloc[0]),
            "duration": float(last.t - df.t.iloc[0]),
            "dissipated": float(last.dissipated - df.dissipated.iloc[0]),
            "end_speed": float(np.sqrt(last.dx**2 + last.dy**2 + (cfg["half_length"] * last.dtheta) ** 2)),
        }
        e["per_time"] = e["x"] / e["duration"]
        e["per_energy"] = e["x"] / e["dissipated"]
        return {"gait": label, **asdict(d), **e, "meets_constraints": meets_constraints(d, e), **extra}

    paper = summary("paper x-gait (Eq. 30)", paper_design(cfg), paper_sim, {"objective": "", "evaluations": ""})
    rows = [paper]
    for objective, (row, df) in optimised.items():
        rows.append(
            summary(
                f"optimum per unit {objective}",
                design_from_row(row),
                df,
                {"objective": objective, "evaluations": row["evaluations"]},
            )
        )
    out = pd.DataFrame(rows)
    out["time_improvement"] = out.per_time / paper["per_time"]
    out["energy_improvement"] = out.per_energy / paper["per_energy"]
    return out


def optimise_from_files(derivation_path, cfg: dict, objective: str, maxiter: int = 40) -> dict[str, pd.DataFrame]:
    """Rule optimise_gait: the optimum's result table and the optimiser's evaluation history.

    ``maxiter`` is the SLSQP iteration budget (config ``optimise_maxiter``, default 40).
    """
    derivation = load_numeric(derivation_path)
    # a generated model takes any parameters; a pickled derivation is specialised to the run's links,
    # with the pads d1, d2 (design variables) left free
    model = compile_model(derivation, design_robot(paper_design(cfg), cfg), free=("d1", "d2"))
    res = optimise_x_gait(model, cfg, objective, maxiter=maxiter)
    return {"result": result_table(res, objective), "history": res["history"]}


def check_from_files(paths: dict, cfg: dict) -> dict[str, pd.DataFrame]:
    """Rule check_optimised_gaits: re-simulate each optimum independently and compare with the paper's gait."""
    derivation = load_numeric(paths["model"])
    optimised, sims = {}, {}
    for objective in OBJECTIVES:
        table = pd.read_csv(paths[f"result_{objective}"])
        row = table.iloc[-1]
        design = design_from_row(row)
        # the optimum's own robot (a pickled derivation: a model specialised to it, nothing shared)
        sims[objective] = resimulate(compile_model(derivation, design_robot(design, cfg)), design, cfg)
        optimised[objective] = (row, sims[objective])
    comp = comparison_table(pd.read_csv(paths["x_gait"]), optimised, cfg)
    return {"time": sims["time"], "energy": sims["energy"], "comparison": comp}
