"""The paper's LaTeX in quotes and the result files' plain symbol names, as inline MathML.

A quote of the paper keeps its ``$...$`` fragments; :func:`quote_html` typesets them with a small
TeX reader (the few macros the quotes use: Greek letters, sub- and superscripts, ``\\dot``,
``\\bar``, fractions).  A sentence written from the result files names symbols in plain text
(``theta``, ``x Delta_a``, ``Gamma_d``); :func:`symbols_html` typesets those.  Standard library
only: a page that shows text pays no sympy import.  Derived expressions are typeset by
:mod:`paperrepro.present.mathml` (sympy's printer).
"""

from __future__ import annotations

import html
import re

__all__ = ["tex_to_mathml", "quote_html", "symbols_html"]


_MATH = '<math xmlns="http://www.w3.org/1998/Math/MathML">{}</math>'
_TEX_SYMBOLS = {
    **{g: chr(c) for g, c in zip(("alpha", "beta", "gamma", "delta"), (0x3B1, 0x3B2, 0x3B3, 0x3B4))},
    "theta": "θ", "phi": "φ", "mu": "μ", "nu": "ν", "kappa": "κ", "tau": "τ", "xi": "ξ", "pi": "π",
    "Gamma": "Γ", "Delta": "Δ", "Phi": "Φ", "ell": "ℓ",
}  # fmt: skip
_TEX_OPERATORS = {
    "leq": "≤", "geq": "≥", "neq": "≠", "pm": "±", "dots": "…", "Leftrightarrow": "⇔", "times": "×",
    "cdot": "·", "in": "∈", "to": "→", "approx": "≈",
}  # fmt: skip
_TEX_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|\d+(?:\.\d+)?|[A-Za-z]|[{}^_]|\S")


def _tex_atom(tokens: list, i: int) -> tuple[str, int]:
    """One atom (a symbol, a number, a group, a command with its argument) of a LaTeX fragment."""
    tok = tokens[i]
    if tok == "{":
        body, i = _tex_row(tokens, i + 1, "}")
        return f"<mrow>{body}</mrow>", i + 1
    if tok.startswith("\\"):
        name = tok[1:]
        if name in ("bar", "hat", "dot", "ddot", "tilde"):
            base, i = _tex_atom(tokens, i + 1)
            accent = {"bar": "‾", "hat": "^", "dot": "˙", "ddot": "¨", "tilde": "~"}[name]
            return f'<mover accent="true">{base}<mo>{accent}</mo></mover>', i
        if name == "frac":
            num, i = _tex_atom(tokens, i + 1)
            den, i = _tex_atom(tokens, i)
            return f"<mfrac>{num}{den}</mfrac>", i
        if name in ("text", "mathrm", "mathbb", "mathcal"):
            body, i = _tex_atom(tokens, i + 1)
            return body, i
        if name in _TEX_SYMBOLS:
            return f"<mi>{_TEX_SYMBOLS[name]}</mi>", i + 1
        return f"<mo>{html.escape(_TEX_OPERATORS.get(name, name.strip(',;! ') or ' '))}</mo>", i + 1
    if tok[0].isdigit():
        return f"<mn>{tok}</mn>", i + 1
    if tok.isalpha():
        return f"<mi>{tok}</mi>", i + 1
    return f"<mo>{html.escape('−' if tok == '-' else tok)}</mo>", i + 1


def _tex_row(tokens: list, i: int, stop: str | None = None) -> tuple[str, int]:
    """Atoms with their sub- and superscripts up to ``stop`` (a closing brace) or the end."""
    out = []
    while i < len(tokens) and tokens[i] != stop:
        base, i = _tex_atom(tokens, i)
        sub = sup = None
        while i < len(tokens) and tokens[i] in "_^" and i + 1 < len(tokens):
            arg, j = _tex_atom(tokens, i + 1)
            sub, sup = (arg, sup) if tokens[i] == "_" else (sub, arg)
            i = j
        if sub and sup:
            base = f"<msubsup>{base}{sub}{sup}</msubsup>"
        elif sub or sup:
            base = f"<m{'sub' if sub else 'sup'}>{base}{sub or sup}</m{'sub' if sub else 'sup'}>"
        out.append(base)
    return "".join(out), i


def tex_to_mathml(tex: str) -> str:
    """A ``<math>`` element for an inline LaTeX fragment of the paper's text (``{}_x\\Delta = -0.452``)."""
    tex = re.sub(r"\\(?:left|right)\b", "", tex)  # delimiter sizing: MathML stretches fences itself
    body, _ = _tex_row(_TEX_TOKEN.findall(tex), 0)
    return _MATH.format(body)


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
