# The distribution path without a cluster: snakemake-executor-plugin-cluster-generic submits
# every job as a local background process through profiles/cluster-local/submit.sh, exactly as
# it would submit to a scheduler (used by tests/test_cluster.py).
executor: cluster-generic
cluster-generic-submit-cmd: "bash profiles/cluster-local/submit.sh"
jobs: 4
latency-wait: 5
rerun-incomplete: true
# a script reruns when its content or that of a package module it imports changes (its rule's `code`
# param, workflow/rules/common.smk), not when only its mtime does: every trigger but `code`
rerun-triggers: [mtime, params, input, software-env]
# jobs are local processes: poll each second, not every 10 s (snakemake's default for a real queue)
seconds-between-status-checks: 1
