"""Checks of the environment before a run starts any job: interpreter path, writable folders, free disk.

Each failure is one :class:`PreflightError` line saying what is wrong and what to do, so a
run that cannot finish stops before its first job instead of failing in every job.
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

__all__ = ["PreflightError", "RUN_BYTES", "check_interpreter", "check_writable", "check_free_space", "preflight"]

RUN_BYTES = 100 * 2**20
"""Bytes a run writes at most (results, report, logs, symbolic cache: a paper run writes about 50 MB)."""


class PreflightError(RuntimeError):
    """The environment cannot run the workflow (one-line message with the remedy)."""


def check_interpreter(executable: str | None = None) -> None:
    """Refuse an interpreter whose path contains whitespace.

    Snakemake's ``script:`` jobs start ``<python> <script>`` with the path unquoted
    (snakemake#2645), so every job of such an environment fails.
    """
    exe = executable or sys.executable
    if any(ch.isspace() for ch in exe):
        raise PreflightError(
            f"the Python interpreter's path {exe!r} contains a space, and Snakemake starts every script job "
            "with that path unquoted (snakemake#2645), so each job would fail; create the virtual "
            "environment in a folder whose path has no spaces (e.g. python3 -m venv ~/venvs/paperrepro)"
        )


def _existing(path: Path) -> Path:
    """``path`` or its nearest existing ancestor (what a ``mkdir -p`` of it writes into)."""
    path = Path(os.path.abspath(path))
    while not path.exists() and path != path.parent:
        path = path.parent
    return path


def _can_create(folder: Path) -> bool:
    """Whether a file can be made and removed in ``folder`` (permissions, ``chattr +i``, a read-only mount).

    Tried, not judged from the mode bits: root passes ``os.access`` on a folder it still cannot write.
    """
    try:
        fd, probe = tempfile.mkstemp(prefix=".paperrepro-probe.", suffix=".tmp", dir=folder)
    except OSError:
        return False
    os.close(fd)
    try:
        os.unlink(probe)
    except OSError:
        return False
    return True


def check_writable(folders) -> None:
    """Refuse a run when one of ``folders`` (or the folder it would be made in) is not writable.

    Every existing folder below each of ``folders`` is tried too: a run replaces files in its
    stage folders (``results/<run>/figures``), not only in the top ones.
    """
    for folder in folders:
        where = _existing(Path(folder))
        below = [where] + (
            [p for p in where.rglob("*") if p.is_dir()] if where == Path(os.path.abspath(folder)) else []
        )
        for place in below:
            if not place.is_dir() or not os.access(place, os.W_OK | os.X_OK) or not _can_create(place):
                raise PreflightError(
                    f"{place} is not a folder this user can write to (permissions, an immutable flag or a "
                    f"read-only disk), and the run writes there; fix it (chmod u+w, chattr -i) or run from a "
                    "project folder you own"
                )


def check_free_space(folder, need: int = RUN_BYTES) -> None:
    """Refuse a run when the disk holding ``folder`` has less than ``need`` bytes free."""
    where = _existing(Path(folder))
    free = shutil.disk_usage(where).free
    if free < need:
        raise PreflightError(
            f"only {free / 2**20:.0f} MB free on the disk of {where}, and a run writes up to "
            f"{need / 2**20:.0f} MB; free some space (or delete old runs under results/) and start again"
        )


def preflight(folders, executable: str | None = None, need: int = RUN_BYTES) -> None:
    """All three checks: interpreter, ``folders`` writable, free space on the first folder's disk."""
    folders = [Path(f) for f in folders]
    check_interpreter(executable)
    check_writable(folders)
    check_free_space(folders[0], need)
