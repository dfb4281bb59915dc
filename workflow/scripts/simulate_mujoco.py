"""Rule simulate_mujoco: one MuJoCo run of `cycles` gait repeats -> its first cycle and all cycles (CSV)."""

from paperrepro.io import job, write_csv
from paperrepro.studies.experiments import run_mujoco_experiment

with job(snakemake):
    cycle, cycles = run_mujoco_experiment(snakemake.params.experiment, dict(snakemake.params.values))
    write_csv(cycle, snakemake.output.cycle)
    write_csv(cycles, snakemake.output.cycles)
