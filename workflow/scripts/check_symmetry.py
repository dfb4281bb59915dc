"""Rule check_symmetry: Table 1 (every sign choice of Lemma 2) plus Prop. 1 residuals."""

from paperrepro.io import job, write_csv
from paperrepro.studies.symmetry import symmetry_report

with job(snakemake):
    write_csv(symmetry_report(**snakemake.input), snakemake.output[0])
