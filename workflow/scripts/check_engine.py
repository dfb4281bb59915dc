"""Rule check_engine: our integration of Eq. (16) vs MuJoCo at two steps -> analyse/engine_check.csv."""

from paperrepro.io import job, read_csv, write_csv
from paperrepro.model.numeric import load_numeric
from paperrepro.studies.engine_check import check_engine

with job(snakemake):
    fine = {gait: read_csv(snakemake.input[f"mujoco_{gait}"]) for gait in ("y_gait", "x_gait")}
    table = check_engine(load_numeric(snakemake.input.model), dict(snakemake.params.values), fine)
    write_csv(table, snakemake.output[0])
