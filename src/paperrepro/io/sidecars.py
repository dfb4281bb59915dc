"""Sidecars: the record beside every output (sha256, what made it) and the one check every reader goes through.

The sidecar ``.<name>.meta.json`` holds the sha256 of the bytes and the code that made them (the
job's code digest, see :mod:`paperrepro.codehash`, and the git commit).  :func:`verify` checks a
file against it: it exists, is a file, lies inside the folder the reader expects, and its bytes are
those recorded; each refusal is a :class:`DamagedFile` error, one line naming the file and the
command that rebuilds it.  Figures, YAML files and copies are written here with their sidecar.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from paperrepro.paths import RESULTS, SYMBOLIC, run_paths

from .atomic import atomic_path, atomic_paths

__all__ = [
    "DamagedFile",
    "meta_path",
    "meta_text",
    "set_provenance",
    "rebuild_command",
    "damaged",
    "write_meta",
    "read_meta",
    "verify",
    "save_figure",
    "write_yaml",
    "copy_file",
]


class DamagedFile(RuntimeError):
    """An intermediate file is missing, truncated or not what its reader needs (one-line message)."""

    one_line = True


def meta_path(path: Path) -> Path:
    """Where the sidecar of ``path`` lies: ``.<name>.meta.json`` beside it."""
    return path.with_name(f".{path.name}.meta.json")


_PROVENANCE: dict = {}
"""What made the files this process writes: ``code`` (digest), ``roots``, ``commit`` (set by :func:`job`)."""


def set_provenance(code: dict | str | None = None, commit: str | None = None) -> None:
    """Record in every sidecar written from now on the code digest (and its roots) and the commit.

    Parameters
    ----------
    code : dict or str, optional
        The job's ``code`` param: ``{"digest": ..., "roots": [...]}`` (workflow/rules/common.smk) or
        a bare digest.
    commit : str, optional
        The git commit of the project (``None``: not a git checkout).
    """
    _PROVENANCE.clear()
    if isinstance(code, dict):
        _PROVENANCE.update(code=code.get("digest"), roots=list(code.get("roots", ())))
    elif code:
        _PROVENANCE.update(code=code)
    if commit:
        _PROVENANCE["commit"] = commit


def meta_text(tmp: Path, **extra) -> str:
    """The sidecar of the bytes at ``tmp``: ``extra``, their sha256 and the provenance (:func:`set_provenance`)."""
    meta = {**extra, "sha256": hashlib.sha256(Path(tmp).read_bytes()).hexdigest(), **_PROVENANCE}
    return json.dumps(meta, separators=(",", ":")) + "\n"


def rebuild_command(path: str | Path) -> str:
    """The command that rebuilds ``path``: its run's own recorded parameters when it is under ``results/<run>/``."""
    path = Path(path)
    parts = path.parts
    cmd = f"snakemake --cores 2 --forcerun {path}"
    if RESULTS in parts[:-2]:
        i = parts.index(RESULTS)
        run = parts[i + 1]
        recorded = run_paths(run, Path(*parts[:i]) if i else ".").run_config
        if run != SYMBOLIC and recorded.exists() and recorded != path:
            cmd += f" --configfile {recorded}"
        elif run not in ("paper", SYMBOLIC):
            cmd += f" --config run={run}"
    return cmd


def damaged(path: Path, what: str) -> DamagedFile:
    """The refusal of ``path``: what is wrong with it and the command that rebuilds it."""
    return DamagedFile(f"{path}: {what}; rebuild it with: {rebuild_command(path)}")


def write_meta(path: str | Path) -> None:
    """Write the sidecar of a finished output ``path`` that its writer did not record (sha256, code, commit)."""
    path = Path(path)
    with atomic_path(meta_path(path)) as tmp:
        Path(tmp).write_text(meta_text(path), encoding="utf-8")


def read_meta(path: str | Path) -> dict:
    """The sidecar of ``path`` (what :func:`write_csv` and :func:`job` record), refused if missing or garbled."""
    path = Path(path)
    sidecar = meta_path(path)
    try:
        meta = json.loads(sidecar.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise damaged(path, f"has no record of how it was written ({sidecar.name} is missing)") from None
    except (OSError, ValueError, UnicodeDecodeError):
        raise damaged(path, f"its record {sidecar.name} is not readable") from None
    if not isinstance(meta, dict) or not isinstance(meta.get("sha256"), str):
        raise damaged(path, f"its record {sidecar.name} is not readable")
    return meta


def verify(path: str | Path, within: str | Path | None = None) -> dict:
    """Check ``path`` before anything reads it; return its sidecar.

    Parameters
    ----------
    path : str or Path
        A file written by this package (it has a sidecar ``.<name>.meta.json``).
    within : str or Path, optional
        The folder the reader expects the file in (a run folder, or one stage of it): a path that
        leads elsewhere (``..``, a symbolic link out) is refused.

    Raises
    ------
    DamagedFile
        Outside ``within``, missing, a folder, without a readable sidecar, or its bytes not those
        the sidecar records (truncated, edited): one line naming the file and the command that
        rebuilds it.
    """
    path = Path(path)
    if within is not None:
        inside = Path(within).resolve()
        target = path.resolve()
        if target != inside and inside not in target.parents:
            raise DamagedFile(f"{path}: outside {within}; name a file of that folder")
    if path.is_dir():
        raise damaged(path, "a folder, not a file")
    if not path.is_file():
        raise damaged(path, "missing")
    meta = read_meta(path)
    try:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError as exc:
        raise damaged(path, f"not readable ({exc.strerror})") from None
    if digest != meta["sha256"]:
        rows = f", {meta['rows']} rows" if "rows" in meta else ""
        raise damaged(path, f"damaged (its bytes differ from those written{rows})")
    return meta


def save_figure(fig, path: str | Path, dpi: int = 110) -> None:
    """Save a matplotlib figure atomically as PNG (no timestamp metadata) and close it."""
    import matplotlib.pyplot as plt
    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    if isinstance(fig.get_layout_engine(), PlaceHolderLayoutEngine):
        fig.set_layout_engine(None)  # laid out already (tight_layout): savefig draws once, not after a dry run
    with atomic_paths(path, meta_path(Path(path))) as (tmp, mtmp):
        fig.savefig(tmp, format="png", dpi=dpi, metadata={"Software": None})
        Path(mtmp).write_text(meta_text(tmp), encoding="utf-8")
    plt.close(fig)


def write_yaml(data: dict, path: str | Path) -> None:
    """Write ``data`` atomically as YAML, keys in their given order."""
    import yaml

    with atomic_paths(path, meta_path(Path(path))) as (tmp, mtmp):
        Path(tmp).write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
        Path(mtmp).write_text(meta_text(tmp), encoding="utf-8")


def copy_file(src: str | Path, dst: str | Path) -> None:
    """Copy ``src`` to ``dst`` atomically (byte-identical), with its sidecar when it has one."""
    src, dst = Path(src), Path(dst)
    if meta_path(src).exists():
        with atomic_paths(dst, meta_path(dst)) as (tmp, mtmp):
            Path(tmp).write_bytes(src.read_bytes())
            Path(mtmp).write_bytes(meta_path(src).read_bytes())
        return
    with atomic_path(dst) as tmp:
        Path(tmp).write_bytes(src.read_bytes())
