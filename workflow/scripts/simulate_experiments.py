"""Rules simulate_<batch>: the batch's simulation CSVs (t, x, y, theta, phi, ...) every dt, one per experiment."""

from paperrepro.io import job, write_csv
from paperrepro.studies.experiments import run_experiment

with job(snakemake):
    for name, values in snakemake.params.values.items():
        write_csv(run_experiment(name, dict(values), snakemake.input[name]), snakemake.output[name])
