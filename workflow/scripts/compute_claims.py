"""Rule compute_claims: claims.csv (every claim of the paper against the pipeline's outputs) and causes.csv."""

from paperrepro.io import job, write_csv
from paperrepro.studies.claims import claims_from_files

with job(snakemake):
    tables = claims_from_files(dict(snakemake.input.items()), dict(snakemake.params.values))
    for key in ("claims", "causes"):
        write_csv(tables[key], snakemake.output[key])
