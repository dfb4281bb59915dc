"""The paper's LaTeX in quotes and the result files' plain symbol names, as inline MathML.

A quote of the paper keeps its ``$...$`` fragments; :func:`quote_html` typesets them with
``latex2mathml``.  A sentence written from the result files names symbols in plain text
(``theta``, ``x Delta_a``, ``Gamma_d``); :func:`symbols_html` typesets those.  No sympy: a page that
shows text pays no sympy import.  Derived expressions are typeset by
:mod:`paperrepro.present.mathml` (sympy's printer).
"""

from __future__ import annotations

import html
import re

import latex2mathml.converter

__all__ = ["tex_to_mathml", "quote_html", "symbols_html"]


_MATH = '<math xmlns="http://www.w3.org/1998/Math/MathML">{}</math>'
_TEX_SYMBOLS = {
    **{g: chr(c) for g, c in zip(("alpha", "beta", "gamma", "delta"), (0x3B1, 0x3B2, 0x3B3, 0x3B4))},
    "theta": "θ", "phi": "φ", "mu": "μ", "nu": "ν", "kappa": "κ", "tau": "τ", "xi": "ξ", "pi": "π",
    "Gamma": "Γ", "Delta": "Δ", "Phi": "Φ", "ell": "ℓ",
}  # fmt: skip
_ENTITY = re.compile(r"&#x([0-9A-Fa-f]+);")
_MARKUP = {"<", ">", "&", '"'}


def _character(m: re.Match) -> str:
    """A numeric entity of ``latex2mathml`` as its character (markup characters stay entities);
    ``\\phi`` as φ (U+03C6) as everywhere else in the report, not TeX's ϕ (U+03D5)."""
    char = chr(int(m.group(1), 16))
    return m.group(0) if char in _MARKUP else "φ" if char == "ϕ" else char


def tex_to_mathml(tex: str) -> str:
    """A ``<math>`` element for an inline LaTeX fragment of the paper's text (``{}_x\\Delta = -0.452``),
    converted by ``latex2mathml``."""
    return _ENTITY.sub(_character, latex2mathml.converter.convert(tex))


def quote_html(text: str) -> str:
    """A quote of the paper as HTML: text escaped, each ``$...$`` typeset as MathML."""
    parts = re.split(r"\$\$?(.+?)\$\$?", str(text))
    return "".join(tex_to_mathml(p) if k % 2 else html.escape(p) for k, p in enumerate(parts))


def _mi(name: str) -> str:
    return f"<mi>{name}</mi>"


_PHI1 = f"<msub>{_mi('φ')}<mn>1</mn></msub>"
_GAMMA_SUB = {"x": "x", "y": "y", "theta": "θ", "dphi1": "φ1", "dphi1_theta": "φ1θ"}
_PLAIN = [
    (r"\b(x|y|theta)\(r_bar\)", lambda m: f"{_sym1(m.group(1))}<mo>(</mo><mover>{_mi('r')}<mo>¯</mo></mover><mo>)</mo>"),
    (r"\b(x|y|theta) ?(?:Delta_|D)([abcd])\b", lambda m: f"<mmultiscripts>{_mi('Δ')}{_mi(m.group(2))}<none/><mprescripts/>"
     f"{_sym1(m.group(1))}<none/></mmultiscripts>"),
    (r"\bL\(q, q'\)", lambda m: f"{_mi('ℒ')}<mo>(</mo>{_mi('q')}<mo>,</mo><mover>{_mi('q')}<mo>˙</mo></mover><mo>)</mo>"),
    (r"\bphi_allowable\b", lambda m: f"<msub>{_mi('φ')}<mtext>allowable</mtext></msub>"),
    (r"\b(?:(x|y|theta)[: ])?(?:drift|push|cross)_(dphi1_theta|dphi1|x|y|theta)\b", lambda m: (
        f"<mmultiscripts>{_mi('γ')}{_mi(_GAMMA_SUB[m.group(2)])}<none/><mprescripts/>{_sym1(m.group(1))}<none/>"
        "</mmultiscripts>" if m.group(1) else f"<msub>{_mi('γ')}{_mi(_GAMMA_SUB[m.group(2)])}</msub>")),
    (r"\bpi/2\b", lambda m: f"<mfrac>{_mi('π')}<mn>2</mn></mfrac>"),
    (r"\bGamma_([dp])\b", lambda m: f"<msub>{_mi('Γ')}{_mi(m.group(1))}</msub>"),
    (r"\btau_d\b", lambda m: f"<msub>{_mi('τ')}{_mi('d')}</msub>"),
    (r"\btau_max\b", lambda m: f"<msub>{_mi('τ')}<mtext>max</mtext></msub>"),
    (r"\bC\^2\b", lambda m: f"<msup>{_mi('C')}<mn>2</mn></msup>"),
    (r"\bA_D\b", lambda m: f"<msub>{_mi('A')}{_mi('D')}</msub>"),
    (r"\bA_P\b", lambda m: f"<msub>{_mi('A')}{_mi('P')}</msub>"),
    (r"\b(x|y|theta) Delta\b", lambda m: f"<mmultiscripts>{_mi('Δ')}<mprescripts/>{_sym1(m.group(1))}<none/>"
     "</mmultiscripts>"),
    (r"\b([sc])\^2\b", lambda m: f"<msubsup>{_mi(m.group(1))}{_PHI1}<mn>2</mn></msubsup>"),
    (r"\b(sin|cos)\^2\b", lambda m: f"<msup><mi>{m.group(1)}</mi><mn>2</mn></msup>"),
    (r"\bd([123])\b", lambda m: f"<msub>{_mi('d')}<mn>{m.group(1)}</mn></msub>"),
    (r"\bphi_?1\b", lambda m: _PHI1),
    (r"\bexp\((-?[\d.]+)\)", lambda m: f"<msup>{_mi('e')}<mrow><mo>−</mo><mn>{m.group(1).lstrip('-')}</mn></mrow>"
     "</msup>" if m.group(1).startswith("-") else f"<msup>{_mi('e')}<mn>{m.group(1)}</mn></msup>"),
    (r"\b(mu|nu|phi|theta|kappa|pi|tau)\b", lambda m: _mi(_TEX_SYMBOLS[m.group(1)])),
    (r"<->", lambda m: "<mo>↔</mo>"),
    (r"->", lambda m: "<mo>→</mo>"),
    (r"<=", lambda m: "<mo>≤</mo>"),
    (r">=", lambda m: "<mo>≥</mo>"),
    (r"!=", lambda m: "<mo>≠</mo>"),
]  # fmt: skip
_PLAIN_RE = re.compile("|".join(f"(?:{p})" for p, _ in _PLAIN))


def _sym1(name: str) -> str:
    return _mi(_TEX_SYMBOLS.get(name, name))


def symbols_html(text: str) -> str:
    """A sentence of the result files as HTML with its plain symbol names typeset as MathML.

    ``mu``, ``nu``, ``phi``, ``theta`` -> Greek letters; ``Gamma_d``, ``A_D``, ``d1`` -> subscripts;
    ``s^2``, ``c^2`` -> the paper's ``s_phi1^2``; ``exp(-3.7)`` -> a power of e; ``<->``, ``->``,
    ``<=`` -> arrows and relations.  Everything else is escaped text.
    """
    out, pos, text = [], 0, html.unescape(str(text))
    text = re.sub(r"(?<=\))\^2", "\u00b2", text)  # (b-a)^2 -> (b-a)²
    for m in _PLAIN_RE.finditer(text):
        out.append(html.escape(text[pos : m.start()]))
        for pattern, make in _PLAIN:
            one = re.fullmatch(pattern, m.group(0))
            if one:
                out.append(_MATH.format(make(one)))
                break
        pos = m.end()
    out.append(html.escape(text[pos:]))
    return _MINUS.sub("−", "".join(out))


_MINUS = re.compile(r"(?<![\w.])-(?=\d)")  # a minus sign before a number, not a hyphen
