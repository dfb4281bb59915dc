"""Rule derive_equations: sympy derivation of Eq. (16), pickled as the shared cache and written as plain Python."""

from paperrepro.io import job
from paperrepro.model.codegen import write_model
from paperrepro.model.derivation import derive_upm, save_derivation

with job(snakemake):
    save_derivation(
        derive_upm(snakemake.params.n_links, identical=snakemake.params.identical), snakemake.output.derivation
    )
    # from the pickle, so the module is exactly what any later reader of the cache would generate
    write_model(snakemake.output.derivation, snakemake.output.model)
