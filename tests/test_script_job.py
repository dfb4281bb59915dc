"""The end of a workflow script's job (paperrepro.io.script_job.job): its process ends with the block.

A script job's process exits as soon as its block has written everything, skipping the interpreter's
teardown, but with the exit handlers run; anywhere else (a test, a REPL: no script file) the block
just returns.
"""

import ast
import hashlib
import os
import subprocess
import sys
import textwrap
from pathlib import Path
from types import SimpleNamespace

from paperrepro.io import job, read_meta, script_job

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted((ROOT / "workflow" / "scripts").glob("*.py"))


def _is_job_block(node) -> bool:
    return (
        isinstance(node, ast.With)
        and len(node.items) == 1
        and isinstance(call := node.items[0].context_expr, ast.Call)
        and isinstance(call.func, ast.Name)
        and call.func.id == "job"
        and [a.id for a in call.args if isinstance(a, ast.Name)] == ["snakemake"]
    )


def ends_with_job_block(source: str) -> bool:
    """True if the script's one top-level ``with job(snakemake):`` block is its last statement."""
    body = ast.parse(source).body
    blocks = [node for node in body if _is_job_block(node)]
    return len(blocks) == 1 and body[-1] is blocks[0]


def test_every_workflow_script_ends_with_its_job_block():
    """Code after the block would never run in a job: the block is each script's last statement."""
    assert SCRIPTS
    for path in SCRIPTS:
        assert ends_with_job_block(path.read_text()), path.name


def test_the_check_sees_code_after_the_block_and_a_block_that_is_not_the_scripts():
    assert ends_with_job_block("from x import job\nwith job(snakemake):\n    pass\n")
    assert not ends_with_job_block("with job(snakemake):\n    pass\nprint('after')\n")
    assert not ends_with_job_block("with job(snakemake), open('f') as fh:\n    pass\n")
    assert not ends_with_job_block("if True:\n    with job(snakemake):\n        pass\n")
    assert not ends_with_job_block("with job(snakemake):\n    pass\nwith job(snakemake):\n    pass\n")


_SCRIPT = """
import atexit, sys
from pathlib import Path
from types import SimpleNamespace
from paperrepro.io import job

folder = Path(sys.argv[1])
snakemake = SimpleNamespace(
    log=[str(folder / "job.log")], input=[], output=[str(folder / "out.txt")], params=SimpleNamespace(code=None)
)
atexit.register(lambda: (folder / "exit_handler_ran").write_text("yes"))
with job(snakemake):
    print("inside the block")
    sys.stdout.write("buffered, not yet flushed")
    sys.__stdout__.write("to the terminal, unflushed")
    (folder / "out.txt").write_text("result\\n")
    {fail}
(folder / "after_the_block").write_text("ran")
"""


def _run(folder: Path, fail: str = "pass") -> subprocess.CompletedProcess:
    script = folder / "script.py"
    script.write_text(textwrap.dedent(_SCRIPT).replace("{fail}", fail))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}  # stdout buffered, as in a job
    return subprocess.run(
        [sys.executable, str(script), str(folder)], capture_output=True, text=True, timeout=120, env=env
    )


def test_a_script_job_ends_with_its_block_after_its_exit_handlers_and_keeps_its_outputs(tmp_path):
    proc = _run(tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "out.txt").read_text() == "result\n"
    digest = hashlib.sha256((tmp_path / "out.txt").read_bytes()).hexdigest()
    assert read_meta(tmp_path / "out.txt")["sha256"] == digest  # the sidecar the block's end writes
    assert (tmp_path / "exit_handler_ran").read_text() == "yes"
    assert not (tmp_path / "after_the_block").exists()
    log = (tmp_path / "job.log").read_text()
    assert "inside the block" in log and "buffered, not yet flushed" in log
    assert proc.stdout == "to the terminal, unflushed"


def test_a_failing_script_job_still_exits_1_through_the_interpreter(tmp_path):
    proc = _run(tmp_path, fail="raise RuntimeError('boom')")
    assert proc.returncode == 1
    assert "RuntimeError: boom" in (tmp_path / "job.log").read_text()
    assert (tmp_path / "exit_handler_ran").read_text() == "yes"
    assert not (tmp_path / "after_the_block").exists()


def _fake(tmp_path):
    return SimpleNamespace(
        log=[str(tmp_path / "job.log")], input=[], output=[str(tmp_path / "out.txt")], params=SimpleNamespace(code=None)
    )


def test_outside_a_script_the_block_returns_and_inside_one_it_ends_the_process(tmp_path, monkeypatch):
    ended = []
    monkeypatch.setattr(script_job, "_end_process", lambda: ended.append(True))
    smk = _fake(tmp_path)
    with job(smk):  # here __main__ is pytest's (or xdist's): not a script whose snakemake this is
        (tmp_path / "out.txt").write_text("x\n")
    assert ended == []
    assert read_meta(tmp_path / "out.txt")["sha256"] == hashlib.sha256(b"x\n").hexdigest()

    main = sys.modules["__main__"]
    monkeypatch.setattr(main, "snakemake", smk, raising=False)
    monkeypatch.setattr(main, "__file__", str(tmp_path / "script.py"), raising=False)
    with job(smk):
        pass
    assert ended == [True]

    monkeypatch.delattr(main, "__file__")  # a REPL or a notebook that defines snakemake: no script file
    with job(smk):
        pass
    assert ended == [True]
