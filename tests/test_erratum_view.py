"""The erratum section's typesetting: once per derivation in a table, and the report's rows read from it."""

import pandas as pd

from paperrepro.io import write_csv
from paperrepro.present.erratum_view import TYPESET_COLUMNS, erratum_context, typeset_erratum

DERIVED_X_DRIFT = "(-mu*cos(2*phi1) - mu + nu*cos(2*phi1) - nu)/(2*M)"  # as erratum.csv holds it
ERR = pd.DataFrame(
    {
        "location": ["Eq. (22)", "Eq. (22)"],
        "term": ["x:drift_x", "x:drift_y"],
        "printed": ["(-mu*sin(phi1)**2 - nu*cos(phi1)**2)/M", "(nu - mu)*sin(2*phi1)/(2*M)"],
        "derived": [DERIVED_X_DRIFT, "(nu - mu)*sin(2*phi1)/(2*M)"],
        "agrees": [False, True],
        "note": ["mu and nu swapped", None],
    }
)


def _cells(context):
    return [(r["printed"], r["derived"], r["marked"]) for g in context["groups"] for r in g["rows"]]


def test_table_from_a_file_gives_the_rows_typeset_in_place(tmp_path):
    """The report reads the typeset table back from CSV: the same MathML as typesetting on the spot."""
    table = typeset_erratum(ERR)
    assert list(table.columns) == TYPESET_COLUMNS and len(table) == len(ERR)
    assert list(table.differs) == [True, False]
    write_csv(table, tmp_path / "erratum_typeset.csv")
    back = pd.read_csv(tmp_path / "erratum_typeset.csv")
    assert _cells(erratum_context(ERR, back)) == _cells(erratum_context(ERR))


def test_a_row_the_table_does_not_hold_is_typeset_in_place():
    """A table of other expressions (stale, or of another derivation) is not used for a changed row."""
    stale = typeset_erratum(ERR.iloc[[1]])
    changed = ERR.copy()
    changed.loc[1, "printed"] = changed.loc[1, "derived"] = "(nu - mu)*sin(phi1)*cos(phi1)/M"
    fresh = erratum_context(changed)
    assert _cells(erratum_context(changed, stale)) == _cells(fresh)
    assert _cells(fresh)[1] != _cells(erratum_context(ERR))[1]  # the change shows in the MathML


def test_rows_the_table_holds_are_not_typeset_again():
    """The report takes the table's MathML as it is (the seconds of sympy are spent once, upstream)."""
    table = pd.DataFrame(
        [[*ERR.iloc[0][["location", "term", "printed", "derived"]], "<math>P</math>", "<math>D</math>", True]],
        columns=TYPESET_COLUMNS,
    )
    assert _cells(erratum_context(ERR.iloc[[0]], table)) == [("<math>P</math>", "<math>D</math>", True)]
