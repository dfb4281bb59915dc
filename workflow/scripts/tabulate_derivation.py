"""Rule tabulate_derivation: the shared tables that need both derivations (Eq. 16 terms, Table 1 for 3 links).

It also typesets the two-link terms for the report (``reduced_terms_typeset.csv``).

One job for the two: they share the coefficient tables computed once per derivation and pad
case.  Parameter-free: it reruns only when a derivation or this code changes.
"""

from paperrepro.io import job, read_csv, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.model.tables import reduced_terms_table
from paperrepro.present.terms_view import typeset_terms
from paperrepro.studies.symmetry import symmetry_table

with job(snakemake):
    der2, der3 = load_derivation(snakemake.input.n2), load_derivation(snakemake.input.n3)
    write_csv(reduced_terms_table([der2, der3]), snakemake.output.terms)
    # typeset from the file as written, as every run's report reads it
    write_csv(typeset_terms(read_csv(snakemake.output.terms)), snakemake.output.terms_typeset)
    write_csv(symmetry_table(der3), snakemake.output.symmetry_n3)
