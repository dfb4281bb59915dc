"""Deterministic, atomic output files, and checked reading of them: :mod:`.atomic` (writing),
:mod:`.sidecars` (the record beside each file, :func:`verify`), :mod:`.csv_tables` (tables),
:mod:`.script_job` (:func:`job`, the body of a workflow script), :mod:`.bench_files` (the jobs'
``benchmark:`` files, :func:`job_times`).

Every file is written to a temporary name in the same folder and renamed into
place, so an interrupted run never leaves a truncated CSV or PNG behind.
Floats are written with a fixed format (12 significant digits) and no
timestamps go into data files, so the same command gives byte-identical
outputs.

:func:`write_csv` also records a small sidecar ``.<name>.meta.json`` beside the
CSV (row count, columns, sha256 of the bytes, and the code that made it: the
job's code digest, see :mod:`paperrepro.codehash`, and the git commit); figures,
YAML files and every other output of a workflow job get one too (:func:`job`).
:func:`verify` is the one check every reader goes through: the file exists, is a
file, lies inside the folder the reader expects, and its bytes are those its
sidecar records.  :func:`read_csv` adds the caller's expectations (columns, row
count, finite values).  Each refusal is a :class:`DamagedFile` error: one line
naming the file and the command that rebuilds it.
"""

from .atomic import OutputError, atomic_path, atomic_paths, remove_temporaries
from .bench_files import job_times
from .csv_tables import FLOAT_FORMAT, SIMULATION_COLUMNS, read_csv, read_simulation, write_csv
from .script_job import job, logged
from .sidecars import (
    DamagedFile,
    copy_file,
    read_meta,
    rebuild_command,
    save_figure,
    set_provenance,
    verify,
    write_meta,
    write_yaml,
)

__all__ = [
    "atomic_path",
    "atomic_paths",
    "remove_temporaries",
    "OutputError",
    "write_csv",
    "read_csv",
    "read_simulation",
    "read_meta",
    "verify",
    "job",
    "write_meta",
    "set_provenance",
    "rebuild_command",
    "DamagedFile",
    "SIMULATION_COLUMNS",
    "save_figure",
    "logged",
    "write_yaml",
    "copy_file",
    "FLOAT_FORMAT",
    "job_times",
]
