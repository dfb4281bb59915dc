"""Rule publish_derive_tables: the run's copies of the shared symbolic tables, each with its sidecar."""

from paperrepro.io import copy_file, job

with job(snakemake):
    for name in snakemake.output.keys():
        copy_file(snakemake.input[name], snakemake.output[name])
