"""Rule run_benchmarks: benchmarks.csv, our engine vs naive and fair baselines (target `benchmarks`)."""

from pathlib import Path

from paperrepro.io import logged, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.studies.benchmarking import run_benchmarks

with logged(snakemake.log[0]):
    table = run_benchmarks(load_derivation(snakemake.input[0]), dict(snakemake.params.cfg), Path.cwd())
    write_csv(table, snakemake.output[0])
