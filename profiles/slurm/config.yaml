# SLURM cluster: pip install snakemake-executor-plugin-slurm (2.x, for snakemake 9).
# snakemake --profile profiles/slurm
# Only the workflow's own defaults (profiles/default) are read without --profile; this file
# replaces them, so the incomplete-output and rerun-trigger settings are repeated here.
executor: slurm
jobs: 100
latency-wait: 30
rerun-incomplete: true
# a script reruns when its content or that of a package module it imports changes (its rule's `code`
# param, workflow/rules/common.smk), not when only its mtime does: every trigger but `code`
rerun-triggers: [mtime, params, input, software-env]
# every rule declares its mem_mb (measured; workflow/rules/common.smk) and runs one thread
default-resources:
  slurm_partition: "main"
  runtime: 30
  cpus_per_task: 1
set-resources:
  sweep_chunk:
    runtime: 20
