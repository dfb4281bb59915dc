"""A finished run's results from Python: ``paperrepro.open_run("paper").simulation("y_gait")``.

:func:`open_run` returns a :class:`Run`, a small read-only view of one run folder
(``results/<run>/``, laid out by :mod:`paperrepro.paths`): its recorded configuration, the claims,
causes and erratum tables, each simulation's table, and the paths of its figures and report.
Tables are read when asked for (through :func:`paperrepro.io.read_csv`, which checks each file
against the sidecar it was written with), so opening a run costs nothing.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from paperrepro.catalogue import EXPERIMENTS, FIGURES, figure_name
from paperrepro.config import recorded_config
from paperrepro.io import read_csv, verify
from paperrepro.paths import RESULTS, RunPaths, run_names

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["PROJECT_MARKERS", "Run", "find_project", "open_run"]


class Run:
    """One run's results, read-only.

    Parameters
    ----------
    paths : paperrepro.paths.RunPaths
        The run's files (its folder ``results/<run>`` must exist).

    Attributes
    ----------
    name : str
        The run's name (config key ``run``).
    folder : pathlib.Path
        ``results/<run>``.
    """

    __slots__ = ("_paths",)

    def __init__(self, paths: RunPaths):
        object.__setattr__(self, "_paths", paths)

    def __setattr__(self, key, value):
        raise AttributeError(f"a Run is read-only (cannot set {key!r})")

    def __repr__(self) -> str:
        return f"Run({self.name!r}, folder={str(self.folder)!r})"

    @property
    def name(self) -> str:
        """The run's name (config key ``run``; ``paper`` for the paper's values)."""
        return self._paths.run

    @property
    def folder(self) -> Path:
        """The run's results folder, ``results/<run>``."""
        return self._paths.results

    @property
    def config(self) -> dict:
        """The configuration the run was built with (``analyse/run_config.yaml``; a new dict each time).

        Keys are the config keys of ``config/README.md`` (e.g. ``mu``, ``nu`` in N s/m, ``d`` and
        ``L`` in m, ``sigmoid``).
        """
        cfg = recorded_config(self.folder)
        if cfg is None:
            raise FileNotFoundError(f"run {self.name!r} has no recorded configuration ({self._paths.run_config})")
        return cfg

    def _table(self, stage: str, name: str) -> pd.DataFrame:
        # verified against its sidecar, and inside the stage's folder of this run
        return read_csv(self._paths.file(stage, name), within=self._paths.results / stage)

    @property
    def claims(self) -> pd.DataFrame:
        """``analyse/claims.csv``: one row per claim of the paper (``claim_id``, ``status``, ``kind``, ``cause``, ...)."""
        return self._table("analyse", "claims.csv")

    @property
    def causes(self) -> pd.DataFrame:
        """``analyse/causes.csv``: what explains each claim that does not reproduce."""
        return self._table("analyse", "causes.csv")

    @property
    def erratum(self) -> pd.DataFrame:
        """``derive/erratum.csv``: each printed expression of Eq. (16) against the derived one."""
        return self._table("derive", "erratum.csv")

    @property
    def experiments(self) -> list[str]:
        """The simulations this run has (``simulate/<experiment>.csv``), sorted."""
        folder = self._paths.results / "simulate"
        return sorted(p.stem for p in folder.glob("*.csv")) if folder.is_dir() else []

    def simulation(self, experiment: str) -> pd.DataFrame:
        """The table of one simulation, ``simulate/<experiment>.csv``.

        Parameters
        ----------
        experiment : str
            An experiment of the catalogue (``y_gait``, ``x_gait``, ``fig3_forward``, ...).

        Returns
        -------
        DataFrame
            Columns ``t`` (s), ``x``, ``y`` (m), ``theta``, ``phi`` (rad), ... sampled every ``dt``.

        Raises
        ------
        ValueError
            ``experiment`` is not one of the catalogue's (the message lists this run's).
        FileNotFoundError
            The experiment is known but this run has not simulated it (yet).
        paperrepro.io.DamagedFile
            The table is not the one written (truncated, edited, its sidecar missing or garbled),
            or a folder: one line naming the file and the command that rebuilds it.
        """
        path = self._paths.file("simulate", f"{experiment}.csv")
        if experiment not in EXPERIMENTS and (not path.is_file() or Path(experiment).name != experiment):
            have = ", ".join(self.experiments) or "none"
            raise ValueError(f"unknown experiment {experiment!r}; run {self.name!r} has: {have}")
        if not path.exists():
            raise FileNotFoundError(f"run {self.name!r} has no simulation {experiment!r} yet ({path})")
        return self._table("simulate", f"{experiment}.csv")

    @property
    def figures(self) -> list[str]:
        """The figures this run has (``figures/<name>.png``), sorted."""
        folder = self._paths.results / "figures"
        return sorted(p.stem for p in folder.glob("*.png")) if folder.is_dir() else []

    def figure(self, name: str) -> Path:
        """The path of one figure, ``figures/<name>.png``.

        Parameters
        ----------
        name : str
            A figure's name: ``fig05``, ``fig5``, ``Fig. 5``, ``fig05.png`` (a paper figure, by
            :func:`paperrepro.catalogue.figure_name`) or one of ours (``sweep_y_gait``).

        Raises
        ------
        ValueError
            ``name`` is not a figure of the catalogue (the message lists this run's).
        FileNotFoundError
            The figure is known but not made in this run (yet).
        """
        typed, name = name, figure_name(name)
        path = self._paths.file("figures", f"{name}.png")
        if name not in FIGURES and (not path.exists() or Path(name).name != name):
            have = ", ".join(self.figures) or "none"
            raise ValueError(f"unknown figure {typed!r}; run {self.name!r} has: {have}")
        if not path.exists():
            raise FileNotFoundError(f"run {self.name!r} has no figure {name!r} yet ({path})")
        verify(path, within=self._paths.results / "figures")  # the PNG its job wrote, not another
        return path

    @property
    def report(self) -> Path:
        """The path of the run's HTML report, ``report/<run>/index.html``.

        Raises
        ------
        FileNotFoundError
            The report has not been built.
        """
        path = self._paths.report
        if not path.exists():
            raise FileNotFoundError(f"run {self.name!r} has no report yet ({path})")
        return path


PROJECT_MARKERS = ("Snakefile", "config/config.yaml")
"""Files that mark a project folder (its root): :func:`find_project` looks for both."""


def find_project(start: str | Path = ".") -> tuple[Path | None, list[Path]]:
    """The project folder holding ``start``, found as git finds its repository: walking up.

    Parameters
    ----------
    start : str or pathlib.Path
        Any folder inside the project (``notebooks/``, ``results/paper/figures``, the root itself).

    Returns
    -------
    root : pathlib.Path or None
        The nearest of ``start`` and its parents that holds every file of :data:`PROJECT_MARKERS`;
        None if none does.
    looked : list of pathlib.Path
        The folders looked in, ``start`` first (for an error message).
    """
    here = Path(start).resolve()
    looked = []
    for folder in (here, *here.parents):
        looked.append(folder)
        if all((folder / marker).is_file() for marker in PROJECT_MARKERS):
            return folder, looked
    return None, looked


def _where_looked(looked: list[Path]) -> str:
    shown = [str(p) for p in looked[:3]] + (["..."] if len(looked) > 4 else []) + [str(p) for p in looked[3:][-1:]]
    return ", ".join(shown)


def open_run(name_or_path: str | Path, root: str | Path | None = None) -> Run:
    """Open a finished run for reading.

    Parameters
    ----------
    name_or_path : str or pathlib.Path
        A run's name (``"paper"``: ``<root>/results/paper``) or the path of a run folder
        (``.../results/<run>``; its project folder is two levels up).
    root : str or pathlib.Path, optional
        The project folder names are looked up in. Default: the project holding the working
        directory, found by :func:`find_project` (the nearest folder, the working directory or
        one of its parents, with a ``Snakefile`` and ``config/config.yaml``), so a notebook in
        ``notebooks/`` opens ``open_run("paper")`` like one at the project's root.

    Returns
    -------
    Run

    Raises
    ------
    FileNotFoundError
        No such run (the message lists the runs under ``<root>/results``), or no project folder
        holds the working directory (the message names the folders looked in).

    Examples
    --------
    >>> import paperrepro
    >>> r = paperrepro.open_run("paper")  # doctest: +SKIP
    >>> r.simulation("y_gait").y.iloc[-1]  # doctest: +SKIP
    -0.380...
    """
    given = Path(name_or_path)
    if len(given.parts) > 1 or (given.is_dir() and given.parent.name == RESULTS):
        folder = given
        paths = RunPaths(folder.name, folder.parent.parent)
        if paths.results.resolve() != folder.resolve() or not folder.is_dir():
            raise FileNotFoundError(f"{folder} is not a run folder (results/<run>)")
        return Run(paths)
    found = ""
    if root is None:
        root, looked = find_project(".")
        if root is None and Path(RESULTS).is_dir():  # a results folder copied out of its project
            root = Path.cwd()
        if root is None:
            raise FileNotFoundError(
                f"no project folder (with {' and '.join(PROJECT_MARKERS)}) holds {Path.cwd()}: looked in "
                f"{_where_looked(looked)}; pass root= the project folder, or a results/<run> path"
            )
        found = f" (the project holding {Path.cwd()})" if root != Path.cwd().resolve() else ""
    paths = RunPaths(str(name_or_path), root)
    if str(name_or_path) not in run_names(root):
        have = ", ".join(run_names(root)) or "none"
        raise FileNotFoundError(f"no run {str(name_or_path)!r} under {Path(root) / RESULTS}{found}; runs there: {have}")
    return Run(paths)
