"""The causes of the failing rows as corrections one can run: each changes the paper, or our reading of it,
in one stated way, and the rows are judged again under it.

A :class:`Correction` maps the run's :class:`~.evidence.Evidence` to corrected evidence (the printed
values relabelled, a printed formula with mu and nu swapped, the locked sections lengthened and the
gaits simulated again, ...).  :mod:`.claims_csv` re-runs the checks of the failing rows on it: a row is
attributed to the smallest set of corrections under which it holds.  Evidence a correction would
change but does not recompute (a simulation it does not repeat) is dropped from the corrected
evidence, so the checks that read it are not re-run and keep their verdict.

``kind`` is ``correction`` (a systematic change) or ``misprint``: printed terms no systematic
correction explains are replaced, term by term, by the derived ones.  That is a substitution of
our value for the paper's, not a correction, and is counted separately.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

from paperrepro.catalogue.claims import printed_tolerance
from paperrepro.dynamics.simulation import simulate
from paperrepro.model.robot import FIBER
from paperrepro.studies.experiments import build_experiment

from .evidence import DRIFT_AVERAGES, Evidence, printed_drift
from .judging import EQ17, GARBLED, LABELS, LOCK, ROLLER, SWAP, TURNS

__all__ = [
    "Correction",
    "CORRECTIONS",
    "DENOMINATOR",
    "FIG4_SIGN",
    "ERRATUM_FIXES",
    "erratum_fix",
    "locked_for_rest",
]

DENOMINATOR, FIG4_SIGN = "printed_denominator_swap", "fig4_pad_sign"

ERRATUM_FIXES = {
    SWAP: r"after mu and nu swapped",
    DENOMINATOR: r"after sin\^2 and cos\^2 swapped in the denominator$",
    GARBLED: r"no single candidate",
}
"""Cause id -> pattern of the ``derive/erratum.csv`` note of the terms it covers (the erratum's own
symbolic search, :func:`paperrepro.model.erratum.erratum_table`, tried the corrections on each term)."""


@dataclass(frozen=True)
class Correction:
    """One cause as a correction: what it changes (``correction``) and the code that applies it."""

    cause_id: str
    correction: str
    apply: Callable[[Evidence], Evidence | None]
    kind: str = "correction"


def erratum_fix(note: str) -> str:
    """The cause id whose correction makes a printed term agree (its erratum ``note``), or ``""``."""
    for cause, pattern in ERRATUM_FIXES.items():
        if re.search(pattern, str(note)):
            return cause
    return ""


def _fix_terms(cause: str) -> Callable[[Evidence], Evidence | None]:
    def apply(ev: Evidence) -> Evidence | None:
        err = ev.tables.get("erratum")
        if err is None:
            return None
        err = err.copy()
        fixed = err.note.fillna("").map(erratum_fix).eq(cause)
        err["agrees"] = err.agrees.astype(str).eq("True") | fixed
        return ev.corrected(tables=ev.tables | {"erratum": err})

    return apply


def _fig4_sign(ev: Evidence) -> Evidence:
    new = ev.corrected()
    dL = -Fraction(ev.paper["fig4_example"]["dL"])
    new.paper["fig4_example"] = dict(new.paper["fig4_example"]) | {"dL": str(dL)}
    return new


def _quintic(ev: Evidence) -> Evidence | None:
    if ev.cfg.get("sigmoid") == "quintic":
        return None
    keep = {k: v for k, v in ev.tables.items() if k == "erratum"}
    return ev.corrected(cfg={"sigmoid": "quintic"}, sims={}, tables=keep)


def locked_for_rest(ev: Evidence) -> float:
    """Five time constants of the slowest mode of ``A_D`` over the x-gait's held shapes (s), up to 0.1 s."""
    return math.ceil(50.0 / ev.slow_mode["slowest"]) / 10.0


def _lock(ev: Evidence) -> Evidence | None:
    lock = locked_for_rest(ev)
    if ev.locked >= lock or "x_gait" not in ev.sims:
        return None
    grow = lock - ev.locked
    cfg = ev.cfg | {"kappa": ev.cfg["kappa"] + grow, "x_period": ev.cfg["x_period"] + 2 * grow}
    robot, gait, integrator = build_experiment("x_gait", cfg)
    x = simulate(ev.model, gait, robot, name=f"x_gait_locked_{lock:g}s", dt=cfg["dt"], integrator=integrator)
    keep = {k: v for k, v in ev.tables.items() if k == "erratum"}
    # the x-gait only (Sec. 4.5.2 sizes its locked sections): the y-gait's 10 s outlast its own 5 tau_d
    return ev.corrected(cfg=cfg, sims={"x_gait": x}, tables=keep)


def _relabel(ev: Evidence) -> Evidence | None:
    """The paper's drift averages with the labels permuted (fewest labels moved) so that each is ours."""
    paper = printed_drift(ev.paper)
    tol = max(printed_tolerance(v) for v in paper.values())
    keys = list(FIBER)
    fits = [
        perm
        for perm in itertools.permutations(keys)
        if all(abs(abs(ev.drift_avg[k]) - float(paper[p])) <= tol for k, p in zip(keys, perm))
    ]
    if not fits:
        return None
    perm = min(fits, key=lambda pm: sum(a != b for a, b in zip(keys, pm)))
    if list(perm) == keys:
        return None
    new = ev.corrected()
    new.paper |= {DRIFT_AVERAGES[k]: paper[p] for k, p in zip(keys, perm)}
    return new


def _y_pads_turning(ev: Evidence) -> Evidence | None:
    if "y_gait" not in ev.sims:
        return None
    new = ev.corrected(sims=ev.sims | {"turning_stroke": ev.sims["y_gait"]})
    new.turning_pads = "y"
    return new


def _roller_y_gait(ev: Evidence) -> Evidence | None:
    need = {"roller_exact_y_gait", "roller_y_gait", "y_gait"}
    if not need <= set(ev.sims):
        return None
    s = ev.sims
    swapped = {"roller_exact_x_gait": s["roller_exact_y_gait"], "roller_x_gait": s["roller_y_gait"]}
    return ev.corrected(sims=s | swapped)


def _misprints(ev: Evidence) -> Evidence | None:
    return _fix_terms(GARBLED)(ev)


CORRECTIONS: tuple[Correction, ...] = (
    Correction(
        LOCK,
        "lock the x-gait's sections for 5 tau_max, the slowest mode of A_D over the gait",
        _lock,
    ),
    Correction(
        SWAP,
        "swap mu <-> nu in the printed formula (with s^2 <-> c^2 or a sign where the erratum's search needs one more)",
        _fix_terms(SWAP),
    ),
    Correction(DENOMINATOR, "swap sin^2 <-> cos^2 in the printed denominator", _fix_terms(DENOMINATOR)),
    Correction(FIG4_SIGN, "read Fig. 4's d/L = -1/3 with the opposite sign of d", _fig4_sign),
    Correction(EQ17, "read Eq. 17 as a quintic step (C^2 at the interfaces)", _quintic),
    Correction(LABELS, "permute the printed drift averages' labels", _relabel),
    Correction(
        TURNS,
        "restrict 'cannot change its orientation' to the pads d1 = -d2 (Eq. 25)",
        _y_pads_turning,
    ),
    Correction(
        ROLLER,
        "restrict the roller racer's statements to the y-gait (Fig. 12(a)), where it comes to rest",
        _roller_y_gait,
    ),
    Correction(
        GARBLED,
        "none: isolated misprints, counted term by term",
        _misprints,
        kind="misprint",
    ),
)
"""Every correction tried, in the order a row's smallest set is searched (the one that simulates again first:
a set of corrections is applied in this order, and the first of it is computed once per run)."""
