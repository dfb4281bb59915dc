"""Rule run_benchmarks: benchmarks.csv (ours vs careful and naive loops) and scaling.csv (target `benchmarks`)."""

from pathlib import Path

from paperrepro.io import job, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.studies.benchmarking import run_benchmarks, run_scaling

with job(snakemake):
    der, cfg = load_derivation(snakemake.input[0]), dict(snakemake.params.cfg)
    write_csv(run_benchmarks(der, cfg, Path.cwd()), snakemake.output.benchmarks)
    write_csv(run_scaling(der, cfg, Path.cwd()), snakemake.output.scaling)
