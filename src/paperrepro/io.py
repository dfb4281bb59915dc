"""Deterministic, atomic output files.

Every file is written to a temporary name in the same folder and renamed into
place, so an interrupted run never leaves a truncated CSV or PNG behind.
Floats are written with a fixed format (12 significant digits) and no
timestamps go into data files, so the same command gives byte-identical
outputs.
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

import pandas as pd

__all__ = ["atomic_path", "write_csv", "read_csv", "save_figure", "logged", "write_yaml", "copy_file", "FLOAT_FORMAT"]

FLOAT_FORMAT = "%.12g"


@contextmanager
def atomic_path(path: str | Path):
    """Yield a temporary path next to ``path``; rename it to ``path`` on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_csv(df: pd.DataFrame, path: str | Path) -> None:
    """Write ``df`` atomically with :data:`FLOAT_FORMAT` and no index."""
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")


def read_csv(path: str | Path) -> pd.DataFrame:
    """Read a CSV written by :func:`write_csv`."""
    return pd.read_csv(path)


def save_figure(fig, path: str | Path, dpi: int = 110) -> None:
    """Save a matplotlib figure atomically as PNG (no timestamp metadata) and close it."""
    import matplotlib.pyplot as plt

    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi, metadata={"Software": None})
    plt.close(fig)


@contextmanager
def logged(path: str | Path):
    """Send this block's stdout, stderr and ``logging`` output to the log file ``path``."""
    import contextlib
    import logging
    import sys

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as fh, contextlib.redirect_stdout(fh), contextlib.redirect_stderr(fh):
        handler = logging.StreamHandler(fh)
        root = logging.getLogger()
        root.addHandler(handler)
        root.setLevel(logging.INFO)
        try:
            yield fh
        except BaseException:
            import traceback

            traceback.print_exc(file=fh)
            fh.flush()
            traceback.print_exc(file=sys.__stderr__)
            raise
        finally:
            root.removeHandler(handler)


def write_yaml(data: dict, path: str | Path) -> None:
    """Write ``data`` atomically as YAML, keys in their given order."""
    import yaml

    with atomic_path(path) as tmp:
        Path(tmp).write_text(yaml.safe_dump(data, sort_keys=False))


def copy_file(src: str | Path, dst: str | Path) -> None:
    """Copy ``src`` to ``dst`` atomically (byte-identical)."""
    with atomic_path(dst) as tmp:
        Path(tmp).write_bytes(Path(src).read_bytes())
