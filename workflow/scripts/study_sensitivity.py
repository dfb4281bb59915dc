"""Rule study_sensitivity: every numeric claim vs the reading of Eq. 17, s and the locked duration."""

from paperrepro.derivation import load_derivation
from paperrepro.io import logged, write_csv
from paperrepro.sensitivity import sensitivity_study

with logged(snakemake.log[0]):
    write_csv(sensitivity_study(load_derivation(snakemake.input[0]), dict(snakemake.params.values)), snakemake.output[0])
