# Symbolic derivation and the tables made from it: parameter-free, computed once in
# results/symbolic/ and shared by every run; each run gets its own copy under derive/.


rule derive_equations:
    output:
        f"{SYMBOLIC}/upm_n{{n_links}}.pkl",
    log:
        "logs/symbolic/derive_equations_n{n_links}.log",
    benchmark:
        "logs/symbolic/derive_equations_n{n_links}.bench.tsv"
    priority: 20
    conda:
        "../envs/paperrepro.yaml"
    params:
        n_links=lambda wildcards: int(wildcards.n_links),
        # two links: per-link symbols (the paper's general case); three: identical links, general pads
        identical=lambda wildcards: int(wildcards.n_links) > 2,
    script:
        "../scripts/derive_equations.py"


rule tabulate_terms:
    input:
        f"{SYMBOLIC}/upm_n2.pkl",
        f"{SYMBOLIC}/upm_n3.pkl",
    output:
        f"{SYMBOLIC}/reduced_terms.csv",
    log:
        "logs/symbolic/tabulate_terms.log",
    benchmark:
        "logs/symbolic/tabulate_terms.bench.tsv"
    conda:
        "../envs/paperrepro.yaml"
    script:
        "../scripts/tabulate_terms.py"


rule compare_erratum:
    input:
        f"{SYMBOLIC}/upm_n2.pkl",
    output:
        f"{SYMBOLIC}/erratum.csv",
    log:
        "logs/symbolic/compare_erratum.log",
    benchmark:
        "logs/symbolic/compare_erratum.bench.tsv"
    priority: 10
    conda:
        "../envs/paperrepro.yaml"
    script:
        "../scripts/compare_erratum.py"


rule tabulate_symmetry:
    input:
        f"{SYMBOLIC}/upm_n{{n_links}}.pkl",
    output:
        f"{SYMBOLIC}/symmetry_table_n{{n_links}}.csv",
    log:
        "logs/symbolic/tabulate_symmetry_n{n_links}.log",
    benchmark:
        "logs/symbolic/tabulate_symmetry_n{n_links}.bench.tsv"
    priority: 10
    conda:
        "../envs/paperrepro.yaml"
    script:
        "../scripts/tabulate_symmetry.py"


rule publish_derive_tables:
    input:
        terms=f"{SYMBOLIC}/reduced_terms.csv",
        erratum=f"{SYMBOLIC}/erratum.csv",
    output:
        terms=result("derive", "reduced_terms.csv"),
        erratum=result("derive", "erratum.csv"),
    log:
        f"{LOGS}/publish_derive_tables.log",
    conda:
        "../envs/paperrepro.yaml"
    script:
        "../scripts/publish_derive_tables.py"
