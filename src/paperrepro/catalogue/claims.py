"""The claims catalogue (standard library only): the entries of ``catalogue/data/claims.toml``, validated, as
:class:`~.claim_rules.ClaimSpec` objects, and the registry of their check functions.

The data file lists every claim of the paper we check and our own findings, grouped by the paper's
sections in the paper's order; its header describes the fields.  This module reads it once (``tomllib``)
and refuses, with the entry and the field named, an unknown field, a missing one, a duplicate id, a
tolerance rule :data:`TOLERANCE_RULES` does not state, an input the rule ``compute_claims`` does not
read, or an unknown ``kind``, ``measure`` or key set.  The checks live in
:mod:`paperrepro.studies.claims`, one small function per claim, attached with :func:`check` by the
name the entry gives (its ``check`` field, by default its id); :func:`verify_checks` names the entries
left without one.  The workflow reads :data:`CLAIM_EXPERIMENTS` and :data:`CLAIM_TABLES` at parse time
for the inputs of rule ``compute_claims``.

Vocabulary
----------
``kind``
    ``paper``: a statement the paper makes; ``finding``: a check of our own (about our models or
    about which of the paper's expressions one of its numbers follows).
``measure``
    ``numeric``: the paper prints a number (``0.372``, ``= 0``), compared at its printed precision;
    ``qualitative``: a definite statement without a printed number (an equality of symbols, a sign,
    "larger", "no solution", "verified"), checked by a computation that can fail.
``depends``
    config keys whose paper values the claim's expected outcome assumes: a run that changes one of
    them shows the claim for comparison (verdict ``not_judged``) instead of judging it.  Statements
    that hold for any parameters (symmetries, the sign of Gamma_d, the structure of the inputs)
    depend on none and are judged in every run.
``tolerance``
    the tolerance rule applied by code, stated once in :data:`TOLERANCE_RULES`.
``value``
    the paper's printed value as printed, in the entry of the claim that states it;
    :data:`PAPER` maps claim ids to them (a check reads them from ``Evidence.paper``, which a
    correction may relabel).
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from .claim_rules import KINDS, MEASURES, TOLERANCE_RULES, ClaimSpec, printed_tolerance, rule_tolerance

__all__ = [
    "CATALOGUE_FILE",
    "CatalogueError",
    "Catalogue",
    "Group",
    "ClaimSpec",
    "CLAIMS",
    "GROUPS",
    "CHECKS",
    "PAPER",
    "TOLERANCE_RULES",
    "CLAIM_EXPERIMENTS",
    "CLAIM_TABLES",
    "check",
    "load_catalogue",
    "parse_catalogue",
    "printed_tolerance",
    "rule_tolerance",
    "spec",
    "verify_checks",
]

CATALOGUE_FILE = Path(__file__).with_name("data") / "claims.toml"
"""The data file of the catalogue."""

FIELDS = (
    "id",
    "check",
    "section",
    "kind",
    "measure",
    "tolerance",
    "value",
    "description",
    "where",
    "quote",
    "depends",
    "reads",
    "perturbation",
)
"""The fields an entry may have."""
REQUIRED = ("id", "section", "kind", "measure", "tolerance", "description", "perturbation")
"""The fields every entry has (a ``paper`` claim has ``where`` and ``quote`` too)."""
DERIVATION = "derivation"
"""The input that is the symbolic derivation (not a file of :data:`CLAIM_TABLES`)."""


class CatalogueError(ValueError):
    """The catalogue's data file is not valid: the message names the entry and what is wrong."""


@dataclass(frozen=True)
class Group:
    """One section of the paper: its number (``"4.4"``), title and the ids of its claims, in the file's order."""

    number: str
    title: str
    claims: tuple[str, ...]


@dataclass(frozen=True)
class Catalogue:
    """The validated content of the data file."""

    claims: tuple[ClaimSpec, ...]
    groups: tuple[Group, ...]
    experiments: tuple[str, ...]
    tables: dict[str, str]


def _text(value) -> str:
    """Whitespace collapsed to single spaces (long description and quote strings wrap in the file)."""
    return re.sub(r"\s+", " ", str(value)).strip()


def _frozen(value):
    """Arrays as tuples, at every depth (a printed value is compared, never changed in place)."""
    if isinstance(value, list):
        return tuple(_frozen(v) for v in value)
    if isinstance(value, dict):
        return {k: _frozen(v) for k, v in value.items()}
    return value


def _expand(keys, key_sets: dict, where: str) -> tuple[str, ...]:
    """Config keys, each name of ``key_sets`` (upper case) replaced by its keys, in order."""
    out: list[str] = []
    for k in keys:
        if k.isupper():
            if k not in key_sets:
                raise CatalogueError(f"{where}: unknown key set {k!r} in depends (key sets: {', '.join(key_sets)})")
            out += _expand(key_sets[k], key_sets, where)
        else:
            out.append(k)
    return tuple(out)


def _entry(raw: dict, group: str, key_sets: dict, readable: set, where: str) -> ClaimSpec:
    """One entry checked and built."""
    unknown = sorted(set(raw) - set(FIELDS))
    if unknown:
        raise CatalogueError(f"{where}: unknown field {', '.join(map(repr, unknown))} (fields: {', '.join(FIELDS)})")
    missing = [f for f in REQUIRED if f not in raw]
    if raw.get("kind") == "paper":
        missing += [f for f in ("where", "quote") if f not in raw]
    if missing:
        raise CatalogueError(f"{where}: missing field {', '.join(map(repr, missing))}")
    for name, allowed in (("kind", KINDS), ("measure", MEASURES), ("tolerance", tuple(TOLERANCE_RULES))):
        if raw[name] not in allowed:
            raise CatalogueError(
                f"{where}: {name} {raw[name]!r} is not one of {', '.join(allowed)}"
                + (
                    " (a new rule is stated once in catalogue/claim_rules.py TOLERANCE_RULES)"
                    if name == "tolerance"
                    else ""
                )
            )
    if raw["kind"] != "paper" and ("quote" in raw or "where" in raw):
        raise CatalogueError(f"{where}: a {raw['kind']} quotes no sentence of the paper (no where, no quote)")
    reads = tuple(raw.get("reads", ()))
    if set(reads) - readable:
        raise CatalogueError(
            f"{where}: reads {', '.join(sorted(set(reads) - readable))}, which rule compute_claims does not read "
            "([inputs] experiments and tables, or derivation)"
        )
    return ClaimSpec(
        claim_id=raw["id"],
        section=raw["section"],
        kind=raw["kind"],
        measure=raw["measure"],
        tolerance=raw["tolerance"],
        description=_text(raw["description"]),
        depends=_expand(raw.get("depends", ()), key_sets, where),
        reads=reads,
        where=raw.get("where", ""),
        quote=_text(raw.get("quote", "")),
        value=_frozen(raw.get("value")),
        check=raw.get("check", raw["id"]),
        perturbation=_text(raw["perturbation"]),
        group=group,
    )


def parse_catalogue(text: str, source: str = "claims.toml") -> Catalogue:
    """The catalogue of the TOML ``text``, validated (:class:`CatalogueError` names the entry and the problem)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise CatalogueError(f"{source}: {err}") from None
    unknown = sorted(set(data) - {"inputs", "key_sets", "group"})
    if unknown:
        raise CatalogueError(
            f"{source}: unknown table {', '.join(map(repr, unknown))} (tables: inputs, key_sets, group)"
        )
    inputs = data.get("inputs", {})
    experiments, tables = tuple(inputs.get("experiments", ())), dict(inputs.get("tables", {}))
    readable = {DERIVATION, *experiments, *tables}
    claims, groups, seen = [], [], {}
    for g in data.get("group", []):
        if set(g) - {"number", "title", "claim"} or not {"number", "title"} <= set(g):
            raise CatalogueError(f"{source}: a [[group]] has the fields number, title and its [[group.claim]] entries")
        ids = []
        for k, raw in enumerate(g.get("claim", [])):
            where = f"{source}, group {g['number']}, claim {raw.get('id', f'number {k + 1}')!r}"
            entry = _entry(raw, g["number"], data.get("key_sets", {}), readable, where)
            if entry.claim_id in seen:
                raise CatalogueError(f"{where}: duplicate id (also in group {seen[entry.claim_id]})")
            seen[entry.claim_id] = g["number"]
            claims.append(entry)
            ids.append(entry.claim_id)
        groups.append(Group(g["number"], g["title"], tuple(ids)))
    return Catalogue(tuple(claims), tuple(groups), experiments, tables)


def load_catalogue(path: str | Path = CATALOGUE_FILE) -> Catalogue:
    """:func:`parse_catalogue` of a data file."""
    path = Path(path)
    return parse_catalogue(path.read_text(encoding="utf-8"), source=path.name)


_CATALOGUE = load_catalogue()

CLAIMS: tuple[ClaimSpec, ...] = _CATALOGUE.claims
"""Every claim, in the paper's order (the order of ``claims.csv``)."""
GROUPS: tuple[Group, ...] = _CATALOGUE.groups
"""The paper's sections the claims are grouped by, in order (the report's groups)."""
CLAIM_EXPERIMENTS: tuple[str, ...] = _CATALOGUE.experiments
"""Simulations (``simulate/<name>.csv``) rule ``compute_claims`` reads."""
CLAIM_TABLES: dict[str, str] = _CATALOGUE.tables
"""Other tables it reads (path in the run folder); none of them depends on ``claims.csv``."""
PAPER: dict[str, object] = {c.claim_id: c.value for c in CLAIMS if c.value is not None}
"""Claim id -> the paper's printed value, as printed (the entries' ``value``)."""

_BY_ID = {c.claim_id: c for c in CLAIMS}
_CLAIMS_OF_CHECK: dict[str, list[str]] = {}
for _c in CLAIMS:
    _CLAIMS_OF_CHECK.setdefault(_c.check, []).append(_c.claim_id)
CHECKS: dict[str, Callable] = {}
"""Claim id -> its check function (filled as :mod:`paperrepro.studies.claims` is imported)."""


def spec(claim_id: str) -> ClaimSpec:
    """The catalogue entry of a claim (KeyError names the unknown id)."""
    try:
        return _BY_ID[claim_id]
    except KeyError:
        raise KeyError(f"claim {claim_id!r} is not in the catalogue") from None


def check(fn: Callable) -> Callable:
    """Decorator: attach ``fn`` as the check of the claims whose ``check`` field is its name (each has one)."""
    ids = _CLAIMS_OF_CHECK.get(fn.__name__)
    if not ids:
        raise KeyError(f"check {fn.__name__!r} is not in the catalogue: no entry of {CATALOGUE_FILE.name} names it")
    for claim_id in ids:
        if claim_id in CHECKS and CHECKS[claim_id] is not fn:
            raise ValueError(f"claim {claim_id!r} already has a check ({CHECKS[claim_id].__module__})")
        CHECKS[claim_id] = fn
    return fn


def verify_checks() -> None:
    """Raise :class:`CatalogueError` naming every entry whose check function no module registered."""
    missing = [f"{c.claim_id} (check {c.check!r})" for c in CLAIMS if c.claim_id not in CHECKS]
    if missing:
        raise CatalogueError(
            f"{CATALOGUE_FILE.name}: no @check function for {', '.join(missing)}: define it in the module of its "
            "section under paperrepro/studies/claims/"
        )
