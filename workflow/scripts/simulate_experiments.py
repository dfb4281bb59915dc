"""Rules simulate_<batch>: the batch's simulation CSVs (t, x, y, theta, phi, ...) every dt, one per experiment."""

from paperrepro.io import logged, write_csv
from paperrepro.studies.experiments import run_experiment

with logged(snakemake.log[0]):
    for name, values in snakemake.params.values.items():
        write_csv(run_experiment(name, dict(values), snakemake.input[name]), snakemake.output[name])
