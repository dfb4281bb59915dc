"""Rule check_engine: our integration of Eq. (16) vs MuJoCo at two steps -> analyse/engine_check.csv."""

from paperrepro.io import logged, read_csv, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.studies.engine_check import check_engine

with logged(snakemake.log[0]):
    fine = {gait: read_csv(snakemake.input[f"mujoco_{gait}"]) for gait in ("y_gait", "x_gait")}
    table = check_engine(load_derivation(snakemake.input.derivation), dict(snakemake.params.values), fine)
    write_csv(table, snakemake.output[0])
