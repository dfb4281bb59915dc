"""Rule check_optimised_gaits: independent re-simulation of each optimum, compared with the paper's x-gait."""

from paperrepro.io import job, write_csv
from paperrepro.studies.optimise import check_from_files

with job(snakemake):
    tables = check_from_files(dict(snakemake.input.items()), dict(snakemake.params.values))
    for key, df in tables.items():
        write_csv(df, snakemake.output[key])
