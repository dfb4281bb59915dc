# Local machine: all cores, jobs as local processes.
# snakemake --profile profiles/local
cores: all
rerun-incomplete: true
# a script reruns when its content or that of a package module it imports changes (its rule's `code`
# param, workflow/rules/common.smk), not when only its mtime does: every trigger but `code`
rerun-triggers: [mtime, params, input, software-env]
