"""Where the paper makes each claim, in its own words (standard library only): the ``where`` and ``quote``
fields of the entries of :data:`paperrepro.catalogue.claims.CLAIMS` (``catalogue/data/claims.toml``), by claim id.

Every ``paper`` claim has a quote; findings (checks of our own) have none.
"""

from __future__ import annotations

import re

from .claims import CLAIMS

__all__ = ["QUOTES", "normalise", "quote_of"]

QUOTES: dict[str, tuple[str, str]] = {c.claim_id: (c.where, c.quote) for c in CLAIMS if c.quote}
"""Claim id -> ``(where, quote)``, for the claims that quote the paper."""


def normalise(text: str) -> str:
    """Whitespace collapsed to single spaces (the only change a quote may make to the paper's text)."""
    return re.sub(r"\s+", " ", str(text)).strip()


def quote_of(claim_id: str) -> tuple[str, str]:
    """``(where, quote)`` of a claim, ``("", "")`` for a finding."""
    return QUOTES.get(claim_id, ("", ""))
