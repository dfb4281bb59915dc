"""The body of a workflow script: its log, its inputs verified, the code that made its outputs recorded."""

from __future__ import annotations

import atexit
import contextlib
import fcntl
import hashlib
import logging
import os
import subprocess
import sys
import traceback
from contextlib import contextmanager
from pathlib import Path

from paperrepro.paths import RESULTS

from .atomic import WRITE_ERRORS, output_error
from .sidecars import DamagedFile, read_meta, set_provenance, verify, write_meta

__all__ = ["logged", "job"]


def _say(text: str, log) -> None:
    """``text`` to the job's log and to the terminal (stderr, which Snakemake shows)."""
    for out in (log, sys.__stderr__):
        try:
            print(text, file=out, flush=True)
        except OSError:  # the log is on the full disk too: stderr still says it
            pass


@contextmanager
def logged(path: str | Path):
    """Send this block's stdout, stderr and ``logging`` output to the log file ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8") as fh, contextlib.redirect_stdout(fh), contextlib.redirect_stderr(fh):
        handler = logging.StreamHandler(fh)
        root = logging.getLogger()
        root.addHandler(handler)
        root.setLevel(logging.INFO)
        try:
            yield fh
        except BaseException as exc:
            if isinstance(exc, OSError) and exc.errno in WRITE_ERRORS and not getattr(exc, "one_line", False):
                exc = output_error(Path(exc.filename or path), exc)  # a write outside atomic_paths
            if getattr(exc, "one_line", False):  # a user-facing error: its message says it all
                _say(f"paperrepro: {exc}", fh)
                raise SystemExit(1) from None
            if isinstance(exc, KeyboardInterrupt):  # Ctrl-C: Snakemake removes this job's outputs
                _say(
                    f"paperrepro: interrupted in {path.stem}; its outputs are not kept; run the same command again", fh
                )
                raise SystemExit(130) from None  # 128 + SIGINT, the shell's convention
            if isinstance(exc, SystemExit):
                raise
            # a defect: its traceback once in the log and once on stderr, not again by the interpreter
            text = traceback.format_exc()
            _say(text.rstrip("\n"), fh)
            raise SystemExit(1) from None
        finally:
            root.removeHandler(handler)


def _commit() -> str | None:
    """The git commit of the working directory's checkout, or None (not a checkout, no git)."""
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None


_JOB_LOCK: list = []


def _hold_job_lock() -> None:
    """Hold, for this process's life, a lock that tells the next start of the run this job still runs.

    The folder comes from the environment (``PAPERREPRO_JOB_LOCKS``, set by the workflow's
    ``onstart``; see :func:`paperrepro.runlock.wait_for_jobs`); outside a run nothing is held.
    """
    folder = os.environ.get("PAPERREPRO_JOB_LOCKS")
    if not folder or _JOB_LOCK:
        return
    try:
        Path(folder).mkdir(parents=True, exist_ok=True)
        path = Path(folder) / f"{os.getpid()}.job"
        fd = os.open(path, os.O_CREAT | os.O_RDWR | os.O_CLOEXEC, 0o644)
        fcntl.flock(fd, fcntl.LOCK_EX)
    except OSError:
        return  # the lock only protects a later start's clean-up; the job itself can go on
    _JOB_LOCK.append(fd)
    atexit.register(path.unlink, missing_ok=True)


@contextmanager
def job(smk):
    """The body of a workflow script: its log, its inputs verified, the code that made its outputs recorded.

    Every input under ``results/`` goes through :func:`verify` before the script reads it, so no
    truncated, edited or unrecorded file reaches a table or a figure.  Every sidecar the job
    writes records its rule's ``code`` param (the digest of the script and the package modules
    it imports) and the commit; outputs written without a sidecar (the derivation's pickle and
    module, the report) get one when the job ends.

    In a script job (``smk`` is the ``snakemake`` of the script file Python runs) the process ends
    when the block has finished and everything is written (:func:`_end_process`); code after the
    block would not run, so the block is each script's last statement (tests/test_script_job.py
    checks it).  Anywhere else (a test, a REPL, a notebook: no script file) the block returns.

    Parameters
    ----------
    smk : snakemake.script.Snakemake
        The ``snakemake`` object of a script job.
    """
    _hold_job_lock()
    with logged(smk.log[0]) as fh:
        set_provenance(getattr(smk.params, "code", None), _commit())
        for f in smk.input:
            if RESULTS in Path(f).parts:
                verify(f)
        yield fh
        for f in smk.output:
            path = Path(f)
            if not path.is_file():
                continue
            try:
                fresh = read_meta(path)["sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
            except DamagedFile:
                fresh = False
            if not fresh:
                write_meta(path)
    if _in_script_job(smk):
        _end_process()


def _in_script_job(smk) -> bool:
    """True if ``smk`` is the ``snakemake`` object of the script file this process runs (Snakemake's
    preamble defines it there); False in a test, a REPL or a notebook, whose ``__main__`` has no file."""
    main = sys.modules.get("__main__")
    return hasattr(main, "__file__") and getattr(main, "snakemake", None) is smk


def _end_process() -> None:
    """End a finished script job's process here, without the interpreter's teardown.

    By now every output and sidecar is closed and renamed into place (:func:`~.atomic.atomic_paths`)
    and the log is closed (:func:`logged`).  A normal exit would then take apart every module the job
    imported (pandas, scipy, numba, matplotlib, sympy) and collect every object: 0.1-0.35 s of CPU per
    job that frees only memory the operating system takes back anyway, about 10 s of a cold
    reproduce's 36 jobs.  The exit handlers still run, as at a normal exit (the job lock's file,
    logging's flush, the libraries' own), then the streams are flushed and the process exits with 0.
    """
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr, sys.__stdout__, sys.__stderr__):
        with contextlib.suppress(Exception):  # a closed or broken stream: nothing left to flush there
            stream.flush()
    os._exit(0)
