# Every simulation: one job per experiment (paperrepro.catalogue.experiments.EXPERIMENTS), and
# the (d/L, nu/mu) sweeps in chunks.


rule simulate_experiment:
    input:
        lambda wildcards: result(
            SYMBOLIC, f"upm_n{n_links(wildcards.experiment)}_model.py"
        ),
    output:
        result("simulate", "{experiment}.csv"),
    log:
        f"{LOGS}/simulate_experiment_{{experiment}}.log",
    benchmark:
        bench("simulate_experiment_{experiment}")
    priority: 5
    conda:
        "../envs/paperrepro.yaml"
    params:
        experiment="{experiment}",
        values=lambda wildcards: experiment_params(wildcards.experiment, config),
    script:
        "../scripts/simulate_experiment.py"


# mujoco_<gait>.csv also matches {experiment}.csv: the MuJoCo rule writes it (with the cycles).
ruleorder: simulate_mujoco > simulate_experiment


rule simulate_mujoco:
    input:
        kernels=KERNELS,
    output:
        cycle=result("simulate", "mujoco_{gait}.csv"),
        cycles=result("simulate", "mujoco_{gait}_cycles.csv"),
    log:
        f"{LOGS}/simulate_experiment_mujoco_{{gait}}.log",
    benchmark:
        bench("simulate_experiment_mujoco_{gait}")
    # long jobs (x-gait ~3.5 s of CPU with the compiled control callback) needing no derivation: started
    # first (after the derivations, which unblock everything else) so they do not end the run alone
    priority: 18
    conda:
        "../envs/paperrepro.yaml"
    params:
        experiment="mujoco_{gait}",
        values=lambda wildcards: experiment_params(f"mujoco_{wildcards.gait}", config),
    script:
        "../scripts/simulate_mujoco.py"


rule sweep_chunk:
    input:
        DERIVATION_N2,
        KERNELS,
    output:
        result("sweep", "{gait}_chunk{chunk}.csv"),
    log:
        f"{LOGS}/sweep_chunk_{{gait}}_{{chunk}}.log",
    benchmark:
        bench("sweep_chunk_{gait}_{chunk}")
    priority: 10
    conda:
        "../envs/paperrepro.yaml"
    params:
        gait="{gait}",
        chunk=lambda wildcards: int(wildcards.chunk),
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
    benchmark:
        bench("merge_sweep_{gait}")
    conda:
        "../envs/paperrepro.yaml"
    script:
        "../scripts/merge_sweep.py"
