"""The workflow's set-up: what the Snakefile checks at parse time and does when a real run starts.

:func:`setup_workflow` runs while Snakemake parses the workflow (every invocation, dry runs too):
the folder's presence lock and a stale Snakemake lock named, each config file read again
strictly, the merged configuration checked once, the run's folders judged (a run named explicitly
is updated in place), the interpreter path checked. :func:`start_run` runs in ``onstart`` (only
a real run with jobs to do): pre-flight checks, the run's lock, the jobs a killed Snakemake left
running, temporaries, the history of an update in place, the cost of a large sweep, the
invocation record, the bytecode and the job graph; :func:`end_run` (``onsuccess``, ``onerror``)
releases the run's lock. Each refusal is one line, ``paperrepro: <what is wrong and what to
do>``, and exit status 1.
"""

from __future__ import annotations

import json
import os
import shlex
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from paperrepro import compile_bytecode
from paperrepro.config import (
    HISTORY_NAME,
    ConfigError,
    check_config,
    check_run_paths,
    load_config_file,
    load_schema,
    paper_defaults,
    record_history,
    run_update,
)
from paperrepro.io import remove_temporaries
from paperrepro.paths import run_paths
from paperrepro.preflight import PreflightError, check_interpreter, preflight
from paperrepro.runlock import (
    JOBS_ENV,
    LOCK_FOLDER,
    RunLock,
    RunLocked,
    acquire,
    hold_presence,
    job_folder,
    release,
    stale_lock_message,
    wait_for_jobs,
)

__all__ = ["SetupError", "Setup", "check_workflow_config", "setup_workflow", "start_run", "end_run", "prepare_run"]


class SetupError(RuntimeError):
    """The workflow cannot start: one line saying what is wrong and what to do."""


@dataclass
class Setup:
    """The checked configuration of one invocation.

    Attributes
    ----------
    config : dict
        Every schema key, values coerced, ``run`` resolved (what the rules read).
    defaults : dict
        The paper's values (the schema's defaults).
    explicit : bool
        Whether the run was named (``run=``), so it may be updated in place.
    update : str or None
        How the configuration differs from the run folder's record, when it is updated in place.
    notices : list of str
        One-line notices for the user (printed at parse time).
    lock : RunLock or None
        The run's lock, once :func:`start_run` holds it.
    """

    config: dict
    defaults: dict
    explicit: bool
    update: str | None = None
    notices: list[str] = field(default_factory=list)
    lock: RunLock | None = None


def _fail(err: Exception):
    """The workflow's refusal: one line on stderr, exit status 1 (no traceback)."""
    sys.stderr.write(f"paperrepro: {err}\n")
    raise SystemExit(1)


def _uses_conda(workflow) -> bool:
    """Whether jobs run in conda environments (then Snakemake starts them as plain `python`)."""
    try:
        methods = workflow.deployment_settings.deployment_method
    except AttributeError:
        return False
    return "conda" in {str(m).lower() for m in methods}


def _cores(workflow) -> int | None:
    """The run's --cores, or None under a cluster executor (it sets no total, and asking raises)."""
    try:
        return workflow.cores
    except Exception:
        return None


def setup_workflow(workflow, config: dict, argv: list[str] | None = None) -> Setup:
    """Parse time, from the Snakefile: check everything, replace ``config`` by the checked configuration.

    Holds the folder's presence lock and names a stale Snakemake lock
    (:mod:`paperrepro.runlock`), then :func:`check_workflow_config` on every config file
    Snakemake read. ``config`` is updated in place (every schema key, values coerced, ``run``
    resolved), so the rules read checked values only. A refusal prints one line and exits
    with status 1, before Snakemake lists any job and so before any file is written.

    Parameters
    ----------
    workflow : snakemake.workflow.Workflow
        The Snakefile's ``workflow`` object.
    config : dict
        The Snakefile's ``config`` (Snakemake's merge of the config files and ``--config``).
    argv : list of str, optional
        The command line (default ``sys.argv[1:]``); ``--unlock`` gets no stale-lock notice.
    """
    argv = sys.argv[1:] if argv is None else argv
    hold_presence()
    stale = None if "--unlock" in argv else stale_lock_message()
    try:
        setup = check_workflow_config(
            config,
            [*workflow.configfiles, *(workflow.overwrite_configfiles or [])],
            jobs_in_conda=_uses_conda(workflow),
        )
    except SetupError as err:
        _fail(err)
    if stale:
        setup.notices.insert(0, stale)
    for notice in setup.notices:
        sys.stderr.write(f"paperrepro: {notice}\n")
    config.clear()
    config.update(setup.config)
    return setup


def check_workflow_config(config: dict, configfiles, jobs_in_conda: bool = False) -> Setup:
    """Parse time: read every config file strictly, check the merged configuration once, judge the run folder.

    Parameters
    ----------
    config : dict
        Snakemake's merged configuration (read leniently: a repeated key's last value, aliases expanded).
    configfiles : iterable of str
        Every config file Snakemake read (``config/config.yaml`` and each ``--configfile``).
    jobs_in_conda : bool
        Whether jobs run in conda environments (then the interpreter is not this one).

    Raises
    ------
    SetupError
        An invalid file or value, a run folder that may not be reused, an interpreter path with a space.
    """
    schema = load_schema()
    defaults = paper_defaults(schema)
    try:
        for path in dict.fromkeys(configfiles):
            load_config_file(path)
        # the run name first, then keys, types, ranges, cross-key rules; then the run's folders
        checked = check_config(config, schema)
        check_run_paths(checked)
    except ConfigError as err:
        raise SetupError(f"invalid configuration: {err}") from None
    explicit = "run" in config
    try:  # a folder built with other values: an explicitly named run is updated in place, any other refused
        update = run_update(checked, ".", defaults, explicit=explicit)
    except ConfigError as err:
        raise SetupError(str(err)) from None
    setup = Setup(checked, defaults, explicit, update)
    if update:
        setup.notices.append(
            f"run '{checked['run']}' was built with other values and is updated in place ({update}): the rules "
            f"that read a changed value rerun; the earlier values are kept in "
            f"results/{checked['run']}/analyse/{HISTORY_NAME}"
        )
    # script jobs start as `<interpreter> <script>`, the path unquoted: refuse a path with a space
    if not jobs_in_conda:
        try:
            check_interpreter()
        except PreflightError as err:
            raise SetupError(str(err)) from None
    return setup


def start_run(setup: Setup, workflow, argv: list[str] | None = None) -> None:
    """``onstart``: :func:`prepare_run`, then the job graph the report's critical path reads.

    Holds the run's lock in ``setup.lock`` until :func:`end_run`. A refusal prints one line and
    exits with status 1 before any job starts.
    """
    try:
        setup.lock = prepare_run(setup, _cores(workflow), sys.argv[1:] if argv is None else argv)
    except SetupError as err:
        _fail(err)
    # pandas: imported by real runs only, not at every parse
    from paperrepro.present.critical_path import write_job_graph

    write_job_graph(workflow.dag, str(run_paths(setup.config["run"]).logs))


def end_run(setup: Setup) -> None:
    """``onsuccess`` and ``onerror``: release the run's lock (nothing if none is held)."""
    release(setup.lock)
    setup.lock = None


def prepare_run(setup: Setup, cores: int | None, argv: list[str], say=None) -> RunLock:
    """Everything a real run does before its first job; return the run's lock (held).

    Parameters
    ----------
    setup : Setup
        From :func:`check_workflow_config`.
    cores : int or None
        The run's ``--cores`` (None under a cluster executor).
    argv : list of str
        Snakemake's command line arguments (recorded for the report's provenance).
    say : callable, optional
        Gets each one-line notice (default: stderr).

    Raises
    ------
    SetupError
        A folder not writable, too little disk, the run already being built, a damaged record.
    """
    say = say or (lambda line: print(line, file=sys.stderr))
    cfg = setup.config
    paths = run_paths(cfg["run"])
    try:
        preflight([paths.results, paths.report_folder, paths.logs, LOCK_FOLDER])
        lock = acquire(LOCK_FOLDER, cfg["run"])
    except (RunLocked, PreflightError, OSError) as err:
        raise SetupError(str(err)) from None
    try:
        # jobs of a SIGKILLed Snakemake outlive it: wait for them before touching what they write
        jobs = job_folder(LOCK_FOLDER, cfg["run"])
        wait_for_jobs(jobs, say=lambda line: say(f"paperrepro: {line}"))
        os.environ[JOBS_ENV] = str(Path(jobs).resolve())
        # under the lock: what a killed run's writers left (a SIGKILL skips their clean-up)
        remove_temporaries(paths.results, paths.report_folder, paths.logs)
        # under the lock: the folder may have changed since parse time
        if run_update(cfg, ".", setup.defaults, explicit=setup.explicit):
            record_history(cfg)
    except (ConfigError, OSError) as err:
        release(lock)
        raise SetupError(str(err)) from None
    from paperrepro.studies.sweeps import sweep_estimate_message  # real runs only: it loads pandas

    estimate = sweep_estimate_message(cfg, cores=cores or 1)
    if estimate:  # a sweep much larger than the default: what it will cost, before it starts
        say(estimate)
    # how this run was started, for the report's provenance; a file, not a param, so that another
    # command line (e.g. the `report` target) does not rebuild the report
    paths.logs.mkdir(parents=True, exist_ok=True)
    (paths.logs / "invocation.json").write_text(
        json.dumps({"command": shlex.join(["snakemake", *argv]), "cores": cores, "started": time.time()}),
        encoding="utf-8",
    )
    compile_bytecode()  # bytecode once for all jobs (see paperrepro.compile_bytecode)
    return lock
