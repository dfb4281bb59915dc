"""The workflow's set-up: what the Snakefile checks at parse time and does when a real run starts.

:func:`check_workflow_config` runs while Snakemake parses the workflow (every invocation, dry runs
too): each config file read again strictly, the merged configuration checked once, the run's
folders judged (a run named explicitly is updated in place), the interpreter path checked.
:func:`start_run` runs in ``onstart`` (only a real run with jobs to do): pre-flight checks, the
run's lock, the jobs a killed Snakemake left running, temporaries, the history of an update in
place, the cost of a large sweep, the invocation record and the bytecode. Each refusal is one
:class:`SetupError` line; the workflow prints it and exits with status 1.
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
    job_folder,
    release,
    wait_for_jobs,
)

__all__ = ["SetupError", "Setup", "check_workflow_config", "start_run"]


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
    """

    config: dict
    defaults: dict
    explicit: bool
    update: str | None = None
    notices: list[str] = field(default_factory=list)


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


def start_run(setup: Setup, cores: int | None, argv: list[str], say=None) -> RunLock:
    """``onstart``: everything a real run does before its first job; return the run's lock (held).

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
