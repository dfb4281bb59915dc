"""Rule derive_equations: sympy derivation of Eq. (16), pickled as the shared cache."""

from paperrepro.derivation import derive_upm, save_derivation
from paperrepro.io import logged

with logged(snakemake.log[0]):
    save_derivation(derive_upm(snakemake.params.n_links, identical=snakemake.params.identical), snakemake.output[0])
