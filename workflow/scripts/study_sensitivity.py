"""Rule study_sensitivity: every numeric claim vs the reading of Eq. 17, s and the locked duration."""

from paperrepro.io import job, read_csv, write_csv
from paperrepro.model.numeric import load_numeric
from paperrepro.studies.sensitivity import sensitivity_study

with job(snakemake):
    baseline = {name: read_csv(path) for name, path in snakemake.input.items() if name != "model"}
    table = sensitivity_study(
        load_numeric(snakemake.input.model),
        dict(snakemake.params.values),
        baseline=baseline,
        n=snakemake.params.n,
    )
    write_csv(table, snakemake.output[0])
