"""Rule study_roller: roller racer end positions, rest, sensitivity, and penalty-vs-exact convergence."""

from paperrepro.derivation import load_derivation
from paperrepro.io import logged, write_csv
from paperrepro.roller import roller_study

with logged(snakemake.log[0]):
    tables = roller_study(load_derivation(snakemake.input[0]), dict(snakemake.params.values), snakemake.params.nus)
    for table, path in zip(tables, (snakemake.output.summary, snakemake.output.convergence, snakemake.output.curves)):
        write_csv(table, path)
