"""Cold reproduces of two commits in interleaved pairs: wall time, exact CPU and the job table's CPU.

    python benchmarks/cold_pairs.py --base 983a99f              # 4 pairs, base against HEAD
    python benchmarks/cold_pairs.py --base 983a99f --pairs 6 --head main

Each run is a fresh tree of its commit (git archive) with an empty numba cache, run with
``snakemake --cores 2`` and then once more (the no-op rerun); the order alternates pair by pair,
so the number of pairs is even (paperrepro.bench.cold_pairs).
Writes results/paper/benchmarks/cold_pairs.csv (one row per run) and prints head / base per
pair and the medians. Run it on a quiet machine and compare ratios within one call only.
"""

import argparse
from pathlib import Path

from paperrepro.bench.cold_pairs import pair_ratios, run_pairs
from paperrepro.io import write_csv

ROOT = Path(__file__).resolve().parents[1]

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--base", required=True, metavar="COMMIT", help="the commit to compare against")
    ap.add_argument("--head", default="HEAD", metavar="COMMIT", help="the commit measured (default HEAD)")
    ap.add_argument("--pairs", type=int, default=4, help="pairs of cold reproduces (default 4; even, at least 2)")
    ap.add_argument("--out", default=str(ROOT / "results" / "paper" / "benchmarks" / "cold_pairs.csv"))
    args = ap.parse_args()
    if args.pairs < 2 or args.pairs % 2:
        ap.error(f"--pairs must be even and at least 2 (each commit runs first in half the pairs), got {args.pairs}")

    def show(row):
        print(
            f"pair {row['pair']} run {row['position']} {row['role']} {row['commit']}: wall {row['wall_s']:.1f} s, "
            f"cpu {row['cpu_s']:.1f} s, job cpu {row['job_cpu_s']:.1f} s over {row['jobs']} jobs, "
            f"no-op {row['noop_s']:.2f} s",
            flush=True,
        )

    table = run_pairs(ROOT, args.base, args.head, args.pairs, progress=show)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    write_csv(table, args.out)
    rows, medians = pair_ratios(table)
    for r in rows:
        print(
            f"pair {r['pair']}: wall {r['wall_ratio']:.3f}, cpu {r['cpu_ratio']:.3f}, "
            f"job cpu {r['job_cpu_ratio']:.3f}, no-op {r['noop_ratio']:.3f}"
        )
    print(
        f"median head/base over {len(rows)} pairs: wall {medians['wall_ratio']:.3f}, cpu {medians['cpu_ratio']:.3f}, "
        f"job cpu {medians['job_cpu_ratio']:.3f}, no-op {medians['noop_ratio']:.3f}"
    )
    print(f"written to {args.out}")
