"""Rule publish_derive_tables: the run's copy of the shared reduced-terms and erratum tables."""

from paperrepro.io import copy_file, logged

with logged(snakemake.log[0]):
    for key in ("terms", "erratum"):
        copy_file(snakemake.input[key], snakemake.output[key])
