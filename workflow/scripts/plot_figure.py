"""Rule plot_figure: one figure as PNG, drawn by the function its catalogue entry names."""

from importlib import import_module

from paperrepro.io import logged, save_figure

with logged(snakemake.log[0]):
    module, _, name = snakemake.params.function.rpartition(".")
    make = getattr(import_module(module), name)
    save_figure(make(dict(snakemake.input.items()), dict(snakemake.params.values)), snakemake.output[0])
