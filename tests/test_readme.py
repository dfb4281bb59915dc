"""The README's commands do what the README says of them (exit status, the files it names, no traceback).

`paperrepro` commands run on a project with two recorded runs; `snakemake` commands are dry
runs of a workflow copy (a real run of each is the tiny run of the e2e tests). The tiny run
also checks what the README states of a reproduce: the files of its outputs table, the job
counts, the verdict words, the Python block (run from a subfolder of a project whose run
``paper`` is the tiny run) and ``paperrepro plan`` with ``--run``. Commands that install, need a
cluster plugin or take minutes (pip, pytest, uv, profiles/slurm, benchmarks, ``plan`` with the
paper's robot) are not run here; nor is a value a comment gives for the paper's own run
(``-0.380...``), which only the paper run has.
"""

import itertools
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from paperrepro.catalogue.claim_rules import STATUS_OF_VERDICT
from paperrepro.cli import VERDICTS

from .conftest import ROOT, copy_workflow
from .test_cli import _run

SKIPPED = ("pip ", "pytest", "uv ", "python benchmarks/", "snakemake --profile profiles/slurm", "paperrepro plan")
README = (ROOT / "README.md").read_text()


def _blocks(lang: str = "bash") -> list[str]:
    return re.findall(rf"```{lang}\n(.*?)```", README, re.S)


def _lines(block: str) -> list[tuple[str, str]]:
    """(command, comment) of each shell command of a block: continued lines (ending in ``&&`` or ``\\``)
    joined, comments dropped except the last line's, and a chain ``a && b`` split into its commands."""
    out, pending = [], ""
    for line in block.splitlines():
        command, _, comment = line.partition("#")
        command = command.strip()
        if not command:  # a comment continuing the previous command's
            if out and comment.strip():
                out[-1] = (out[-1][0], f"{out[-1][1]} {comment.strip()}")
            continue
        joined = f"{pending} {command}".strip()
        if joined.endswith(("&&", "\\")):
            pending = joined.removesuffix("\\")
            continue
        pending = ""
        out += [(part.strip(), comment.strip()) for part in joined.split("&&")]
    return out


def readme_commands(prefix: str) -> list[tuple[str, str]]:
    """(command, comment) of every command of the README's bash blocks starting with ``prefix``."""
    commands = [c for block in _blocks() for c in _lines(block)]
    return [(c, note) for c, note in commands if c.startswith(prefix) and not c.startswith(SKIPPED)]


def _section(title: str) -> str:
    return README.split(f"\n## {title}\n", 1)[1].split("\n## ", 1)[0]


def test_the_readme_shows_commands_of_both_kinds():
    assert len(readme_commands("paperrepro ")) >= 5 and len(readme_commands("snakemake ")) >= 4


def test_the_setup_is_one_block_from_a_bare_python_to_the_tests():
    """Python 3.11 alone: make and activate a venv, install the lock and the project, reproduce; then pytest."""
    block = _section("Set up").split("```bash\n", 1)[1].split("```", 1)[0]
    first = [c for c, _ in _lines(block)]
    assert first[:5] == [
        "python3.11 -m venv .venv",
        ". .venv/bin/activate",
        "pip install --require-hashes -r requirements.lock",
        "pip install --no-deps -e .",
        "snakemake --cores 2",
    ]
    assert first[5:] == ["pytest"], "after the chain: the tests, and nothing else"
    assert all(ln.rstrip().endswith("&&") for ln in block.split("\n")[:2]), "one chain: a failed step stops it"
    ignored = subprocess.run(["git", "check-ignore", "-q", ".venv/bin/python"], cwd=ROOT)
    assert ignored.returncode == 0, ".venv/ must be ignored by git"


def _built_runs(command: str) -> set:
    """Runs a snakemake command of the README builds: ``run=NAME``, a config file's ``run:``, else ``paper``."""
    if not command.startswith("snakemake "):
        return set()
    named = re.findall(r"\brun=(\S+)", command)
    for configfile in re.findall(r"--configfile (\S+)", command):
        named += re.findall(r"^run: *(\S+)", (ROOT / configfile).read_text(), re.M)
    if named:
        return set(named)
    return {"paper"} if "--config" not in command else set()


def _used_runs(command: str) -> set:
    """Runs a paperrepro command of the README reads: ``view RUN``, ``compare A B``, ``--run RUN``."""
    args = shlex.split(command)[1:]
    used = set(re.findall(r"--run (\S+)", command))
    if args and args[0] == "view":
        used.add(args[1] if len(args) > 1 and not args[1].startswith("-") else "paper")
    if args and args[0] == "compare":
        used |= set(args[1:3])
    return used


def test_nothing_is_used_before_the_readme_builds_it():
    built = set()
    for block in _blocks():
        for command, _ in _lines(block):
            missing = _used_runs(command) - built if command.startswith("paperrepro ") else set()
            assert not missing, f"{command!r} uses run(s) {missing} before a command builds them"
            built |= _built_runs(command)
    assert {"paper", "soft"} <= built


def test_the_verdict_words_are_the_clis():
    words = re.search(r"Each claim's verdict is `(\w+)`, `(\w+)`, `(\w+)` or `(\w+)`", README).groups()
    assert words == VERDICTS


def test_the_readme_names_the_contracts_status_of_each_verdict():
    said = re.search(r"column `status`, the same word except that both `(\w+)` and\s+`(\w+)` are `(\w+)`", README)
    assert said, "the README relates status to verdict"
    assert {v: said.group(3) for v in said.groups()[:2]} == {v: s for v, s in STATUS_OF_VERDICT.items() if s != v}


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("readme")
    _run(root, "paper")
    _run(root, "soft", {"mu": 0.3, "nu": 2.0})
    for run in ("paper", "soft"):
        (root / "report" / run).mkdir(parents=True)
        (root / "report" / run / "index.html").write_text("<!DOCTYPE html>")
    return root


@pytest.mark.parametrize("command, comment", readme_commands("paperrepro "))
def test_readme_paperrepro_command(two_runs, command, comment):
    exe = Path(sys.executable).with_name("paperrepro")
    env = os.environ | {"BROWSER": "true"}  # "opens it in the browser": a browser that exits at once
    proc = subprocess.run([exe, *shlex.split(command)[1:]], cwd=two_runs, capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout
    for named in re.findall(r"report/\S+\.html", comment):  # a file the comment says it prints or writes
        assert (two_runs / named).exists() or named in proc.stdout, (named, proc.stdout)
    if command.split()[1] == "compare":
        assert (two_runs / "report" / "paper" / "compare-soft.html").exists()


@pytest.fixture(scope="module")
def workflow_copy(tmp_path_factory):
    return copy_workflow(tmp_path_factory.mktemp("readme_wf"))


@pytest.mark.e2e
@pytest.mark.parametrize("command, comment", readme_commands("snakemake "))
def test_readme_snakemake_command_plans_what_it_says(workflow_copy, command, comment):
    args = shlex.split(command)[1:]
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", *args], cwd=workflow_copy, capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr + proc.stdout
    for folder in re.findall(r"results/[^\s,]+/", comment):  # "writes results/<run>/"
        assert folder in proc.stdout, (folder, proc.stdout[-1500:])
    assert not (workflow_copy / "results").exists() or not any((workflow_copy / "results").iterdir())


def _stated(pattern: str) -> int:
    found = re.findall(pattern, " ".join(_section("Set up").split()))
    assert len(found) == 1, (pattern, found)
    return int(found[0])


@pytest.mark.e2e
def test_the_job_counts_are_snakemakes_and_the_reports(workflow_copy, tiny_project):
    """ "runs N jobs", Snakemake's "N+1 of N+1 steps" (with ``all``) and the provenance's "over M jobs"."""
    jobs, steps = _stated(r"runs (\d+) jobs"), _stated(r'"(\d+) of \1 steps"')
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--cores", "2"], cwd=workflow_copy, capture_output=True, text=True
    )
    stats = dict(re.findall(r"^(\w+)\s+(\d+)$", proc.stdout + proc.stderr, re.M))
    assert int(stats["total"]) == steps and stats["all"] == "1" and jobs == steps - 1, proc.stdout[-1500:]
    timed = _stated(r'\("over (\d+) jobs"\)')
    report = (tiny_project / "report" / "tiny" / "index.html").read_text()
    assert re.search(rf"over {timed} jobs\)", report), re.findall(r"over \d+ jobs", report)
    untimed = re.search(r"all but (.*?) itself", " ".join(_section("Set up").split())).group(1)
    assert jobs - timed == len(re.findall(r"`(\w+)`", untimed))


def _expand(pattern: str) -> list[str]:
    """``fig{02,03}.png`` -> ``fig02.png``, ``fig03.png`` (every brace group, in order)."""
    parts = re.split(r"\{([^{}]*)\}", pattern)
    options = [p.split(",") if k % 2 else [p] for k, p in enumerate(parts)]
    return ["".join(choice) for choice in itertools.product(*options)]


def _outputs_table() -> list[re.Pattern]:
    """A pattern per file the README's outputs table names under results/ (``<run>``, ``<i>`` any name)."""
    rows = re.findall(r"^\| `(results/[^`]+)` \| (.*) \|$", _section("Where outputs land"), re.M)
    patterns = []
    for path, content in rows:
        if path.endswith("/benchmarks/"):  # "only after snakemake --cores 2 benchmarks"
            continue
        tokens = re.findall(r"`([\w.{},<>]+)`", content)
        if path.endswith("/simulate/"):  # experiment names: simulate/<experiment>.csv
            names = [f"{path}{t}.csv" for t in tokens]
        elif path.endswith("/"):  # file names; other quoted words are columns or config keys
            names = [path + t for t in tokens if re.search(r"\.(csv|png|pkl|py|yaml)$", t)]
        else:
            names = [path]
        for name in (n for pattern in names for n in _expand(pattern)):
            patterns.append(re.compile(re.escape(name).replace("<run>", r"[^/]+").replace("<i>", r"\d+")))
    return patterns


@pytest.mark.e2e
def test_the_outputs_table_lists_what_a_reproduce_writes(tiny_project):
    patterns = _outputs_table()
    written = sorted(
        str(p.relative_to(tiny_project))
        for p in (tiny_project / "results").rglob("*")
        if p.is_file() and not p.name.startswith(".") and p.name != "README.md"
    )
    unlisted = [f for f in written if not any(p.fullmatch(f) for p in patterns)]
    assert not unlisted, f"written but not in the README's table: {unlisted}"
    missing = [p.pattern for p in patterns if not any(p.fullmatch(f) for f in written)]
    conditional = ("run_config_history", "_chunk")  # written by a named run updated in place, a chunked sweep
    assert all(any(c in m for c in conditional) for m in missing), f"in the README's table but not written: {missing}"
    assert "`run_config_history.yaml` (earlier values of a run updated in place) only once" in README
    assert "with `sweep_chunks` > 1 merged from `y_gait_chunk<i>.csv`" in README


@pytest.fixture(scope="module")
def tiny_as_paper(tiny_project, tmp_path_factory):
    """A project whose run ``paper`` is the tiny run (linked), with an empty ``notebooks/`` folder."""
    root = tmp_path_factory.mktemp("as_paper")
    shutil.copy(ROOT / "Snakefile", root / "Snakefile")
    shutil.copytree(ROOT / "config", root / "config")
    for top in ("results", "report"):
        (root / top).mkdir()
        (root / top / "paper").symlink_to(tiny_project / top / "tiny")
    (root / "results" / "symbolic").symlink_to(tiny_project / "results" / "symbolic")
    (root / "notebooks").mkdir()
    return root


@pytest.mark.e2e
def test_the_python_block_runs_from_a_notebooks_folder(tiny_as_paper, monkeypatch):
    (block,) = _blocks("python")
    monkeypatch.chdir(tiny_as_paper / "notebooks")
    namespace: dict = {}
    exec(compile(block, "README.md", "exec"), namespace)  # the README's own code, as a notebook runs it
    r = namespace["r"]
    assert r.folder.resolve() == (tiny_as_paper / "results" / "paper").resolve()
    shown = {str(r.figure("fig05").relative_to(r.folder)), str(r.report.relative_to(r.folder.parent.parent))}
    for named in re.findall(r"\b(?:figures|report)/[\w/]+\.\w+", block):  # "paths of figures/fig05.png ..."
        assert named in shown, (named, shown)
    typed = re.findall(r'"(fig\w+|Fig\. \d+)"', block)  # "Fig. 5", "fig5", "fig05"
    assert len(typed) >= 3 and all(r.figure(t).name == "fig05.png" for t in typed), typed


@pytest.mark.e2e
@pytest.mark.slow  # plans a path and simulates it (about 10 s): in CI (pytest -m slow)
def test_plan_with_a_run_writes_the_files_the_readme_names(tiny_project, tmp_path):
    (command,) = [c for block in _blocks() for c, _ in _lines(block) if "plan" in c and "--run" in c]
    args = shlex.split(command.replace("--run soft", "--run tiny"))[1:]  # the tiny run in place of soft
    exe = Path(sys.executable).with_name("paperrepro")
    proc = subprocess.run(
        [exe, "--root", str(tiny_project), *args], cwd=tmp_path, capture_output=True, text=True, timeout=300
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    prefix = args[args.index("--out") + 1]
    section = _section("Beyond the paper")
    for tail in re.findall(r"`PREFIX([\w.]+)`", section):  # PREFIX.csv, PREFIX_path.csv, PREFIX.png
        assert (tmp_path / f"{prefix}{tail}").is_file(), tail
    assert re.search(r"^\d+ segments, ", proc.stdout, re.M) and "reached (" in proc.stdout
    for name in (f"{prefix}.csv", "plan.csv", "plan.png"):  # the example's and the default prefix's
        ignored = subprocess.run(["git", "check-ignore", "-q", name], cwd=ROOT)
        assert ignored.returncode == 0, f"{name} is not ignored by git"
