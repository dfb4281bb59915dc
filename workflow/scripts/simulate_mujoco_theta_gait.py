"""Rule simulate_mujoco_theta_gait: the theta-gait's input in MuJoCo -> its first cycle and all cycles (CSV)."""

from paperrepro.io import job, write_csv
from paperrepro.studies.turning import run_mujoco_theta_gait

with job(snakemake):
    cycle, cycles = run_mujoco_theta_gait(dict(snakemake.params.values), snakemake.input.theta_gait)
    write_csv(cycle, snakemake.output.cycle)
    write_csv(cycles, snakemake.output.cycles)
