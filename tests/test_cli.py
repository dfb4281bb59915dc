"""The ``paperrepro`` command line: help, version, runs (damaged ones too), compare, view, check, the wheel."""

import os
import re
import subprocess
import sys
import sysconfig
from pathlib import Path

import pandas as pd
import pytest
import yaml

from paperrepro.catalogue.claim_rules import STATUS_OF_VERDICT
from paperrepro.cli import VERDICTS, build_parser, compare_runs, main, rebuild_command, run_table
from paperrepro.config import check_config
from paperrepro.io import read_csv, write_csv

from .conftest import ROOT


def _run(root: Path, name: str, cfg: dict | None = None, verdicts=("reproduced", "reproduced", "not_judged")):
    folder = root / "results" / name / "analyse"
    folder.mkdir(parents=True)
    claims = pd.DataFrame(
        {
            "claim_id": [f"c{i}" for i in range(len(verdicts))],
            "description": [f"claim {i}" for i in range(len(verdicts))],
            "paper_value": [0.1 * i for i in range(len(verdicts))],
            "reproduced_value": [0.1 * i + 0.01 for i in range(len(verdicts))],
            "status": [STATUS_OF_VERDICT[v] for v in verdicts],
            "verdict": list(verdicts),
            "tolerance": [0.05] * len(verdicts),
            "section": ["4.1"] * len(verdicts),
            "interpretation": [""] * len(verdicts),
        }
    )
    write_csv(claims, folder / "claims.csv")
    (folder / "run_config.yaml").write_text(yaml.safe_dump(check_config((cfg or {}) | {"run": name}), sort_keys=False))
    return folder


def _actions(parser):
    for action in parser._actions:
        yield action
        for sub in getattr(action, "choices", None) or {}:
            if hasattr(action.choices[sub], "_actions"):
                yield from _actions(action.choices[sub])


def test_every_argument_has_help_without_markup():
    for action in _actions(build_parser()):
        if action.dest not in ("help", "cmd"):
            assert action.help, action.dest
            assert "``" not in action.help, action.dest
    assert "``" not in build_parser().format_help()


def test_version(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0 and capsys.readouterr().out.startswith("paperrepro ")


def test_runs_lists_a_damaged_run_and_goes_on(tmp_path, capsys):
    _run(tmp_path, "good", {"mu": 0.3})
    bad = _run(tmp_path, "bad")
    (bad / "claims.csv").write_text("\x00\x01garbage without a status column\n")
    (bad / "run_config.yaml").write_text(": : not yaml [\n")
    (tmp_path / "results" / "symbolic").mkdir()
    (tmp_path / "results" / "README.md").write_text("")
    table = run_table(tmp_path).set_index("run")
    assert sorted(table.index) == ["bad", "good"]
    assert table.loc["good", "reproduced"] == 2 and table.loc["good", "parameters"] == "mu=0.3"
    assert table.loc["good", "state"] == "complete"
    assert table.loc["bad", "state"].startswith(
        "damaged: analyse/claims.csv damaged or unrecorded; analyse/run_config.yaml"
    )
    assert main(["--root", str(tmp_path), "runs"]) == 0
    assert "damaged" in capsys.readouterr().out


def test_compare_a_run_with_itself_has_sensible_columns(tmp_path):
    _run(tmp_path, "paper")
    _run(tmp_path, "soft", {"mu": 0.3}, verdicts=("reproduced", "not_reproduced", "not_judged"))
    same = compare_runs(tmp_path, "paper", "paper")
    assert list(same.columns) == ["claim", "paper value", "paper", "paper verdict"]
    both = compare_runs(tmp_path, "paper", "soft")
    assert list(both.columns) == ["claim", "paper value", "paper", "paper verdict", "soft", "soft verdict"]
    assert not any(c.endswith(("_x", "_y")) for c in list(same.columns) + list(both.columns))


def test_compare_into_a_closed_pipe_has_no_traceback(tmp_path):
    for i in range(3):
        _run(tmp_path, f"r{i}", {"mu": 0.3 + i / 10}, verdicts=("reproduced",) * 2000)
    cmd = f"{sys.executable} -m paperrepro.cli --root {tmp_path} compare r0 r1 | head -n 2"
    proc = subprocess.run(cmd, shell=True, capture_output=True, text=True, env=os.environ.copy())
    assert len(proc.stdout.splitlines()) == 2
    assert "Traceback" not in proc.stderr and "BrokenPipe" not in proc.stderr, proc.stderr


def test_view_suggests_the_runs_own_parameters(tmp_path, capsys):
    _run(tmp_path, "soft", {"mu": 0.3, "nu": 2.0})
    assert main(["--root", str(tmp_path), "view", "soft", "--no-browser"]) == 1
    err = capsys.readouterr().err
    assert "snakemake --cores 2 report --config run=soft mu=0.3 nu=2.0" in err
    assert rebuild_command(tmp_path, "paper") == "snakemake --cores 2 report"


def test_check_command(tmp_path, capsys):
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text((ROOT / "config" / "config.yaml").read_text())
    assert main(["--root", str(tmp_path), "check", "mu=0.3000001"]) == 0
    assert "run name: mu-0.3000001" in capsys.readouterr().out
    assert main(["--root", str(tmp_path), "check", "M=2"]) == 1
    assert capsys.readouterr().err.strip() == (
        "paperrepro: invalid configuration: config key 'M' was renamed to 'mass': use mass=2 (in a config file: `mass: 2`)"
    )
    assert main(["--root", str(tmp_path), "check", "--configfile", str(tmp_path / "nope.yaml")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "nope.yaml does not exist" in err


def test_bad_run_name_is_one_line(tmp_path, capsys):
    assert main(["--root", str(tmp_path), "view", "../x", "--no-browser"]) == 2
    assert capsys.readouterr().err.strip() == "paperrepro: invalid run name '../x': no path separators or '..'"


@pytest.mark.e2e
@pytest.mark.slow  # builds a wheel and a virtual environment (about 10 s): in CI (pytest -m slow)
def test_wheel_installs_and_runs_outside_the_source_tree(tmp_path):
    import shutil

    src = tmp_path / "src"  # a clean copy: no build/ or egg-info left from an earlier build may supply files
    shutil.copytree(ROOT / "src", src / "src", ignore=shutil.ignore_patterns("*.egg-info", "__pycache__"))
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy(ROOT / name, src / name)
    wheels = tmp_path / "wheels"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(src)],
        check=True,
        capture_output=True,
    )
    (wheel,) = wheels.glob("paperrepro-*.whl")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    py = venv / "bin" / "python"
    # the dependencies of this environment, without its (editable) paperrepro: a plain path in a .pth file
    # adds the folder but does not run the .pth files inside it
    purelib = subprocess.run(
        [py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], capture_output=True, text=True
    ).stdout.strip()
    Path(purelib, "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    subprocess.run([py, "-m", "pip", "install", "-q", "--no-deps", "--force-reinstall", str(wheel)], check=True)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    work = tmp_path / "elsewhere"
    (work / "results").mkdir(parents=True)
    exe = venv / "bin" / "paperrepro"
    for args, code in (
        (["--help"], 0),
        (["--version"], 0),
        (["runs"], 1),
        (["check", "mu=0.3"], 0),
        (["check", "M=2"], 1),  # an invalid configuration: 1, as snakemake --config M=2
    ):
        proc = subprocess.run([exe, *args], cwd=work, env=env, capture_output=True, text=True)
        assert proc.returncode == code, (args, proc.stdout, proc.stderr)
        assert "Traceback" not in proc.stderr, proc.stderr
    where = subprocess.run(
        [py, "-c", "import paperrepro.config as c; print(c.__file__); print(c.check_config({'mu': 0.3})['run'])"],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    assert str(venv) in where[0] and where[1] == "mu-0.3"


def test_plan_refuses_a_target_that_is_not_finite_in_one_line(capsys, tmp_path):
    from paperrepro.cli import main

    assert main(["--root", str(tmp_path), "plan", "nan", "0", "0"]) != 0
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "finite" in err


def test_plan_without_a_generated_model_says_how_to_build_it(capsys, tmp_path):
    from paperrepro.cli import main

    assert main(["--root", str(tmp_path), "plan", "0.1", "0", "0"]) != 0
    assert "snakemake --cores 1" in capsys.readouterr().err


@pytest.mark.parametrize(
    "argv, named",
    [
        (["--bogus"], "unrecognized arguments: --bogus"),
        (["view", "--bogus"], "paperrepro view: error: unrecognized arguments: --bogus"),  # the command's usage
        (["check", "--bogus"], "paperrepro check: error: unrecognized arguments: --bogus"),
        (["compare", "paper"], "the following arguments are required: RUN_B"),
        (["frobnicate"], "invalid choice: 'frobnicate'"),
        ([], "missing COMMAND"),
    ],
)
def test_usage_errors_name_the_argument_and_exit_2(argv, named, capsys):
    with pytest.raises(SystemExit) as info:
        main(argv)
    err = capsys.readouterr().err
    assert info.value.code == 2 and named in err and "Traceback" not in err


@pytest.mark.parametrize("argv", [["view", "nothere", "--no-browser"], ["compare", "paper", "nothere"]])
def test_unknown_run_exits_1_listing_the_runs(tmp_path, argv, capsys):
    _run(tmp_path, "paper")
    _run(tmp_path, "soft", {"mu": 0.3})
    assert main(["--root", str(tmp_path), *argv]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no run 'nothere'" in err and "(runs: paper, soft)" in err


def test_compare_prints_and_writes_the_page(tmp_path, capsys):
    _run(tmp_path, "paper")
    _run(tmp_path, "soft", {"mu": 0.3}, verdicts=("reproduced", "not_reproduced", "not_judged"))
    assert main(["--root", str(tmp_path), "compare", "paper", "soft"]) == 0
    out, err = capsys.readouterr()
    page = tmp_path / "report" / "paper" / "compare-soft.html"
    assert "soft verdict" in out and "not_judged: the paper's number assumes" in out
    assert f"comparison page written to {page}" in err
    html = page.read_text()
    assert html.startswith("<!DOCTYPE html>") and "claim 1" in html and "mu" in html


def test_runs_explains_not_judged(tmp_path, capsys):
    _run(tmp_path, "paper")
    assert main(["--root", str(tmp_path), "runs"]) == 0
    assert "not_judged: the paper's number assumes" in capsys.readouterr().out


def test_runs_counts_the_verdicts_not_the_contracts_status(tmp_path):
    _run(tmp_path, "soft", {"mu": 0.3}, verdicts=("reproduced", "not_meaningful", "not_judged"))
    row = run_table(tmp_path).set_index("run").loc["soft"]
    assert [row[k] for k in VERDICTS] == [1, 0, 1, 1]


def test_runs_reads_a_claims_file_without_verdict_from_its_status(tmp_path):
    folder = _run(tmp_path, "old", {"mu": 0.3}, verdicts=("reproduced", "not_reproduced", "not_judged"))
    write_csv(read_csv(folder / "claims.csv").drop(columns="verdict"), folder / "claims.csv")  # an older layout
    row = run_table(tmp_path).set_index("run").loc["old"]
    assert [row[k] for k in VERDICTS] == [1, 1, 1, 0]  # status qualitative: not judged


def test_a_malformed_override_is_a_usage_error_and_a_bad_value_an_invalid_configuration(tmp_path, capsys):
    """Same kinds, same codes as the workflow: not KEY=VALUE exits 2; a value out of range exits 1."""
    assert main(["--root", str(tmp_path), "check", "mu"]) == 2
    assert "override 'mu' is not KEY=VALUE" in capsys.readouterr().err
    assert main(["--root", str(tmp_path), "check", "mu=abc"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("paperrepro: invalid configuration: config key 'mu'")


def test_compare_on_a_full_disk_is_one_line_and_leaves_no_page(tmp_path, capsys, monkeypatch):
    import errno

    _run(tmp_path, "paper")
    _run(tmp_path, "soft", {"mu": 0.3})

    def full(self, *args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr("pathlib.Path.write_text", full)
    assert main(["--root", str(tmp_path), "compare", "paper", "soft"]) == 1
    err = capsys.readouterr().err.splitlines()[-1]
    assert re.match(r"paperrepro: cannot write .*compare-soft\.html: No space left on device \(ENOSPC\)", err)
    assert [p.name for p in (tmp_path / "report" / "paper").iterdir()] == []


def test_plan_prefix_default_folder_and_empty(tmp_path):
    from paperrepro.cli import UsageError
    from paperrepro.cli.plan_command import plan_prefix

    assert plan_prefix(None, tmp_path, "soft") == tmp_path / "results" / "soft" / "plans" / "plan"
    assert plan_prefix("sub/", tmp_path, "paper") == Path("sub") / "plan"  # a folder: the files go inside it
    (tmp_path / "there").mkdir()
    assert plan_prefix(str(tmp_path / "there"), tmp_path, "paper") == tmp_path / "there" / "plan"
    assert plan_prefix("plans/turn.v2", tmp_path, "paper") == Path("plans/turn.v2")
    for empty in ("", "  "):
        with pytest.raises(UsageError, match="--out must name a prefix"):
            plan_prefix(empty, tmp_path, "paper")


@pytest.mark.parametrize(
    "argv, message",
    [
        (["plan", "0", "0", "0.3", "--max-time", "nan"], "--max-time must be a finite number of seconds > 0"),
        (["plan", "0", "0", "0.3", "--max-time", "-5"], "--max-time must be a finite number of seconds > 0"),
        (["plan", "0.001", "0", "0"], "within the plan's tolerance"),
        (["plan", "0", "0", "6.2832"], "within the plan's tolerance"),  # a full turn is the start
        (["plan", "0", "0", "0.3", "--out", ""], "--out must name a prefix"),
    ],
)
def test_plan_refusals_are_one_line_with_exit_2(tmp_path, capsys, argv, message):
    assert main(["--root", str(tmp_path), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("paperrepro: ") and "\n" not in err and message in err


def test_a_second_plan_with_the_same_prefix_is_refused(tmp_path):
    from paperrepro.cli import CliError
    from paperrepro.cli.plan_command import hold_plan_lock
    from paperrepro.runlock import release

    lock = hold_plan_lock(tmp_path / "plans" / "turn")
    try:
        code = (
            "import sys; from pathlib import Path; from paperrepro.cli import CliError; from paperrepro.cli.plan_command import hold_plan_lock\n"
            f"try: hold_plan_lock(Path({str(tmp_path / 'plans' / 'turn')!r}))\n"
            "except CliError as e: print(e); sys.exit(3)"
        )
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        assert proc.returncode == 3 and "another plan is writing" in proc.stdout
    finally:
        release(lock)
    release(hold_plan_lock(tmp_path / "plans" / "turn"))  # free again once the first one ends
    # nothing but the lock's own file, which filelock keeps (unlocked) so that every waiter locks one inode
    assert [p.name for p in (tmp_path / "plans").iterdir()] == [".turn.plan.lock"]
    assert CliError


def test_ctrl_c_is_one_line_and_exit_130(tmp_path, capsys, monkeypatch):
    import paperrepro.cli as cli

    def interrupted(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "cmd_runs", interrupted)
    assert main(["--root", str(tmp_path), "runs"]) == 130
    err = capsys.readouterr().err.strip()
    assert err == "paperrepro: interrupted; nothing of `runs` was written"


def test_missing_command_names_plan(capsys):
    with pytest.raises(SystemExit) as info:
        main([])
    assert info.value.code == 2 and "view, runs, compare, check, plan" in capsys.readouterr().err
    assert "plan a motion" in build_parser().format_help()


def test_view_of_a_run_not_built_says_how_to_build_it(tmp_path, capsys):
    assert main(["--root", str(tmp_path), "view", "soft", "--no-browser"]) == 1
    err = capsys.readouterr().err.strip()
    assert (
        "\n" not in err
        and "no run 'soft'" in err
        and "build it with: snakemake --cores 2 report --config run=soft" in err
    )


@pytest.mark.parametrize("kind", ["symlink", "fifo", "device", "missing folder", "folder"])
def test_compare_refuses_a_page_path_that_is_not_a_regular_file(tmp_path, capsys, kind):
    _run(tmp_path, "paper")
    target = tmp_path / "kept.html"
    target.write_text("kept")
    out = {
        "symlink": tmp_path / "link.html",
        "fifo": tmp_path / "fifo.html",
        "device": Path("/dev/null"),
        "missing folder": tmp_path / "nowhere" / "x.html",
        "folder": tmp_path / "dir.html",
    }[kind]
    if kind == "symlink":
        out.symlink_to(target)
    elif kind == "fifo":
        os.mkfifo(out)
    elif kind == "folder":
        out.mkdir()
    assert main(["--root", str(tmp_path), "compare", "paper", "paper", "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith("paperrepro: --out ") and "\n" not in err
    assert target.read_text() == "kept" and not (tmp_path / "nowhere").exists()


def test_check_updates_a_named_run_in_place_as_the_workflow_does(tmp_path, capsys):
    _run(tmp_path, "tiny", {"slope": 12.0})
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text("run: tiny\nslope: 12.0\n")
    assert main(["--root", str(tmp_path), "check", "--configfile", str(cfg), "run=tiny", "slope=13"]) == 0
    out = capsys.readouterr().out
    assert "run name: tiny" in out and "would be updated in place: slope: recorded 12.0, requested 13.0" in out


def test_check_never_updates_an_automatic_run(tmp_path, capsys):
    _run(tmp_path, "mu-0.3", {"mu": 0.3})
    assert main(["--root", str(tmp_path), "check", "run=mu-0.3", "nu=2"]) == 1
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "run 'mu-0.3' is named after the values it was built with" in err
    assert main(["--root", str(tmp_path), "check", "mu=0.3"]) == 0  # the folder still holds its name's values


def test_check_reads_files_in_a_c_locale(tmp_path):
    env = os.environ | {"LC_ALL": "C", "LANG": "C", "PYTHONUTF8": "0", "PYTHONIOENCODING": ""}
    exe = Path(sys.executable).with_name("paperrepro")
    proc = subprocess.run([exe, "--root", str(tmp_path), "check", "mu=0.3"], capture_output=True, text=True, env=env)
    assert proc.returncode == 0 and "run name: mu-0.3" in proc.stdout, proc.stderr


def test_runs_marks_a_run_with_a_truncated_simulation_damaged(tmp_path):
    folder = _run(tmp_path, "good")
    sim = folder.parent / "simulate" / "mujoco_y_gait_cycles.csv"
    write_csv(pd.DataFrame({"t": [0.0, 1.0, 2.0], "y": [0.0, -0.1, -0.2]}), sim)
    assert run_table(tmp_path).set_index("run").loc["good", "state"] == "complete"
    sim.write_bytes(sim.read_bytes()[:12])  # cut short
    state = run_table(tmp_path).set_index("run").loc["good", "state"]
    assert state == "damaged: simulate/mujoco_y_gait_cycles.csv damaged"
