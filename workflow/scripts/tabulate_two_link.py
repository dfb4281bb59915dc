"""Rule tabulate_two_link: the erratum (printed vs derived Eq. 16 terms), its MathML, and Table 1 for two links.

From the two-link derivation alone, so the erratum's typesetting need not wait for the
three-link one.  Parameter-free: it reruns only when the derivation or this code changes.
"""

from paperrepro.io import job, read_csv, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.model.erratum import erratum_table
from paperrepro.present.erratum_view import typeset_erratum
from paperrepro.studies.symmetry import symmetry_table

with job(snakemake):
    der2 = load_derivation(snakemake.input[0])
    write_csv(erratum_table(der2), snakemake.output.erratum)
    write_csv(symmetry_table(der2), snakemake.output.symmetry)
    # typeset from the file as written, as every run's report reads it
    write_csv(typeset_erratum(read_csv(snakemake.output.erratum)), snakemake.output.typeset)
