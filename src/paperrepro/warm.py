"""A warm worker: Snakemake's script jobs start from a process that has already imported the libraries.

Every Snakemake ``script:`` job is a fresh Python process.  Most of this workflow's jobs do well
under a second of work but spend 0.8-1.1 s of CPU importing numpy, pandas, scipy, matplotlib,
sympy and the package first; over the paper run's ~55 jobs that is about 50 s of CPU on a
2-core machine, the largest single cost of a cold reproduce.

The worker removes that start-up without merging jobs (every output keeps its own rule, so a
parameter change reruns exactly the jobs it touches, and Snakemake still schedules, logs and
benchmarks each job):

* A job's script begins with :func:`hand_over`.  It connects to the worker's Unix socket and
  sends the job's command line, working directory, environment, ``sys.path`` and its standard
  streams (file descriptors, ``SCM_RIGHTS``).  The worker forks a *supervisor*, the supervisor
  forks the *job*, and the job runs the very same script file as ``__main__`` with all imports
  already done (the job process is marked as such, so its own :func:`hand_over` returns; processes
  the job starts, e.g. a nested Snakemake, are ordinary clients again).
* The job process (the client Snakemake started) waits and ends with the job's exit status,
  or dies of the same signal.  Signals it receives (SIGTERM, SIGINT, SIGHUP) are forwarded to
  the job's process group; if the client itself disappears (SIGKILL), the supervisor sees its
  socket close and kills the job.  So cancelling or killing a run stops its work as before.
* No worker yet: the first job starts one in the background (its own session, its standard
  streams on ``/dev/null``) and runs itself in-process; later jobs find it ready.  Anything
  unexpected while handing over (no socket, a refused or broken connection) also falls back to
  running in-process, so the worker can only make a job faster, never fail it.
* One worker per user, interpreter, environment and *version of the code*: its socket name is
  a digest of the interpreter, the variables that change what an import does (``PYTHON*``,
  ``NUMBA_*``, ``MPL*``, thread counts, ``PAPERREPRO_*``), the installed site-packages and
  the package's source files (mtime and size).  Editing the package starts a new worker; the
  old one, like any worker, exits after :data:`IDLE_SECONDS` without a job.
* Sockets live in a folder only the user can enter (``$XDG_RUNTIME_DIR`` or the temporary
  folder, ``paperrepro-warm-<uid>``, mode 0700, checked).
* ``PAPERREPRO_WARM=0`` turns it off (every job runs in its own fresh process, as Snakemake
  starts it).  It is off by itself inside a scheduler's job (``SLURM_JOB_ID`` and the like: a
  cluster node has no run's worth of jobs to share one), and the cluster-local profile sets it, so
  that profile keeps imitating a scheduler.  Any other ``PAPERREPRO_*`` variable gives a worker of
  its own; the benchmark sets ``PAPERREPRO_WARM_TAG`` to time a cold reproduce with a new worker.

Resource accounting
-------------------
Snakemake's ``benchmark:`` files time a job correctly (the client lives exactly as long as the
job), but their CPU time and memory are sampled from the client's own process tree, which the
forked job is not part of.  So every job also writes its own exact record,
``logs/<run>/bench/<job>.usage.json`` (CPU seconds and peak RSS from ``wait4``/``getrusage``,
and whether it ran in the worker); the report's table of job times reads it.
"""

from __future__ import annotations

import json
import os
import socket
import struct
import sys
import time

__all__ = ["hand_over", "serve", "socket_path", "usage_path", "IDLE_SECONDS", "PRELOAD"]

ENV_SWITCH = "PAPERREPRO_WARM"
SCHEDULER_JOBS = ("SLURM_JOB_ID", "PBS_JOBID", "LSB_JOBID", "JOB_ID", "FLUX_JOB_ID")
"""Variables that say this process is a cluster scheduler's job (the worker is then off)."""

_in_worker = False
"""True in a job process forked by the worker (set by :func:`_run_job`)."""

IDLE_SECONDS = 20.0
"""A worker with no job for this long exits (jobs of one run arrive well within it)."""

PRELOAD = (
    "numpy",
    "pandas",
    "scipy.integrate",
    "scipy.optimize",
    "scipy.linalg",
    "sympy",
    "sympy.physics.units",  # sympy.solve imports it (through simplify) on first use
    "yaml",
    "jsonschema",
    "jinja2",
    "matplotlib",
    "matplotlib.pyplot",
    "numba",
    "mujoco",
    "snakemake.iocontainers",
    "snakemake.script",
)
"""Modules the worker imports before its first job (then every module of the package)."""

_ENV_PREFIXES = ("PYTHON", "NUMBA_", "MPL", "MATPLOTLIB", "OMP_", "OPENBLAS_", "MKL_", "PAPERREPRO_", "LD_")
_HEADER = struct.Struct("!I")
_FORWARDED = ("SIGTERM", "SIGINT", "SIGHUP", "SIGQUIT")


# ---------------------------------------------------------------------------------------------
# where, and which worker


def _folder() -> str | None:
    """The user's private socket folder, created 0700; None if it is not safely ours."""
    base = os.environ.get("XDG_RUNTIME_DIR") or os.environ.get("TMPDIR") or "/tmp"
    folder = os.path.join(base, f"paperrepro-warm-{os.getuid()}")
    try:
        os.makedirs(folder, mode=0o700, exist_ok=True)
        st = os.lstat(folder)
    except OSError:
        return None
    import stat

    if not stat.S_ISDIR(st.st_mode) or st.st_uid != os.getuid() or st.st_mode & 0o077:
        return None
    return folder


def _code_stamp(h, root: str | None = None) -> None:
    """Feed path, mtime and size of every source file under ``root`` (default: the package) into ``h``."""
    stack = [root or os.path.dirname(os.path.abspath(__file__))]
    while stack:
        with os.scandir(stack.pop()) as entries:
            for e in sorted(entries, key=lambda e: e.name):
                if e.is_dir(follow_symlinks=False):
                    if e.name != "__pycache__":
                        stack.append(e.path)
                elif e.name.endswith((".py", ".yaml", ".j2", ".html", ".css", ".js")):
                    st = e.stat()
                    h.update(f"{e.path}:{st.st_mtime_ns}:{st.st_size}\n".encode())


def worker_key() -> str:
    """Digest naming the worker this process may use (interpreter, environment, code version)."""
    import hashlib

    h = hashlib.sha256()
    h.update(f"{sys.executable}\n{sys.version}\n{sys.prefix}\n".encode())
    for k in sorted(os.environ):
        if k.startswith(_ENV_PREFIXES):
            h.update(f"{k}={os.environ[k]}\n".encode())
    for p in sys.path:
        if p.endswith("site-packages") and os.path.isdir(p):
            h.update(f"{p}:{os.stat(p).st_mtime_ns}\n".encode())
    _code_stamp(h)
    return h.hexdigest()[:20]


def socket_path() -> str | None:
    """Path of this process's worker socket (None where there is no private folder)."""
    folder = _folder()
    path = None if folder is None else os.path.join(folder, worker_key() + ".sock")
    return path if path and len(os.fsencode(path)) < 100 else None  # AF_UNIX paths end at 107 bytes


def usage_path(log: str) -> str:
    """Resource record of the job whose log is ``logs/<run>/<job>.log``: ``logs/<run>/bench/<job>.usage.json``."""
    head, name = os.path.split(log)
    return os.path.join(head, "bench", os.path.splitext(name)[0] + ".usage.json")


# ---------------------------------------------------------------------------------------------
# framing: a 4-byte length, then JSON


def _send(sock: socket.socket, obj: dict, fds: list[int] | None = None) -> None:
    data = json.dumps(obj).encode()
    msg = _HEADER.pack(len(data)) + data
    if fds:
        socket.send_fds(sock, [msg], fds)
    else:
        sock.sendall(msg)


def _recv_exact(sock: socket.socket, n: int) -> bytes | None:
    buf = b""
    while len(buf) < n:
        part = sock.recv(n - len(buf))
        if not part:
            return None
        buf += part
    return buf


def _recv(sock: socket.socket) -> dict | None:
    """One message, or None at end of stream."""
    head = _recv_exact(sock, _HEADER.size)
    if head is None:
        return None
    body = _recv_exact(sock, _HEADER.unpack(head)[0])
    return None if body is None else json.loads(body)


# ---------------------------------------------------------------------------------------------
# the client: first lines of every workflow script


def _write_usage(log: str | None, started: float, cpu_s: float, max_rss_mb: float, warm: bool) -> None:
    """Write the job's resource record (:func:`usage_path` of its log) atomically; wall time since ``started``."""
    if not log:
        return
    usage = {"wall_s": time.monotonic() - started, "cpu_s": cpu_s, "max_rss_mb": max_rss_mb, "warm": warm}
    path = usage_path(log)
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        tmp = f"{path}.{os.getpid()}.tmp"
        with open(tmp, "w") as fh:
            json.dump(usage, fh)
        os.replace(tmp, path)
    except OSError:
        pass


def _job_log() -> str | None:
    """The job's first log file, from the ``snakemake`` object of the script preamble."""
    sm = getattr(sys.modules.get("__main__"), "snakemake", None)
    try:
        return str(sm.log[0]) if sm is not None and len(sm.log) else None
    except (AttributeError, IndexError, TypeError):
        return None


def _record_here(log: str | None, started: float) -> None:
    """In-process run: write the job's own resource record when the interpreter exits."""
    import atexit
    import resource

    def record():
        me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime
        _write_usage(log, started, cpu, max(me.ru_maxrss, kids.ru_maxrss) / 1024, warm=False)

    atexit.register(record)


def _std_fds() -> list[int]:
    fds = []
    for fd in (0, 1, 2):
        try:
            os.fstat(fd)
            fds.append(fd)
        except OSError:
            fds.append(os.open(os.devnull, os.O_RDWR))
    return fds


def hand_over() -> None:
    """Run this Snakemake script job in the warm worker if one is up; otherwise return and run here.

    Call it first in a workflow script, before the script's own imports.  When the worker takes
    the job, this function does not return: the process ends with the job's exit status (or its
    signal).  When it returns, the job runs in this process as usual, and its resource record is
    written at exit.  Inside the worker's job process it returns at once.
    """
    started = time.monotonic()
    if _in_worker:
        return
    log = _job_log()
    if log:
        try:
            os.unlink(usage_path(log))
        except OSError:
            pass
    # the file Python runs: Snakemake's preamble points __file__ at the original script and keeps
    # the temporary one, preamble included, as __real_file__
    main_module = sys.modules.get("__main__")
    main = getattr(main_module, "__real_file__", None) or getattr(main_module, "__file__", None)
    usable = main and enabled()
    path = socket_path() if usable else None
    if path is None:
        _record_here(log, started)
        return
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.connect(path)
        request = {
            "argv": sys.argv,
            "cwd": os.getcwd(),
            "env": dict(os.environ),
            "path": sys.path,
            "main": os.path.abspath(main),
            # dispositions this process inherited (a background job's SIGINT is ignored): the job gets the same
            "ignored": _ignored_signals(),
        }
        _send(sock, request, _std_fds())
        reply = _recv(sock)
    except OSError:
        reply = None
        _start_worker(path)
    if not reply or "started" not in reply:
        sock.close()
        _record_here(log, started)
        return
    _wait_for_job(sock, log, started)


def _ignored_signals() -> list[str]:
    """Those of :data:`_FORWARDED` this process ignores (inherited from its parent; Python keeps them)."""
    import signal

    return [name for name in _FORWARDED if signal.getsignal(getattr(signal, name)) == signal.SIG_IGN]


def enabled() -> bool:
    """Whether jobs of this process's environment use the worker (see the module's notes)."""
    if os.environ.get(ENV_SWITCH, "1").strip().lower() in ("0", "false", "no", "off"):
        return False
    if any(os.environ.get(k) for k in SCHEDULER_JOBS):
        return False
    return hasattr(os, "pidfd_open") and hasattr(socket, "send_fds")


def _wait_for_job(sock: socket.socket, log: str | None, started: float) -> None:
    """The worker has the job: forward signals, wait for its status, end this process with it."""
    import signal

    def forward(signum, _frame):
        try:
            _send(sock, {"signal": signum})
        except OSError:
            pass

    for name in set(_FORWARDED) - set(_ignored_signals()):  # an ignored signal stays ignored, as in the job
        signal.signal(getattr(signal, name), forward)
    done = _recv(sock)
    if done is None:
        sys.stderr.write("paperrepro: the warm worker's supervisor of this job ended without a status\n")
        sys.stderr.flush()
        os._exit(1)
    _write_usage(log, started, done["cpu_s"], done["max_rss_mb"], warm=True)
    status = done["status"]
    sys.stdout.flush()
    sys.stderr.flush()
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        signal.signal(sig, signal.SIG_DFL)
        os.kill(os.getpid(), sig)
        time.sleep(1)
    os._exit(os.waitstatus_to_exitcode(status) if os.WIFEXITED(status) else 1)


def _start_worker(path: str) -> None:
    """Start the worker for ``path`` in the background (its own session, no terminal, no output)."""
    import subprocess

    try:  # one is importing its modules already (a marker older than a minute is a dead start's)
        if time.time() - os.stat(path + ".starting").st_mtime < 60:
            return
    except OSError:
        pass
    log = path[: -len(".sock")] + ".log"
    try:
        with open(os.devnull, "rb") as null, open(log, "ab") as out:
            subprocess.Popen(
                # not `-m`: the worker and the scripts must share one module object (_in_worker)
                [sys.executable, "-c", "import sys; from paperrepro.warm import serve; serve(sys.argv[1])", path],
                stdin=null,
                stdout=out,
                stderr=out,
                start_new_session=True,
                close_fds=True,
                cwd="/",
            )
    except OSError:
        pass


# ---------------------------------------------------------------------------------------------
# the worker


def _preload() -> None:
    import importlib
    import pkgutil

    os.environ.setdefault("MPLBACKEND", "Agg")
    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except Exception as exc:  # a missing optional library: its jobs import it themselves
            print(f"warm worker: not preloaded {name}: {exc!r}", flush=True)
    import paperrepro

    for info in pkgutil.walk_packages(paperrepro.__path__, "paperrepro."):
        if info.name.endswith(".__main__"):
            continue
        try:
            importlib.import_module(info.name)
        except Exception as exc:
            print(f"warm worker: not preloaded {info.name}: {exc!r}", flush=True)
    try:  # matplotlib's fonts (text and mathtext): loaded at a figure's first draw otherwise
        import io

        import matplotlib.pyplot as plt

        fig, ax = plt.subplots()
        ax.set_title(r"$\theta$ (rad)", fontweight="bold")
        fig.savefig(io.BytesIO(), format="png")
        plt.close(fig)
    except Exception as exc:
        print(f"warm worker: fonts not loaded: {exc!r}", flush=True)
    try:  # numba's CPU target registries: ~0.3 s at the first numba use of every job otherwise
        from numba.core.registry import cpu_target

        cpu_target.target_context.refresh()
        cpu_target.typing_context.refresh()
    except Exception as exc:
        print(f"warm worker: numba target not prepared: {exc!r}", flush=True)


def _run_job(request: dict, fds: list[int]) -> None:
    """In the forked job process: become the job Snakemake started, run its script, exit."""
    import runpy
    import signal

    os.setpgid(0, 0)
    # the dispositions the client started with, as a fresh interpreter in its place would have them: an
    # inherited SIG_IGN kept, SIGINT otherwise raising KeyboardInterrupt; SIGPIPE stays ignored, as Python sets it
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    for name in _FORWARDED:
        default = signal.default_int_handler if name == "SIGINT" else signal.SIG_DFL
        signal.signal(getattr(signal, name), signal.SIG_IGN if name in request["ignored"] else default)
    for target, fd in zip((0, 1, 2), fds):
        os.dup2(fd, target)
    for fd in fds:
        if fd > 2:
            os.close(fd)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    global _in_worker
    _in_worker = True
    sys.argv = list(request["argv"])
    sys.path[:] = request["path"]
    code = 0
    try:
        runpy.run_path(request["main"], run_name="__main__")
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        if exc.code is not None and not isinstance(exc.code, int):
            print(exc.code, file=sys.stderr)
    except BaseException:
        import traceback

        traceback.print_exc()
        code = 1
    try:
        import atexit

        atexit._run_exitfuncs()
        sys.stdout.flush()
        sys.stderr.flush()
    finally:
        os._exit(code)


def _supervise(conn: socket.socket) -> None:
    """In the forked supervisor: take the request, fork the job, relay signals, report its status."""
    import select
    import signal

    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    # the descriptors travel with the message's first bytes: take the header with them, then the body
    head, fds, _flags, _addr = socket.recv_fds(conn, _HEADER.size, 3)
    if head and len(head) < _HEADER.size:
        head += _recv_exact(conn, _HEADER.size - len(head)) or b""
    body = _recv_exact(conn, _HEADER.unpack(head)[0]) if len(head) == _HEADER.size else None
    if body is None:  # the client went away mid-request
        os._exit(0)
    request = json.loads(body)
    pid = os.fork()
    if pid == 0:
        conn.close()
        _run_job(request, list(fds))
    for fd in fds:
        os.close(fd)
    pidfd = os.pidfd_open(pid)
    try:
        _send(conn, {"started": pid})
    except OSError:  # the client went away before the job began
        _end(pid, pidfd)
    while True:
        ready, _, _ = select.select([conn, pidfd], [], [])
        if pidfd in ready:
            break
        try:
            note = _recv(conn)
        except OSError:
            note = None
        if note is None:  # the client is gone (killed): so is its job
            _end(pid, pidfd)
        if "signal" in note:
            _kill(pid, note["signal"])
    _, status, ru = os.wait4(pid, 0)
    try:
        _send(
            conn,
            {"status": status, "cpu_s": ru.ru_utime + ru.ru_stime, "max_rss_mb": ru.ru_maxrss / 1024},
        )
    except OSError:
        pass
    os._exit(0)


def _end(pid: int, pidfd: int) -> None:
    """Stop the job (its process group): SIGTERM, then SIGKILL after 2 s; reap it; end the supervisor."""
    import select
    import signal

    _kill(pid, signal.SIGTERM)
    if not select.select([pidfd], [], [], 2.0)[0]:
        _kill(pid, signal.SIGKILL)
    os.wait4(pid, 0)
    os._exit(0)


def _kill(pid: int, sig: int) -> None:
    try:
        os.killpg(pid, sig)
    except OSError:
        try:
            os.kill(pid, sig)
        except OSError:
            pass


def _tidy(folder: str, keep: str, age: float = 86400.0) -> None:
    """Remove the files of workers gone for over ``age`` seconds (older code versions) from ``folder``.

    A worker's files are ``<key>.lock``, ``.log``, ``.sock`` (and ``.sock.starting``); a key is
    left alone while its lock is held (its worker is alive) or any of its files is recent.
    """
    import fcntl
    import glob

    now = time.time()
    for lock in glob.glob(os.path.join(folder, "*.lock")):
        key = os.path.basename(lock)[: -len(".lock")]
        files = glob.glob(os.path.join(folder, glob.escape(key) + ".*"))
        if key == keep or any(now - os.lstat(f).st_mtime < age for f in files if os.path.lexists(f)):
            continue
        try:
            fd = os.open(lock, os.O_RDWR)
        except OSError:
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # not held: no worker of this key is alive
            for f in files:
                try:
                    os.unlink(f)
                except OSError:
                    pass
        except OSError:
            pass
        finally:
            os.close(fd)


def serve(path: str, idle: float = IDLE_SECONDS, preload: bool = True) -> None:
    """Run the worker on socket ``path`` until it has had no job for ``idle`` seconds.

    One worker per ``path``: a second one started at the same time finds the lock taken and
    leaves.  The socket is bound under a temporary name and renamed into place once every
    module is imported, so a client never waits on a half-ready worker.
    """
    import fcntl
    import gc
    import select
    import signal

    lock = os.open(path[: -len(".sock")] + ".lock", os.O_RDWR | os.O_CREAT, 0o600)
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return
    starting = path + ".starting"
    open(starting, "w").close()
    _tidy(os.path.dirname(path), keep=os.path.basename(path)[: -len(".sock")])
    try:
        if preload:
            _preload()
        gc.collect()
        gc.freeze()  # forked jobs do not touch (and copy) the preloaded objects when they collect
        tmp = f"{path}.{os.getpid()}"
        server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        server.bind(tmp)
        server.listen(64)
        os.replace(tmp, path)
    finally:
        os.unlink(starting)
    inode = os.stat(path).st_ino
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    live: set[int] = set()
    last = time.monotonic()
    try:
        while True:
            for pid in list(live):
                try:
                    done, _ = os.waitpid(pid, os.WNOHANG)
                except ChildProcessError:
                    done = pid
                if done:
                    live.discard(pid)
            if live:
                last = time.monotonic()
            if time.monotonic() - last > idle:
                break
            try:
                if os.stat(path).st_ino != inode:  # replaced by another worker
                    break
            except OSError:
                break
            if not select.select([server], [], [], 1.0)[0]:
                continue
            conn, _ = server.accept()
            last = time.monotonic()
            pid = os.fork()
            if pid == 0:
                server.close()
                try:
                    _supervise(conn)
                finally:
                    os._exit(0)
            conn.close()
            live.add(pid)
    finally:
        try:
            if os.stat(path).st_ino == inode:
                os.unlink(path)
        except OSError:
            pass
