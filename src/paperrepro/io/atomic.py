"""Atomic writes: a file (and its sidecar) written to temporary names beside it and renamed into place.

An interrupted job never leaves a truncated file behind; a refused write (full disk, no permission)
is one :class:`OutputError` line naming the file.
"""

from __future__ import annotations

import errno
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

__all__ = ["OutputError", "WRITE_ERRORS", "output_error", "atomic_paths", "atomic_path", "remove_temporaries"]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


class OutputError(OSError):
    """An output cannot be written (full disk, no permission): one line naming the file."""

    one_line = True

    def __str__(self) -> str:  # the message alone, not OSError's "[Errno 28] ..." form
        return str(self.args[0])


WRITE_ERRORS = (errno.ENOSPC, errno.EDQUOT, errno.EACCES, errno.EPERM, errno.EROFS)
"""What a write meets when the disk or the folder refuses it (not a defect of the code)."""


def output_error(path: Path, exc: OSError) -> OutputError:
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
        raise output_error(current, exc) from None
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
