"""Rule build_report: report/<run>/index.html, one self-contained offline file."""

import json
from pathlib import Path

from paperrepro.io import job
from paperrepro.present.report import write_report

with job(snakemake):
    paths = {k: v for k, v in snakemake.input.items() if k != "bench"}
    paths |= {key: table["path"] for key, table in snakemake.params.benchmarks.items()}
    started = Path(snakemake.params.invocation)
    invocation = json.loads(started.read_text(encoding="utf-8")) if started.exists() else {}
    write_report(
        paths,
        dict(snakemake.params.cfg),
        dict(snakemake.params.defaults),
        list(snakemake.input.bench),
        snakemake.output[0],
        command=invocation.get("command"),
        cores=invocation.get("cores"),
        paper_run=snakemake.params.paper_run.get("path"),
    )
