"""The one divergence we cannot explain: the printed distances 0.372 (y-gait) and -0.452 (x-gait).

Ours are within a few per cent.  :func:`distances_unexplained` lists every hypothesis tried with
what it gives, each computed from the run: the readings of Eq. 17 and the slope ``s`` (the
sensitivity study), the locked duration, the printed Eq. 26, the model with ``mu`` and ``nu``
swapped, the pads mirrored (``d -> -d``) and the x-gait judged at rest.  None gives both numbers.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from paperrepro.catalogue.claims import PAPER, printed_tolerance
from paperrepro.dynamics.simulation import final_state
from paperrepro.setup import x_gait_from, x_gait_robot, y_gait_from, y_gait_robot
from paperrepro.studies.quantities import net_motion, y_equation_net

from .judging import DISTANCES

__all__ = ["distances_unexplained", "hypotheses"]


def _pair(y: float, x: float) -> str:
    return f"y {abs(y):.4f}, x {x:+.4f}"


def _crossings(d: pd.DataFrame, target: float) -> list[float]:
    s, v = d.value.astype(float).to_numpy(), d.result.to_numpy() - target
    return [
        float(s[i] - v[i] * (s[i + 1] - s[i]) / (v[i + 1] - v[i])) for i in range(len(s) - 1) if v[i] * v[i + 1] <= 0
    ]


def _factor(sens: pd.DataFrame, factor: str) -> dict[str, pd.DataFrame]:
    return {
        q: sens[(sens.factor == factor) & (sens.quantity == q)].sort_values(
            "value", key=lambda c: pd.to_numeric(c, errors="coerce")
        )
        for q in ("y_gait_net_y", "x_gait_net_x")
    }


def _sensitivity_hypotheses(sens: pd.DataFrame | None) -> list[str]:
    if sens is None:
        return []
    out = []
    q = _factor(sens, "sigmoid")
    if len(q["y_gait_net_y"]):
        pairs = dict(zip(q["x_gait_net_x"].value, q["x_gait_net_x"].result))
        out.append(
            "Eq. 17 read as "
            + "; ".join(
                f"'{v}': {_pair(r, pairs.get(v, np.nan))}"
                for v, r in zip(q["y_gait_net_y"].value, q["y_gait_net_y"].result)
            )
        )
    q = _factor(sens, "s")
    if len(q["y_gait_net_y"]) >= 2:
        grid = q["y_gait_net_y"].value.astype(float).to_numpy()

        def at(name, s):
            return float(np.interp(s, grid, q[name].result.to_numpy()))

        sy = _crossings(q["y_gait_net_y"], float(PAPER["y_gait_net_y"]))
        sx = _crossings(q["x_gait_net_x"], float(PAPER["x_gait_net_x"]))
        ys = "; ".join(f"s = {s:.2f} 1/s gives y 0.372 with x {at('x_gait_net_x', s):+.4f}" for s in sy) or "none"
        xs = "; ".join(f"s = {s:.2f} 1/s gives x -0.452 with y {at('y_gait_net_y', s):.4f}" for s in sx) or "none"
        out.append(f"slope s of Eq. 17 over {grid.min():g}-{grid.max():g} 1/s: {ys}; {xs}")
    q = _factor(sens, "locked_duration")
    if len(q["y_gait_net_y"]):
        y, x = q["y_gait_net_y"], q["x_gait_net_x"]
        out.append(
            f"locked duration {y.value.astype(float).min():g}-{y.value.astype(float).max():g} s: y "
            f"{y.result.min():.4f}-{y.result.max():.4f}, x {x.result.min():+.4f} to {x.result.max():+.4f}"
        )
    return out


def _model_hypotheses(ev) -> list[str]:
    p = ev.cfg
    yg, xg = y_gait_from(p), x_gait_from(p)

    def both(ry, rx) -> str:
        return _pair(final_state(ev.model, yg, ry)[1], final_state(ev.model, xg, rx)[0])

    swap = {"mu": p["nu"], "nu": p["mu"]}
    mirrored = (y_gait_robot(p).replace(d=(p["pad"], -p["pad"])), x_gait_robot(p).replace(d=-p["pad"]))
    printed = abs(y_equation_net(yg, *ev.gammas["printed"]))
    return [
        f"mu and nu swapped in the model (mu = {p['nu']:g}, nu = {p['mu']:g}): "
        + both(y_gait_robot(p).replace(**swap), x_gait_robot(p).replace(**swap)),
        f"the printed Gamma_d, Gamma_p of Eq. 26 in the y equation: y {printed:.4f}",
        "pads mirrored (d -> -d): " + both(*mirrored),
        _pad_offsets(ev, both),
        f"the x-gait judged at rest instead of at 120 s: x {ev.at_rest('x_gait')['x']:+.4f}",
    ]


_PAD_SCALES = (0.8, 0.9, 1.0, 1.1, 1.2)  # pad distance d as a multiple of the run's, both gaits


def _pad_offsets(ev, both) -> str:
    """The pad distance d (m) at which each printed distance is met, by interpolation over :data:`_PAD_SCALES`."""
    p = ev.cfg
    d = [k * p["pad"] for k in _PAD_SCALES]
    y = [abs(final_state(ev.model, y_gait_from(p), y_gait_robot(p | {"pad": v}))[1]) for v in d]
    x = [final_state(ev.model, x_gait_from(p), x_gait_robot(p | {"pad": v}))[0] for v in d]
    table = pd.DataFrame({"value": d, "y": y, "x": x})
    parts = []
    for col, other, target, label in (("y", "x", PAPER["y_gait_net_y"], "y"), ("x", "y", PAPER["x_gait_net_x"], "x")):
        hits = _crossings(table.rename(columns={col: "result"}), float(target))
        at = [float(np.interp(h, table.value, table[other])) for h in hits]
        parts.append(
            "; ".join(f"d = {h:.3f} m gives {label} {target} with {other} {a:+.4f}" for h, a in zip(hits, at))
            or f"no d gives {label} {target}"
        )
    return f"pad distance d over {min(d):g}-{max(d):g} m (both gaits): " + "; ".join(parts)


def hypotheses(ev) -> list[str]:
    """Every hypothesis tried for the two printed distances, with what it gives (m)."""
    return _sensitivity_hypotheses(ev.tables.get("sensitivity")) + _model_hypotheses(ev)


def distances_unexplained(ev) -> dict | None:
    """The unexplained row of ``causes.csv``, when either printed distance is not reproduced."""
    if not {"y_gait", "x_gait"} <= set(ev.sims):
        return None
    y = abs(net_motion(ev.sims["y_gait"])["y"])
    x = net_motion(ev.sims["x_gait"])["x"]
    py, px = float(PAPER["y_gait_net_y"]), float(PAPER["x_gait_net_x"])
    if abs(y - py) <= printed_tolerance(PAPER["y_gait_net_y"]) and abs(x - px) <= printed_tolerance(
        PAPER["x_gait_net_x"]
    ):
        return None
    dy, dx = (y - py) / abs(py), (abs(x) - abs(px)) / abs(px)
    return {
        "cause_id": DISTANCES,
        "title": "unexplained: both printed distances",
        "description": "unexplained: the printed net distances of the two gaits are not reproduced, and no reading "
        "of the paper we tried gives both",
        "size": f"y-gait {y:.4f} vs 0.372 ({dy:+.1%}); x-gait {x:+.4f} vs -0.452 ({dx:+.1%} in magnitude)",
        "lead_claim": "y_gait_net_y",
        "paper_value": f"{PAPER['y_gait_net_y']}; {PAPER['x_gait_net_x']} m",
        "ours": f"{y:.3f}; {x:+.3f} m",
        "difference": f"{dy:+.1%}; {dx:+.1%}",
        "evidence": "simulate/y_gait.csv, simulate/x_gait.csv; analyse/sensitivity.csv; the models below",
        "hypotheses": " | ".join(hypotheses(ev)),
    }
