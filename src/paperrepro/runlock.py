"""One lock per run, held by the kernel, so a killed run can simply be started again.

Snakemake's own directory lock survives a SIGKILL and then blocks every later
start until ``--unlock``; it also serialises unrelated runs. The workflow
profile turns it off (``nolock: true``) and this lock takes its place: an
``fcntl.flock`` on one file per run name. The kernel drops the lock when its
process ends, however it ends, so there is no stale lock and no pid race: the
pid written into the file is only for the message a second start prints.
Different runs never block each other; they share only the symbolic cache,
which is written atomically.

Only real runs take the lock (Snakemake's ``onstart`` hook, which dry runs,
``--lint`` and the other listing commands never reach), so those leave no file.
"""

from __future__ import annotations

import fcntl
import os
from pathlib import Path

__all__ = ["RunLocked", "RunLock", "acquire", "release", "LOCK_FOLDER"]

LOCK_FOLDER = ".snakemake/paperrepro-locks"


class RunLocked(RuntimeError):
    """Another live process is building the same run."""


class RunLock:
    """A held run lock: an open file descriptor with an exclusive ``flock`` on ``path``."""

    def __init__(self, path: Path, fd: int):
        self.path = path
        self.fd = fd

    def __repr__(self) -> str:
        return f"RunLock({str(self.path)!r})"


def _owner(path: Path) -> str:
    try:
        pid = path.read_text().strip()
    except OSError:
        pid = ""
    return f"process {pid}" if pid.isdigit() else "another process"


def acquire(folder: str | Path, run: str) -> RunLock:
    """Take the lock of ``run`` in ``folder`` without waiting.

    The file is opened (created if needed) and locked with ``LOCK_EX | LOCK_NB``;
    if it was unlinked by a releasing owner between the open and the lock, the
    attempt is repeated on the new file (compared by inode), so two starts can
    never both hold it.

    Raises
    ------
    RunLocked
        If another live process holds the lock of ``run``.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{run}.lock"
    for _ in range(10):
        fd = os.open(path, os.O_CREAT | os.O_RDWR | os.O_CLOEXEC, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise RunLocked(
                f"run '{run}' is already being built by {_owner(path)}; wait for it or stop it "
                "(the lock is freed as soon as that process ends)"
            ) from None
        try:
            same = os.fstat(fd).st_ino == os.stat(path).st_ino
        except FileNotFoundError:
            same = False
        if same:
            os.ftruncate(fd, 0)
            os.write(fd, str(os.getpid()).encode())
            return RunLock(path, fd)
        os.close(fd)  # the file we locked was removed by its releasing owner: lock the new one
    raise RunLocked(f"could not take the lock of run '{run}' ({path})")  # pragma: no cover


def release(lock: RunLock | None) -> None:
    """Drop a lock taken by :func:`acquire` and remove its file (safe to call twice)."""
    if lock is None or lock.fd < 0:
        return
    try:
        os.unlink(lock.path)  # while still locked: a waiting start re-opens by name and sees a new inode
    except FileNotFoundError:
        pass
    os.close(lock.fd)
    lock.fd = -1
