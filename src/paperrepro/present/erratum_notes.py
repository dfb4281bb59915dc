"""What an erratum note says: the correction that makes a printed formula agree, in the paper's letters.

``derive/erratum.csv``'s ``note`` names the correction under which a printed expression agrees
with the derived one ("agrees with the derivation after mu <-> nu"); the erratum table and the
report's top both show it.  Standard library only.
"""

from __future__ import annotations

import re

__all__ = ["pretty", "correction_of"]

_PRETTY = [
    (r"\bmu\b", "μ"),
    (r"\bnu\b", "ν"),
    (r"\bsin\^2\b", "sin²"),
    (r"\bcos\^2\b", "cos²"),
    (r"\bs\^2\b", "sin²"),
    (r"\bc\^2\b", "cos²"),
    (r"\bphi\b", "φ"),
    (r"<->", "↔"),
    (r"->", "→"),
]


def pretty(text: str) -> str:
    """Plain-text symbol names of the result files in the paper's letters (mu -> μ, sin^2 -> sin²)."""
    for pattern, repl in _PRETTY:
        text = re.sub(pattern, repl, text)
    return text


def correction_of(note: str) -> str:
    """The correction an erratum note names ("μ and ν swapped"), or a short reason it has none."""
    m = re.search(r"agrees with the derivation after (.+)$", str(note))
    if m:
        return pretty(m.group(1).strip())
    if "no single candidate" in str(note):
        return "no simple correction explains it"
    return "differs"
