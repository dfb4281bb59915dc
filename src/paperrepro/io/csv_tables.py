"""CSV tables: written with a fixed float format and their sidecar, read back checked.

Floats are written with :data:`FLOAT_FORMAT` (12 significant digits) and no timestamps go into
data files, so the same command gives byte-identical outputs.  :func:`read_csv` adds the caller's
expectations (columns, row count, finite values) to :func:`~paperrepro.io.sidecars.verify`.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from .atomic import atomic_paths
from .sidecars import damaged, meta_path, meta_text, verify

if TYPE_CHECKING:  # pandas is imported where tables are read: record_config writes YAML only (~0.4 s CPU)
    import pandas as pd

__all__ = ["FLOAT_FORMAT", "SIMULATION_COLUMNS", "write_csv", "read_csv", "read_simulation"]

FLOAT_FORMAT = "%.12g"
SIMULATION_COLUMNS = ("t", "x", "y", "theta", "phi")


def _numeric_csv(df: pd.DataFrame) -> str | None:
    """The bytes ``df.to_csv`` writes (no index, :data:`FLOAT_FORMAT`), for plain float64/int/bool columns.

    pandas formats every float through a Python call of its own (2.4 us a value: 1.3 s for a
    48,001 x 12 simulation table); one ``%`` per value in a list is 3.5x faster, and one ``%`` per
    row (every table without NaN) a quarter faster again.  ``None``
    for anything else (strings, objects, nullable or float32 dtypes, names that need quoting):
    those go through pandas.
    """
    import numpy as np

    # pandas quotes a lone empty field ("" for a one-column NaN row) and odd labels (empty, NaN,
    # duplicated): those tables are left to it
    labels = list(df.columns)
    if len(labels) < 2 or df.columns.has_duplicates or not all(type(c) in (str, int) for c in labels):
        return None
    names = [str(c) for c in labels]
    if any(not name or any(ch in name for ch in ',"\n\r') for name in names):
        return None
    values, formats, has_nan = [], [], False
    for c in labels:
        if not isinstance(df[c].dtype, np.dtype):  # pandas extension dtypes (nullable, categorical, ...)
            return None
        v = df[c].to_numpy()
        if v.dtype == "float64":
            formats.append(FLOAT_FORMAT)
            has_nan = has_nan or bool(np.isnan(v).any())
        elif v.dtype.kind in "iub" and v.dtype.itemsize <= 8:
            formats.append("%s")  # str() of a Python int or bool, as pandas writes them
        else:
            return None
        values.append(v.tolist())
    head = ",".join(names) + "\n"
    if not has_nan:  # one % per row formats every field in C: a quarter faster than a % per value
        row = ",".join(formats) + "\n"
        return head + "".join(map(row.__mod__, zip(*values)))
    cols = [
        ["" if x != x else f % x for x in col] if f == FLOAT_FORMAT else [f % x for x in col]  # NaN -> "" as pandas
        for f, col in zip(formats, values)
    ]
    return head + "".join(",".join(r) + "\n" for r in zip(*cols))


def write_csv(df: pd.DataFrame, path: str | Path) -> None:
    """Write ``df`` atomically with :data:`FLOAT_FORMAT` and no index, and its sidecar (rows, columns, sha256)."""
    path = Path(path)
    with atomic_paths(path, meta_path(path)) as (tmp, mtmp):
        text = _numeric_csv(df)
        if text is None:
            df.to_csv(tmp, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")
        else:
            with open(tmp, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
        meta = meta_text(tmp, rows=len(df), columns=[str(c) for c in df.columns])
        Path(mtmp).write_text(meta, encoding="utf-8")


def _parse(path: Path, within=None) -> pd.DataFrame:
    import pandas as pd

    meta = verify(path, within)
    try:
        df = pd.read_csv(path, encoding="utf-8")
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise damaged(path, f"not a readable CSV ({exc.__class__.__name__})") from None
    if "rows" in meta and len(df) != meta["rows"]:
        raise damaged(path, f"{len(df)} rows, written with {meta['rows']}")
    return df


def read_csv(
    path: str | Path,
    columns=None,
    rows: int | None = None,
    finite=None,
    min_rows: int = 0,
    within: str | Path | None = None,
) -> pd.DataFrame:
    """Read a CSV written by :func:`write_csv` and check it.

    Parameters
    ----------
    path : str or Path
        The file.
    columns : sequence of str, optional
        Columns that must be present.
    rows : int, optional
        The exact row count expected (e.g. ``duration / dt + 1`` samples).
    finite : sequence of str or True, optional
        Columns whose values must all be finite (True: every numeric column).
    min_rows : int
        Fewest rows accepted.
    within : str or Path, optional
        The folder the file must lie in (see :func:`verify`).

    Raises
    ------
    DamagedFile
        Outside ``within``, missing, a folder, without its sidecar, damaged (sidecar sha256),
        unreadable, or not as expected: one line naming the file and the command that rebuilds it.
    """
    import numpy as np
    import pandas as pd

    path = Path(path)
    df = _parse(path, within)
    missing = [c for c in (columns or ()) if c not in df.columns]
    if missing:
        raise damaged(path, f"missing columns {', '.join(missing)} (has {', '.join(map(str, df.columns))})")
    if rows is not None and len(df) != rows:
        raise damaged(path, f"{len(df)} rows, expected {rows}")
    if len(df) < min_rows:
        raise damaged(path, f"{len(df)} rows, expected at least {min_rows}")
    if finite is True:
        finite = list(df.select_dtypes("number").columns)
    for col in finite or ():
        values = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
        if not np.all(np.isfinite(values)):
            bad = int(np.sum(~np.isfinite(values)))
            raise damaged(path, f"column {col} has {bad} non-finite or non-numeric values")
    return df


def read_simulation(path: str | Path, duration: float | None = None, dt: float | None = None) -> pd.DataFrame:
    """Read a simulation CSV (columns ``t, x, y, theta, phi``, finite) sampled every ``dt`` over ``duration``.

    The row count is ``round(duration / dt) + 1`` when both are given; ``t`` must start
    at 0 and increase.
    """
    rows = None if duration is None or dt is None else int(round(duration / dt)) + 1
    df = read_csv(path, columns=SIMULATION_COLUMNS, rows=rows, finite=SIMULATION_COLUMNS, min_rows=2)
    t = df["t"].to_numpy()
    if t[0] != 0 or not (t[1:] > t[:-1]).all():
        raise damaged(Path(path), "column t does not start at 0 and increase")
    return df
