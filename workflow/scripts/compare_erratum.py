"""Rule compare_erratum: erratum.csv, printed expressions against the derived ones."""

from paperrepro.io import logged, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.model.erratum import erratum_table

with logged(snakemake.log[0]):
    write_csv(erratum_table(load_derivation(snakemake.input[0])), snakemake.output[0])
