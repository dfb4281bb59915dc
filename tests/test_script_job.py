"""The end of a workflow script's job (paperrepro.io.script_job.job): its process ends with the block.

A script job's process exits as soon as its block has written everything, skipping the interpreter's
teardown, but with the exit handlers run; anywhere else (a test, a notebook) the block just returns.
"""

import ast
import hashlib
import os
import subprocess
import sys
import textwrap
from pathlib import Path
from types import SimpleNamespace

from paperrepro.io import job, read_meta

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


def test_every_workflow_script_ends_with_its_job_block():
    """Code after the block would never run in a job: the block is each script's last statement."""
    assert SCRIPTS
    for path in SCRIPTS:
        body = ast.parse(path.read_text()).body
        blocks = [node for node in body if _is_job_block(node)]
        assert len(blocks) == 1 and body[-1] is blocks[0], path.name


def test_the_check_sees_code_after_the_block(tmp_path):
    body = ast.parse("with job(snakemake):\n    pass\nprint('after')\n").body
    assert _is_job_block(body[0]) and body[-1] is not body[0]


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


def test_outside_a_script_the_block_returns(tmp_path):
    smk = SimpleNamespace(
        log=[str(tmp_path / "job.log")], input=[], output=[str(tmp_path / "out.txt")], params=SimpleNamespace(code=None)
    )
    ran = []
    with job(smk):
        (tmp_path / "out.txt").write_text("x\n")
    ran.append("after the block")  # this process (pytest's) goes on
    assert ran == ["after the block"]
    assert read_meta(tmp_path / "out.txt")["sha256"] == hashlib.sha256(b"x\n").hexdigest()
