# The self-contained HTML report of a run.


rule build_report:
    input:
        unpack(report_inputs),
    output:
        REPORT_HTML,
    log:
        f"{LOGS}/build_report.log",
    priority: CRITICAL
    conda:
        "../envs/paperrepro.yaml"
    resources:
        mem_mb=250,
    params:
        code=code("build_report"),
        cfg=dict(config),
        defaults=PAPER_DEFAULTS,
        benchmarks=benchmark_files(),
        paper_run=paper_run(),
        invocation=INVOCATION,
    script:
        "../scripts/build_report.py"
