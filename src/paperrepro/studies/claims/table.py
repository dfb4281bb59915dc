"""``claims.csv`` and ``causes.csv``: every check run, each failing claim assigned one cause, the headline.

Order of assembly: run every catalogued check whose inputs are present; mark the rows whose paper
value assumes parameters the run changed as not judged (status ``qualitative``); then give each
row still ``not_reproduced`` exactly one cause (the first of its candidates a detector found, or
an ``unexplained_<claim>`` row); ``causes.csv`` lists each cause once with the claims it explains.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from paperrepro.catalogue.claims import CHECKS, CLAIM_EXPERIMENTS, CLAIMS, TOLERANCE_RULES, spec
from paperrepro.catalogue.quotes import quote_of
from paperrepro.io import SIMULATION_COLUMNS, read_csv

from .causes import CAUSE_COLUMNS, CAUSE_DETECTORS, unexplained
from .distances import distances_unexplained
from .evidence import Evidence, Outcome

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
    "interpretation",
    "kind",
    "measure",
    "cause",
    "quote",
    "where",
]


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
        "tolerance": f"{out.tolerance:g} ({sp.rule})" if isinstance(out.tolerance, float) else out.tolerance,
        "status": "reproduced" if out.holds else "not_reproduced",
        "interpretation": out.interpretation,
        "kind": sp.kind,
        "measure": sp.measure,
        "cause": "",
        "where": where,
        "quote": quote,
    }


def _detect(ev: Evidence) -> dict:
    found = [detect(ev) for detect in CAUSE_DETECTORS] + [distances_unexplained(ev)]
    return {c["cause_id"]: c for c in found if c}


def claims_table(ev: Evidence, differing: dict | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Every catalogued claim whose inputs are present, judged, with one cause per failing row.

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
    rows, candidates = [], {}
    for sp in CLAIMS:
        if not all(ev.has(r) for r in sp.reads):
            continue
        out = CHECKS[sp.claim_id](ev)
        rows.append(_row(sp, out))
        candidates[sp.claim_id] = out.causes
    claims = _mark_parameter_dependence(pd.DataFrame(rows, columns=CLAIM_COLUMNS), differing or {})
    ev.differing = dict(differing or {})
    found = _detect(ev)
    explained: dict[str, list[str]] = {}
    for i, r in claims.iterrows():
        if r.status != "not_reproduced":
            continue
        hit = next((c for c in candidates[r.claim_id] if c in found), "")
        if not hit and r.kind == "paper":
            hit = f"unexplained_{r.claim_id}"
            found[hit] = unexplained(r.claim_id, r.description)
        claims.at[i, "cause"] = hit
        if hit:
            explained.setdefault(hit, []).append(r.claim_id)
    causes = pd.DataFrame([found[k] | {"claims": "; ".join(v)} for k, v in explained.items()], columns=CAUSE_COLUMNS)
    return claims, causes


def _mark_parameter_dependence(df: pd.DataFrame, differing: dict) -> pd.DataFrame:
    """Claims whose paper value assumes parameters this run changed become ``qualitative`` (not judged)."""
    df = df.copy()
    for i, cid in enumerate(df.claim_id):
        keys = [k for k in spec(cid).depends if k in differing]
        if not keys or df.at[i, "status"] == "qualitative":
            continue
        changed = ", ".join(f"{k} = {differing[k][0]} (paper {differing[k][1]})" for k in keys)
        df.at[i, "interpretation"] = (
            f"not judged: the paper value assumes the paper's parameters and this run changes {changed}; shown for "
            f"comparison (status without the change: {df.at[i, 'status']}). " + df.at[i, "interpretation"]
        )
        df.at[i, "status"], df.at[i, "cause"] = "qualitative", ""
    return df


def _counts(rows: pd.DataFrame) -> dict:
    judged = rows[rows.status != "qualitative"]
    return {
        "total": len(rows),
        "judged": len(judged),
        "reproduced": int((judged.status == "reproduced").sum()),
        "not_judged": int((rows.status == "qualitative").sum()),
    }


def headline(claims: pd.DataFrame, causes: pd.DataFrame, differing: dict | None = None) -> dict:
    """What the report says first: the independent divergences, then the counts.

    Returns
    -------
    dict
        ``divergences`` (cause ids explaining paper rows, in ``causes.csv`` order), ``unexplained``
        (those of them we cannot explain), ``numbers`` / ``statements`` (paper rows with /
        without a printed number) and ``findings``, each ``total, judged, reproduced,
        not_judged``; ``not_reproduced`` paper rows; ``text``, one sentence.
    """
    paper, found = claims[claims.kind == "paper"], claims[claims.kind == "finding"]
    failed = paper[paper.status == "not_reproduced"]
    on_paper = set(failed.cause.fillna(""))
    ids = [c for c in (causes.cause_id if len(causes) else []) if c in on_paper]
    desc = dict(zip(causes.cause_id, causes.description)) if len(causes) else {}
    unexp = [c for c in ids if c.startswith("unexplained") or desc.get(c, "").startswith("unexplained")]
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
    text = (
        f"{len(ids)} independent divergences ({len(unexp)} unexplained) account for the {len(failed)} paper rows "
        f"not reproduced. Reproduced: {numbers['reproduced']} of {numbers['judged']} printed numbers and "
        f"{statements['reproduced']} of {statements['judged']} statements judged; findings of our own: "
        f"{_counts(found)['reproduced']} of {len(found)} hold." + judged
    )
    return {
        "divergences": ids,
        "unexplained": unexp,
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
    from paperrepro.config import differences

    diff = differences(cfg)
    return {"cfg": {k: v for k, v in cfg.items() if k != "run"}, "differing": {k: list(v) for k, v in diff.items()}}


def claims_from_files(paths: dict, values: dict) -> dict:
    """Rule compute_claims: ``{"claims": claims.csv, "causes": causes.csv}`` from the rule's inputs.

    ``paths``: ``derivation`` (pickle), optionally ``model`` (the generated module), the experiments
    of :data:`CLAIM_EXPERIMENTS` and the tables of :data:`paperrepro.catalogue.claims.CLAIM_TABLES`
    by name (any missing one drops the claims that read it); ``values``: :func:`claim_params` of
    the run.
    """
    from paperrepro.catalogue.claims import CLAIM_TABLES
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
        from paperrepro.model.numeric import load_model

        model = load_model(paths["model"]).model
    ev = Evidence(load_derivation(str(paths["derivation"])), dict(values["cfg"]), sims, tables, model=model)
    differing = {k: tuple(v) for k, v in dict(values.get("differing", {})).items()}
    claims, causes = claims_table(ev, differing)
    return {"claims": claims, "causes": causes}
