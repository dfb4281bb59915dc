"""Per-run lock held by the kernel: a live owner blocks, a killed owner frees it at once, no pid race."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from paperrepro.runlock import JOBS_ENV, RunLocked, acquire, job_folder, release, wait_for_jobs

HOLDER = textwrap.dedent(
    """
    import sys, time
    from paperrepro.runlock import acquire
    lock = acquire(sys.argv[1], "a")
    print("locked", flush=True)
    time.sleep(60)
    """
)


def _holder(folder):
    proc = subprocess.Popen(
        [sys.executable, "-c", HOLDER, str(folder)], stdout=subprocess.PIPE, text=True, env=os.environ.copy()
    )
    assert proc.stdout.readline().strip() == "locked"
    return proc


def test_live_owner_blocks_and_other_runs_do_not(tmp_path):
    holder = _holder(tmp_path)
    try:
        with pytest.raises(RunLocked, match=rf"run 'a' is already being built by process {holder.pid}"):
            acquire(tmp_path, "a")
        other = acquire(tmp_path, "b")  # another run is never blocked
        release(other)
        assert not other.path.exists()
    finally:
        holder.kill()
        holder.wait()


def test_killed_owner_frees_the_lock(tmp_path):
    holder = _holder(tmp_path)
    holder.send_signal(signal.SIGKILL)
    holder.wait()
    lock = acquire(tmp_path, "a")  # no stale lock, no --unlock
    assert lock.path.read_text() == str(os.getpid())
    release(lock)
    assert not lock.path.exists()
    release(lock)  # twice is harmless


def test_second_acquire_in_one_process_is_refused(tmp_path):
    lock = acquire(tmp_path, "a")
    try:
        with pytest.raises(RunLocked):  # flock on a second open file description conflicts too
            acquire(tmp_path, "a")
    finally:
        release(lock)


def test_empty_or_foreign_lock_file_is_not_a_lock(tmp_path):
    # the old pid-file race: a file without a live flock (empty, or a dead pid) never blocks
    (tmp_path / "a.lock").write_text("")
    release(acquire(tmp_path, "a"))
    (tmp_path / "a.lock").write_text("1")
    release(acquire(tmp_path, "a"))


def test_release_then_acquire_by_name_gets_a_fresh_file(tmp_path):
    first = acquire(tmp_path, "a")
    old_fd = os.open(first.path, os.O_RDWR)  # a racing start that opened the file before the release
    release(first)
    second = acquire(tmp_path, "a")
    try:
        assert os.fstat(old_fd).st_ino != os.stat(second.path).st_ino  # the racer's file is not the lock any more
    finally:
        os.close(old_fd)
        release(second)


def _job(folder, seconds):
    """A process that holds a job lock as a workflow job does (paperrepro.io.job) for ``seconds``."""
    code = textwrap.dedent(
        f"""
        import sys, time
        from paperrepro.io.script_job import _hold_job_lock
        _hold_job_lock()
        print("held", flush=True)
        time.sleep({seconds})
        """
    )
    env = os.environ | {JOBS_ENV: str(folder)}
    proc = subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "held"
    return proc


def test_a_start_waits_for_the_jobs_of_a_killed_snakemake(tmp_path):
    folder = job_folder(tmp_path, "k1")
    orphan = _job(folder, 1.5)
    (folder / "999999.job").write_text("")  # a SIGKILLed job's file: nobody holds its lock
    said = []
    start = time.monotonic()
    assert wait_for_jobs(folder, say=said.append) == [orphan.pid]
    assert time.monotonic() - start >= 0.5  # waited until its process ended (its lock went with it)
    assert orphan.wait(timeout=10) == 0
    assert len(said) == 1 and f"pid {orphan.pid}" in said[0] and f"kill {orphan.pid}" in said[0]
    assert list(folder.iterdir()) == []  # both files gone
    assert wait_for_jobs(folder, say=said.append) == [] and len(said) == 1  # nothing left: no wait, no line


def test_a_job_outside_a_run_holds_nothing(tmp_path, monkeypatch):
    from paperrepro.io import script_job as io

    monkeypatch.delenv(JOBS_ENV, raising=False)
    monkeypatch.setattr(io, "_JOB_LOCK", [])
    io._hold_job_lock()
    assert io._JOB_LOCK == []
