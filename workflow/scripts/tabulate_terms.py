"""Rule tabulate_terms: reduced_terms.csv (drift, push and cross coefficients of Eq. 16)."""

from paperrepro.derivation import load_derivation, reduced_terms_table
from paperrepro.io import logged, write_csv

with logged(snakemake.log[0]):
    write_csv(reduced_terms_table([load_derivation(p) for p in snakemake.input]), snakemake.output[0])
