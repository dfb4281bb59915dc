import sys
from pathlib import Path

from paperrepro.studies.claims import CLAIM_EXPERIMENTS, claim_params
from paperrepro import precompile
from paperrepro.config import ConfigError, check_config, load_schema, paper_defaults
from paperrepro.studies.experiments import EXPERIMENTS, experiment_params, n_links
from paperrepro.present.figures import FIGURES, figure_params
from paperrepro.runlock import RunLocked, acquire, release
from paperrepro.studies.sweeps import SWEEP_KEYS

_SCHEMA = load_schema(Path(workflow.basedir) / "workflow/schemas/config.schema.yaml")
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
SYMBOLIC = "results/symbolic"


wildcard_constraints:
    experiment="|".join(EXPERIMENTS),
    n_links=r"[2-9]",
    gait="y_gait|x_gait",
    chunk=r"[0-9]{1,4}",
    objective="time|energy",


def result(stage, name):
    """Path of a run's output file: results/<run>/<stage>/<name>."""
    return f"{RESULTS}/{stage}/{name}"


def simulations(names=EXPERIMENTS):
    return [result("simulate", f"{name}.csv") for name in names]


FIGURE_NUMBERS = sorted(n for n in FIGURES if n.isdigit())


def figure_files():
    return [result("figures", f"fig{n}.png") for n in FIGURE_NUMBERS]


def bench_files():
    """Benchmark files of every job the report's inputs come from."""
    jobs = [
        "check_symmetry",
        "compute_claims",
        "study_roller",
        "study_sensitivity",
        "study_three_link",
        "optimise_gait_time",
        "optimise_gait_energy",
        "check_optimised_gaits",
        "plot_three_link",
        "plot_optimised_gait",
    ]
    jobs += [f"simulate_experiment_{e}" for e in EXPERIMENTS]
    jobs += [f"plot_fig{n}" for n in FIGURE_NUMBERS]
    return [f"{LOGS}/bench/{j}.tsv" for j in jobs]


def benchmark_table():
    """The run's benchmarks.csv and a digest of it, if it exists.

    Benchmarks take minutes and are their own target, so the report does not take
    them as an input (that would rerun them whenever their inputs change); it reads
    them through params, and the digest makes the next run rebuild the report once
    `snakemake benchmarks` has written a new table.
    """
    import hashlib

    path = Path(result("benchmarks", "benchmarks.csv"))
    if not path.exists():
        return {}
    return {"path": str(path), "sha256": hashlib.sha256(path.read_bytes()).hexdigest()}


def report_inputs(wildcards):
    inputs = {
        "claims": result("analyse", "claims.csv"),
        "symmetry": result("analyse", "symmetry.csv"),
        "erratum": result("derive", "erratum.csv"),
        "terms": result("derive", "reduced_terms.csv"),
        "bench": bench_files(),
    }
    inputs.update({f"fig{n}": result("figures", f"fig{n}.png") for n in FIGURE_NUMBERS})
    inputs["roller_summary"] = result("analyse", "roller_summary.csv")
    inputs["convergence"] = result("analyse", "roller_convergence.csv")
    inputs["fig_convergence"] = result("figures", "roller_convergence.png")
    inputs["sensitivity"] = result("analyse", "sensitivity.csv")
    inputs["fig_sweep_y_gait"] = result("figures", "sweep_y_gait.png")
    inputs["fig_sweep_x_gait"] = result("figures", "sweep_x_gait.png")
    inputs["fig_sensitivity"] = result("figures", "sensitivity.png")
    for key in ("three_link_summary", "three_link_pads", "three_link_symmetry"):
        inputs[key] = result("analyse", f"{key}.csv")
    inputs["fig_three_link"] = result("figures", "three_link.png")
    inputs["optimisation"] = result("analyse", "optimisation.csv")
    inputs["fig_optimised"] = result("figures", "optimised_x_gait.png")
    return inputs
