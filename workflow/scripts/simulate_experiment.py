"""Rule simulate_experiment: one simulation CSV (t, x, y, theta, phi, ...) every dt."""

from paperrepro.io import logged, write_csv
from paperrepro.studies.experiments import run_experiment

with logged(snakemake.log[0]):
    df = run_experiment(snakemake.params.experiment, dict(snakemake.params.values), snakemake.input[0])
    write_csv(df, snakemake.output[0])
