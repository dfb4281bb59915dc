"""Rule tabulate_terms: reduced_terms.csv (drift, push and cross coefficients of Eq. 16)."""

from paperrepro.io import logged, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.model.tables import reduced_terms_table

with logged(snakemake.log[0]):
    write_csv(reduced_terms_table([load_derivation(p) for p in snakemake.input]), snakemake.output[0])
