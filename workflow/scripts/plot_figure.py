"""Rules plot_figNN: one paper figure as PNG (paperrepro.present.figures.figure_NN)."""

from paperrepro.io import logged, save_figure
from paperrepro.present.figures import make_figure

with logged(snakemake.log[0]):
    fig = make_figure(snakemake.params.number, dict(snakemake.input.items()), dict(snakemake.params.values))
    save_figure(fig, snakemake.output[0])
