"""Rule simulate_mujoco_theta_gait: the theta-gait's input in MuJoCo -> its first cycle, all cycles, the summary (CSV)."""

from paperrepro.io import job, write_csv
from paperrepro.studies.turning import run_mujoco_theta_gait, summary_from_files

with job(snakemake):
    values = dict(snakemake.params.values)
    cycle, cycles = run_mujoco_theta_gait(values, snakemake.input.theta_gait)
    write_csv(cycle, snakemake.output.cycle)
    write_csv(cycles, snakemake.output.cycles)
    # from the written tables, as every reader of them sees them
    write_csv(summary_from_files(snakemake.input.theta_gait, snakemake.output.cycle, values), snakemake.output.summary)
