"""The warm worker (paperrepro.warm): a job handed over behaves as the same job run in its own process.

Each test runs a small stand-in for a Snakemake script job: a file whose first lines imitate
Snakemake's preamble (a ``snakemake`` object with ``log``, ``__real_file__``) and then call
:func:`hand_over`.  The worker of these tests lives in a private socket folder (``XDG_RUNTIME_DIR``
of the test), so it never serves, or is served by, a developer's or another test's worker.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from paperrepro import warm

JOB = """\
import sys, types
snakemake = types.SimpleNamespace(log=[{log!r}])
__real_file__ = __file__
from paperrepro.warm import hand_over
hand_over()
import os
print("numpy preloaded:", "numpy" in sys.modules, flush=True)
print("cwd:", os.getcwd(), "var:", os.environ.get("JOB_VAR"), "argv:", sys.argv[1:], flush=True)
print("to stderr", file=sys.stderr, flush=True)
import signal
print("signals:", [str(signal.getsignal(s)) for s in (signal.SIGPIPE, signal.SIGINT, signal.SIGTERM)], flush=True)
{body}
"""


def _env(folder: Path, **extra) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PAPERREPRO_", "XDG_RUNTIME_DIR"))}
    return env | {"XDG_RUNTIME_DIR": str(folder), "PAPERREPRO_WARM_TAG": "tests"} | extra


def _script(tmp: Path, name: str, body: str = "") -> Path:
    path = tmp / f"{name}.py"
    log = tmp / "logs" / f"{name}.log"
    path.write_text(JOB.format(log=str(log), body=textwrap.dedent(body)))
    return path


def _usage(tmp: Path, name: str) -> dict:
    return json.loads((tmp / "logs" / "bench" / f"{name}.usage.json").read_text())


@pytest.fixture(scope="module")
def worker(tmp_path_factory):
    """A running worker in a private folder: (env for clients, socket path)."""
    folder = tmp_path_factory.mktemp("run")
    env = _env(folder)
    path = subprocess.run(
        [sys.executable, "-c", "from paperrepro.warm import socket_path; print(socket_path())"],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    code = "import sys; from paperrepro.warm import serve; serve(sys.argv[1], idle=120)"
    proc = subprocess.Popen([sys.executable, "-c", code, path], env=env, start_new_session=True)
    deadline = time.time() + 120
    while not os.path.exists(path):
        assert proc.poll() is None and time.time() < deadline, "the worker did not come up"
        time.sleep(0.1)
    yield env, path
    proc.terminate()
    proc.wait(timeout=10)


def _run(script: Path, env: dict, *args, **kw) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(script), *args], env=env, cwd=script.parent, capture_output=True, text=True, **kw
    )


def test_a_handed_over_job_runs_with_its_own_streams_cwd_env_and_status(worker, tmp_path):
    env, _ = worker
    script = _script(tmp_path, "job", "raise SystemExit(3)")
    done = _run(script, env | {"JOB_VAR": "seven"}, "--flag")
    assert done.returncode == 3, done.stderr
    assert "numpy preloaded: True" in done.stdout  # the imports were done before the job began
    assert f"cwd: {tmp_path} var: seven argv: ['--flag']" in done.stdout
    assert "to stderr" in done.stderr
    usage = _usage(tmp_path, "job")
    assert usage["warm"] is True and usage["cpu_s"] >= 0 and usage["max_rss_mb"] > 10
    cold = _run(script, _env(tmp_path, PAPERREPRO_WARM="0", JOB_VAR="seven"), "--flag")
    signals = [line for line in cold.stdout.splitlines() if line.startswith("signals:")]
    assert signals and signals[0] in done.stdout  # the signal dispositions of a fresh interpreter


def test_without_a_worker_the_job_runs_here_and_records_itself(tmp_path):
    env = _env(tmp_path, PAPERREPRO_WARM="0")
    script = _script(tmp_path, "cold", "import numpy; numpy.ones(10**6).sum()")
    done = _run(script, env)
    assert done.returncode == 0, done.stderr
    assert "numpy preloaded: False" in done.stdout
    usage = _usage(tmp_path, "cold")
    assert usage["warm"] is False and usage["cpu_s"] > 0.01 and usage["max_rss_mb"] > 10
    assert not list(tmp_path.glob(f"paperrepro-warm-{os.getuid()}/*.sock"))  # and started no worker


def test_an_exception_in_a_handed_over_job_fails_it_with_its_traceback(worker, tmp_path):
    env, _ = worker
    done = _run(_script(tmp_path, "boom", "raise ValueError('the job broke')"), env)
    assert done.returncode == 1
    assert "ValueError: the job broke" in done.stderr and "Traceback" in done.stderr
    assert not (tmp_path / "logs" / "bench" / "boom.usage.json").exists() or _usage(tmp_path, "boom")["warm"]


def test_an_ignored_signal_stays_ignored_in_the_handed_over_job(worker, tmp_path):
    """A job started in the background (SIGINT ignored, inherited) ignores it in the worker too, like a fresh one."""
    env, _ = worker
    script = _script(tmp_path, "bg")
    ignore = lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)  # noqa: E731
    warm_run = _run(script, env, preexec_fn=ignore)
    cold_run = _run(script, _env(tmp_path, PAPERREPRO_WARM="0"), preexec_fn=ignore)
    assert "numpy preloaded: True" in warm_run.stdout
    line = next(x for x in cold_run.stdout.splitlines() if x.startswith("signals:"))
    assert "'1', '1'" in line and line in warm_run.stdout  # SIGPIPE and SIGINT ignored in both


def _wait_for(path: Path, seconds: float = 30) -> str:
    deadline = time.time() + seconds
    while not (path.exists() and path.read_text().strip()):
        assert time.time() < deadline, f"{path} never written"
        time.sleep(0.05)
    return path.read_text().strip()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return Path(f"/proc/{pid}").exists() and "Z" not in Path(f"/proc/{pid}/stat").read_text().split()[2]


SLEEPER = """
from pathlib import Path
Path("pid.txt").write_text(str(os.getpid()))
import time
time.sleep(60)
"""


@pytest.mark.parametrize("how", ["SIGKILL", "SIGTERM"])
def test_killing_the_client_stops_the_job(worker, tmp_path, how):
    env, _ = worker
    script = _script(tmp_path, "sleeper", SLEEPER)
    client = subprocess.Popen([sys.executable, str(script)], env=env, cwd=tmp_path, stdout=subprocess.DEVNULL)
    job = int(_wait_for(tmp_path / "pid.txt"))
    assert job != client.pid  # it really runs in the worker's job process
    client.send_signal(getattr(signal, how))
    assert client.wait(timeout=10) == -getattr(signal, how)  # the client ends as the job did
    deadline = time.time() + 10
    while _alive(job):
        assert time.time() < deadline, f"the job outlived its client ({how})"
        time.sleep(0.05)


def test_worker_key_follows_environment_and_code(tmp_path, monkeypatch):
    import hashlib

    monkeypatch.setenv("PAPERREPRO_WARM_TAG", "one")
    one = warm.worker_key()
    monkeypatch.setenv("PAPERREPRO_WARM_TAG", "two")
    assert warm.worker_key() != one
    monkeypatch.setenv("PAPERREPRO_WARM_TAG", "one")
    assert warm.worker_key() == one
    (tmp_path / "m.py").write_text("x = 1\n")

    def stamp():
        h = hashlib.sha256()
        warm._code_stamp(h, str(tmp_path))
        return h.hexdigest()

    before = stamp()
    (tmp_path / "m.py").write_text("x = 22\n")
    assert stamp() != before


def test_no_worker_in_an_unsafe_folder_or_a_scheduler_job(tmp_path_factory, monkeypatch):
    tmp_path = tmp_path_factory.mktemp("u")  # short: a socket's address is at most 107 bytes
    monkeypatch.setenv("XDG_RUNTIME_DIR", str(tmp_path))
    folder = tmp_path / f"paperrepro-warm-{os.getuid()}"
    folder.mkdir(mode=0o700)
    assert warm.socket_path().startswith(str(folder))
    folder.chmod(0o777)
    assert warm.socket_path() is None
    long = tmp_path / ("x" * 90)
    long.mkdir()
    monkeypatch.setenv("XDG_RUNTIME_DIR", str(long))
    assert warm.socket_path() is None  # longer than a Unix socket's address can be
    monkeypatch.setenv("SLURM_JOB_ID", "42")
    assert not warm.enabled()
    monkeypatch.delenv("SLURM_JOB_ID")
    monkeypatch.setenv("PAPERREPRO_WARM", "0")
    assert not warm.enabled()


def test_an_idle_worker_exits_and_removes_its_socket(tmp_path):
    env = _env(tmp_path, PAPERREPRO_WARM_TAG="idle")
    path = str(tmp_path / "w.sock")
    code = "import sys; from paperrepro.warm import serve; serve(sys.argv[1], idle=1, preload=False)"
    proc = subprocess.Popen([sys.executable, "-c", code, path], env=env)
    assert proc.wait(timeout=120) == 0
    assert not os.path.exists(path)


def test_usage_record_sits_beside_the_benchmark_file():
    assert warm.usage_path("logs/paper/plot_figure_fig03.log") == os.path.join(
        "logs", "paper", "bench", "plot_figure_fig03.usage.json"
    )


def test_every_rule_names_its_log_and_benchmark_alike():
    """The report finds a job's usage record from its benchmark file: both must carry the job's name."""
    import re

    rules = Path(__file__).parents[1] / "workflow" / "rules"
    pairs = 0
    for smk in rules.glob("*.smk"):
        for body in re.split(r"\nrule ", smk.read_text()):
            log = re.search(r"log:\s*\n\s*f?\"([^\"]+)\"", body)
            bench = re.search(r"benchmark:\s*\n\s*(?:bench\(\"([^\"]+)\"\)|\"([^\"]+)\")", body)
            if log and bench:
                name = bench.group(1) or Path(bench.group(2)).stem
                assert Path(log.group(1).replace("{{", "{").replace("}}", "}")).stem == name, body[:60]
                pairs += 1
    assert pairs >= 15


def test_every_workflow_script_hands_over_before_its_imports():
    """A script that imports first pays its imports in the client: the worker would save it nothing."""
    import ast

    scripts = sorted((Path(__file__).parents[1] / "workflow" / "scripts").glob("*.py"))
    assert len(scripts) >= 15
    for script in scripts:
        body = ast.parse(script.read_text()).body
        first = [node for node in body if not (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant))]
        assert ast.unparse(first[0]) == "from paperrepro.warm import hand_over", script.name
        assert ast.unparse(first[1]) == "hand_over()", script.name


def test_a_new_worker_removes_the_files_of_workers_long_gone(tmp_path):
    old, recent = tmp_path / "old", tmp_path / "recent"
    for key in (old, recent):
        for suffix in (".lock", ".log", ".sock"):
            Path(f"{key}{suffix}").write_text("")
    day_ago = time.time() - 2 * 86400
    for suffix in (".lock", ".log", ".sock"):
        os.utime(f"{old}{suffix}", (day_ago, day_ago))
    warm._tidy(str(tmp_path), keep="new")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["recent.lock", "recent.log", "recent.sock"]


def test_tidying_spares_a_live_workers_files(tmp_path):
    import fcntl

    lock = tmp_path / "live.lock"
    lock.write_text("")
    (tmp_path / "live.log").write_text("")
    day_ago = time.time() - 2 * 86400
    for f in tmp_path.iterdir():
        os.utime(f, (day_ago, day_ago))
    with open(lock) as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        warm._tidy(str(tmp_path), keep="new")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["live.lock", "live.log"]
