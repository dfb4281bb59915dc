"""Rule derive_equations: sympy derivation of Eq. (16), pickled as the shared cache."""

from paperrepro.io import logged
from paperrepro.model.derivation import derive_upm, save_derivation

with logged(snakemake.log[0]):
    save_derivation(derive_upm(snakemake.params.n_links, identical=snakemake.params.identical), snakemake.output[0])
