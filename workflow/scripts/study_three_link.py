"""Rule study_three_link: Prop. 1 for three links (symbolic and numeric), y-gait pads, summary."""

from paperrepro.io import job, write_csv
from paperrepro.studies.three_link import study_from_files

with job(snakemake):
    tables = study_from_files(
        snakemake.input.derivation,
        snakemake.input.symmetry,
        snakemake.input.sim,
        dict(snakemake.params.values),
        model_path=snakemake.input.model,
    )
    for key, df in tables.items():
        write_csv(df, snakemake.output[key])
