# Parse time: the config check, the run lock, and path helpers. Only the catalogue, config, lockcheck and
# runlock modules of paperrepro are imported here (standard library, jsonschema, yaml): every
# rule's inputs and params are read from the catalogue's tables.
import hashlib
import json
import shlex
import sys
import time
from importlib import resources
from pathlib import Path

from snakemake.utils import validate

from paperrepro import precompile
from paperrepro.catalogue import (
    CLAIM_EXPERIMENTS,
    CLAIM_TABLES,
    EXPERIMENTS,
    FIGURES,
    REPORT_TABLES,
    SWEEP_GAITS,
    SWEEP_KEYS,
    SYMBOLIC,
    experiment_params,
    figure_params,
    n_links,
)
from paperrepro.catalogue.experiments import PLAN_EXAMPLE, simulation_batches
from paperrepro.catalogue.figures import figure_sheets
from paperrepro.config import (
    ConfigError,
    check_config,
    HISTORY_NAME,
    check_run_paths,
    differences,
    load_config_file,
    load_schema,
    paper_defaults,
    record_history,
    run_update,
)
from paperrepro.lockcheck import LOCK_FILE as _LOCK_NAME, fingerprint
from paperrepro.paths import run_paths, symbolic_bench, symbolic_file
from paperrepro.preflight import PreflightError, check_interpreter, preflight
from paperrepro.runlock import LOCK_FOLDER, RunLocked, acquire, release

# The schema is package data (workflow/schemas/config.schema.yaml links to it).
SCHEMA_FILE = str(resources.files("paperrepro.data") / "config.schema.yaml")
_SCHEMA = load_schema()
PAPER_DEFAULTS = paper_defaults(_SCHEMA)
try:
    # Snakemake has read config/config.yaml and every --configfile already, leniently (a repeated
    # key: the last wins; aliases expanded): read each again strictly before judging the values
    for _file in dict.fromkeys(
        [*workflow.configfiles, *(workflow.overwrite_configfiles or [])]
    ):
        load_config_file(_file)
    # the run name first, then keys, types, ranges, cross-key rules; then the run's folders
    _checked = check_config(config, _SCHEMA)
    check_run_paths(_checked)
except ConfigError as err:
    sys.stderr.write(f"paperrepro: invalid configuration: {err}\n")
    sys.exit(1)
# A run folder built with other values: an explicitly named run (not `paper`) is updated in
# place, any other is refused here, before Snakemake lists the jobs.
try:
    _EXPLICIT_RUN = "run" in config
    _UPDATE = run_update(_checked, ".", PAPER_DEFAULTS, explicit=_EXPLICIT_RUN)
except ConfigError as err:
    sys.stderr.write(f"paperrepro: {err}\n")
    sys.exit(1)
if _UPDATE:
    sys.stderr.write(
        f"paperrepro: run '{_checked['run']}' was built with other values and is updated in place "
        f"({_UPDATE}): the rules that read a changed value rerun; the earlier values are kept in "
        f"results/{_checked['run']}/analyse/{HISTORY_NAME}\n"
    )
config.clear()
config.update(_checked)


def _uses_conda():
    """Whether jobs run in conda environments (then Snakemake starts them as plain `python`)."""
    try:
        return "conda" in {
            str(m).lower() for m in workflow.deployment_settings.deployment_method
        }
    except AttributeError:
        return False


# Every script job starts as `<interpreter> <script>`, the path unquoted (snakemake issue
# 2645): an interpreter path with a space would fail every job, so refuse it before planning.
if not _uses_conda():
    try:
        check_interpreter()
    except PreflightError as err:
        sys.stderr.write(f"paperrepro: {err}\n")
        sys.exit(1)

RUN = config["run"]

# One kernel-held lock per run (replaces snakemake's directory lock, see profiles/default).
# Taken in onstart, which only a real run with jobs to do reaches: dry runs, --lint, --list
# and "nothing to be done" take no lock and leave no file.
_RUN_LOCK = []


def _cores():
    """The run's --cores, or None under a cluster executor (it sets no total, and asking raises)."""
    try:
        return workflow.cores
    except Exception:
        return None


onstart:
    try:
        preflight([PATHS.results, PATHS.report_folder, PATHS.logs, LOCK_FOLDER])
        _RUN_LOCK.append(acquire(LOCK_FOLDER, RUN))
        from paperrepro.io import remove_temporaries

        # under the lock: what a killed run's writers left (a SIGKILL skips their clean-up)
        remove_temporaries(PATHS.results, PATHS.report_folder, PATHS.logs)
        # under the lock: the folder may have changed since parse time
        if run_update(config, ".", PAPER_DEFAULTS, explicit=_EXPLICIT_RUN):
            record_history(config)
    except (RunLocked, ConfigError, PreflightError, OSError) as err:
        sys.stderr.write(f"paperrepro: {err}\n")
        sys.exit(1)
    from paperrepro.studies.sweeps import (
        sweep_estimate_message,
    )  # real runs only (loads pandas)

    _estimate = sweep_estimate_message(config, cores=_cores() or 1)
    # a sweep much larger than the default: say what it will cost before it starts
    if _estimate:
        print(_estimate, file=sys.stderr)
    # how this run was started, for the report's provenance; a file, not a param, so that
    # another command line (e.g. the `report` target) does not rebuild the report
    Path(LOGS).mkdir(parents=True, exist_ok=True)
    Path(INVOCATION).write_text(
        json.dumps(
            {
                "command": shlex.join(["snakemake", *sys.argv[1:]]),
                "cores": _cores(),
                "started": time.time(),
            }
        )
    )
    precompile()  # bytecode once for all jobs (see paperrepro.precompile)


onsuccess:
    release(_RUN_LOCK[0] if _RUN_LOCK else None)


onerror:
    release(_RUN_LOCK[0] if _RUN_LOCK else None)


PATHS = run_paths(RUN)
LOGS = str(PATHS.logs)
INVOCATION = f"{LOGS}/invocation.json"
REPORT_HTML = str(PATHS.report)
# the tested set of packages at the project root (README, "Set up"), which the run's environment
# is compared with (rule record_environment)
LOCK_FILE = str(Path(workflow.basedir) / _LOCK_NAME)
DERIVATION_N2 = str(symbolic_file("upm_n2.pkl"))
# the numeric model generated from it (plain Python, no sympy): what simulations load
MODEL_N2 = str(symbolic_file("upm_n2_model.py"))
# which numba kernels are compiled (by compile_kernels): an input of the jobs that use them
KERNELS = str(symbolic_file("compiled_kernels.csv"))


wildcard_constraints:
    n_links=r"[2-9]",
    gait="|".join(SWEEP_GAITS),
    chunk=r"[0-9]{1,4}",
    objective="time|energy",


def result(stage, name):
    """Path of an output file: results/<run>/<stage>/<name>, or results/symbolic/<name>."""
    return str(PATHS.file(stage, name))


def bench(job):
    """Benchmark file of a run's job: logs/<run>/bench/<job>.tsv."""
    return str(PATHS.bench(job))


ROLLER_EXPERIMENTS = [
    name for name, exp in EXPERIMENTS.items() if exp.kind in ("roller", "roller_exact")
]


def simulations(names=EXPERIMENTS):
    return [result("simulate", f"{name}.csv") for name in names]


def figure_files(names=FIGURES):
    return [result("figures", f"{name}.png") for name in names]


def sheet_inputs(names):
    """Every input file of the figures ``names`` (one sheet), once each."""
    files = {
        result(*where) for name in names for where in FIGURES[name].inputs.values()
    }
    return sorted(files)


def sheet_params(names, cfg):
    """Per figure of a sheet: the function that draws it, its named input files, its config values."""
    return {
        name: {
            "function": FIGURES[name].function,
            "inputs": {k: result(*where) for k, where in FIGURES[name].inputs.items()},
            "values": figure_params(name, cfg),
        }
        for name in names
    }


def claim_params(cfg):
    """The configuration (and how it differs from the paper's) that the claims depend on."""
    diff = differences(cfg, PAPER_DEFAULTS)
    return {
        "cfg": {k: v for k, v in cfg.items() if k != "run"},
        "differing": {k: list(v) for k, v in diff.items()},
    }


STUDY_JOBS = [
    "check_symmetry",
    "compute_claims",
    "study_roller",
    "study_sensitivity",
    "study_three_link",
    "optimise_gait_time",
    "optimise_gait_energy",
    "check_optimised_gaits",
    "check_engine",
    "simulate_mujoco_theta_gait",
    "study_turning",
]


def bench_files():
    """Benchmark files of every job of the run the report comes from (the timing table)."""
    jobs = STUDY_JOBS + [f"simulate_{batch}" for batch in simulation_batches()]
    jobs += [f"simulate_mujoco_{gait}" for gait in SWEEP_GAITS]
    jobs += [f"plot_{sheet}" for sheet in figure_sheets()]
    jobs += [f"merge_sweep_{gait}" for gait in SWEEP_GAITS]
    jobs += ["record_environment"]
    jobs += [
        f"sweep_chunk_{gait}_{k}"
        for gait in SWEEP_GAITS
        for k in range(config["sweep_chunks"])
    ]
    files = [bench(job) for job in jobs]
    symbolic = [f"derive_equations_n{n}" for n in (2, 3)]
    symbolic += [
        "tabulate_two_link",
        "tabulate_derivation",
        "compile_kernels",
    ]
    return files + [str(symbolic_bench(job)) for job in symbolic]


def benchmark_files():
    """The run's benchmark tables (benchmarks.csv, scaling.csv) that exist, with digests.

    Benchmarks take minutes and are their own target, so the report does not take
    them as inputs (that would rerun them whenever their inputs change); it reads
    them through params, and the digests make the next run rebuild the report once
    `snakemake benchmarks` has written new tables.
    """
    found = {}
    for key in ("benchmarks", "scaling"):
        path = Path(result("benchmarks", f"{key}.csv"))
        if path.exists():
            found[key] = {"path": str(path), "sha256": _digest(path)}
    return found


def _digest(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def paper_run():
    """The paper run an override run's report compares with, and a digest of what it reads.

    Read through params, not inputs: building an override run's report must not build
    the paper run; the digest rebuilds the report once the paper run changes.
    """
    folder = run_paths("paper").results
    if RUN == "paper" or not (folder / "analyse" / "claims.csv").exists():
        return {}
    files = ["analyse/claims.csv", "analyse/run_config.yaml"]
    files += ["simulate/y_gait.csv", "simulate/x_gait.csv"]
    digests = {f: _digest(folder / f) for f in files if (folder / f).exists()}
    return {"path": str(folder), "sha256": digests}


def report_inputs(wildcards):
    """Every file the HTML report shows: tables, figures (by report key), simulations, job benchmarks."""
    inputs = {key: result(*where) for key, where in REPORT_TABLES.items()}
    inputs |= {
        fig.report_key: result("figures", f"{name}.png")
        for name, fig in FIGURES.items()
    }
    inputs |= {name: result("simulate", f"{name}.csv") for name in EXPERIMENTS}
    inputs["bench"] = bench_files()
    # the robustness study's section, when that study has been run (snakemake robustness)
    optional = [
        ("analyse", "robustness_modes.csv"),
        ("analyse", "robustness_findings.csv"),
    ]
    optional += [
        ("figures", "robustness_paths.png"),
        ("figures", "robustness_misses.png"),
    ]
    for stage, name in optional:
        if Path(result(stage, name)).exists():
            inputs[name.rsplit(".", 1)[0]] = result(stage, name)
    return inputs
