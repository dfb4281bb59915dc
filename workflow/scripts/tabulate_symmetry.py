"""Rule tabulate_symmetry: Table 1, every sign choice of Lemma 2 checked symbolically (shared)."""

from paperrepro.io import logged, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.studies.symmetry import symmetry_table

with logged(snakemake.log[0]):
    write_csv(symmetry_table(load_derivation(snakemake.input[0])), snakemake.output[0])
