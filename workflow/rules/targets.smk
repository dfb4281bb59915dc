# Named targets: snakemake --cores 2 <target>


rule reproduce:
    input:
        result("derive", "reduced_terms.csv"),
        result("derive", "erratum.csv"),
        simulations(),
        result("analyse", "symmetry.csv"),
        result("analyse", "claims.csv"),
        result("analyse", "roller_summary.csv"),
        result("analyse", "run_config.yaml"),
        result("analyse", "three_link_summary.csv"),
        result("analyse", "optimisation.csv"),
        [result("sweep", f"{gait}.csv") for gait in SWEEP_GAITS],
        figure_files(),
        REPORT_HTML,


rule report:
    input:
        REPORT_HTML,


rule sweeps:
    input:
        [result("sweep", f"{gait}.csv") for gait in SWEEP_GAITS],
        figure_files(f"sweep_{gait}" for gait in SWEEP_GAITS),


rule benchmarks:
    input:
        result("benchmarks", "benchmarks.csv"),
        result("benchmarks", "scaling.csv"),


rule run_benchmarks:
    input:
        DERIVATION_N2,
    output:
        benchmarks=result("benchmarks", "benchmarks.csv"),
        scaling=result("benchmarks", "scaling.csv"),
    log:
        f"{LOGS}/run_benchmarks.log",
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=1000,
    params:
        code=code("run_benchmarks"),
        cfg=dict(config),
    script:
        "../scripts/run_benchmarks.py"
