"""Rule record_config: the run's validated configuration, for `paperrepro runs` and provenance."""

from paperrepro.io import job, write_yaml

with job(snakemake):
    write_yaml(dict(snakemake.params.cfg), snakemake.output[0])
