"""The locks Snakemake's own does not give: per run, per job, and the presence that tells a stale Snakemake lock."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from paperrepro import runlock
from paperrepro.runlock import (
    JOBS_ENV,
    RunLocked,
    acquire,
    hold_presence,
    job_folder,
    release,
    stale_lock_message,
    wait_for_jobs,
)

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
        release(acquire(tmp_path, "b"))  # released: free again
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
    release(lock)  # twice is harmless
    release(None)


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


def test_a_released_lock_is_taken_by_the_next_process_with_its_pid(tmp_path):
    release(acquire(tmp_path, "a"))
    holder = _holder(tmp_path)  # the file of the released lock stays; the next owner takes it
    try:
        with pytest.raises(RunLocked, match=rf"by process {holder.pid};"):
            acquire(tmp_path, "a")
    finally:
        holder.kill()
        holder.wait()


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


PRESENT = textwrap.dedent(
    """
    import sys, time
    from paperrepro.runlock import hold_presence
    hold_presence(sys.argv[1])
    print("present", flush=True)
    time.sleep(60)
    """
)


@pytest.fixture
def own_presence(monkeypatch):
    """This test process's presence lock, as the workflow's parse takes it (one per process)."""
    monkeypatch.setattr(runlock, "_PRESENCE", [])
    yield
    for fd in runlock._PRESENCE:
        os.close(fd)


def _snakemake_lock(root):
    locks = root / "locks"
    locks.mkdir()
    (locks / "0.output.lock").write_text("results/a/simulate/y_gait.csv\n")
    return locks


def test_no_snakemake_lock_no_notice(tmp_path, own_presence):
    hold_presence(tmp_path / "ours")
    assert stale_lock_message(tmp_path / "locks", tmp_path / "ours") is None
    (tmp_path / "locks").mkdir()
    assert stale_lock_message(tmp_path / "locks", tmp_path / "ours") is None


def test_a_live_snakemake_owns_its_lock_and_a_killed_one_leaves_a_stale_lock(tmp_path, own_presence):
    locks = _snakemake_lock(tmp_path)
    folder = tmp_path / "ours"
    hold_presence(folder)  # this process parses too: its own presence does not count
    live = subprocess.Popen([sys.executable, "-c", PRESENT, str(folder)], stdout=subprocess.PIPE, text=True)
    try:
        assert live.stdout.readline().strip() == "present"
        assert stale_lock_message(locks, folder) is None  # another Snakemake of this folder is alive
    finally:
        live.send_signal(signal.SIGKILL)
        live.wait()
    message = stale_lock_message(locks, folder)
    assert message is not None and "`snakemake --unlock`" in message and str(locks) in message
    assert "\n" not in message
    # the probe left this process's presence held: another process sees this one alive
    probe = f"from paperrepro.runlock import stale_lock_message as m; print(m({str(locks)!r}, {str(folder)!r}))"
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=60)
    assert done.stdout.strip() == "None", done.stderr
