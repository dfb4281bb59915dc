"""Rule record_environment: the run's installed packages against requirements.lock, for the report's provenance."""

import pandas as pd

from paperrepro.io import job, write_csv
from paperrepro.lockcheck import COLUMNS, environment_rows

with job(snakemake):
    rows = environment_rows(snakemake.params.lock)
    write_csv(pd.DataFrame(rows, columns=list(COLUMNS)), snakemake.output[0])
