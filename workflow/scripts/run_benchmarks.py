"""Rule run_benchmarks: benchmarks.csv (ours vs careful and naive loops) and scaling.csv (target `benchmarks`)."""

from pathlib import Path

from paperrepro.bench.scaling import run_scaling
from paperrepro.bench.speed import run_benchmarks
from paperrepro.io import job, write_csv
from paperrepro.model.derivation import load_derivation

with job(snakemake):
    der, cfg = load_derivation(snakemake.input[0]), dict(snakemake.params.cfg)
    write_csv(run_benchmarks(der, cfg, Path.cwd()), snakemake.output.benchmarks)
    write_csv(run_scaling(der, cfg, Path.cwd()), snakemake.output.scaling)
