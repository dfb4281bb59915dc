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

__all__ = [
    "RunLocked",
    "RunLock",
    "acquire",
    "acquire_path",
    "release",
    "LOCK_FOLDER",
    "JOBS_ENV",
    "job_folder",
    "wait_for_jobs",
]

LOCK_FOLDER = ".snakemake/paperrepro-locks"

JOBS_ENV = "PAPERREPRO_JOB_LOCKS"
"""Environment variable naming the folder where each job of the running Snakemake holds a lock.

Set by the workflow's ``onstart`` before any job starts (jobs inherit Snakemake's environment);
:func:`paperrepro.io.job` creates ``<pid>.job`` there and holds an ``flock`` on it while it runs.
A job outlives a SIGKILLed Snakemake, and its lock with it: the next start of the run finds it
(:func:`wait_for_jobs`) and waits before it removes temporaries such a job may still be writing.
"""


def job_folder(folder: str | Path, run: str) -> Path:
    """The folder of the per-job locks of ``run`` (``<folder>/<run>.jobs``)."""
    return Path(folder) / f"{run}.jobs"


def wait_for_jobs(folder: str | Path, say=None, poll: float = 1.0) -> list[int]:
    """Wait until no job of an earlier Snakemake of this run still runs; return the pids waited for.

    Each ``<pid>.job`` file whose lock can be taken belongs to a job that has ended (removed);
    one whose lock is held belongs to a job still running, whose Snakemake was killed (the
    caller holds the run's lock, so no live Snakemake of the run has jobs). ``say`` gets one
    line naming those pids before the wait.
    """
    folder = Path(folder)
    if not folder.is_dir():
        return []
    waiting: dict[int, int] = {}
    for path in sorted(folder.glob("*.job")):
        try:
            fd = os.open(path, os.O_RDWR | os.O_CLOEXEC)
        except FileNotFoundError:
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            waiting[int(path.stem) if path.stem.isdigit() else -1] = fd
            continue
        path.unlink(missing_ok=True)
        os.close(fd)
    if waiting and say is not None:
        pids = " ".join(str(p) for p in sorted(waiting))
        say(
            f"{len(waiting)} job(s) of an earlier start of this run still run after their Snakemake ended "
            f"(pid {pids}); waiting for them to finish (or stop them: kill {pids})"
        )
    for pid, fd in waiting.items():
        fcntl.flock(fd, fcntl.LOCK_EX)  # returns when that job's process ends
        os.close(fd)
        (folder / f"{pid}.job").unlink(missing_ok=True)
    return sorted(waiting)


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
        pid = path.read_text(encoding="utf-8", errors="replace").strip()
    except OSError:
        pid = ""
    return f"process {pid}" if pid.isdigit() else "another process"


def acquire(folder: str | Path, run: str) -> RunLock:
    """Take the lock of ``run`` in ``folder`` without waiting.

    Raises
    ------
    RunLocked
        If another live process holds the lock of ``run``.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{run}.lock"
    return acquire_path(
        path,
        f"run '{run}' is already being built by {{owner}}; wait for it or stop it "
        "(the lock is freed as soon as that process ends)",
    )


def acquire_path(path: str | Path, busy: str) -> RunLock:
    """Take an exclusive lock on the file ``path`` without waiting (created if needed).

    The file is opened and locked with ``LOCK_EX | LOCK_NB``; if it was unlinked by a
    releasing owner between the open and the lock, the attempt is repeated on the new file
    (compared by inode), so two processes can never both hold it.

    Parameters
    ----------
    path : str or Path
        The lock file (its folder must exist).
    busy : str
        The message when another process holds it; ``{owner}`` becomes "process <pid>".

    Raises
    ------
    RunLocked
        If another live process holds the lock.
    """
    path = Path(path)
    for _ in range(10):
        fd = os.open(path, os.O_CREAT | os.O_RDWR | os.O_CLOEXEC, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise RunLocked(busy.replace("{owner}", _owner(path))) from None
        try:
            same = os.fstat(fd).st_ino == os.stat(path).st_ino
        except FileNotFoundError:
            same = False
        if same:
            os.ftruncate(fd, 0)
            os.write(fd, str(os.getpid()).encode())
            return RunLock(path, fd)
        os.close(fd)  # the file we locked was removed by its releasing owner: lock the new one
    raise RunLocked(f"could not take the lock {path}")  # pragma: no cover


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
