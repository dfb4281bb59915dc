"""Snakemake's ``benchmark:`` files read back: one reader for the report's job table and the benchmarks."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["job_times"]


def job_times(bench_files: list) -> pd.DataFrame:
    """One row per Snakemake ``benchmark:`` file: job, wall time (s), CPU (s), max RSS (MB), end time.

    Every job is the process Snakemake starts, so its benchmark file is the job's whole account:
    wall time, CPU seconds (``cpu_time``) and peak resident memory (``max_rss``, MB).  Unreadable or
    empty files are skipped (a job that never ran has none).
    """
    import pandas as pd  # a reader of tables: record_config and the other table-free jobs never load it

    rows = []
    for f in sorted({Path(f) for f in bench_files}):
        try:
            b = pd.read_csv(f, sep="\t")
            rows.append(
                {
                    "job": f.stem,
                    "wall time (s)": float(b["s"].iloc[0]),
                    "CPU (s)": float(b["cpu_time"].iloc[0]) if "cpu_time" in b else float("nan"),
                    "max RSS (MB)": float(b["max_rss"].iloc[0]) if "max_rss" in b else float("nan"),
                    "end": f.stat().st_mtime,
                }
            )
        except (OSError, ValueError, KeyError, IndexError, pd.errors.EmptyDataError):
            continue
    df = pd.DataFrame(rows, columns=["job", "wall time (s)", "CPU (s)", "max RSS (MB)", "end"])
    return df.sort_values("wall time (s)", ascending=False, ignore_index=True)
