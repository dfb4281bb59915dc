# Every figure: one rule for all of them. Each figure's inputs, config keys, caption, report
# category and the function that draws it are its entry in paperrepro.catalogue.figures.FIGURES.


rule plot_figure:
    input:
        unpack(figure_inputs),
    output:
        report(
            result("figures", "{figure}.png"),
            caption="../report/figure.rst",
            category=lambda wildcards: FIGURES[wildcards.figure].category,
        ),
    log:
        f"{LOGS}/plot_figure_{{figure}}.log",
    benchmark:
        bench("plot_figure_{figure}")
    conda:
        "../envs/paperrepro.yaml"
    params:
        function=lambda wildcards: FIGURES[wildcards.figure].function,
        values=lambda wildcards: figure_params(wildcards.figure, config),
        caption=lambda wildcards: CaptionFile(
            f"workflow/report/{FIGURES[wildcards.figure].caption}"
        ),
    script:
        "../scripts/plot_figure.py"
