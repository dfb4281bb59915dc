"""Rule study_roller: roller racer end positions, rest, sensitivity, and penalty-vs-exact convergence."""

from paperrepro.io import job, read_csv, write_csv
from paperrepro.model.numeric import load_numeric
from paperrepro.studies.roller_study import roller_study

with job(snakemake):
    baseline = {name: read_csv(path) for name, path in snakemake.input.items() if name != "model"}
    tables = roller_study(
        load_numeric(snakemake.input.model), dict(snakemake.params.values), snakemake.params.nus, baseline
    )
    for table, path in zip(tables, (snakemake.output.summary, snakemake.output.convergence, snakemake.output.curves)):
        write_csv(table, path)
