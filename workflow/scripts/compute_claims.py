"""Rule compute_claims: claims.csv (every claim of the paper against the pipeline's outputs) and causes.csv."""

from paperrepro.io import logged, write_csv
from paperrepro.studies.claims import claims_from_files

with logged(snakemake.log[0]):
    tables = claims_from_files(dict(snakemake.input.items()), dict(snakemake.params.values))
    if not isinstance(tables, dict):  # until claims_from_files returns {"claims", "causes"} (brief's interface)
        tables = {"claims": tables, "causes": tables.iloc[:0, :0].assign(cause_id=[], description=[], evidence=[], claims=[])}
    for key, df in tables.items():
        write_csv(df, snakemake.output[key])
