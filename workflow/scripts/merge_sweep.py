"""Rule merge_sweep: the chunks of one sweep back into one table in grid order."""

from paperrepro.io import job, read_csv, write_csv
from paperrepro.studies.sweeps import merge_chunks

with job(snakemake):
    write_csv(merge_chunks([read_csv(p) for p in snakemake.input]), snakemake.output[0])
