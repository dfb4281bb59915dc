"""Benchmarks of paperrepro against a careful and a naive per-point baseline, and the sweep's scaling, in one run.

    python benchmarks/run_benchmarks.py                 # benchmarks.csv, scaling.csv, scaling.png
    python benchmarks/run_benchmarks.py --no-workflow   # skip the cold-reproduce timing
    python benchmarks/run_benchmarks.py --no-chunked    # scaling in this process only (no cluster-local jobs)
    python benchmarks/run_benchmarks.py --baseline-ref 1ec4e96   # also time that commit's cold reproduce

Writes results/paper/benchmarks/{benchmarks.csv, scaling.csv, scaling.png}; the closing notes
state every speed target against the careful loop (benchmarks/careful_loop.py).
The benchmarks table alone is also the Snakemake target `benchmarks`.
"""

import argparse
import time
from pathlib import Path

from paperrepro.bench.scaling import run_scaling
from paperrepro.bench.speed import run_benchmarks, target_notes
from paperrepro.config import check_config
from paperrepro.io import write_csv
from paperrepro.model.derivation import derive_upm
from paperrepro.present.bench_plots import plot_scaling

ROOT = Path(__file__).resolve().parents[1]

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-workflow", action="store_true", help="skip cold reproduce / no-op rerun timings")
    ap.add_argument("--no-scaling", action="store_true", help="skip the scaling benchmark")
    ap.add_argument("--no-chunked", action="store_true", help="scaling: skip the chunk jobs (cluster-local profile)")
    ap.add_argument(
        "--baseline-ref",
        metavar="COMMIT",
        help="also time this commit's cold reproduce in the same window (baseline_s of 'cold full reproduce')",
    )
    ap.add_argument("--out", default=str(ROOT / "results" / "paper" / "benchmarks" / "benchmarks.csv"))
    args = ap.parse_args()
    start = time.perf_counter()
    der, cfg = derive_upm(2), check_config({})
    table = run_benchmarks(der, cfg, ROOT, workflow=not args.no_workflow, baseline_ref=args.baseline_ref)
    write_csv(table, args.out)
    print(table.to_string(index=False))
    print(f"\nwritten to {args.out}")
    if not args.no_scaling:
        scaling = run_scaling(der, cfg, ROOT, chunked=not args.no_chunked)
        out = Path(args.out).with_name("scaling.csv")
        write_csv(scaling, out)
        plot_scaling(scaling).savefig(out.with_suffix(".png"), dpi=120)
        print(scaling.drop(columns="notes").to_string(index=False))
        print(f"\nwritten to {out} and {out.with_suffix('.png')}")
    print("\n" + "\n".join(target_notes(table)))
    print(f"total benchmark time {time.perf_counter() - start:.0f} s")
