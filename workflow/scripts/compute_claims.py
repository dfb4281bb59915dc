"""Rule compute_claims: claims.csv (every claim of the paper against the pipeline's outputs) and causes.csv."""

from paperrepro.io import logged, write_csv
from paperrepro.studies.claims import claims_from_files

CAUSE_COLUMNS = ["cause_id", "description", "evidence", "claims"]

with logged(snakemake.log[0]):
    tables = claims_from_files(dict(snakemake.input.items()), dict(snakemake.params.values))
    if not isinstance(tables, dict):  # transitional: until claims_from_files returns {"claims", "causes"}
        tables = {"claims": tables, "causes": type(tables)(columns=CAUSE_COLUMNS)}
    for key, df in tables.items():
        write_csv(df, snakemake.output[key])
