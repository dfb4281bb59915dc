"""Per-run lock: a live owner blocks, a dead (killed) owner is taken over."""

import subprocess
import sys

import pytest

from paperrepro.runlock import RunLocked, acquire, release


def test_live_owner_blocks_and_release_frees(tmp_path):
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(30)"])
    try:
        acquire(tmp_path, "a", pid=sleeper.pid)
        with pytest.raises(RunLocked, match=rf"run 'a' is already being built by process {sleeper.pid}"):
            acquire(tmp_path, "a")
        other = acquire(tmp_path, "b")  # another run is never blocked
        release(other)
        assert not other.exists()
    finally:
        sleeper.kill()
        sleeper.wait()


def test_dead_owner_is_taken_over(tmp_path):
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    acquire(tmp_path, "a", pid=dead.pid)
    path = acquire(tmp_path, "a")
    assert path.read_text() == str(__import__("os").getpid())
    release(path)
    assert not path.exists()


def test_release_leaves_foreign_lock(tmp_path):
    path = tmp_path / "a.pid"
    path.write_text("1")
    release(path)
    assert path.exists()
