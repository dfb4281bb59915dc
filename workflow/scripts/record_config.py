"""Rule record_config: the run's validated configuration, for `paperrepro runs` and provenance."""

from paperrepro.io import logged, write_yaml

with logged(snakemake.log[0]):
    write_yaml(dict(snakemake.params.cfg), snakemake.output[0])
