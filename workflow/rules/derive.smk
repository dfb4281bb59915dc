# Symbolic derivation and the tables made from it: parameter-free, computed once in
# results/symbolic/ and shared by every run; each run gets its own copy under derive/.


# The derivation is pickled (for the symbolic tables) and written as plain Python
# (paperrepro.model.codegen) in the same job: simulations load that module without sympy.
rule derive_equations:
    output:
        derivation=result(SYMBOLIC, "upm_n{n_links}.pkl"),
        model=result(SYMBOLIC, "upm_n{n_links}_model.py"),
    log:
        "logs/symbolic/derive_equations_n{n_links}.log",
    benchmark:
        "logs/symbolic/bench/derive_equations_n{n_links}.tsv"
    priority: CRITICAL
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("derive_equations"),
        n_links=lambda wildcards: int(wildcards.n_links),
        # two links: per-link symbols (the paper's general case); three: identical links, general pads
        identical=lambda wildcards: int(wildcards.n_links) > 2,
    script:
        "../scripts/derive_equations.py"


# The two-link tables, from the two-link derivation alone: the erratum's typesetting (the
# longest symbolic step) waits only for it, not for the three-link derivation.
rule tabulate_two_link:
    input:
        result(SYMBOLIC, "upm_n2.pkl"),
    output:
        erratum=result(SYMBOLIC, "erratum.csv"),
        symmetry=result(SYMBOLIC, "symmetry_table_n2.csv"),
        # MathML of every erratum row for the report: seconds of sympy, parameter-free, so once
        # beside the derivation instead of in every run's build_report
        typeset=result(SYMBOLIC, "erratum_typeset.csv"),
    log:
        "logs/symbolic/tabulate_two_link.log",
    benchmark:
        "logs/symbolic/bench/tabulate_two_link.tsv"
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("tabulate_two_link"),
    script:
        "../scripts/tabulate_two_link.py"


rule tabulate_derivation:
    input:
        n2=result(SYMBOLIC, "upm_n2.pkl"),
        n3=result(SYMBOLIC, "upm_n3.pkl"),
    output:
        terms=result(SYMBOLIC, "reduced_terms.csv"),
        # MathML of the two-link terms for the report: sympy, parameter-free, so once here
        # instead of in every run's build_report
        terms_typeset=result(SYMBOLIC, "reduced_terms_typeset.csv"),
        symmetry_n3=result(SYMBOLIC, "symmetry_table_n3.csv"),
    log:
        "logs/symbolic/tabulate_derivation.log",
    benchmark:
        "logs/symbolic/bench/tabulate_derivation.tsv"
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("tabulate_derivation"),
    script:
        "../scripts/tabulate_derivation.py"


# A copy, with the sidecar that says which code made the table (paperrepro.io.copy_file); no
# pandas is imported.
rule publish_derive_tables:
    input:
        terms=result(SYMBOLIC, "reduced_terms.csv"),
        erratum=result(SYMBOLIC, "erratum.csv"),
    output:
        terms=result("derive", "reduced_terms.csv"),
        erratum=result("derive", "erratum.csv"),
    log:
        f"{LOGS}/publish_derive_tables.log",
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("publish_derive_tables"),
    script:
        "../scripts/publish_derive_tables.py"


# numba compiles a kernel at its first call; on a fresh clone the jobs sharing a kernel would
# each compile it at once (paperrepro.studies.precompile). Compiled once here, they load it.
rule compile_kernels:
    output:
        KERNELS,
    log:
        "logs/symbolic/compile_kernels.log",
    benchmark:
        "logs/symbolic/bench/compile_kernels.tsv"
    priority: CRITICAL
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=500,
    params:
        code=code("compile_kernels"),
    script:
        "../scripts/compile_kernels.py"
