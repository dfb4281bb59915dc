# Named targets: snakemake --cores 2 <target>


rule reproduce:
    input:
        result("derive", "reduced_terms.csv"),
        result("derive", "erratum.csv"),
        simulations(),
        result("analyse", "symmetry.csv"),
        result("analyse", "claims.csv"),
        figure_files(),
        f"report/{RUN}/index.html",


rule report:
    input:
        f"report/{RUN}/index.html",
