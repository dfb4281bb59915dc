"""Rules plot_<sheet>: the sheet's figures as PNGs, each drawn by the function its catalogue entry names."""

from importlib import import_module

from paperrepro.io import job, save_figure

with job(snakemake):
    for name, spec in snakemake.params.figures.items():
        module, _, function = spec["function"].rpartition(".")
        make = getattr(import_module(module), function)
        save_figure(make(dict(spec["inputs"]), dict(spec["values"])), snakemake.output[name])
