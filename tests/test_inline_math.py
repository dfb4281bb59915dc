"""The paper's LaTeX and the result files' plain symbol names as inline MathML (present/inline_math.py)."""


def test_quotes_typeset_the_papers_latex():
    from paperrepro.present.inline_math import quote_html

    out = quote_html(r"we have ${}_x\Delta = -0.452$ while $x\bar{\gamma}_x = 3.91rd$ & more")
    assert out.count("<math") == 2 and "&amp; more" in out
    assert "<mi>Δ</mi>" in out and "<mo>−</mo><mn>0.452</mn>" in out
    assert '<mover><mrow><mi>γ</mi></mrow><mo stretchy="true">¯</mo></mover>' in out  # the bar over gamma
    assert "\\" not in out and "$" not in out


def test_phi_is_the_reports_phi_and_script_letters_keep_their_style():
    from paperrepro.present.inline_math import tex_to_mathml

    out = tex_to_mathml(r"\mathcal{L}(q, \dot{q}) = \phi_1 + \cos \phi_1")
    assert "φ" in out and "ϕ" not in out  # U+03C6, as the rest of the report, not TeX's U+03D5
    assert "<mi>ℒ</mi>" in out and "<mi>cos</mi>" in out
    assert "&#x" not in out  # characters, not numeric entities


def test_plain_symbol_names_become_mathml_and_text_stays_escaped():
    import re

    from paperrepro.present.inline_math import symbols_html

    out = symbols_html("Eq. 26 with mu <-> nu, Gamma_d, s^2 <-> c^2, exp(-3.7) = 2.4% <b>, d1 = -d2, -0.452 m")
    text = re.sub(r"<math.*?</math>", "", out)
    for ascii_name in ("mu", "nu", "Gamma", "^2", "exp", "<->"):
        assert ascii_name not in text, ascii_name
    assert "&lt;b&gt;" in out and "−0.452 m" in out
    assert "<msub><mi>Γ</mi><mi>d</mi></msub>" in out and "<mi>μ</mi>" in out
    assert "<msup><mi>e</mi><mrow><mo>−</mo><mn>3.7</mn></mrow></msup>" in out
    assert symbols_html("emulate the nucleus") == "emulate the nucleus"  # whole words only


def test_delimiter_sizing_is_dropped_not_printed():
    from paperrepro.present.inline_math import tex_to_mathml

    out = tex_to_mathml(r"\left(J + M \right) \dot{\theta}^2")
    assert "left" not in out and "right" not in out
    assert out.count("(") == 1 and out.count(")") == 1 and 'stretchy="true" fence="true"' in out


def test_a_squared_bracket_is_a_superscript_not_a_caret():
    from paperrepro.present.inline_math import symbols_html

    out = symbols_html("phi'' (b-a)^2, scaled by B - A")
    assert "^" not in out and "(b-a)\u00b2" in out and "<math" in out
