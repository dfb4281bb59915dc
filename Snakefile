# paperrepro: re-derive, re-simulate and re-check
# "Motion Planning for an Underactuated Planar Robot in a Viscous Environment".
# Reproduce everything:  snakemake --cores 2
from paperrepro.runstart import end_run, setup_workflow, start_run


configfile: "config/config.yaml"


# The set-up is one package function (paperrepro.runstart.setup_workflow): every config file read
# strictly and the merged configuration checked once (the schema and the rules that relate keys;
# one-line message, exit status 1), the run folder judged, a stale Snakemake lock named; `config`
# then holds the checked values only.
SETUP = setup_workflow(workflow, config)


include: "workflow/rules/common.smk"
include: "workflow/rules/derive.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/robustness.smk"
include: "workflow/rules/targets.smk"


_CODE.save()  # each module's imports and digest, for the next parse


# A real run with jobs to do (dry runs and "nothing to be done" never get here): the run's lock,
# the clean-up of a killed start, the invocation record, the job graph (paperrepro.runstart).
onstart:
    start_run(SETUP, workflow)


onsuccess:
    end_run(SETUP)


onerror:
    end_run(SETUP)


rule all:
    default_target: True
    input:
        rules.reproduce.input,
