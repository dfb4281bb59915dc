# SLURM cluster (pip install snakemake-executor-plugin-slurm; it must suit snakemake <8.17).
# snakemake --profile profiles/slurm
executor: slurm
jobs: 100
latency-wait: 30
rerun-incomplete: true
nolock: true
default-resources:
  slurm_partition: "main"
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  sweep_chunk:
    runtime: 20
    mem_mb: 1500
