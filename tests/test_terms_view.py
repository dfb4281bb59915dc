"""The Eq. 16 terms' table: typeset once (typeset_terms), read by the report (terms_html)."""

import pandas as pd

from paperrepro.present.terms_view import TERMS_TYPESET_COLUMNS, terms_html, typeset_terms

TERMS = pd.DataFrame(
    {
        "n_links": [2, 2, 3],
        "pads": ["general", "d1=-d2", "general"],
        "equation": ["y", "y", "y"],
        "term": ["drift_y", "push_dphi1", "drift_y"],
        "expression": ["mu*cos(phi1)/M", "-nu*sin(phi1)**2/M", "mu + nu + M"],
    }
)


def test_typeset_holds_the_two_link_rows_as_mathml():
    t = typeset_terms(TERMS)
    assert list(t.columns) == TERMS_TYPESET_COLUMNS
    assert list(t.expression) == ["mu*cos(phi1)/M", "-nu*sin(phi1)**2/M"]  # the three-link row is not shown
    assert all(m.startswith("<math") for m in t.mathml)
    assert "cos" in t.mathml[0] and "sin" in t.mathml[1]


def test_the_report_reads_the_typeset_file_and_typesets_only_what_it_lacks(tmp_path):
    path = tmp_path / "reduced_terms_typeset.csv"
    typeset = typeset_terms(TERMS)
    typeset.loc[0, "mathml"] = "<math>FROM-THE-FILE</math>"
    typeset.iloc[[0]].to_csv(path, index=False)  # the file holds the first row only
    html = terms_html(TERMS, pd.read_csv(path))
    assert "FROM-THE-FILE" in html  # read, not typeset again
    assert typeset_terms(TERMS).mathml[1] in html  # the row the file lacks: typeset here
    assert html.count("<tr><td>") == 2  # two-link rows only
    assert terms_html(TERMS) == terms_html(TERMS, typeset_terms(TERMS))  # no file: the same table


def test_the_table_from_the_file_is_the_table_typeset_inline(der2, tmp_path):
    """The derivation's real terms, through the files the pipeline writes: the same HTML as typesetting them here."""
    from paperrepro.io import read_csv, write_csv
    from paperrepro.model.tables import reduced_terms_table

    write_csv(reduced_terms_table([der2]), tmp_path / "reduced_terms.csv")
    terms = read_csv(tmp_path / "reduced_terms.csv")
    write_csv(typeset_terms(terms), tmp_path / "reduced_terms_typeset.csv")
    typeset = read_csv(tmp_path / "reduced_terms_typeset.csv")
    assert len(typeset) == len(terms) > 0  # every two-link row is in the file
    assert terms_html(terms, typeset) == terms_html(terms)
