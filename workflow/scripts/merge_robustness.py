"""Rule merge_robustness: the targets' tables joined, the per-mode summary and the study's findings (CSV)."""

from paperrepro.io import job, write_csv
from paperrepro.studies.robustness import merge_from_files

with job(snakemake):
    out = merge_from_files({key: list(snakemake.input[key]) for key in ("summary", "inputs", "worlds")})
    for key, df in out.items():
        write_csv(df, snakemake.output[key])
