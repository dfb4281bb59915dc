"""Rule plot_robustness: the three paths in one world, and the final misses over all worlds (PNG)."""

from paperrepro.io import job, read_csv
from paperrepro.present.robustness_view import plot_misses, plot_paths

with job(snakemake):
    summary, inputs = read_csv(snakemake.input.summary), read_csv(snakemake.input.inputs)
    plot_paths(inputs, summary).savefig(snakemake.output.paths, dpi=120)
    plot_misses(summary).savefig(snakemake.output.misses, dpi=120)
