"""``claims.csv`` and ``causes.csv``: every check run, each failing row attributed to corrections, the headline.

Order of assembly: run every catalogued check whose inputs are present; mark the rows whose paper
value assumes parameters the run changed ``not_judged``; run every correction of
:data:`.corrections.CORRECTIONS` on the rows still failing (or not meaningful) and attribute each to
the smallest set of corrections under which it holds (single corrections first, then sets of those
that move it); a ``paper`` row no set makes hold is ``unexplained`` (with what each correction gave).
Each row's ``verdict`` (:data:`~paperrepro.catalogue.claim_rules.VERDICTS`) is written with the output
contract's ``status`` beside it (:data:`~paperrepro.catalogue.claim_rules.STATUS_OF_VERDICT`).
``causes.csv`` lists each cause once with its rows, the distinct sentences they quote and the causes
it overlaps (its correction changes their rows or theirs change its).
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from paperrepro.catalogue.claim_rules import STATUS_OF_VERDICT, verdicts
from paperrepro.catalogue.claims import CHECKS, CLAIM_EXPERIMENTS, CLAIM_TABLES, CLAIMS, TOLERANCE_RULES, spec
from paperrepro.catalogue.quotes import quote_of
from paperrepro.io import SIMULATION_COLUMNS, read_csv
from paperrepro.model.numeric import load_model

from .causes import CAUSE_COLUMNS, DESCRIBERS, unexplained
from .corrections import CORRECTIONS
from .distances import distances_unexplained
from .evidence import Evidence, Outcome
from .judging import DISTANCES

__all__ = [
    "CLAIM_COLUMNS",
    "claims_table",
    "claims_from_files",
    "claim_params",
    "headline",
    "headline_from_files",
    "tolerance_rules",
]

CLAIM_COLUMNS = [
    "claim_id",
    "section",
    "description",
    "paper_value",
    "reproduced_value",
    "abs_error",
    "rel_error",
    "tolerance",
    "status",
    "verdict",
    "interpretation",
    "kind",
    "measure",
    "cause",
    "quote",
    "where",
]


def verdict_of(out: Outcome) -> str:
    """``not_meaningful``, ``reproduced`` or ``not_reproduced`` (``not_judged`` is set by the run's parameters)."""
    if not out.meaningful:
        return "not_meaningful"
    return "reproduced" if out.holds else "not_reproduced"


def _row(sp, out: Outcome) -> dict:
    pv, rv = out.paper_value, out.reproduced_value
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (pv, rv))
    abs_err = abs(rv - pv) if numeric else np.nan
    where, quote = quote_of(sp.claim_id)
    return {
        "claim_id": sp.claim_id,
        "section": sp.section,
        "description": sp.description,
        "paper_value": pv,
        "reproduced_value": rv,
        "abs_error": abs_err,
        "rel_error": abs_err / abs(pv) if numeric and pv != 0 else np.nan,
        "tolerance": f"{out.tolerance:g} ({sp.tolerance})" if isinstance(out.tolerance, float) else out.tolerance,
        "status": "",
        "verdict": verdict_of(out),
        "interpretation": out.interpretation,
        "kind": sp.kind,
        "measure": sp.measure,
        "cause": "",
        "where": where,
        "quote": quote,
    }


def judge(ev: Evidence, ids=None) -> dict[str, Outcome]:
    """Outcome of every catalogued check (of ``ids`` only, when given) whose inputs ``ev`` has."""
    return {
        sp.claim_id: CHECKS[sp.claim_id](ev)
        for sp in CLAIMS
        if (ids is None or sp.claim_id in ids) and all(ev.has(r) for r in sp.reads)
    }


def _same(a: Outcome, b: Outcome) -> bool:
    """Same verdict and value (numbers to 1e-9 relative)."""
    if verdict_of(a) != verdict_of(b):
        return False
    x, y = a.reproduced_value, b.reproduced_value
    if isinstance(x, (int, float)) and isinstance(y, (int, float)):
        return bool(np.isclose(x, y, rtol=1e-9, atol=0.0, equal_nan=True))
    return str(x) == str(y)


def _value_text(out: Outcome | None) -> str:
    if out is None:
        return "not re-run (it would change what the row reads without recomputing it)"
    v = out.reproduced_value
    v = f"{v:.4g}" if isinstance(v, float) else str(v)
    return f"{v}, {verdict_of(out).replace('_', ' ')}"


def _compose(first: Evidence | None, corrections) -> Evidence | None:
    """``first`` (the first correction applied) with the others applied in turn."""
    ev = first
    for c in corrections:
        ev = c.apply(ev) if ev is not None else None
    return ev


def attribute(ev: Evidence, outcomes: dict[str, Outcome], kinds: dict[str, str]) -> dict:
    """Every correction run on the rows that fail or are not meaningful; each failing row's smallest set.

    Rows are the ``paper`` rows and the findings whose outcome names the causes it bears on.

    Parameters
    ----------
    ev : Evidence
        The run's outputs.
    outcomes : dict
        Claim id -> :class:`Outcome` of the run (the rows judged).
    kinds : dict
        Claim id -> ``paper`` or ``finding``.

    Returns
    -------
    dict
        ``trials``: cause id -> claim id -> Outcome under that correction alone (rows it re-ran);
        ``causes``: claim id -> list of cause ids (the smallest set under which the row holds; empty
        when none does); ``tried``: claim id -> text of what each correction gave.
    """
    # the paper's rows, and the findings that name a cause they bear on (the others are checks of which
    # printed expression a number follows: no correction is meant to change them)
    open_rows = {
        i
        for i, o in outcomes.items()
        if verdict_of(o) in ("not_reproduced", "not_meaningful") and (kinds[i] == "paper" or o.causes)
    }
    trials, applied = {}, {}
    for c in CORRECTIONS:
        applied[c.cause_id] = corrected = c.apply(ev)
        trials[c.cause_id] = {} if corrected is None else judge(corrected, open_rows)
    causes, tried = {}, {}
    by_id = {c.cause_id: c for c in CORRECTIONS}
    for cid in sorted(open_rows, key=list(outcomes).index):
        base = outcomes[cid]
        if not base.meaningful:
            causes[cid] = [c for c in base.causes if c in by_id][:1]
            continue
        singles = [c.cause_id for c in CORRECTIONS if cid in trials[c.cause_id] and trials[c.cause_id][cid].holds]
        tried[cid] = [f"{c.cause_id}: {_value_text(trials[c.cause_id].get(cid))}" for c in CORRECTIONS]
        if singles:
            causes[cid] = singles[:1]
            continue
        moved = [c for c in CORRECTIONS if cid in trials[c.cause_id] and not _same(trials[c.cause_id][cid], base)]
        causes[cid] = []
        for size in range(2, len(moved) + 1):
            hit = next(
                (
                    combo
                    for combo in itertools.combinations(moved, size)
                    if (fixed := _compose(applied[combo[0].cause_id], combo[1:])) is not None
                    and judge(fixed, {cid}).get(cid, base).holds
                ),
                None,
            )
            if hit:
                causes[cid] = [c.cause_id for c in hit]
                break
    return {"trials": trials, "causes": causes, "tried": tried}


def overlaps(attributed: dict[str, list[str]], trials: dict, outcomes: dict[str, Outcome]) -> dict[str, set]:
    """Cause id -> the causes it is not independent of: X and Y overlap when X's correction changes the
    verdict or value of a row of Y's (not also X's), or Y's changes one of X's."""
    rows: dict[str, set] = {}
    for cid, ids in attributed.items():
        for c in ids:
            rows.setdefault(c, set()).add(cid)
    out = {c: set() for c in rows}
    for x in rows:
        for y in rows:
            if x == y:
                continue
            moved = [r for r in rows[y] - rows[x] if r in trials.get(x, {}) and not _same(trials[x][r], outcomes[r])]
            if moved:
                out[x].add(y)
                out[y].add(x)
    return out


def _distinct_sentences(claims: pd.DataFrame, ids) -> int:
    rows = claims.set_index("claim_id")
    return len({str(rows.at[i, "quote"]) or i for i in ids if i in rows.index})


def claims_table(ev: Evidence, differing: dict | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Every catalogued claim whose inputs are present, judged, each failing row attributed to its corrections.

    Parameters
    ----------
    ev : Evidence
        The run's outputs.
    differing : dict, optional
        Config key -> ``(value, paper value)`` for the keys this run changes.

    Returns
    -------
    claims, causes : pandas.DataFrame
        Columns :data:`CLAIM_COLUMNS` and :data:`~.causes.CAUSE_COLUMNS`.
    """
    outcomes = judge(ev)
    rows = [_row(spec(cid), out) for cid, out in outcomes.items()]
    claims = _mark_parameter_dependence(pd.DataFrame(rows, columns=CLAIM_COLUMNS), differing or {})
    ev.differing = dict(differing or {})
    judged = dict(zip(claims.claim_id, claims.verdict))
    kinds = dict(zip(claims.claim_id, claims.kind))
    open_outcomes = {i: o for i, o in outcomes.items() if judged[i] != "not_judged"}
    att = attribute(ev, open_outcomes, kinds)
    attributed: dict[str, list[str]] = {}
    found: dict[str, dict] = {}
    distances: list = []  # distances_unexplained(ev), computed once (it simulates both gaits under each hypothesis)
    for cid, ids in att["causes"].items():
        if ids:
            attributed[cid] = ids
        elif kinds[cid] == "paper":
            if DISTANCES in outcomes[cid].causes and not distances:
                distances.append(distances_unexplained(ev))
            dist = distances[0] if DISTANCES in outcomes[cid].causes else None
            key = DISTANCES if dist else f"unexplained_{cid}"
            if key not in found:
                found[key] = dist or unexplained(cid, spec(cid).description, att["tried"][cid])
            if dist:
                found[key]["hypotheses"] += f" | corrections tried on {cid}, with what each gave: " + "; ".join(
                    att["tried"][cid]
                )
            attributed[cid] = [key]
    for i, r in claims.iterrows():
        claims.at[i, "cause"] = "; ".join(attributed.get(r.claim_id, []))
    claims["status"] = claims.verdict.map(STATUS_OF_VERDICT)
    over = overlaps(attributed, att["trials"], open_outcomes)
    by_id = {c.cause_id: c for c in CORRECTIONS}
    out = []
    for c in [c.cause_id for c in CORRECTIONS] + [k for k in found if k not in by_id]:
        ids = [cid for cid, cs in attributed.items() if c in cs]
        if not ids:
            continue
        row = found[c] if c in found else DESCRIBERS[c](ev)
        kind = by_id[c].kind if c in by_id else "unexplained"
        correction = (
            by_id[c].correction
            if c in by_id
            else f"none of the {len(CORRECTIONS)} corrections tried (each with what it gave under hypotheses)"
        )
        out.append(
            row
            | {
                "kind": kind,
                "correction": correction,
                "claims": "; ".join(ids),
                "n_rows": len(ids),
                "n_sentences": _distinct_sentences(claims, ids),
                "overlaps": "; ".join(sorted(over.get(c, ()))),
            }
        )
    return claims, pd.DataFrame(out, columns=CAUSE_COLUMNS)


def _mark_parameter_dependence(df: pd.DataFrame, differing: dict) -> pd.DataFrame:
    """Claims whose paper value assumes parameters this run changed become ``not_judged``."""
    df = df.copy()
    for i, cid in enumerate(df.claim_id):
        keys = [k for k in spec(cid).depends if k in differing]
        if not keys or df.at[i, "verdict"] == "not_judged":
            continue
        changed = ", ".join(f"{k} = {differing[k][0]} (paper {differing[k][1]})" for k in keys)
        df.at[i, "interpretation"] = (
            f"not judged: the paper value assumes the paper's parameters and this run changes {changed}; shown for "
            f"comparison (verdict without the change: {df.at[i, 'verdict']}). " + df.at[i, "interpretation"]
        )
        df.at[i, "verdict"], df.at[i, "cause"] = "not_judged", ""
    return df


def _counts(rows: pd.DataFrame) -> dict:
    verdict = verdicts(rows)
    return {
        "total": len(rows),
        "judged": int((~verdict.isin(["not_judged", "not_meaningful"])).sum()),
        "reproduced": int((verdict == "reproduced").sum()),
        "not_judged": int((verdict == "not_judged").sum()),
        "not_meaningful": int((verdict == "not_meaningful").sum()),
    }


def headline(claims: pd.DataFrame, causes: pd.DataFrame, differing: dict | None = None) -> dict:
    """What the report says first, computed: the causes, the distinct sentences, then the counts.

    Returns
    -------
    dict
        ``divergences`` (cause ids explaining paper rows, in ``causes.csv`` order), ``unexplained``
        (those of them no correction explains), ``corrections`` / ``misprints`` (ids by kind),
        ``independent`` (no two causes overlap), ``overlapping`` (pairs that do), ``sentences``
        (distinct sentences of the paper among the rows not reproduced), ``numbers`` / ``statements``
        (paper rows with / without a printed number) and ``findings``, each ``total, judged,
        reproduced, not_judged, not_meaningful``; ``not_reproduced`` paper rows; ``text``, one sentence.
    """
    paper, found = claims[claims.kind == "paper"], claims[claims.kind == "finding"]
    failed = paper[verdicts(paper) == "not_reproduced"]
    on_paper = {c for cs in failed.cause.fillna("") for c in str(cs).split("; ") if c}
    # object columns first: an empty column read back from causes.csv is float64, and "" is no float
    causes = causes.reindex(columns=list(dict.fromkeys([*causes.columns, *CAUSE_COLUMNS]))).astype(object).fillna("")
    rows = causes[causes.cause_id.isin(on_paper)]
    ids = list(rows.cause_id)
    kind = {
        c: k or ("unexplained" if c.startswith("unexplained") or str(d).startswith("unexplained") else "correction")
        for c, k, d in zip(rows.cause_id, rows.kind, rows.description)
    }
    unexp = [c for c in ids if kind.get(c) == "unexplained"]
    pairs = sorted(
        {
            tuple(sorted((c, o)))
            for c, ov in zip(rows.cause_id, rows.overlaps)
            for o in str(ov).split("; ")
            if o and o in ids
        }
    )
    quotes = failed["quote"] if "quote" in failed else [""] * len(failed)
    sentences = len({str(q) or i for i, q in zip(failed.claim_id, quotes)})
    numbers, statements = (_counts(paper[paper.measure == m]) for m in ("numeric", "qualitative"))
    not_judged = numbers["not_judged"] + statements["not_judged"]
    judged = (
        ""
        if not not_judged
        else (
            f" This run changes {', '.join(differing or {}) or 'parameters'}: {not_judged} paper rows whose value assumes "
            "the paper's parameters are not judged; the counts are of the rows judged."
        )
    )
    independence = "independent" if not pairs else f"not independent ({len(pairs)} overlapping pairs)"
    text = (
        f"{len(ids)} causes, {independence} ({len(unexp)} unexplained), account for the {len(failed)} paper rows not "
        f"reproduced, {sentences} distinct sentences of the paper. Reproduced: {numbers['reproduced']} of "
        f"{numbers['judged']} printed numbers and {statements['reproduced']} of {statements['judged']} statements "
        f"judged; findings of our own: {_counts(found)['reproduced']} of {len(found)} hold." + judged
    )
    return {
        "divergences": ids,
        "unexplained": unexp,
        "corrections": [c for c in ids if kind.get(c) == "correction"],
        "misprints": [c for c in ids if kind.get(c) == "misprint"],
        "independent": not pairs,
        "overlapping": pairs,
        "sentences": sentences,
        "not_reproduced": len(failed),
        "numbers": numbers,
        "statements": statements,
        "findings": _counts(found),
        "not_judged": not_judged,
        "text": text,
    }


def headline_from_files(claims_path, causes_path, differing: dict | None = None) -> dict:
    """:func:`headline` from ``claims.csv`` and ``causes.csv``."""
    causes = pd.read_csv(causes_path, keep_default_na=False) if causes_path else pd.DataFrame(columns=CAUSE_COLUMNS)
    return headline(pd.read_csv(claims_path, keep_default_na=False), causes, differing)


def tolerance_rules() -> pd.DataFrame:
    """The tolerance rules, once each (for the report)."""
    return pd.DataFrame(
        [{"rule": k, "tolerance": "" if v[0] is None else v[0], "statement": v[1]} for k, v in TOLERANCE_RULES.items()]
    )


def claim_params(cfg: dict) -> dict:
    """The configuration (and how it differs from the paper's) that the claims depend on."""
    from paperrepro.config import differences  # reason: config's YAML and schema loaders, not needed by the job

    diff = differences(cfg)
    return {"cfg": {k: v for k, v in cfg.items() if k != "run"}, "differing": {k: list(v) for k, v in diff.items()}}


def claims_from_files(paths: dict, values: dict) -> dict:
    """Rule compute_claims: ``{"claims": claims.csv, "causes": causes.csv}`` from the rule's inputs.

    ``paths``: ``derivation`` (pickle), optionally ``model`` (the generated module), the experiments
    of :data:`CLAIM_EXPERIMENTS` and the tables of :data:`paperrepro.catalogue.claims.CLAIM_TABLES`
    by name (any missing one drops the claims that read it); ``values``: :func:`claim_params` of
    the run.
    """
    # sympy: here, where the checks run; build_report imports this package for the headline only
    from paperrepro.model.derivation import load_derivation

    # checked reads: a truncated or edited intermediate stops here with the command that rebuilds it
    sims = {
        n: read_csv(paths[n], columns=SIMULATION_COLUMNS, finite=SIMULATION_COLUMNS)
        for n in CLAIM_EXPERIMENTS
        if n in paths
    }
    tables = {n: read_csv(paths[n]) for n in CLAIM_TABLES if n in paths}
    # the numbers (drift averages, push terms) from the generated model when given: no lambdify here
    model = None
    if "model" in paths:
        model = load_model(paths["model"]).model
    ev = Evidence(load_derivation(str(paths["derivation"])), dict(values["cfg"]), sims, tables, model=model)
    differing = {k: tuple(v) for k, v in dict(values.get("differing", {})).items()}
    claims, causes = claims_table(ev, differing)
    return {"claims": claims, "causes": causes}
