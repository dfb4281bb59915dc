"""Rule build_report: report/<run>/index.html, one self-contained offline file."""

from paperrepro.io import logged
from paperrepro.present.report import write_report

with logged(snakemake.log[0]):
    paths = {k: v for k, v in snakemake.input.items() if k != "bench"}
    if snakemake.params.benchmarks:
        paths["benchmarks"] = snakemake.params.benchmarks["path"]
    write_report(
        paths,
        dict(snakemake.params.cfg),
        dict(snakemake.params.defaults),
        list(snakemake.input.bench),
        snakemake.output[0],
    )
