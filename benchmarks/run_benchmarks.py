"""Benchmarks of paperrepro against naive and fair per-point baselines, in one run.

    python benchmarks/run_benchmarks.py            # writes results/paper/benchmarks/benchmarks.csv
    python benchmarks/run_benchmarks.py --no-workflow   # skip the cold-reproduce timing

The same measurement runs as the Snakemake target `benchmarks`.
"""

import argparse
from pathlib import Path

from paperrepro.config import check_config
from paperrepro.io import write_csv
from paperrepro.model.derivation import derive_upm
from paperrepro.studies.benchmarking import run_benchmarks

ROOT = Path(__file__).resolve().parents[1]

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-workflow", action="store_true", help="skip cold reproduce / no-op rerun timings")
    ap.add_argument("--out", default=str(ROOT / "results" / "paper" / "benchmarks" / "benchmarks.csv"))
    args = ap.parse_args()
    table = run_benchmarks(derive_upm(2), check_config({}), ROOT, workflow=not args.no_workflow)
    write_csv(table, args.out)
    print(table.to_string(index=False))
    print(f"\nwritten to {args.out}")
