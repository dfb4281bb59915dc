"""Rule study_robustness: every other mismatched world of one target, in its three modes (CSV)."""

from paperrepro.io import job, write_csv
from paperrepro.studies.robustness import study_from_files

with job(snakemake):
    w = snakemake.wildcards
    out = study_from_files(
        snakemake.input.model, dict(snakemake.params.cfg), int(w.k), int(w.part), snakemake.params.parts
    )
    for key, df in out.items():
        write_csv(df, snakemake.output[key])
