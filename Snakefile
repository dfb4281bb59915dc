# paperrepro: re-derive, re-simulate and re-check
# "Motion Planning for an Underactuated Planar Robot in a Viscous Environment".
# Reproduce everything:  snakemake --cores 2


from snakemake.utils import validate


configfile: "config/config.yaml"


# common.smk checks every key (clear message, non-zero exit) before any rule runs
include: "workflow/rules/common.smk"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/derive.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/targets.smk"


rule all:
    default_target: True
    input:
        rules.reproduce.input,
