# Every simulation of the paper: one job per experiment.


rule simulate_experiment:
    input:
        f"{SYMBOLIC}/upm_n2.pkl",
    output:
        result("simulate", "{experiment}.csv"),
    log:
        f"{LOGS}/simulate_experiment_{{experiment}}.log",
    benchmark:
        f"{LOGS}/bench/simulate_experiment_{{experiment}}.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        values=lambda wildcards: experiment_params(wildcards.experiment, config),
    script:
        "../scripts/simulate_experiment.py"
