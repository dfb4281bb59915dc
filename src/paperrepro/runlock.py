"""What Snakemake's own lock does not cover: one Snakemake per run, the jobs a killed one left, stale locks.

Snakemake locks the files of its DAG (``.snakemake/locks``: the inputs of every job, the outputs of
the jobs it runs) and refuses a second invocation whose files overlap: two runs of different names
share only the symbolic derivation's files, so they build at once when those exist, and the
second waits until the first has built them otherwise. That lock survives a SIGKILL; the next
start is then refused until ``snakemake --unlock``. Three locks here complete it, each an
``flock`` the kernel drops when its process ends, however it ends:

- the run's lock (:func:`acquire`, one ``filelock`` per run name, taken in ``onstart``): one
  Snakemake per run folder, even for targets whose files do not overlap, because ``onstart``
  removes the run's temporaries and writes its history, invocation and job graph;
- the job locks (:func:`wait_for_jobs`): the jobs of a killed Snakemake outlive it, and the next
  start waits for them before it removes temporaries they may still write;
- the folder's presence lock (:func:`hold_presence`, shared by every Snakemake that parses this
  workflow in the folder): when nobody holds it, the locks Snakemake left in ``.snakemake/locks``
  belong to no live process, and :func:`stale_lock_message` says so with the command that
  removes them.

Only real runs take the run's lock (Snakemake's ``onstart`` hook, which dry runs, ``--lint`` and
the other listing commands never reach), so those leave no run lock.
"""

from __future__ import annotations

import fcntl
import os
from pathlib import Path

import filelock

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
    "hold_presence",
    "stale_lock_message",
]

LOCK_FOLDER = ".snakemake/paperrepro-locks"

SNAKEMAKE_LOCKS = ".snakemake/locks"
"""Where Snakemake writes its lock files (``<n>.input.lock``, ``<n>.output.lock``)."""

PRESENCE_FILE = "snakemake.present"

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
    """A held lock: the ``filelock.FileLock`` on ``path``."""

    def __init__(self, path: Path, lock: filelock.FileLock):
        self.path = path
        self.lock = lock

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
    return acquire_path(
        folder / f"{run}.lock",
        f"run '{run}' is already being built by {{owner}}; wait for it or stop it "
        "(the lock is freed as soon as that process ends)",
    )


def _write_pid(fd: int) -> None:
    """Record the holder's pid in the lock file (read only for the message of a refused start)."""
    os.ftruncate(fd, 0)
    os.pwrite(fd, str(os.getpid()).encode(), 0)


def acquire_path(path: str | Path, busy: str) -> RunLock:
    """Take an exclusive lock on the file ``path`` without waiting (created if needed).

    The file stays in place when the lock is released (``filelock`` keeps one inode for every
    waiter); it holds the pid of its last holder, which only the message of a refused start reads.

    Parameters
    ----------
    path : str or Path
        The lock file (its folder must exist).
    busy : str
        The message when another process holds it; ``{owner}`` becomes "process <pid>".

    Raises
    ------
    RunLocked
        If another live process (or another lock of this process) holds it.
    """
    path = Path(path)
    lock = filelock.FileLock(path, timeout=0, on_acquired=_write_pid)
    try:
        lock.acquire()
    except filelock.Timeout:
        raise RunLocked(busy.replace("{owner}", _owner(path))) from None
    return RunLock(path, lock)


def release(lock: RunLock | None) -> None:
    """Drop a lock taken by :func:`acquire` (safe to call twice, or with None)."""
    if lock is not None and lock.lock.is_locked:
        lock.lock.release(force=True)


_PRESENCE: list[int] = []


def hold_presence(folder: str | Path = LOCK_FOLDER) -> None:
    """Hold, for this process's life, a shared lock saying a Snakemake of this folder is alive.

    Called while the workflow is parsed (every invocation, before Snakemake writes its own lock);
    any number of processes hold it at once. Held once per process; an unwritable folder holds nothing.
    """
    if _PRESENCE:
        return
    try:
        Path(folder).mkdir(parents=True, exist_ok=True)
        fd = os.open(Path(folder) / PRESENCE_FILE, os.O_CREAT | os.O_RDWR | os.O_CLOEXEC, 0o644)
        fcntl.flock(fd, fcntl.LOCK_SH)
    except OSError:
        return
    _PRESENCE.append(fd)


def _nobody_present(folder: Path) -> bool:
    """Whether no other process holds the presence lock (probed with an exclusive lock, then shared again)."""
    try:
        fd = os.open(folder / PRESENCE_FILE, os.O_CREAT | os.O_RDWR | os.O_CLOEXEC, 0o644)
    except OSError:
        return False
    try:
        if _PRESENCE:  # our own shared lock would conflict with the probe
            fcntl.flock(_PRESENCE[0], fcntl.LOCK_UN)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return False
        fcntl.flock(fd, fcntl.LOCK_UN)
        return True
    finally:
        os.close(fd)
        if _PRESENCE:
            fcntl.flock(_PRESENCE[0], fcntl.LOCK_SH)


def stale_lock_message(locks: str | Path = SNAKEMAKE_LOCKS, folder: str | Path = LOCK_FOLDER) -> str | None:
    """A one-line notice when Snakemake's lock files belong to no live Snakemake, else None.

    Snakemake refuses to start while ``.snakemake/locks`` names files of its DAG; after a SIGKILL
    they stay. When no other process holds the presence lock (:func:`hold_presence`), no
    Snakemake of this folder is alive, so the files are stale and ``snakemake --unlock`` is safe.
    """
    locks = Path(locks)
    if not locks.is_dir() or not any(locks.glob("*.lock")):
        return None
    if not _nobody_present(Path(folder)):
        return None
    return (
        f"a Snakemake of this folder was stopped without releasing its lock ({locks}/); no Snakemake "
        "runs here now, so remove the lock with `snakemake --unlock`, then start again"
    )
