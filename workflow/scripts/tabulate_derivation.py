"""Rule tabulate_derivation: the shared tables of the derivation (Eq. 16 terms, erratum, Table 1 for 2 and 3 links).

One job for the four: each is seconds of work on the same two derivations (their coefficient
tables are computed once per derivation and pad case and shared), so a job per table cost
more in start-up (sympy, pandas, unpickling) than in work.  Parameter-free: it reruns only
when the derivation or this code changes.
"""

from paperrepro.warm import hand_over

hand_over()  # imports below are done already if the warm worker takes the job

from paperrepro.io import logged, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.model.erratum import erratum_table
from paperrepro.model.tables import reduced_terms_table
from paperrepro.studies.symmetry import symmetry_table

with logged(snakemake.log[0]):
    der2, der3 = load_derivation(snakemake.input.n2), load_derivation(snakemake.input.n3)
    write_csv(reduced_terms_table([der2, der3]), snakemake.output.terms)
    write_csv(erratum_table(der2), snakemake.output.erratum)
    write_csv(symmetry_table(der2), snakemake.output.symmetry_n2)
    write_csv(symmetry_table(der3), snakemake.output.symmetry_n3)
