"""Rule typeset_erratum: erratum_typeset.csv, the MathML of every erratum row (shared by every run's report)."""

import pandas as pd

from paperrepro.io import logged, write_csv
from paperrepro.present.erratum_view import typeset_erratum

with logged(snakemake.log[0]):
    write_csv(typeset_erratum(pd.read_csv(snakemake.input[0])), snakemake.output[0])
