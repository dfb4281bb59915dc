# Every simulation: one job per batch of experiments (paperrepro.catalogue.experiments:
# experiments that share their inputs and nearly all their keys), the MuJoCo runs, and the
# (d/L, nu/mu) sweeps in chunks.


for batch, names in simulation_batches().items():

    rule:
        name:
            f"simulate_{batch}"
        input:
            **{
                name: result(SYMBOLIC, f"upm_n{n_links(name)}_model.py")
                for name in names
            },
            # the theta-gait's search integrates with the compiled final-state kernel
            **({"kernels": KERNELS} if batch == "theta_gait" else {}),
        output:
            **{name: result("simulate", f"{name}.csv") for name in names},
        log:
            f"{LOGS}/simulate_{batch}.log",
        benchmark:
            bench(f"simulate_{batch}")
        priority: CRITICAL if batch == "theta_gait" else 0
        conda:
            "../envs/paperrepro.yaml"
        resources:
            mem_mb=1000 if batch == "theta_gait" else 250,
        params:
            code=code("simulate_experiments"),
            values={name: experiment_params(name, config) for name in names},
        script:
            "../scripts/simulate_experiments.py"


rule simulate_mujoco:
    input:
        kernels=KERNELS,
    output:
        cycle=result("simulate", "mujoco_{gait}.csv"),
        cycles=result("simulate", "mujoco_{gait}_cycles.csv"),
    log:
        f"{LOGS}/simulate_mujoco_{{gait}}.log",
    benchmark:
        bench("simulate_mujoco_{gait}")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=500,
    params:
        code=code("simulate_mujoco"),
        experiment="mujoco_{gait}",
        values=lambda wildcards: experiment_params(f"mujoco_{wildcards.gait}", config),
    script:
        "../scripts/simulate_mujoco.py"


# One chunk (the default): the chunk job writes the sweep's table itself (a merge would only copy it).
SWEEP_CHUNKED = config["sweep_chunks"] > 1
SWEEP_CHUNK = "{chunk}" if SWEEP_CHUNKED else "0"


rule sweep_chunk:
    input:
        derivation=DERIVATION_N2,
        # the x-gait's sweep integrates with the compiled kernel; the y-gait's needs none
        kernels=lambda wildcards: KERNELS if wildcards.gait == "x_gait" else [],
    output:
        (
            result("sweep", "{gait}_chunk{chunk}.csv")
            if SWEEP_CHUNKED
            else report(
                result("sweep", "{gait}.csv"),
                caption="../report/sweep.rst",
                category="Sweeps",
            )
        ),
    log:
        f"{LOGS}/sweep_chunk_{{gait}}_{SWEEP_CHUNK}.log",
    benchmark:
        bench(f"sweep_chunk_{{gait}}_{SWEEP_CHUNK}")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=500,
    params:
        code=code("sweep_chunk"),
        gait="{gait}",
        chunk=lambda wildcards: int(wildcards.get("chunk", 0)),
        values=lambda wildcards: experiment_params(wildcards.gait, config)
        | {k: config[k] for k in SWEEP_KEYS},
    script:
        "../scripts/sweep_chunk.py"


if SWEEP_CHUNKED:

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
        resources:
            mem_mb=250,
        params:
            code=code("merge_sweep"),
        script:
            "../scripts/merge_sweep.py"


# The theta-gait in MuJoCo: the input found by simulate_theta_gait (its levels read back from
# its table), repeated `cycles` times; and the finding's summary, ours beside MuJoCo's.
rule simulate_mujoco_theta_gait:
    input:
        theta_gait=result("simulate", "theta_gait.csv"),
        kernels=KERNELS,
    output:
        cycle=result("simulate", "mujoco_theta_gait.csv"),
        cycles=result("simulate", "mujoco_theta_gait_cycles.csv"),
        summary=result("analyse", "theta_gait.csv"),
    log:
        f"{LOGS}/simulate_mujoco_theta_gait.log",
    benchmark:
        bench("simulate_mujoco_theta_gait")
    priority: CRITICAL
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=500,
    params:
        code=code("simulate_mujoco_theta_gait"),
        values=experiment_params("mujoco_theta_gait", config),
    script:
        "../scripts/simulate_mujoco_theta_gait.py"
