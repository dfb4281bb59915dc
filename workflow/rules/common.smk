# Parse time: the config check, the run lock, and path helpers. Only the catalogue, config and
# runlock modules of paperrepro are imported here (standard library, jsonschema, yaml): every
# rule's inputs and params are read from the catalogue's tables.
import hashlib
import sys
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
from paperrepro.catalogue.figures import CaptionFile
from paperrepro.config import (
    ConfigError,
    check_config,
    differences,
    load_schema,
    paper_defaults,
)
from paperrepro.runlock import RunLocked, acquire, release

# The schema is package data (workflow/schemas/config.schema.yaml links to it).
SCHEMA_FILE = str(resources.files("paperrepro.data") / "config.schema.yaml")
_SCHEMA = load_schema()
PAPER_DEFAULTS = paper_defaults(_SCHEMA)
try:
    _checked = check_config(config, _SCHEMA)
except ConfigError as err:
    sys.stderr.write(f"paperrepro: invalid configuration: {err}\n")
    sys.exit(1)
config.clear()
config.update(_checked)

RUN = config["run"]

# One lock per run (replaces snakemake's directory lock, see profiles/default): only the
# top-level process of a real run takes it; job processes and dry runs do not.
_RUN_LOCK = None
if workflow.is_main_process and not workflow.dryrun:
    try:
        _RUN_LOCK = acquire(".snakemake/paperrepro-locks", RUN)
    except RunLocked as err:
        sys.stderr.write(f"paperrepro: {err}\n")
        sys.exit(1)
    precompile()  # bytecode once for all jobs (see paperrepro.precompile)


onsuccess:
    release(_RUN_LOCK)


onerror:
    release(_RUN_LOCK)


RESULTS = f"results/{RUN}"
LOGS = f"logs/{RUN}"
SYMBOLIC_DIR = f"results/{SYMBOLIC}"
DERIVATION_N2 = f"{SYMBOLIC_DIR}/upm_n2.pkl"


wildcard_constraints:
    experiment="|".join(EXPERIMENTS),
    figure="|".join(FIGURES),
    n_links=r"[2-9]",
    gait="|".join(SWEEP_GAITS),
    chunk=r"[0-9]{1,4}",
    objective="time|energy",


def result(stage, name):
    """Path of an output file: results/<run>/<stage>/<name>, or results/symbolic/<name>."""
    return (
        f"{SYMBOLIC_DIR}/{name}" if stage == SYMBOLIC else f"{RESULTS}/{stage}/{name}"
    )


def bench(job):
    """Benchmark file of a run's job: logs/<run>/bench/<job>.tsv."""
    return f"{LOGS}/bench/{job}.tsv"


ROLLER_EXPERIMENTS = [
    name for name, exp in EXPERIMENTS.items() if exp.kind in ("roller", "roller_exact")
]


def simulations(names=EXPERIMENTS):
    return [result("simulate", f"{name}.csv") for name in names]


def figure_files(names=FIGURES):
    return [result("figures", f"{name}.png") for name in names]


def figure_inputs(wildcards):
    """Named input files of figure {figure} (catalogue entry), for unpack()."""
    return {
        key: result(*where) for key, where in FIGURES[wildcards.figure].inputs.items()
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
]


def bench_files():
    """Benchmark files of every job of the run the report comes from."""
    jobs = STUDY_JOBS + [f"simulate_experiment_{e}" for e in EXPERIMENTS]
    jobs += [f"plot_figure_{name}" for name in FIGURES]
    return [bench(job) for job in jobs]


def benchmark_table():
    """The run's benchmarks.csv and a digest of it, if it exists.

    Benchmarks take minutes and are their own target, so the report does not take
    them as an input (that would rerun them whenever their inputs change); it reads
    them through params, and the digest makes the next run rebuild the report once
    `snakemake benchmarks` has written a new table.
    """
    path = Path(result("benchmarks", "benchmarks.csv"))
    if not path.exists():
        return {}
    return {"path": str(path), "sha256": hashlib.sha256(path.read_bytes()).hexdigest()}


def report_inputs(wildcards):
    """Every file the HTML report shows: tables, figures (by report key), simulations, job benchmarks."""
    inputs = {key: result(*where) for key, where in REPORT_TABLES.items()}
    inputs |= {
        fig.report_key: result("figures", f"{name}.png")
        for name, fig in FIGURES.items()
    }
    inputs |= {name: result("simulate", f"{name}.csv") for name in EXPERIMENTS}
    inputs["bench"] = bench_files()
    return inputs
