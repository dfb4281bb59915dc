# One rule per paper figure. All share workflow/scripts/plot_figure.py: the figure's
# logic is paperrepro.present.figures.figure_NN, so per-figure scripts would be identical.


rule plot_fig02:
    output:
        report(
            result("figures", "fig02.png"),
            caption="../report/fig02.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig02.log",
    benchmark:
        f"{LOGS}/bench/plot_fig02.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="02",
        values=figure_params("02", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig03:
    input:
        fig3_forward=result("simulate", "fig3_forward.csv"),
        fig3_reverse=result("simulate", "fig3_reverse.csv"),
    output:
        report(
            result("figures", "fig03.png"),
            caption="../report/fig03.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig03.log",
    benchmark:
        f"{LOGS}/bench/plot_fig03.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="03",
        values=figure_params("03", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig04:
    input:
        derivation=f"{SYMBOLIC}/upm_n2.pkl",
    output:
        report(
            result("figures", "fig04.png"),
            caption="../report/fig04.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig04.log",
    benchmark:
        f"{LOGS}/bench/plot_fig04.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="04",
        values=figure_params("04", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig05:
    input:
        y_gait=result("simulate", "y_gait.csv"),
        derivation=f"{SYMBOLIC}/upm_n2.pkl",
    output:
        report(
            result("figures", "fig05.png"),
            caption="../report/fig05.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig05.log",
    benchmark:
        f"{LOGS}/bench/plot_fig05.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="05",
        values=figure_params("05", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig06:
    input:
        y_gait=result("simulate", "y_gait.csv"),
    output:
        report(
            result("figures", "fig06.png"),
            caption="../report/fig06.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig06.log",
    benchmark:
        f"{LOGS}/bench/plot_fig06.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="06",
        values=figure_params("06", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig07:
    input:
        y_gait=result("simulate", "y_gait.csv"),
        y_gait_cycles=result("simulate", "y_gait_cycles.csv"),
    output:
        report(
            result("figures", "fig07.png"),
            caption="../report/fig07.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig07.log",
    benchmark:
        f"{LOGS}/bench/plot_fig07.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="07",
        values=figure_params("07", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig08:
    input:
        derivation=f"{SYMBOLIC}/upm_n2.pkl",
    output:
        report(
            result("figures", "fig08.png"),
            caption="../report/fig08.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig08.log",
    benchmark:
        f"{LOGS}/bench/plot_fig08.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="08",
        values=figure_params("08", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig09:
    input:
        x_gait=result("simulate", "x_gait.csv"),
    output:
        report(
            result("figures", "fig09.png"),
            caption="../report/fig09.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig09.log",
    benchmark:
        f"{LOGS}/bench/plot_fig09.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="09",
        values=figure_params("09", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig10:
    input:
        x_gait=result("simulate", "x_gait.csv"),
    output:
        report(
            result("figures", "fig10.png"),
            caption="../report/fig10.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig10.log",
    benchmark:
        f"{LOGS}/bench/plot_fig10.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="10",
        values=figure_params("10", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig11:
    input:
        x_gait=result("simulate", "x_gait.csv"),
        x_gait_cycles=result("simulate", "x_gait_cycles.csv"),
    output:
        report(
            result("figures", "fig11.png"),
            caption="../report/fig11.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig11.log",
    benchmark:
        f"{LOGS}/bench/plot_fig11.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="11",
        values=figure_params("11", config),
    script:
        "../scripts/plot_figure.py"


rule plot_fig12:
    input:
        y_gait=result("simulate", "y_gait.csv"),
        x_gait=result("simulate", "x_gait.csv"),
        roller_y_gait=result("simulate", "roller_y_gait.csv"),
        roller_x_gait=result("simulate", "roller_x_gait.csv"),
        roller_exact_y_gait=result("simulate", "roller_exact_y_gait.csv"),
        roller_exact_x_gait=result("simulate", "roller_exact_x_gait.csv"),
    output:
        report(
            result("figures", "fig12.png"),
            caption="../report/fig12.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_fig12.log",
    benchmark:
        f"{LOGS}/bench/plot_fig12.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="12",
        values=figure_params("12", config),
    script:
        "../scripts/plot_figure.py"


rule plot_roller_convergence:
    input:
        convergence=result("analyse", "roller_convergence.csv"),
        curves=result("analyse", "roller_convergence_curves.csv"),
    output:
        report(
            result("figures", "roller_convergence.png"),
            caption="../report/roller_convergence.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_roller_convergence.log",
    benchmark:
        f"{LOGS}/bench/plot_roller_convergence.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="roller_convergence",
        values={},
    script:
        "../scripts/plot_figure.py"


rule plot_sensitivity:
    input:
        sensitivity=result("analyse", "sensitivity.csv"),
    output:
        report(
            result("figures", "sensitivity.png"),
            caption="../report/sensitivity.rst",
            category="Figures",
        ),
    log:
        f"{LOGS}/plot_sensitivity.log",
    benchmark:
        f"{LOGS}/bench/plot_sensitivity.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="sensitivity",
        values={},
    script:
        "../scripts/plot_figure.py"


rule plot_sweep:
    input:
        sweep=result("sweep", "{gait}.csv"),
        derivation=f"{SYMBOLIC}/upm_n2.pkl",
    output:
        report(
            result("figures", "sweep_{gait}.png"),
            caption="../report/sweep.rst",
            category="Sweeps",
        ),
    log:
        f"{LOGS}/plot_sweep_{{gait}}.log",
    benchmark:
        f"{LOGS}/bench/plot_sweep_{{gait}}.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number=lambda wildcards: f"sweep_{wildcards.gait}",
        values=lambda wildcards: {"phi_to": config["phi_to"], "phi_from": config["phi_from"]},
    script:
        "../scripts/plot_figure.py"


rule plot_three_link:
    input:
        three_link_y_gait=result("simulate", "three_link_y_gait.csv"),
    output:
        report(
            result("figures", "three_link.png"),
            caption="../report/three_link.rst",
            category="Three links",
        ),
    log:
        f"{LOGS}/plot_three_link.log",
    benchmark:
        f"{LOGS}/bench/plot_three_link.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="three_link",
        values=figure_params("three_link", config),
    script:
        "../scripts/plot_figure.py"


rule plot_optimised_gait:
    input:
        x_gait=result("simulate", "x_gait.csv"),
        time=result("simulate", "optimised_x_gait.csv"),
        energy=result("simulate", "optimised_x_gait_energy.csv"),
    output:
        report(
            result("figures", "optimised_x_gait.png"),
            caption="../report/optimisation.rst",
            category="Gait optimisation",
        ),
    log:
        f"{LOGS}/plot_optimised_gait.log",
    benchmark:
        f"{LOGS}/bench/plot_optimised_gait.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        number="optimised_x_gait",
        values={},
    script:
        "../scripts/plot_figure.py"
