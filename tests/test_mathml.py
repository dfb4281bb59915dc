"""Printed vs derived formulas: paper notation, equal values, the difference marked."""

import random
import xml.dom.minidom

import pytest
import sympy as sp

from paperrepro.present import mathml
from paperrepro.present.mathml import Marked

S = mathml.SYMBOLS
mu, nu, M, phi = S["mu"], S["nu"], S["M"], S["phi1"]
c, s = sp.cos(phi), sp.sin(phi)
DERIVED_X_DRIFT = "(-mu*cos(2*phi1) - mu + nu*cos(2*phi1) - nu)/(2*M)"  # as erratum.csv holds it


def _same_value(a, b, n=5):
    rng = random.Random(3)
    syms = sorted(a.free_symbols | b.free_symbols, key=str)
    for _ in range(n):
        point = {x: rng.uniform(0.2, 1.4) for x in syms}
        assert float(a.subs(point)) == pytest.approx(float(b.subs(point)), rel=1e-12)  # exact identity, round-off


def _unmark(e):
    return e.replace(lambda x: isinstance(x, Marked), lambda x: x.args[0])


def test_paper_form_has_no_multiple_angles_and_keeps_the_value():
    derived = mathml.parse(DERIVED_X_DRIFT)
    form = mathml.paper_form(derived)
    assert not form.has(sp.cos(2 * phi)) and (form.has(c**2) or form.has(s**2))
    _same_value(form, derived)


@pytest.mark.parametrize(
    "text",
    [
        "nu*(-L*d1 - L*d2 + d1**2 - d2**2)/(2*J + L**2*M*cos(2*phi1) + L**2*M)",
        "(L*mu*cos(phi1) - L*mu*cos(3*phi1) - L*nu*cos(phi1) + L*nu*cos(3*phi1) - 4*d*nu*cos(phi1))/(4*M)",
        "(-L**2*M*dphi1**2/2 + L**2*M*dtheta**2/2)*cos(2*phi1) + J*dtheta**2 + M*dx**2",
    ],
)
def test_paper_form_equal_for_erratum_like_terms(text):
    derived = mathml.parse(text)
    _same_value(mathml.paper_form(derived), derived)


def test_swapped_friction_marks_only_mu_and_nu():
    printed = sp.factor_terms(-(nu * c**2 + mu * s**2) / M)
    derived = mathml.paper_form(mathml.parse(DERIVED_X_DRIFT), like=printed)
    mp, md = mathml.mark_differences(printed, derived)
    _same_value(_unmark(mp), printed)
    _same_value(_unmark(md), derived)
    marked = {m.args[0] for m in mp.atoms(Marked)} | {m.args[0] for m in md.atoms(Marked)}
    assert marked <= {mu, nu, s**2, c**2} and marked  # the coefficients (or their trig factors), nothing else
    same, _ = mathml.mark_differences(printed, printed)
    assert not same.atoms(Marked)


def test_mathml_is_presentation_markup_in_paper_notation():
    f = mathml.erratum_formula("(-mu*sin(phi1)**2 - nu*cos(phi1)**2)/M", DERIVED_X_DRIFT)
    assert f.differs
    for text in (f.printed, f.derived):
        dom = xml.dom.minidom.parseString(text)  # well-formed
        assert dom.documentElement.tagName == "math"
        assert "<msup><mi>cos</mi><mn>2</mn></msup>" in text  # cos^2 phi, not cos(phi)^2
        assert "<mn>2</mn><mo>&#8290;</mo><msub><mi>&#966;" not in text  # no 2 phi: no multiple angles
        assert 'class="diff"' in text
    assert "<mi>&#956;</mi>" in f.printed and "<mi>&#957;</mi>" in f.derived  # Greek mu, nu


def test_dotted_velocities_and_unknown_symbols():
    text = mathml.to_mathml(mathml.parse("M*dx**2 + J*dphi1**2"))
    assert text.count('<mover accent="true">') == 2
    with pytest.raises(ValueError, match="unknown symbol"):
        mathml.parse("mu*q")


def test_closest_form_is_the_first_of_least_cost():
    """Ties on marked size and operation count fall to srepr; among equal costs the first form stands."""
    printed = sp.factor_terms(-(nu * c**2 + mu * s**2) / M)
    forms = [sp.cos(2 * phi) * mu / M, -(mu * c**2 + nu * s**2) / M, -(nu * c**2 + mu * s**2) / M]
    assert mathml._closest(forms, printed) == forms[2]
    assert mathml._closest(forms[:2], None) == min(forms[:2], key=lambda f: (sp.count_ops(f), sp.srepr(f)))
