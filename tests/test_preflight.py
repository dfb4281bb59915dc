"""Pre-flight checks: an environment that cannot run the workflow is refused in one line before any job."""

import os
from collections import namedtuple

import pytest

from paperrepro.preflight import PreflightError, check_free_space, check_interpreter, check_writable, preflight


def test_an_interpreter_path_with_a_space_is_refused_with_the_remedy():
    with pytest.raises(PreflightError, match=r"'/home/a user/venv/bin/python' contains a space.*snakemake#2645"):
        check_interpreter("/home/a user/venv/bin/python")
    check_interpreter("/home/user/venv/bin/python")  # no space: accepted


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into any folder")
def test_a_folder_the_user_cannot_write_is_refused(tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        with pytest.raises(PreflightError, match=r"locked is not a folder this user can write to"):
            check_writable([locked / "results" / "paper"])  # checked where mkdir -p would write
    finally:
        locked.chmod(0o700)


def test_a_path_below_a_file_is_refused(tmp_path):
    (tmp_path / "results").write_text("not a folder")
    with pytest.raises(PreflightError, match=r"results is not a folder this user can write to"):
        check_writable([tmp_path / "results" / "paper"])


def test_too_little_free_space_is_refused_before_the_run(tmp_path, monkeypatch):
    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr("paperrepro.preflight.shutil.disk_usage", lambda p: usage(10 * 2**20, 9 * 2**20, 2**20))
    with pytest.raises(PreflightError, match=r"only 1 MB free on the disk of .*a run writes up to 100 MB"):
        check_free_space(tmp_path / "results")
    monkeypatch.setattr("paperrepro.preflight.shutil.disk_usage", lambda p: usage(2**40, 0, 2**40))
    preflight([tmp_path / "results", tmp_path / "report"], executable="/usr/bin/python3")  # all three pass
