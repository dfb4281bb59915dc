# Proposition 1 / Table 1, the claims table, and the studies beyond the paper.


rule check_symmetry:
    input:
        table=result(SYMBOLIC, "symmetry_table_n2.csv"),
        fig3_forward=result("simulate", "fig3_forward.csv"),
        fig3_reverse=result("simulate", "fig3_reverse.csv"),
    output:
        report(
            result("analyse", "symmetry.csv"),
            caption="../report/symmetry.rst",
            category="Tables",
        ),
    log:
        f"{LOGS}/check_symmetry.log",
    benchmark:
        bench("check_symmetry")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("check_symmetry"),
    script:
        "../scripts/check_symmetry.py"


rule check_engine:
    input:
        model=MODEL_N2,
        kernels=KERNELS,
        mujoco_y_gait=result("simulate", "mujoco_y_gait.csv"),
        mujoco_x_gait=result("simulate", "mujoco_x_gait.csv"),
    output:
        report(
            result("analyse", "engine_check.csv"),
            caption="../report/engine_check.rst",
            category="Tables",
        ),
    log:
        f"{LOGS}/check_engine.log",
    benchmark:
        bench("check_engine")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=500,
    params:
        code=code("check_engine"),
        values=lambda wildcards: experiment_params("mujoco_y_gait", config)
        | experiment_params("mujoco_x_gait", config),
    script:
        "../scripts/check_engine.py"


rule compute_claims:
    input:
        **{name: result("simulate", f"{name}.csv") for name in CLAIM_EXPERIMENTS},
        **{name: result(*path.split("/")) for name, path in CLAIM_TABLES.items()},
        derivation=DERIVATION_N2,
        model=MODEL_N2,
    output:
        claims=report(
            result("analyse", "claims.csv"),
            caption="../report/claims.rst",
            category="Tables",
        ),
        causes=result("analyse", "causes.csv"),
    log:
        f"{LOGS}/compute_claims.log",
    benchmark:
        bench("compute_claims")
    priority: CRITICAL
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("compute_claims"),
        values=claim_params(config),
    script:
        "../scripts/compute_claims.py"


rule study_roller:
    input:
        **{name: result("simulate", f"{name}.csv") for name in ROLLER_EXPERIMENTS},
        model=MODEL_N2,
    output:
        summary=report(
            result("analyse", "roller_summary.csv"),
            caption="../report/roller_summary.rst",
            category="Tables",
        ),
        convergence=result("analyse", "roller_convergence.csv"),
        curves=result("analyse", "roller_convergence_curves.csv"),
    log:
        f"{LOGS}/study_roller.log",
    benchmark:
        bench("study_roller")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("study_roller"),
        values=lambda wildcards: experiment_params("roller_x_gait", config)
        | experiment_params("roller_y_gait", config),
        nus=[1e2, 1e3, 1e4, 1e5],
    script:
        "../scripts/study_roller.py"


rule record_config:
    output:
        result("analyse", "run_config.yaml"),
    log:
        f"{LOGS}/record_config.log",
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("record_config"),
        cfg=dict(config),
    script:
        "../scripts/record_config.py"


rule study_sensitivity:
    input:
        **{
            name: result("simulate", f"{name}.csv")
            for name in ("y_gait", "x_gait", *ROLLER_EXPERIMENTS)
        },
        model=MODEL_N2,
    output:
        report(
            result("analyse", "sensitivity.csv"),
            caption="../report/sensitivity.rst",
            category="Tables",
        ),
    log:
        f"{LOGS}/study_sensitivity.log",
    benchmark:
        bench("study_sensitivity")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("study_sensitivity"),
        values=lambda wildcards: experiment_params("x_gait", config)
        | experiment_params("roller_x_gait", config),
        n=config["sensitivity_n"],
    script:
        "../scripts/study_sensitivity.py"


rule study_three_link:
    input:
        derivation=result(SYMBOLIC, "upm_n3.pkl"),
        model=result(SYMBOLIC, "upm_n3_model.py"),
        symmetry=result(SYMBOLIC, "symmetry_table_n3.csv"),
        sim=result("simulate", "three_link_y_gait.csv"),
    output:
        symmetry=report(
            result("analyse", "three_link_symmetry.csv"),
            caption="../report/three_link.rst",
            category="Three links",
        ),
        pads=result("analyse", "three_link_pads.csv"),
        summary=result("analyse", "three_link_summary.csv"),
    log:
        f"{LOGS}/study_three_link.log",
    benchmark:
        bench("study_three_link")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("study_three_link"),
        values=lambda wildcards: experiment_params("fig3_forward", config)
        | experiment_params("three_link_y_gait", config),
    script:
        "../scripts/study_three_link.py"


rule optimise_gait:
    input:
        MODEL_N2,
        KERNELS,
    output:
        result=result("analyse", "optimised_x_gait_{objective}.csv"),
        history=result("analyse", "optimised_x_gait_{objective}_history.csv"),
    log:
        f"{LOGS}/optimise_gait_{{objective}}.log",
    benchmark:
        bench("optimise_gait_{objective}")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=500,
    params:
        code=code("optimise_gait"),
        objective="{objective}",
        values=lambda wildcards: experiment_params("x_gait", config),
        maxiter=config["optimise_maxiter"],
    script:
        "../scripts/optimise_gait.py"


rule check_optimised_gaits:
    input:
        model=MODEL_N2,
        x_gait=result("simulate", "x_gait.csv"),
        result_time=result("analyse", "optimised_x_gait_time.csv"),
        result_energy=result("analyse", "optimised_x_gait_energy.csv"),
    output:
        time=result("simulate", "optimised_x_gait.csv"),
        energy=result("simulate", "optimised_x_gait_energy.csv"),
        comparison=report(
            result("analyse", "optimisation.csv"),
            caption="../report/optimisation.rst",
            category="Gait optimisation",
        ),
    log:
        f"{LOGS}/check_optimised_gaits.log",
    benchmark:
        bench("check_optimised_gaits")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("check_optimised_gaits"),
        values=lambda wildcards: experiment_params("x_gait", config),
    script:
        "../scripts/check_optimised_gaits.py"


rule record_environment:
    output:
        result("analyse", "environment.csv"),
    log:
        f"{LOGS}/record_environment.log",
    benchmark:
        bench("record_environment")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("record_environment"),
        lock=LOCK_FILE,
        # reruns (and so rebuilds the report) when the lock or an installed version changes
        fingerprint=ENVIRONMENT,
    script:
        "../scripts/record_environment.py"


# Turning in place: the stroke's motion over the pads, and one planned motion verified by a fresh
# simulation (the theta-gait's summary is written beside its MuJoCo run, simulate.smk).
rule study_turning:
    input:
        model=MODEL_N2,
        kernels=KERNELS,
    output:
        pads=result("analyse", "turning_pads.csv"),
        plan=result("analyse", "plan_example.csv"),
        plan_path=result("analyse", "plan_example_path.csv"),
    log:
        f"{LOGS}/study_turning.log",
    benchmark:
        bench("study_turning")
    priority: CRITICAL
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=1000,
    params:
        code=code("study_turning"),
        values=experiment_params("theta_gait", config),
        target=list(PLAN_EXAMPLE),
    script:
        "../scripts/study_turning.py"
