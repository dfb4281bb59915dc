import sys
from pathlib import Path

from paperrepro.config import ConfigError, check_config, load_schema
from paperrepro.experiments import EXPERIMENTS, experiment_params

try:
    _checked = check_config(
        config,
        load_schema(Path(workflow.basedir) / "workflow/schemas/config.schema.yaml"),
    )
except ConfigError as err:
    sys.stderr.write(f"paperrepro: invalid configuration: {err}\n")
    sys.exit(1)
config.clear()
config.update(_checked)

RUN = config["run"]
RESULTS = f"results/{RUN}"
LOGS = f"logs/{RUN}"
SYMBOLIC = "results/symbolic"


wildcard_constraints:
    experiment="|".join(EXPERIMENTS),
    n_links=r"[2-9]",


def result(stage, name):
    """Path of a run's output file: results/<run>/<stage>/<name>."""
    return f"{RESULTS}/{stage}/{name}"


def simulations(names=EXPERIMENTS):
    return [result("simulate", f"{name}.csv") for name in names]
