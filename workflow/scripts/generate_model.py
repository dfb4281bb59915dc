"""Rule generate_model: the derivation's numeric model as a plain-Python module (paperrepro.model.codegen)."""

from paperrepro.io import logged
from paperrepro.model.codegen import write_model

with logged(snakemake.log[0]):
    write_model(snakemake.input[0], snakemake.output[0])
