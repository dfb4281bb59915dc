# Helpers and input functions of the rules; the set-up (config check, run folder, run lock) is
# paperrepro.runstart, called from the Snakefile. Every rule's inputs and params are read from the
# catalogue's tables.
import hashlib
import sys
from pathlib import Path

from snakemake.io import strip_wildcard_constraints

from paperrepro.catalogue import (
    EXPERIMENTS,
    FIGURES,
    REPORT_TABLES,
    SWEEP_GAITS,
    SWEEP_KEYS,
    ROBUSTNESS_KEYS,
    ROBUSTNESS_PARTS,
    ROBUSTNESS_PLANNER,
    ROBUSTNESS_TARGETS,
    SYMBOLIC,
    experiment_params,
    figure_params,
    n_links,
)
from paperrepro.catalogue.claims import CLAIM_EXPERIMENTS, CLAIM_TABLES
from paperrepro.catalogue.experiments import PLAN_EXAMPLE, simulation_batches
from paperrepro.catalogue.figures import figure_sheets
from paperrepro.config import differences
from paperrepro.codehash import CodeIndex, memo
from paperrepro.lockcheck import LOCK_FILE as _LOCK_NAME, fingerprint
from paperrepro.paths import run_paths, symbolic_bench, symbolic_file

PAPER_DEFAULTS = SETUP.defaults
RUN = config["run"]
PATHS = run_paths(RUN)
LOGS = str(PATHS.logs)
INVOCATION = f"{LOGS}/invocation.json"
REPORT_HTML = str(PATHS.report)
# the tested set of packages at the project root (README, "Set up"), which the run's environment
# is compared with (rule record_environment)
LOCK_FILE = str(Path(workflow.basedir) / _LOCK_NAME)
# the lock's bytes and every installed distribution's version (rule record_environment reruns when
# it changes); reading the versions takes ~0.1 s, so it is kept until the lock or a folder of the
# interpreter's search path (where installing or removing a package adds or removes an entry) changes
ENVIRONMENT = memo(
    ".snakemake/paperrepro-env.json",
    "fingerprint",
    [LOCK_FILE, *(p for p in sys.path if p and Path(p).is_dir())],
    lambda: fingerprint(LOCK_FILE),
)
DERIVATION_N2 = str(symbolic_file("upm_n2.pkl"))
# the numeric model generated from it (plain Python, no sympy): what simulations load
MODEL_N2 = str(symbolic_file("upm_n2_model.py"))
# which numba kernels are compiled (by compile_kernels): an input of the jobs that use them
KERNELS = str(symbolic_file("compiled_kernels.csv"))
# priority: of the jobs on the longest chain (derivation, kernels, theta-gait search, its MuJoCo
# run, claims, report): started first when several jobs are ready, they bound the wall time
CRITICAL = 50
# resources: mem_mb of each rule is its jobs' peak resident memory measured on the paper run
# (max_rss in logs/paper/bench/*.tsv; build_report, not benchmarked, under /usr/bin/time) rounded
# up to 250, 500 or 1000 MB with at least 25 % headroom (study_turning: 585 MB, 1000). A cluster
# executor requests it; a local run is limited by it only with --resources mem_mb=N. Every job is
# single-threaded (numpy, scipy and numba without parallel loops): no `threads` directive.


# Code is an input: each rule's `code` param is the content digest of its script and of every
# package module the script imports (paperrepro.codehash), so a change of a module reruns the jobs
# that import it (Snakemake's params trigger) and their consumers, and restoring its content reruns
# nothing. Scripts are judged by that digest, not by their mtime: the profiles leave out the `code`
# rerun trigger. Each file's imports are cached by mtime and size, so parsing stays fast.
_CODE = CodeIndex(".snakemake/paperrepro-code.json")


def code(script, *modules):
    """The code of a job: workflow/scripts/<script>.py, ``modules`` and the package code they import.

    ``{"digest": ..., "roots": [...]}``; the job records both in its outputs' sidecars, so the
    report can tell a file made by other code.
    """
    roots = [f"workflow/scripts/{script}.py", *modules]
    digest = _CODE.digest([Path(workflow.basedir) / roots[0], *modules])
    return {"digest": digest, "roots": roots}


# the objectives of the gait optimisation (rule optimise_gait), each a job
OBJECTIVES = ("time", "energy")


wildcard_constraints:
    n_links=r"[2-9]",
    gait="|".join(SWEEP_GAITS),
    chunk=r"[0-9]{1,4}",
    objective="|".join(OBJECTIVES),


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


# Rules of a target of their own (snakemake robustness): the rules of robustness.smk. A reproduce
# does not run them, so their jobs are not in the run's timing table and the report does not wait
# for them.
def own_target(rule):
    return Path(rule.snakefile).name == "robustness.smk"


# The values each wildcard of a benchmarked rule takes in a run (the report's timing table lists
# one benchmark file per job).
def _wildcard_values():
    return {
        "gait": list(SWEEP_GAITS),
        "chunk": [str(k) for k in range(config["sweep_chunks"])],
        "objective": list(OBJECTIVES),
        "n_links": sorted({str(n_links(name)) for name in EXPERIMENTS}),
    }


def bench_files():
    """Benchmark files of every job of the run the report comes from (the timing table).

    Derived from the workflow: the benchmark file of each of its rules that has one (but those of
    a target of their own), the wildcards expanded over the values they take in a run.
    """
    values = _wildcard_values()
    files = []
    for r in workflow.rules:
        if not r.benchmark or own_target(r):
            continue
        names = sorted(r.wildcard_names)
        pattern = strip_wildcard_constraints(str(r.benchmark))
        files += expand(pattern, **{name: values[name] for name in names})
    return sorted(set(files))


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
