# Workflow profile, read automatically by snakemake (profiles/default beside the Snakefile).
# A run killed midway (SIGINT/SIGKILL) leaves its job outputs marked incomplete; rerun them
# on the next start instead of stopping with IncompleteFilesException. Outputs are also
# written atomically (tmp file + rename), so no truncated CSV or PNG can survive a kill.
rerun-incomplete: true
# a script reruns when its content or that of a package module it imports changes (its rule's `code`
# param, workflow/rules/common.smk), not when only its mtime does: every trigger but `code`
rerun-triggers: [mtime, params, input, software-env]
printshellcmds: false
# The ILP scheduler costs time per decision and gains nothing on a DAG of independent jobs.
scheduler: greedy
