"""What every command of the command line shares: its errors, the project folder, run names, the rebuild command."""

from __future__ import annotations

from importlib import metadata
from pathlib import Path

from paperrepro.config import ConfigError, differences, recorded_config
from paperrepro.paths import run_names, run_paths

__all__ = ["CliError", "UsageError", "unknown_run", "project_root", "check_run_name", "version", "rebuild_command"]


class CliError(Exception):
    """A user-facing error: printed as one line ``paperrepro: ...``, exit status 1 (2 for a usage error)."""

    status = 1


class UsageError(CliError):
    """A malformed argument (argparse's convention: exit status 2)."""

    status = 2


def unknown_run(root: Path, run: str) -> CliError:
    """The error for a run that does not exist, listing those that do."""
    runs = run_names(root)
    listed = ", ".join(runs) if runs else "none yet; make one with: snakemake --cores 2"
    return CliError(f"no run '{run}' under {run_paths(run, root).results.parent} (runs: {listed})")


def project_root(path: str | None) -> Path:
    """The project folder ``--root`` names (default: the current directory), resolved."""
    return Path(path or ".").resolve()


def check_run_name(run: str) -> str:
    """``run`` if it is a plain folder name (no path separators or ``..``), else a usage error."""
    if not run or "/" in run or "\\" in run or ".." in run:
        raise UsageError(f"invalid run name {run!r}: no path separators or '..'")
    return run


def version() -> str:
    """The installed package's version."""
    try:
        return metadata.version("paperrepro")
    except metadata.PackageNotFoundError:  # pragma: no cover - running from a source tree without install
        return "unknown (not installed)"


def rebuild_command(root: Path, run: str, target: str = "report") -> str:
    """The command that builds ``target`` of ``run`` with the run's own recorded parameters."""
    cmd = f"snakemake --cores 2 {target}"
    try:
        cfg = recorded_config(run_paths(run, root).results)
    except ConfigError:
        cfg = None
    if cfg is not None:
        diff = differences(cfg)
        overrides = " ".join(f"{k}={v}" for k, (v, _) in diff.items() if k != "run")
        if run != "paper" or overrides:
            cmd += f" --config run={run}" + (f" {overrides}" if overrides else "")
    elif run != "paper":
        cmd += f" --config run={run} KEY=VALUE ...  (the parameters of run '{run}' are not recorded)"
    return cmd
