"""Rule study_turning: theta-gait finding (ours, MuJoCo), stroke rotation over pads, one planned motion (CSV)."""

from paperrepro.io import job, write_csv
from paperrepro.studies.turning import study_from_files

with job(snakemake):
    out = study_from_files(dict(snakemake.input), dict(snakemake.params.values), snakemake.params.target)
    for key, df in out.items():
        write_csv(df, snakemake.output[key])
