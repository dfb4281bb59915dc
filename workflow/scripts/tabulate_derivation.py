"""Rule tabulate_derivation: the shared tables that need both derivations (Eq. 16 terms, Table 1 for 3 links).

One job for the two: they share the coefficient tables computed once per derivation and pad
case.  Parameter-free: it reruns only when a derivation or this code changes.
"""

from paperrepro.io import job, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.model.tables import reduced_terms_table
from paperrepro.studies.symmetry import symmetry_table

with job(snakemake):
    der2, der3 = load_derivation(snakemake.input.n2), load_derivation(snakemake.input.n3)
    write_csv(reduced_terms_table([der2, der3]), snakemake.output.terms)
    write_csv(symmetry_table(der3), snakemake.output.symmetry_n3)
