"""Rule optimise_gait: the x-gait family optimised per unit time or per unit dissipated energy."""

from paperrepro.io import job, write_csv
from paperrepro.studies.optimise import optimise_from_files

with job(snakemake):
    tables = optimise_from_files(
        snakemake.input[0], dict(snakemake.params.values), snakemake.params.objective, snakemake.params.maxiter
    )
    for key, df in tables.items():
        write_csv(df, snakemake.output[key])
