# Named targets: snakemake --cores 2 <target>


rule reproduce:
    input:
        result("derive", "reduced_terms.csv"),
        result("derive", "erratum.csv"),
        simulations(),
