"""The claims as a reader meets them: what reproduces, the causes with their corrections, rows by paper section.

Input is ``analyse/claims.csv`` (columns :data:`paperrepro.studies.claims.CLAIM_COLUMNS`, listed in the README: ``kind`` is
``paper`` or ``finding``, ``measure`` is ``numeric`` or ``qualitative``,
``cause`` the ids of ``analyse/causes.csv`` explaining the row, ``; ``-separated), ``causes.csv`` (``cause_id,
kind, correction, description, evidence, claims``) and ``derive/erratum.csv``.  Every sentence
built here takes its numbers from those tables.
"""

from __future__ import annotations

import re

import pandas as pd
from markupsafe import Markup

from paperrepro.catalogue.claim_rules import verdicts
from paperrepro.catalogue.claims import GROUPS

from .erratum_notes import correction_of
from .inline_math import quote_html, symbols_html
from .tables import fmt

__all__ = [
    "VERDICT_LABEL",
    "paper_section",
    "claims_by_id",
    "claim_groups",
    "verdict_groups",
    "divergences",
    "figure_verdict",
    "top_summary",
]

VERDICT_LABEL = {
    "reproduced": "reproduced",
    "not_reproduced": "not reproduced",
    "not_judged": "not judged",
    "not_meaningful": "not meaningful",
}
"""Badge text per verdict (the one word for each, as in ``claims.csv``'s ``verdict`` with ``_`` read as a
space); ``not_judged`` rows are those whose paper value assumes parameters the run changes."""

FINDING_LABEL = {"supports": "supports the paper", "refutes": "refutes the paper", "": "does not hold"}
"""Badge text of a finding: what it shows about the paper (:func:`finding_badge`)."""

FINDING_BEARING = {
    "engine_agrees_y_gait": "supports",
    "engine_agrees_x_gait": "supports",
    "engine_converges": "supports",
    "roller_exact_y_gait_no_motion": "supports",
    "roller_x_gait_at_rest": "supports",
    "theta_gait_turns": "refutes",
    "printed_y_gait_time_constant": "refutes",
    "printed_fig4_example": "refutes",
    "printed_y_gait_net_y": "refutes",
    "printed_drift_averages": "refutes",
    "printed_drift_higher_second": "refutes",
}
"""Finding id -> what it shows about the paper when it holds (a failing ``supports`` finding refutes it)."""


def finding_badge(claim_id: str, verdict: str) -> tuple[str, str]:
    """``(css class, text)`` of a finding's badge: findings are evidence about the paper, not verdicts on it."""
    if verdict in ("not_judged", "not_meaningful"):
        return verdict, VERDICT_LABEL[verdict]
    bearing = FINDING_BEARING.get(claim_id, "supports")
    if verdict == "reproduced":
        return ("finding-" + bearing), FINDING_LABEL[bearing]
    return ("finding-refutes", FINDING_LABEL["refutes"]) if bearing == "supports" else ("none", FINDING_LABEL[""])


_SECTION_TITLES = [(g.number, g.title) for g in GROUPS] + [("9", "Other")]
"""Report group -> title: the paper's sections the catalogue groups its claims by, in order, then rows of none."""
_EQ_SECTION = [(17, "3"), (22, "4.1"), (23, "4.3"), (25, "4.4"), (28, "4.5")]
_FIG_SECTION = {
    2: "3",
    3: "4.3",
    4: "4.4",
    5: "4.4",
    6: "4.4",
    7: "4.4",
    8: "4.5",
    9: "4.5",
    10: "4.5",
    11: "4.5",
    12: "4.6",
}


def paper_section(section: str) -> str:
    """Report group (``"4.4"``, ...) of a claim from its ``section`` text (``"Sec. 4.4.3"``, ``"Eq. 25"``, ...)."""
    m = re.search(r"Sec\. (\d)(?:\.(\d))?", section)
    if m:
        top = m.group(1) + (f".{m.group(2)}" if m.group(2) else "")
        return {"4.2": "4.1", "3.1": "3", "3.2": "3"}.get(top, top if top in dict(_SECTION_TITLES) else m.group(1))
    if re.search(r"Prop\. 1|Table 1|Lemma", section):
        return "4.3"
    m = re.search(r"Figs?\. (\d+)", section)
    if m and int(m.group(1)) in _FIG_SECTION:
        return _FIG_SECTION[int(m.group(1))]
    m = re.search(r"Eq\. (\d+)", section)
    if m:
        return [s for eq, s in _EQ_SECTION if int(m.group(1)) >= eq][-1] if int(m.group(1)) >= 17 else "3"
    return "9"


def _claim(row, verdict: str) -> dict:
    css, label = (
        finding_badge(row.claim_id, verdict)
        if row.kind == "finding"
        else (verdict, VERDICT_LABEL.get(verdict, verdict))
    )
    return {
        "id": row.claim_id,
        "section": row.section,
        "description": Markup(symbols_html(row.description)),
        "quote": Markup(quote_html(getattr(row, "quote", "") or "")),
        "where": getattr(row, "where", "") or "",
        "paper": Markup(symbols_html(fmt(row.paper_value))),
        "ours": Markup(symbols_html(fmt(row.reproduced_value))),
        "verdict": verdict,
        "badge": css,
        "label": label,
        "tolerance": fmt(row.tolerance),
        "interpretation": Markup(symbols_html(row.interpretation)),
        "abs_error": fmt(row.abs_error),
        "rel_error": fmt(row.rel_error),
        "kind": row.kind,
        "measure": row.measure,
        "cause": row.cause,
    }


def claims_by_id(claims: pd.DataFrame) -> dict:
    return {r.claim_id: _claim(r, v) for r, v in zip(claims.itertuples(index=False), verdicts(claims))}


def claim_groups(claims: pd.DataFrame) -> list[dict]:
    """Claims grouped by paper section (paper's order), each group with its counts."""
    keyed = [
        (paper_section(str(r.section)), _claim(r, v)) for r, v in zip(claims.itertuples(index=False), verdicts(claims))
    ]
    groups = []
    for key, title in _SECTION_TITLES:
        rows = [c for k, c in keyed if k == key]
        if rows:
            n_ok = sum(c["verdict"] == "reproduced" for c in rows)
            groups.append({"key": key, "title": title, "claims": rows, "n": len(rows), "n_ok": n_ok})
    return groups


def _badge(n_ok: int, n: int) -> str:
    if n == 0:
        return "none"
    return "reproduced" if n_ok == n else ("not_reproduced" if n_ok == 0 else "partly")


def _claim_card(title: str, rows: pd.DataFrame, what: str) -> dict:
    verdict = verdicts(rows)
    n, n_ok = len(rows), int((verdict == "reproduced").sum())
    bad = [
        {"href": f"#claim-{r.claim_id}", "text": r.description, "verdict": v}
        for r, v in zip(rows.itertuples(index=False), verdict)
        if v != "reproduced"
    ]
    return {
        "title": title,
        "n": n,
        "n_ok": n_ok,
        "badge": _badge(n_ok, n),
        "what": what,
        "failures": bad,
        "unit": "claims",
    }


def verdict_groups(claims: pd.DataFrame, err: pd.DataFrame) -> list[dict]:
    """The four verdicts at the top: the paper's numbers, its printed formulas, its qualitative claims, our findings."""
    paper = claims[claims.kind == "paper"]
    cards = [
        _claim_card("The paper's numbers", paper[paper.measure == "numeric"], "numbers printed in the paper"),
        None,
        _claim_card("Its qualitative claims", paper[paper.measure != "numeric"], "statements checked by computation"),
        _claim_card("Our findings beyond the paper", claims[claims.kind != "paper"], "checks of our own"),
    ]
    agrees = err.agrees.astype(str) == "True"
    wrong = err[~agrees]
    fixes = wrong.note.map(correction_of).value_counts()
    cards[1] = {
        "title": "Its printed formulas",
        "n": len(err),
        "n_ok": int(agrees.sum()),
        "what": "printed expressions",
        "badge": _badge(int(agrees.sum()), len(err)),
        "unit": "expressions",
        "failures": [
            {"href": "#erratum", "text": f"{k}: {v} expression{'s' if v > 1 else ''}", "verdict": "not_reproduced"}
            for k, v in fixes.items()
        ],
    }
    return cards


def _split_ids(text: str) -> list[str]:
    return [t for t in re.split(r"[;,\s]+", str(text)) if t]


def _link_evidence(text: str) -> Markup:
    """``text`` with its symbols typeset (:func:`symbols_html`) and the report sections it names linked."""
    out = symbols_html(str(text))
    out = re.sub(
        r"\b(?:fig|Fig\. ?)(\d{1,2})\b", lambda m: f'<a href="#fig{int(m.group(1)):02d}">{m.group(0)}</a>', out
    )
    for word, anchor in (
        ("erratum", "erratum"),
        ("sensitivity", "sensitivity"),
        ("roller_convergence", "roller"),
        ("optimisation", "optimisation"),
        ("symmetry", "prop1"),
    ):
        out = re.sub(rf"\b({word}(?:\.csv)?)\b", rf'<a href="#{anchor}">\1</a>', out, count=1)
    return Markup(out)


def divergences(claims: pd.DataFrame, causes: pd.DataFrame | None, err: pd.DataFrame) -> list[dict]:
    """One entry per cause of a divergence: what it is, the claims it explains (links), its evidence.

    With ``causes.csv``: its rows (those explaining at least one claim not reproduced come first).
    Without it: failing claims grouped by their ``cause`` column, or one entry per failing claim.
    The printed formulas that disagree are summarised per correction, linked to the erratum.
    """
    failing = claims[verdicts(claims) == "not_reproduced"]
    by_id = claims_by_id(claims)
    out = []
    if causes is not None and len(causes):
        for r in causes.fillna("").itertuples(index=False):
            ids = [i for i in _split_ids(r.claims) if i in by_id] or list(failing.claim_id[failing.cause == r.cause_id])
            hyp = str(getattr(r, "hypotheses", "") or "")
            out.append(
                {
                    "title": Markup(symbols_html(r.description)),
                    "correction": Markup(symbols_html(str(getattr(r, "correction", "") or ""))),
                    "cause": r.cause_id,
                    "size": Markup(symbols_html(getattr(r, "size", "") or "")),
                    "evidence": _link_evidence(r.evidence),
                    "hypotheses": [Markup(symbols_html(h)) for h in hyp.split(" | ") if h and h != "none tried"],
                    "claims": [by_id[i] for i in ids],
                }
            )
        explained = {c["id"] for d in out for c in d["claims"]}
        rest = failing[~failing.claim_id.isin(explained)]
    else:
        for cause, g in failing[failing.cause != ""].groupby("cause", sort=False):
            out.append({"title": cause, "cause": cause, "evidence": "", "claims": [by_id[i] for i in g.claim_id]})
        rest = failing[failing.cause == ""]
    for r in rest.itertuples(index=False):
        first = re.split(r"(?<=\.)\s", r.interpretation, maxsplit=1)[0]
        out.append(
            {
                "title": Markup(symbols_html(r.description)),
                "cause": "",
                "evidence": _link_evidence(first),
                "claims": [by_id[r.claim_id]],
            }
        )
    # as the top lists them: unexplained first, then by the number of failing claims each explains
    out.sort(
        key=lambda d: (
            not any(c["verdict"] == "not_reproduced" for c in d["claims"]),
            not str(d["title"]).startswith("unexplained"),
            -sum(c["verdict"] == "not_reproduced" for c in d["claims"]),
        )
    )
    wrong = err[err.agrees.astype(str) != "True"].reset_index()
    for k, (fix, g) in enumerate(wrong.groupby(wrong.note.map(correction_of), sort=False)):
        links = [
            {"href": f"#err-{int(i)}", "text": Markup(symbols_html(f"{r.location} {r.term}"))}
            for i, r in zip(g["index"], g.itertuples())
        ]
        out.append(
            {
                "title": f"Printed formulas: {fix}",
                "cause": f"erratum-{k + 1}",
                "evidence": "",
                "claims": [],
                "formulas": links,
            }
        )
    return out


def figure_verdict(claim_ids: list[str], by_id: dict) -> dict:
    """``reproduced`` only if every claim the figure supports is; else partly / not; ``none`` without claims."""
    found = [by_id[c]["verdict"] for c in claim_ids if c in by_id]
    n, n_ok = len(found), sum(v == "reproduced" for v in found)
    badge = _badge(n_ok, n)
    text = {
        "reproduced": "reproduced",
        "not_reproduced": "not reproduced",
        "none": "no claim checked",
        "partly": f"partly reproduced ({n_ok} of {n} claims)",
    }[badge]
    return {"badge": badge, "text": text}


def _quote_of(claims: pd.DataFrame, ids: list[str]) -> tuple[str, str, str]:
    """``(claim id, quote, where)`` of the first of ``ids`` with a quote of the paper."""
    rows = claims.set_index("claim_id")
    for cid in ids:
        if cid in rows.index and str(rows.at[cid, "quote"] or "").strip():
            return cid, str(rows.at[cid, "quote"]), str(rows.at[cid, "where"])
    return (ids[0] if ids else ""), "", ""


def _count(rows: pd.DataFrame) -> dict:
    verdict = verdicts(rows)
    judged = verdict[~verdict.isin(["not_judged", "not_meaningful"])]
    return {"n": len(judged), "ok": int((judged == "reproduced").sum()), "not_judged": len(rows) - len(judged)}


def top_summary(claims: pd.DataFrame, causes: pd.DataFrame | None, err: pd.DataFrame, differing: dict) -> dict:
    """The report's first screen: what reproduces, then the causes, one line each, then the counts.

    Each line is a row of ``causes.csv`` that explains at least one failing ``paper`` row of
    ``claims.csv``: the paper's words (the quote of its lead claim), the paper's value, ours, the
    difference and the correction that removes it, all as written there.  Corrections come first,
    by the number of paper rows each explains, then the isolated misprints, then the unexplained.

    Parameters
    ----------
    claims, causes, err : pandas.DataFrame
        ``claims.csv``, ``causes.csv`` (or None) and ``derive/erratum.csv``.
    differing : dict
        Config key -> ``(value, paper value)`` for the keys the run changes (empty for the paper run).

    Returns
    -------
    dict
        ``rows`` (dicts: ``cause``, ``quote``, ``where``, ``claim``, ``paper``, ``ours``,
        ``difference``, ``description``, ``correction``, ``kind``, ``n_claims``, ``unexplained``),
        ``reproduces`` (:func:`what_reproduces`), ``headline`` (:func:`paperrepro.studies.claims.headline`),
        ``n_unexplained``,
        ``counts`` (``numbers``, ``statements``, ``findings``, ``formulas``: ``n``, ``ok``,
        ``not_judged``), ``not_judged`` and ``differing``.
    """
    paper = claims[claims.kind == "paper"]
    failing = paper[verdicts(paper) == "not_reproduced"]
    rows = []
    if causes is not None and len(causes):
        for r in causes.fillna("").itertuples(index=False):
            ids = [i for i in _split_ids(r.claims) if i in set(failing.claim_id)]
            if not ids:
                continue
            lead = [str(getattr(r, "lead_claim", ""))] if str(getattr(r, "lead_claim", "")) in ids else []
            cid, quote, where = _quote_of(claims, lead + ids)
            rows.append(
                {
                    "cause": r.cause_id,
                    "claim": cid,
                    "quote": Markup(quote_html(quote)) if quote else "",
                    "quote_text": quote,
                    "where": where,
                    "paper": Markup(symbols_html(getattr(r, "paper_value", ""))),
                    "ours": Markup(symbols_html(getattr(r, "ours", ""))),
                    "difference": Markup(symbols_html(getattr(r, "difference", ""))),
                    "description": Markup(symbols_html(r.description)),
                    "description_text": str(r.description),
                    "title_text": str(getattr(r, "title", "") or r.cause_id),
                    "title": Markup(symbols_html(getattr(r, "title", "") or r.cause_id.replace("_", " "))),
                    "correction": Markup(symbols_html(str(getattr(r, "correction", "") or ""))),
                    "kind": str(getattr(r, "kind", "") or ""),
                    "n_claims": len(ids),
                    "unexplained": str(getattr(r, "kind", "")) == "unexplained"
                    or r.cause_id.startswith("unexplained")
                    or str(r.description).startswith("unexplained"),
                }
            )
    rows.sort(key=lambda d: (d["unexplained"], d["kind"] == "misprint", -d["n_claims"]))
    agrees = err.agrees.astype(str) == "True"
    counts = {
        "numbers": _count(paper[paper.measure == "numeric"]),
        "statements": _count(paper[paper.measure != "numeric"]),
        "findings": _count(claims[claims.kind != "paper"]),
        "formulas": {"n": len(err), "ok": int(agrees.sum()), "not_judged": 0},
    }
    from paperrepro.studies.claims import headline  # reason: the package registers every check and its models

    head = headline(claims, causes if causes is not None else pd.DataFrame(columns=["cause_id"]), differing)
    return {
        "rows": rows,
        "reproduces": what_reproduces(claims),
        "headline": head,
        "n_unexplained": sum(d["unexplained"] for d in rows),
        "n_failing": len(failing),
        "counts": counts,
        "not_judged": int((verdicts(paper) == "not_judged").sum()),
        "differing": differing,
    }


def _value(claims: pd.DataFrame, cid: str):
    rows = claims.set_index("claim_id")
    return rows.at[cid, "reproduced_value"] if cid in rows.index else None


def _verdict(claims: pd.DataFrame, cid: str) -> str:
    rows = claims.assign(verdict=verdicts(claims)).set_index("claim_id")
    return str(rows.at[cid, "verdict"]) if cid in rows.index else ""


def what_reproduces(claims: pd.DataFrame) -> list[dict]:
    """The sentences of the first paragraph: what reproduces, each with its number from ``claims.csv``.

    Returns
    -------
    list of dict
        ``text`` (with numbers), ``claim`` (anchor id), ``ok`` (the rows it rests on are reproduced);
        only the sentences whose rows this run has.
    """
    by = claims.set_index("claim_id")

    def interp(cid: str) -> str:
        return str(by.at[cid, "interpretation"]) if cid in by.index else ""

    out = []
    if {"two_directions", "y_gait_net_x_theta"} <= set(by.index):
        y = re.search(r"y-gait: along y ([+-][\d.]+) m", interp("two_directions"))
        x = re.search(r"x-gait at rest: along x ([+-][\d.]+) m, off ([-\d.e+]+) m", interp("two_directions"))
        off = float(by.at["y_gait_net_x_theta", "reproduced_value"])
        if y and x:
            frac = abs(float(x.group(2))) / abs(float(x.group(1)))
            out.append(
                {
                    "text": f"the y-gait moves the robot {abs(float(y.group(1))):.3f} m along y with x and θ "
                    + ("exactly 0" if off == 0 else f"within {off:.0e} of 0")
                    + f", and the x-gait {abs(float(x.group(1))):.3f} m along x with {frac:.1%} of it off "
                    "the axis",
                    "claim": "two_directions",
                    "ok": _verdict(claims, "two_directions") == "reproduced",
                }
            )
    prop = [c for c in ("prop1_x_even", "prop1_y_odd", "prop1_theta_odd") if c in by.index]
    if prop:
        worst = max(float(by.at[c, "reproduced_value"]) for c in prop)
        out.append(
            {
                "text": "Proposition 1 holds: x is even, y and θ odd under the reversed input ("
                + ("residuals exactly 0" if worst == 0 else f"largest residual {worst:.0e}")
                + ")",
                "claim": prop[0],
                "ok": all(_verdict(claims, c) == "reproduced" for c in prop),
            }
        )
    if "drift_mechanism" in by.index:
        nets = re.findall(r"(\d+) times: ([\d.]+)", interp("drift_mechanism"))
        if nets:
            out.append(
                {
                    "text": "drift is what moves the robot: the y-gait slowed "
                    + ", ".join(f"{k}×" for k, _ in nets)
                    + " moves it "
                    + ", ".join(f"{v}" for _, v in nets)
                    + " m",
                    "claim": "drift_mechanism",
                    "ok": _verdict(claims, "drift_mechanism") == "reproduced",
                }
            )
    if "webots_identical_motion" in by.index:
        out.append(
            {
                "text": f"an independent engine (MuJoCo) ends both gaits within "
                f"{float(by.at['webots_identical_motion', 'reproduced_value']):.0e} m of our integration of Eq. 16",
                "claim": "webots_identical_motion",
                "ok": _verdict(claims, "webots_identical_motion") == "reproduced",
            }
        )
    return out
