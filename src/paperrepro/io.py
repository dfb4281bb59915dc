"""Deterministic, atomic output files, and checked reading of them.

Every file is written to a temporary name in the same folder and renamed into
place, so an interrupted run never leaves a truncated CSV or PNG behind.
Floats are written with a fixed format (12 significant digits) and no
timestamps go into data files, so the same command gives byte-identical
outputs.

:func:`write_csv` also records a small sidecar ``.<name>.meta.json`` beside the
CSV (row count, columns, sha256 of the bytes, and the code that made it: the
job's code digest, see :mod:`paperrepro.codehash`, and the git commit); figures,
YAML files and every other output of a workflow job get one too (:func:`job`).
:func:`verify` is the one check every reader goes through: the file exists, is a
file, lies inside the folder the reader expects, and its bytes are those its
sidecar records.  :func:`read_csv` adds the caller's expectations (columns, row
count, finite values).  Each refusal is a :class:`DamagedFile` error: one line
naming the file and the command that rebuilds it.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

from paperrepro.paths import RESULTS, SYMBOLIC, run_paths

if TYPE_CHECKING:  # pandas is imported where tables are read: record_config writes YAML only (~0.4 s CPU)
    import pandas as pd

__all__ = [
    "atomic_path",
    "atomic_paths",
    "remove_temporaries",
    "OutputError",
    "write_csv",
    "read_csv",
    "read_simulation",
    "read_meta",
    "verify",
    "job",
    "write_meta",
    "set_provenance",
    "rebuild_command",
    "DamagedFile",
    "SIMULATION_COLUMNS",
    "save_figure",
    "logged",
    "write_yaml",
    "copy_file",
    "FLOAT_FORMAT",
]

FLOAT_FORMAT = "%.12g"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


class OutputError(OSError):
    """An output cannot be written (full disk, no permission): one line naming the file."""

    one_line = True

    def __str__(self) -> str:  # the message alone, not OSError's "[Errno 28] ..." form
        return str(self.args[0])


_WRITE_ERRORS = (errno.ENOSPC, errno.EDQUOT, errno.EACCES, errno.EPERM, errno.EROFS)
"""What a write meets when the disk or the folder refuses it (not a defect of the code)."""


def _output_error(path: Path, exc: OSError) -> OutputError:
    name = errno.errorcode.get(exc.errno, "") if exc.errno else ""
    reason = f"{exc.strerror or exc.__class__.__name__}" + (f" ({name})" if name else "")
    hint = {
        errno.ENOSPC: "free disk space",
        errno.EDQUOT: "free disk space (quota)",
        errno.EACCES: "make the folder writable",
        errno.EPERM: "make the folder writable",
        errno.EROFS: "run on a writable file system",
    }.get(exc.errno, "fix the cause")
    err = OutputError(f"cannot write {path}: {reason}; nothing of it was kept; {hint} and run the same command again")
    err.errno, err.filename = exc.errno, str(path)
    return err


@contextmanager
def atomic_paths(*paths: str | Path, mode: int | None = None):
    """Yield temporary paths next to ``paths``; rename every one into place only when all are written.

    A file and its sidecar are written through one call, so either both are replaced or
    neither (a failure between the renames removes what was renamed already). An ``OSError``
    (full disk, no permission) becomes one :class:`OutputError` line naming the file, and no
    temporary file is left.
    """
    paths = [Path(p) for p in paths]
    tmps: list[Path] = []
    placed: list[Path] = []
    current = paths[0]
    try:
        for path in paths:
            current = path
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
            os.close(fd)
            tmps.append(Path(tmp))
        current = paths[0]
        yield tmps if len(tmps) > 1 else tmps[0]
        mode = 0o666 & ~_umask() if mode is None else mode  # mkstemp makes 0600; outputs are meant to be shared
        for tmp, path in zip(tmps, paths):
            current = path
            os.chmod(tmp, mode)
            os.replace(tmp, path)
            placed.append(path)
    except OSError as exc:
        if placed:  # both or neither: a file without its sidecar (or beside an old one) is not kept
            for path in paths:
                path.unlink(missing_ok=True)
        if isinstance(exc, OutputError):
            raise
        raise _output_error(current, exc) from None
    finally:
        for tmp in tmps:
            if os.path.exists(tmp):
                os.unlink(tmp)


def remove_temporaries(*folders: str | Path) -> list[Path]:
    """Remove the temporary files (``.<name>.<random>.tmp``) a killed writer left under ``folders``.

    A SIGKILL ends a job inside :func:`atomic_paths` before its clean-up runs. Call this only
    with the run's lock held (the workflow's onstart): then no live process writes there.
    """
    removed = []
    for folder in folders:
        for tmp in Path(folder).rglob(".*.tmp") if Path(folder).is_dir() else ():
            if tmp.is_file():
                tmp.unlink(missing_ok=True)
                removed.append(tmp)
    return removed


def atomic_path(path: str | Path, mode: int | None = None):
    """Yield a temporary path next to ``path``; rename it to ``path`` on success (see :func:`atomic_paths`)."""
    return atomic_paths(path, mode=mode)


SIMULATION_COLUMNS = ("t", "x", "y", "theta", "phi")


class DamagedFile(RuntimeError):
    """An intermediate file is missing, truncated or not what its reader needs (one-line message)."""

    one_line = True


def _meta_path(path: Path) -> Path:
    return path.with_name(f".{path.name}.meta.json")


_PROVENANCE: dict = {}
"""What made the files this process writes: ``code`` (digest), ``roots``, ``commit`` (set by :func:`job`)."""


def set_provenance(code: dict | str | None = None, commit: str | None = None) -> None:
    """Record in every sidecar written from now on the code digest (and its roots) and the commit.

    Parameters
    ----------
    code : dict or str, optional
        The job's ``code`` param: ``{"digest": ..., "roots": [...]}`` (workflow/rules/common.smk) or
        a bare digest.
    commit : str, optional
        The git commit of the project (``None``: not a git checkout).
    """
    _PROVENANCE.clear()
    if isinstance(code, dict):
        _PROVENANCE.update(code=code.get("digest"), roots=list(code.get("roots", ())))
    elif code:
        _PROVENANCE.update(code=code)
    if commit:
        _PROVENANCE["commit"] = commit


def _meta(tmp: Path, **extra) -> str:
    meta = {**extra, "sha256": hashlib.sha256(Path(tmp).read_bytes()).hexdigest(), **_PROVENANCE}
    return json.dumps(meta, separators=(",", ":")) + "\n"


def rebuild_command(path: str | Path) -> str:
    """The command that rebuilds ``path``: its run's own recorded parameters when it is under ``results/<run>/``."""
    path = Path(path)
    parts = path.parts
    cmd = f"snakemake --cores 2 --forcerun {path}"
    if RESULTS in parts[:-2]:
        i = parts.index(RESULTS)
        run = parts[i + 1]
        recorded = run_paths(run, Path(*parts[:i]) if i else ".").run_config
        if run != SYMBOLIC and recorded.exists() and recorded != path:
            cmd += f" --configfile {recorded}"
        elif run not in ("paper", SYMBOLIC):
            cmd += f" --config run={run}"
    return cmd


def _damaged(path: Path, what: str) -> DamagedFile:
    return DamagedFile(f"{path}: {what}; rebuild it with: {rebuild_command(path)}")


def _numeric_csv(df: pd.DataFrame) -> str | None:
    """The bytes ``df.to_csv`` writes (no index, :data:`FLOAT_FORMAT`), for plain float64/int/bool columns.

    pandas formats every float through a Python call of its own (2.4 us a value: 1.3 s for a
    48,001 x 12 simulation table); one ``%`` per value in a list is 3.5x faster.  ``None``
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
    cols = []
    for c in labels:
        if not isinstance(df[c].dtype, np.dtype):  # pandas extension dtypes (nullable, categorical, ...)
            return None
        v = df[c].to_numpy()
        if v.dtype == "float64":
            cols.append(["" if x != x else FLOAT_FORMAT % x for x in v.tolist()])  # NaN -> "" as pandas
        elif v.dtype.kind in "iub" and v.dtype.itemsize <= 8:
            cols.append([str(x) for x in v.tolist()])
        else:
            return None
    return ",".join(names) + "\n" + "".join(",".join(row) + "\n" for row in zip(*cols))


def write_csv(df: pd.DataFrame, path: str | Path) -> None:
    """Write ``df`` atomically with :data:`FLOAT_FORMAT` and no index, and its sidecar (rows, columns, sha256)."""
    path = Path(path)
    with atomic_paths(path, _meta_path(path)) as (tmp, mtmp):
        text = _numeric_csv(df)
        if text is None:
            df.to_csv(tmp, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")
        else:
            with open(tmp, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
        meta = _meta(tmp, rows=len(df), columns=[str(c) for c in df.columns])
        Path(mtmp).write_text(meta, encoding="utf-8")


def write_meta(path: str | Path) -> None:
    """Write the sidecar of a finished output ``path`` that its writer did not record (sha256, code, commit)."""
    path = Path(path)
    with atomic_path(_meta_path(path)) as tmp:
        Path(tmp).write_text(_meta(path), encoding="utf-8")


def read_meta(path: str | Path) -> dict:
    """The sidecar of ``path`` (what :func:`write_csv` and :func:`job` record), refused if missing or garbled."""
    path = Path(path)
    meta_path = _meta_path(path)
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise _damaged(path, f"has no record of how it was written ({meta_path.name} is missing)") from None
    except (OSError, ValueError, UnicodeDecodeError):
        raise _damaged(path, f"its record {meta_path.name} is not readable") from None
    if not isinstance(meta, dict) or not isinstance(meta.get("sha256"), str):
        raise _damaged(path, f"its record {meta_path.name} is not readable")
    return meta


def verify(path: str | Path, within: str | Path | None = None) -> dict:
    """Check ``path`` before anything reads it; return its sidecar.

    Parameters
    ----------
    path : str or Path
        A file written by this package (it has a sidecar ``.<name>.meta.json``).
    within : str or Path, optional
        The folder the reader expects the file in (a run folder, or one stage of it): a path that
        leads elsewhere (``..``, a symbolic link out) is refused.

    Raises
    ------
    DamagedFile
        Outside ``within``, missing, a folder, without a readable sidecar, or its bytes not those
        the sidecar records (truncated, edited): one line naming the file and the command that
        rebuilds it.
    """
    path = Path(path)
    if within is not None:
        inside = Path(within).resolve()
        target = path.resolve()
        if target != inside and inside not in target.parents:
            raise DamagedFile(f"{path}: outside {within}; name a file of that folder")
    if path.is_dir():
        raise _damaged(path, "a folder, not a file")
    if not path.is_file():
        raise _damaged(path, "missing")
    meta = read_meta(path)
    try:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError as exc:
        raise _damaged(path, f"not readable ({exc.strerror})") from None
    if digest != meta["sha256"]:
        rows = f", {meta['rows']} rows" if "rows" in meta else ""
        raise _damaged(path, f"damaged (its bytes differ from those written{rows})")
    return meta


def _parse(path: Path, within=None) -> pd.DataFrame:
    import pandas as pd

    meta = verify(path, within)
    try:
        df = pd.read_csv(path, encoding="utf-8")
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise _damaged(path, f"not a readable CSV ({exc.__class__.__name__})") from None
    if "rows" in meta and len(df) != meta["rows"]:
        raise _damaged(path, f"{len(df)} rows, written with {meta['rows']}")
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
        raise _damaged(path, f"missing columns {', '.join(missing)} (has {', '.join(map(str, df.columns))})")
    if rows is not None and len(df) != rows:
        raise _damaged(path, f"{len(df)} rows, expected {rows}")
    if len(df) < min_rows:
        raise _damaged(path, f"{len(df)} rows, expected at least {min_rows}")
    if finite is True:
        finite = list(df.select_dtypes("number").columns)
    for col in finite or ():
        values = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
        if not np.all(np.isfinite(values)):
            bad = int(np.sum(~np.isfinite(values)))
            raise _damaged(path, f"column {col} has {bad} non-finite or non-numeric values")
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
        raise _damaged(Path(path), "column t does not start at 0 and increase")
    return df


def save_figure(fig, path: str | Path, dpi: int = 110) -> None:
    """Save a matplotlib figure atomically as PNG (no timestamp metadata) and close it."""
    import matplotlib.pyplot as plt
    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    if isinstance(fig.get_layout_engine(), PlaceHolderLayoutEngine):
        fig.set_layout_engine(None)  # laid out already (tight_layout): savefig draws once, not after a dry run
    with atomic_paths(path, _meta_path(Path(path))) as (tmp, mtmp):
        fig.savefig(tmp, format="png", dpi=dpi, metadata={"Software": None})
        Path(mtmp).write_text(_meta(tmp), encoding="utf-8")
    plt.close(fig)


def _say(text: str, log) -> None:
    """``text`` to the job's log and to the terminal (stderr, which Snakemake shows)."""
    import sys

    for out in (log, sys.__stderr__):
        try:
            print(text, file=out, flush=True)
        except OSError:  # the log is on the full disk too: stderr still says it
            pass


@contextmanager
def logged(path: str | Path):
    """Send this block's stdout, stderr and ``logging`` output to the log file ``path``."""
    import contextlib
    import logging

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8") as fh, contextlib.redirect_stdout(fh), contextlib.redirect_stderr(fh):
        handler = logging.StreamHandler(fh)
        root = logging.getLogger()
        root.addHandler(handler)
        root.setLevel(logging.INFO)
        try:
            yield fh
        except BaseException as exc:
            if isinstance(exc, OSError) and exc.errno in _WRITE_ERRORS and not getattr(exc, "one_line", False):
                exc = _output_error(Path(exc.filename or path), exc)  # a write outside atomic_paths
            if getattr(exc, "one_line", False):  # a user-facing error: its message says it all
                _say(f"paperrepro: {exc}", fh)
                raise SystemExit(1) from None
            if isinstance(exc, KeyboardInterrupt):  # Ctrl-C: Snakemake removes this job's outputs
                _say(
                    f"paperrepro: interrupted in {path.stem}; its outputs are not kept; run the same command again", fh
                )
                raise SystemExit(130) from None  # 128 + SIGINT, the shell's convention
            if isinstance(exc, SystemExit):
                raise
            import traceback

            # a defect: its traceback once in the log and once on stderr, not again by the interpreter
            text = traceback.format_exc()
            _say(text.rstrip("\n"), fh)
            raise SystemExit(1) from None
        finally:
            root.removeHandler(handler)


def _commit() -> str | None:
    """The git commit of the working directory's checkout, or None (not a checkout, no git)."""
    import subprocess

    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


_JOB_LOCK: list = []


def _hold_job_lock() -> None:
    """Hold, for this process's life, a lock that tells the next start of the run this job still runs.

    The folder comes from the environment (``PAPERREPRO_JOB_LOCKS``, set by the workflow's
    ``onstart``; see :func:`paperrepro.runlock.wait_for_jobs`); outside a run nothing is held.
    """
    import fcntl

    folder = os.environ.get("PAPERREPRO_JOB_LOCKS")
    if not folder or _JOB_LOCK:
        return
    try:
        Path(folder).mkdir(parents=True, exist_ok=True)
        path = Path(folder) / f"{os.getpid()}.job"
        fd = os.open(path, os.O_CREAT | os.O_RDWR | os.O_CLOEXEC, 0o644)
        fcntl.flock(fd, fcntl.LOCK_EX)
    except OSError:
        return  # the lock only protects a later start's clean-up; the job itself can go on
    _JOB_LOCK.append(fd)
    import atexit

    atexit.register(path.unlink, missing_ok=True)


@contextmanager
def job(smk):
    """The body of a workflow script: its log, its inputs verified, the code that made its outputs recorded.

    Every input under ``results/`` goes through :func:`verify` before the script reads it, so no
    truncated, edited or unrecorded file reaches a table or a figure.  Every sidecar the job
    writes records its rule's ``code`` param (the digest of the script and the package modules
    it imports) and the commit; outputs written without a sidecar (the derivation's pickle and
    module, the report) get one when the job ends.

    Parameters
    ----------
    smk : snakemake.script.Snakemake
        The ``snakemake`` object of a script job.
    """
    _hold_job_lock()
    with logged(smk.log[0]) as fh:
        set_provenance(getattr(smk.params, "code", None), _commit())
        for f in smk.input:
            if RESULTS in Path(f).parts:
                verify(f)
        yield fh
        for f in smk.output:
            path = Path(f)
            if not path.is_file():
                continue
            try:
                fresh = read_meta(path)["sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
            except DamagedFile:
                fresh = False
            if not fresh:
                write_meta(path)


def write_yaml(data: dict, path: str | Path) -> None:
    """Write ``data`` atomically as YAML, keys in their given order."""
    import yaml

    with atomic_paths(path, _meta_path(Path(path))) as (tmp, mtmp):
        Path(tmp).write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
        Path(mtmp).write_text(_meta(tmp), encoding="utf-8")


def copy_file(src: str | Path, dst: str | Path) -> None:
    """Copy ``src`` to ``dst`` atomically (byte-identical), with its sidecar when it has one."""
    src, dst = Path(src), Path(dst)
    if _meta_path(src).exists():
        with atomic_paths(dst, _meta_path(dst)) as (tmp, mtmp):
            Path(tmp).write_bytes(src.read_bytes())
            Path(mtmp).write_bytes(_meta_path(src).read_bytes())
        return
    with atomic_path(dst) as tmp:
        Path(tmp).write_bytes(src.read_bytes())
