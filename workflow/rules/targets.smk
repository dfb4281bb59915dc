# Named targets: snakemake --cores 2 <target>


rule reproduce:
    input:
        result("derive", "reduced_terms.csv"),
        result("derive", "erratum.csv"),
        simulations(),
        result("analyse", "symmetry.csv"),
        result("analyse", "claims.csv"),
        figure_files(),
        result("analyse", "roller_summary.csv"),
        result("analyse", "run_config.yaml"),
        result("sweep", "y_gait.csv"),
        result("sweep", "x_gait.csv"),
        result("figures", "sweep_y_gait.png"),
        result("figures", "sweep_x_gait.png"),
        result("figures", "roller_convergence.png"),
        result("analyse", "three_link_summary.csv"),
        result("figures", "three_link.png"),
        result("analyse", "optimisation.csv"),
        result("figures", "optimised_x_gait.png"),
        f"report/{RUN}/index.html",


rule report:
    input:
        f"report/{RUN}/index.html",


rule sweeps:
    input:
        result("sweep", "y_gait.csv"),
        result("sweep", "x_gait.csv"),
        result("figures", "sweep_y_gait.png"),
        result("figures", "sweep_x_gait.png"),


rule benchmarks:
    input:
        result("benchmarks", "benchmarks.csv"),


rule run_benchmarks:
    input:
        f"{SYMBOLIC}/upm_n2.pkl",
    output:
        result("benchmarks", "benchmarks.csv"),
    log:
        f"{LOGS}/run_benchmarks.log",
    conda:
        "../envs/paperrepro.yaml"
    params:
        cfg={k: v for k, v in config.items()},
    script:
        "../scripts/run_benchmarks.py"
