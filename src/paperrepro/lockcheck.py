"""Does the running environment match ``requirements.lock``? (standard library only)

``requirements.lock`` at the project root pins every runtime and test dependency, with sha256
hashes, for Python 3.11 on Linux x86_64 (README, "Set up"; refreshed with ``uv pip compile``).
This module reads its pins, compares them with the distributions installed in the running
interpreter, and says, package by package, where they differ.  The workflow records the result
(rule ``record_environment``: ``results/<run>/analyse/environment.csv``) and the report's
provenance shows it; ``.ci/run`` uses :func:`main` to print which packages of the newest versions
the ranges allow differ from the lock.

Run as ``python -m paperrepro.lockcheck LOCK`` (compare the environment with a lock) or
``python -m paperrepro.lockcheck LOCK OTHER`` (compare two pin files); ``--exact`` first makes
any difference exit 1.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import re
import sys
from importlib import metadata
from pathlib import Path

__all__ = [
    "LOCK_FILE",
    "IGNORED",
    "COLUMNS",
    "normalise",
    "parse_pins",
    "read_pins",
    "installed_versions",
    "compare",
    "environment_rows",
    "summary",
    "fingerprint",
    "uncovered",
    "write_rows",
    "main",
]

LOCK_FILE = "requirements.lock"
"""The lock's file name at the project root."""

IGNORED = frozenset({"paperrepro", "pip", "setuptools", "wheel"})
"""Distributions never compared: the project itself (installed with ``--no-deps``) and the installer's own."""

COLUMNS = ("package", "locked", "installed", "status")
"""Columns of :func:`environment_rows` (and of ``environment.csv``)."""

MISSING = "not installed"
"""The ``installed`` (or ``locked``) value of a package the other side does not have."""

_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)(?:\[[^\]]*\])?\s*==\s*([^\s;\\#]+)")


def normalise(name: str) -> str:
    """A distribution name in PEP 503 form (``Foo_Bar.baz`` -> ``foo-bar-baz``)."""
    return re.sub(r"[-_.]+", "-", name).lower()


def parse_pins(text: str) -> dict[str, str]:
    """``{name: version}`` of the ``name==version`` lines of a requirements file's text.

    Hash continuation lines (``--hash=sha256:...``), comments and options are skipped; names are
    normalised (:func:`normalise`).
    """
    pins = {}
    for line in text.splitlines():
        m = _PIN.match(line.strip())
        if m:
            pins[normalise(m.group(1))] = m.group(2)
    return pins


def read_pins(path: str | Path) -> dict[str, str]:
    """The pins of a requirements file (:func:`parse_pins`); ``FileNotFoundError`` if it is missing."""
    return parse_pins(Path(path).read_text(encoding="utf-8"))


def installed_versions() -> dict[str, str]:
    """``{name: version}`` of every distribution the running interpreter sees (names normalised)."""
    out = {}
    for dist in metadata.distributions():
        # dist.metadata parses the METADATA file on each access: read once for both fields
        meta = dist.metadata
        name = meta["Name"]
        if name:
            out.setdefault(normalise(name), meta["Version"])
    return out


def compare(locked: dict[str, str], installed: dict[str, str], extra: bool = True) -> list[dict]:
    """One row per package of ``locked`` (and, with ``extra``, per package only in ``installed``).

    Parameters
    ----------
    locked, installed : dict
        ``{normalised name: version}``.
    extra : bool
        Also list packages installed but not locked (status ``not in lock``).

    Returns
    -------
    list of dict
        Rows with :data:`COLUMNS`, sorted by package; ``status`` is ``match``, ``differs``,
        ``missing`` (locked, not installed) or ``not in lock``.  :data:`IGNORED` packages are left out.
    """
    rows = []
    for name in sorted(set(locked) | (set(installed) if extra else set())):
        if name in IGNORED:
            continue
        want, have = locked.get(name), installed.get(name)
        if want is None:
            status = "not in lock"
        elif have is None:
            status = "missing"
        else:
            status = "match" if have == want else "differs"
        rows.append({"package": name, "locked": want or MISSING, "installed": have or MISSING, "status": status})
    return rows


def environment_rows(lock: str | Path) -> list[dict]:
    """:func:`compare` of the lock at ``lock`` with this interpreter's distributions.

    A missing lock gives no rows (:func:`summary` then says so).
    """
    try:
        locked = read_pins(lock)
    except FileNotFoundError:
        return []
    return compare(locked, installed_versions())


def summary(rows: list[dict]) -> str:
    """One sentence for the report: "environment matches requirements.lock" or the differences.

    Only locked packages decide the match; packages the lock does not name (a user's own
    environment) are counted, not held against it.
    """
    if not rows:
        return f"environment not compared: no {LOCK_FILE} found"
    locked = [r for r in rows if r["status"] != "not in lock"]
    off = [r for r in locked if r["status"] != "match"]
    extra = len(rows) - len(locked)
    tail = (
        f"; {extra} further package{'s' if extra != 1 else ''} installed that the lock does not name" if extra else ""
    )
    if not off:
        return f"environment matches {LOCK_FILE} ({len(locked)} package{'s' if len(locked) != 1 else ''}){tail}"
    listed = ", ".join(f"{r['package']} {r['installed']} (locked {r['locked']})" for r in off)
    return f"environment differs from {LOCK_FILE} in {len(off)} of {len(locked)} packages: {listed}{tail}"


def fingerprint(lock: str | Path) -> str:
    """sha256 of the lock's bytes and the installed versions: changes whenever either does.

    The workflow passes it as a rule parameter, so the environment record (and the report) is
    rebuilt when the environment or the lock changes and kept otherwise.
    """
    h = hashlib.sha256()
    try:
        h.update(Path(lock).read_bytes())
    except OSError:
        h.update(b"no lock")
    for name, version in sorted(installed_versions().items()):
        h.update(f"{name}=={version}\n".encode())
    return h.hexdigest()[:16]


def uncovered(pyproject: str | Path, lock: str | Path, extras: tuple[str, ...] = ("test",)) -> list[str]:
    """The dependencies ``pyproject.toml`` declares that ``lock`` does not pin inside their range.

    Parameters
    ----------
    pyproject, lock : str or pathlib.Path
        The project's ``pyproject.toml`` and its lock.
    extras : tuple of str
        Optional-dependency groups the lock covers besides the runtime ones.

    Returns
    -------
    list of str
        One message per declared requirement that is unpinned or pinned outside its specifier
        (e.g. a test dependency added to ``pyproject.toml`` after the lock was compiled); empty
        when the lock covers them all.
    """
    import tomllib

    from packaging.requirements import Requirement  # not at import: the workflow parses with this module

    project = tomllib.loads(Path(pyproject).read_text(encoding="utf-8"))["project"]
    specs = [*project.get("dependencies", [])]
    for extra in extras:
        specs += project.get("optional-dependencies", {}).get(extra, [])
    pins = read_pins(lock)
    out = []
    for spec in specs:
        req = Requirement(spec)
        name = normalise(req.name)
        if name not in pins:
            out.append(f"{req.name} ({spec}) is declared in {Path(pyproject).name} but not pinned in {Path(lock).name}")
        elif not req.specifier.contains(pins[name], prereleases=True):
            out.append(f"{req.name}=={pins[name]} in {Path(lock).name} is outside {spec} of {Path(pyproject).name}")
    return out


def write_rows(rows: list[dict], path: str | Path) -> None:
    """Write ``rows`` (:data:`COLUMNS`) as CSV at ``path``."""
    with open(path, "w", encoding="utf-8", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)


def _table(rows: list[dict], other: str) -> str:
    width = max([len(r["package"]) for r in rows] + [7])
    lines = [f"  {'package':<{width}}  {'locked':<14}  {other}"]
    lines += [f"  {r['package']:<{width}}  {r['locked']:<14}  {r['installed']}" for r in rows]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Command line: print where an environment (or a second pin file) differs from a lock.

    ``python -m paperrepro.lockcheck LOCK`` compares this interpreter's distributions with
    ``LOCK``; ``python -m paperrepro.lockcheck LOCK OTHER`` compares the pins of ``OTHER`` (the
    newest versions the ranges allow, or ``pip freeze`` output) with ``LOCK``.  Exit status 0
    either way, the caller deciding what a difference means, unless ``--exact`` is given:
    then 1 when any package differs, is missing, or is present on one side only (how
    ``.ci/run`` checks that ``pip freeze`` after the README's install equals the lock), or when
    the ``pyproject.toml`` beside the lock declares a dependency the lock does not pin in range
    (:func:`uncovered`).
    """
    parser = argparse.ArgumentParser(
        prog="python -m paperrepro.lockcheck",
        description="Print where an environment (or a second pin file) differs from a lock.",
    )
    parser.add_argument("--exact", action="store_true", help="exit 1 on any difference or a stale lock")
    parser.add_argument("lock", metavar="LOCK", help="the pins to compare with (requirements.lock)")
    parser.add_argument("other", metavar="OTHER", nargs="?", help="a second pin file instead of this environment")
    try:
        opts = parser.parse_args(argv)
    except SystemExit as exc:  # a usage error: argparse has printed the usage; the status is returned
        return int(exc.code or 0)
    exact, args = opts.exact, [opts.lock] + ([opts.other] if opts.other else [])
    locked = read_pins(args[0])
    project = Path(args[0]).with_name("pyproject.toml")
    stale = uncovered(project, args[0]) if exact and project.exists() else []
    for line in stale:
        print(f"stale lock: {line}; refresh it (README, Set up)")
    if len(args) == 1:
        rows = compare(locked, installed_versions(), extra=exact)
        print(summary(rows))
    else:
        rows = compare(locked, read_pins(args[1]))
        rows = [{k: ("absent" if v == MISSING else v) for k, v in r.items()} for r in rows]
        print(f"{sum(r['status'] != 'match' for r in rows)} of {len(rows)} packages of {args[1]} differ from {args[0]}")
    off = [r for r in rows if r["status"] != "match"]
    if off:
        print(_table(off, "installed" if len(args) == 1 else Path(args[1]).stem))
    return 1 if exact and (off or stale) else 0


if __name__ == "__main__":
    sys.exit(main())
