"""Rule compile_kernels: the package's numba kernels compiled once (or loaded) before the jobs that use them."""

from paperrepro.io import job, write_csv
from paperrepro.studies.precompile import compile_kernels

with job(snakemake):
    write_csv(compile_kernels(), snakemake.output[0])
