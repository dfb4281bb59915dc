"""Rule sweep_chunk: net motion of one gait over one chunk of the (d/L, nu/mu) grid (batched)."""

from paperrepro.io import job, write_csv
from paperrepro.model.derivation import load_derivation
from paperrepro.studies.sweeps import sweep_chunk

with job(snakemake):
    der = load_derivation(snakemake.input[0])
    df = sweep_chunk(der, dict(snakemake.params.values), snakemake.params.gait, snakemake.params.chunk)
    write_csv(df, snakemake.output[0])
