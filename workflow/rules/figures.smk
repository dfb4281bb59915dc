# Every figure, drawn sheet by sheet: one job per sheet of paperrepro.catalogue.figures
# (figures that read the same simulations), so matplotlib is imported once per sheet, not
# once per figure. Each figure's inputs, config keys, caption, report category and the
# function that draws it are its entry in FIGURES; a change of a key redraws its sheet.


for sheet, names in figure_sheets().items():

    rule:
        name:
            f"plot_{sheet}"
        input:
            sheet_inputs(names),
        output:
            **{
                name: report(
                    result("figures", f"{name}.png"),
                    caption=f"../report/{FIGURES[name].caption}",
                    category=FIGURES[name].category,
                )
                for name in names
            },
        log:
            f"{LOGS}/plot_{sheet}.log",
        benchmark:
            bench(f"plot_{sheet}")
        conda:
            "../envs/paperrepro.yaml"
        resources:
            mem_mb=500 if sheet in ("x_gait", "y_gait", "turning") else 250,
        params:
            code=code("plot_figures", *(FIGURES[name].function for name in names)),
            figures=sheet_params(names, config),
        script:
            "../scripts/plot_figures.py"
