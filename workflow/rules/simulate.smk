# Every simulation of the paper: one job per experiment.


rule simulate_experiment:
    input:
        lambda wildcards: f"{SYMBOLIC}/upm_n{n_links(wildcards.experiment)}.pkl",
    output:
        result("simulate", "{experiment}.csv"),
    log:
        f"{LOGS}/simulate_experiment_{{experiment}}.log",
    benchmark:
        f"{LOGS}/bench/simulate_experiment_{{experiment}}.tsv"
    priority: 5
    conda:
        "../envs/paperrepro.yaml"
    params:
        values=lambda wildcards: experiment_params(wildcards.experiment, config),
    script:
        "../scripts/simulate_experiment.py"


rule sweep_chunk:
    input:
        f"{SYMBOLIC}/upm_n2.pkl",
    output:
        result("sweep", "{gait}_chunk{chunk}.csv"),
    log:
        f"{LOGS}/sweep_chunk_{{gait}}_{{chunk}}.log",
    benchmark:
        f"{LOGS}/bench/sweep_chunk_{{gait}}_{{chunk}}.tsv"
    priority: 10
    conda:
        "../envs/paperrepro.yaml"
    params:
        values=lambda wildcards: experiment_params(wildcards.gait, config)
        | {k: config[k] for k in SWEEP_KEYS},
    script:
        "../scripts/sweep_chunk.py"


rule merge_sweep:
    input:
        lambda wildcards: [
            result("sweep", f"{wildcards.gait}_chunk{k}.csv")
            for k in range(config["sweep_chunks"])
        ],
    output:
        report(
            result("sweep", "{gait}.csv"),
            caption="../report/sweep.rst",
            category="Sweeps",
        ),
    log:
        f"{LOGS}/merge_sweep_{{gait}}.log",
    conda:
        "../envs/paperrepro.yaml"
    script:
        "../scripts/merge_sweep.py"
