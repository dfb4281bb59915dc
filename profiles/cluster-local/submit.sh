#!/usr/bin/env bash
# Submit a snakemake job script as a detached local process; print a job id like a scheduler.
# Each submission is recorded in .snakemake/cluster-local-submitted.txt (checked by the tests).
jobscript="$1"
nohup bash "$jobscript" > "${jobscript}.out" 2>&1 &
echo "local-$!"
mkdir -p .snakemake && echo "local-$! $jobscript" >> .snakemake/cluster-local-submitted.txt
