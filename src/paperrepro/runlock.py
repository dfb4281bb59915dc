"""One lock per run, so a killed run can simply be started again.

Snakemake's own directory lock survives a SIGKILL and then blocks every later
start until ``--unlock``; it also serialises unrelated runs. The workflow
profile turns it off (``nolock: true``) and this lock takes its place: one
file per run name holding the owner's PID. A lock whose PID is dead (a killed
run) is taken over; a live one stops the second start with a clear message.
Different runs never block each other; they share only the symbolic cache,
which is written atomically.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["RunLocked", "acquire", "release"]


class RunLocked(RuntimeError):
    """Another live process is building the same run."""


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def acquire(folder: str | Path, run: str, pid: int | None = None) -> Path:
    """Take the lock of ``run`` in ``folder``; replace it if its owner is dead.

    Raises
    ------
    RunLocked
        If a live process (not this one) holds the lock.
    """
    pid = os.getpid() if pid is None else pid
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{run}.pid"
    for _ in range(3):
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
        except FileExistsError:
            try:
                owner = int(path.read_text().strip() or 0)
            except (OSError, ValueError):
                owner = 0
            if owner and owner != pid and _alive(owner):
                raise RunLocked(
                    f"run '{run}' is already being built by process {owner}; wait for it or stop it "
                    f"(a stale lock is {path})"
                ) from None
            path.unlink(missing_ok=True)  # stale: its owner was killed
            continue
        with os.fdopen(fd, "w") as fh:
            fh.write(str(pid))
        return path
    raise RunLocked(f"could not take the lock of run '{run}' ({path})")


def release(path: str | Path | None) -> None:
    """Drop a lock taken by :func:`acquire` (only if this process still owns it)."""
    if path is None:
        return
    path = Path(path)
    try:
        if int(path.read_text().strip() or 0) == os.getpid():
            path.unlink()
    except (OSError, ValueError):
        pass
