# The robustness study of the planner (not part of reproduce: snakemake --cores 2 robustness).
# Its rules are the rules of this file: the report lists the jobs of a reproduce only
# (bench_files, common.smk), so these are left out by the file that holds them.


rule robustness:
    input:
        result("analyse", "robustness.csv"),
        result("analyse", "robustness_findings.csv"),
        result("figures", "robustness_paths.png"),
        result("figures", "robustness_misses.png"),


# each target's worlds in ROBUSTNESS_PARTS jobs (job `part` takes every ROBUSTNESS_PARTS-th world)
ROBUSTNESS_JOBS = [
    f"{k}_{part}"
    for k in range(len(ROBUSTNESS_TARGETS))
    for part in range(ROBUSTNESS_PARTS)
]


rule study_robustness:
    input:
        model=MODEL_N2,
        kernels=KERNELS,
    output:
        summary=result("analyse", "robustness_{k}_{part}.csv"),
        inputs=result("analyse", "robustness_inputs_{k}_{part}.csv"),
        worlds=result("analyse", "robustness_worlds_{k}_{part}.csv"),
    log:
        f"{LOGS}/study_robustness_{{k}}_{{part}}.log",
    benchmark:
        bench("study_robustness_{k}_{part}")
    wildcard_constraints:
        k="[0-9]",
        part="[0-9]",
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=1000,
    params:
        code=code("study_robustness"),
        cfg=experiment_params(ROBUSTNESS_PLANNER, config)
        | {k: config[k] for k in ROBUSTNESS_KEYS},
        parts=ROBUSTNESS_PARTS,
    script:
        "../scripts/study_robustness.py"


rule merge_robustness:
    input:
        summary=[result("analyse", f"robustness_{j}.csv") for j in ROBUSTNESS_JOBS],
        inputs=[
            result("analyse", f"robustness_inputs_{j}.csv") for j in ROBUSTNESS_JOBS
        ],
        worlds=[
            result("analyse", f"robustness_worlds_{j}.csv") for j in ROBUSTNESS_JOBS
        ],
    output:
        summary=result("analyse", "robustness.csv"),
        inputs=result("analyse", "robustness_inputs.csv"),
        worlds=result("analyse", "robustness_worlds.csv"),
        modes=result("analyse", "robustness_modes.csv"),
        findings=result("analyse", "robustness_findings.csv"),
    log:
        f"{LOGS}/merge_robustness.log",
    benchmark:
        bench("merge_robustness")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("merge_robustness"),
    script:
        "../scripts/merge_robustness.py"


rule plot_robustness:
    input:
        summary=result("analyse", "robustness.csv"),
        inputs=result("analyse", "robustness_inputs.csv"),
    output:
        paths=result("figures", "robustness_paths.png"),
        misses=result("figures", "robustness_misses.png"),
    log:
        f"{LOGS}/plot_robustness.log",
    benchmark:
        bench("plot_robustness")
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=500,
    params:
        code=code("plot_robustness"),
    script:
        "../scripts/plot_robustness.py"
