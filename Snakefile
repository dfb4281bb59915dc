# paperrepro: re-derive, re-simulate and re-check
# "Motion Planning for an Underactuated Planar Robot in a Viscous Environment".
# Reproduce everything:  snakemake --cores 2


configfile: "config/config.yaml"


# common.smk checks every key once (paperrepro.config.check_config: the schema and the rules that
# relate keys; one-line message, non-zero exit) before any rule runs
include: "workflow/rules/common.smk"
include: "workflow/rules/derive.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/targets.smk"


_CODE.save()  # each module's imports and digest, for the next parse


rule all:
    default_target: True
    input:
        rules.reproduce.input,
