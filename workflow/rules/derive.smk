# Symbolic derivation (parameter-free, shared by every run) and per-run tables.


rule derive_equations:
    output:
        f"{SYMBOLIC}/upm_n{{n_links}}.pkl",
    log:
        "logs/symbolic/derive_equations_n{n_links}.log",
    benchmark:
        "logs/symbolic/derive_equations_n{n_links}.bench.tsv"
    conda:
        "../envs/paperrepro.yaml"
    params:
        n_links=lambda wildcards: int(wildcards.n_links),
    script:
        "../scripts/derive_equations.py"


rule tabulate_terms:
    input:
        f"{SYMBOLIC}/upm_n2.pkl",
    output:
        result("derive", "reduced_terms.csv"),
    log:
        f"{LOGS}/tabulate_terms.log",
    benchmark:
        f"{LOGS}/bench/tabulate_terms.tsv"
    conda:
        "../envs/paperrepro.yaml"
    script:
        "../scripts/tabulate_terms.py"


rule compare_erratum:
    input:
        f"{SYMBOLIC}/upm_n2.pkl",
    output:
        result("derive", "erratum.csv"),
    log:
        f"{LOGS}/compare_erratum.log",
    benchmark:
        f"{LOGS}/bench/compare_erratum.tsv"
    conda:
        "../envs/paperrepro.yaml"
    script:
        "../scripts/compare_erratum.py"
