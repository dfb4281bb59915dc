# Local machine: all cores, jobs as local processes.
# snakemake --profile profiles/local
cores: all
rerun-incomplete: true
nolock: true
