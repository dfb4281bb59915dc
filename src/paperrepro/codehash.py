"""The code a job runs, as one content digest: what makes a code change rerun exactly the jobs it affects.

A workflow job runs a script that imports modules of this package, which import others.
:func:`code_digest` follows those imports statically (every ``import`` and ``from ... import``
anywhere in a module, function-local ones included, relative ones resolved), adds the package
``__init__`` modules Python executes on the way and every data folder a module names in a string
literal (``"templates"`` for ``present/templates/``), and hashes the content of every file reached.  The workflow passes the
digest as a ``params:`` value of the rule, so Snakemake's ``params`` trigger reruns the job when
the content of any of its modules changes, and only then: restoring a file's content restores the
digest, and a module no job imports changes nothing.

Hashing reads a few hundred kilobytes; what costs is parsing each module for its imports, so the
imports and digest of every file are cached by (mtime, size) in a JSON file when a cache path is
given.  Standard library only (the workflow's parse time imports it).
"""

from __future__ import annotations

import ast
import functools
import hashlib
import json
import os
from pathlib import Path

__all__ = ["PACKAGE", "PACKAGE_DIR", "CodeIndex", "code_digest", "memo", "module_files"]

PACKAGE = "paperrepro"
PACKAGE_DIR = Path(__file__).resolve().parent
"""The package's source folder (``src/paperrepro`` of an editable install)."""


@functools.cache
def _module_path(name: str) -> Path | None:
    """The file of module ``name`` (``paperrepro.a.b``): ``a/b.py`` or ``a/b/__init__.py``; None if neither."""
    parts = name.split(".")
    if parts[0] != PACKAGE:
        return None
    base = PACKAGE_DIR.joinpath(*parts[1:])
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


@functools.cache
def _module_name(path: Path) -> str | None:
    """The dotted name of a package file, or None for a file outside the package (a workflow script)."""
    try:
        rel = path.resolve().relative_to(PACKAGE_DIR)
    except ValueError:
        return None
    parts = [PACKAGE, *rel.with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _data_folders(folder: Path) -> set[str]:
    """Sub-folders of a package folder that are not packages (data such as ``templates``)."""
    return {
        sub.name
        for sub in folder.iterdir()
        if sub.is_dir() and sub.name != "__pycache__" and not (sub / "__init__.py").exists()
    }


def _parse_imports(path: Path, text: bytes) -> list[str]:
    """The package modules ``text`` imports (relative imports made absolute), and ``/<folder>`` for
    each data folder beside it that a string literal of ``text`` names (e.g. ``"templates"``)."""
    own = _module_name(path)
    is_package = path.name == "__init__.py"
    folders = _data_folders(path.parent) if own else set()
    found = []
    for node in ast.walk(ast.parse(text, filename=str(path))):
        if isinstance(node, ast.Constant) and node.value in folders:
            found.append(f"/{node.value}")
        elif isinstance(node, ast.Import):
            found += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level and own:
                anchor = own.split(".")
                anchor = anchor[: len(anchor) - node.level + (1 if is_package else 0)]
                base = ".".join([*anchor, base] if base else anchor)
            found += [base] + [f"{base}.{alias.name}" for alias in node.names]
    return sorted({name for name in found if name.startswith(("/", PACKAGE + ".")) or name == PACKAGE})


class CodeIndex:
    """Each file's content digest and imports, cached by (mtime, size) in ``cache`` (a JSON file) if given."""

    def __init__(self, cache: str | Path | None = None):
        self.cache = Path(cache) if cache else None
        self._entries: dict[str, list] = {}
        self._checked: dict[Path, tuple[str, list[str]]] = {}  # stat-ed once per index: files do not change mid-parse
        self._dirty = False
        if self.cache is not None:
            try:
                self._entries = json.loads(self.cache.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                self._entries = {}

    def entry(self, path: Path) -> tuple[str, list[str]]:
        """``(sha256 of the bytes, package modules imported)`` of one file (imports only for ``.py``)."""
        if path in self._checked:
            return self._checked[path]
        key = str(path)
        st = path.stat()
        stamp = [st.st_mtime_ns, st.st_size]
        cached = self._entries.get(key)
        if cached and cached[:2] == stamp:
            self._checked[path] = cached[2], cached[3]
            return self._checked[path]
        text = path.read_bytes()
        imports = _parse_imports(path, text) if path.suffix == ".py" else []
        digest = hashlib.sha256(text).hexdigest()
        self._entries[key] = [*stamp, digest, imports]
        self._dirty = True
        self._checked[path] = digest, imports
        return digest, imports

    def save(self) -> None:
        """Write the cache (atomically; a failure only costs the next parse its speed)."""
        if self.cache is None or not self._dirty:
            return
        try:
            self.cache.parent.mkdir(parents=True, exist_ok=True)
            tmp = self.cache.with_name(f".{self.cache.name}.{os.getpid()}.tmp")
            tmp.write_text(json.dumps(self._entries), encoding="utf-8")
            os.replace(tmp, self.cache)
            self._dirty = False
        except OSError:
            pass

    def files(self, roots) -> list[Path]:
        """Every file whose content the code of ``roots`` (script paths or module names) depends on, sorted."""
        seen: set[Path] = set()
        todo = []
        for root in roots:
            if isinstance(root, str) and not root.endswith(".py"):  # a module, or a function in one
                path = _module_path(root) or _module_path(root.rpartition(".")[0])
            else:
                path = Path(root)
            if path is None or not path.is_file():
                raise ValueError(f"{root!r} is neither a file nor a module of {PACKAGE}")
            todo.append(path)
        while todo:
            path = todo.pop()
            if path in seen:
                continue
            seen.add(path)
            _, imports = self.entry(path)
            name = _module_name(path)
            parents = []
            if name:  # `import paperrepro.a.b` runs paperrepro/__init__ and paperrepro/a/__init__ first
                parts = name.split(".")
                parents = [".".join(parts[:i]) for i in range(1, len(parts))]
            for module in [*imports, *parents]:
                if module.startswith("/"):  # a data folder this module reads (its templates)
                    folder = path.parent / module[1:]
                    seen.update(f for f in folder.rglob("*") if f.is_file() and "__pycache__" not in f.parts)
                    continue
                found = _module_path(module)
                if found is not None and found not in seen:
                    todo.append(found)
        return sorted(seen)

    def digest(self, roots) -> str:
        """One sha256 (hex, 16 digits) of the names and contents of :meth:`files` of ``roots``.

        Files are hashed in the order of their names, not of their paths: a workflow copied to a
        folder that sorts before or after the package's (a test's temporary project) keeps its digest.
        """
        h = hashlib.sha256()
        for name, path in sorted((_digest_name(path), path) for path in self.files(roots)):
            h.update(f"{name}\0{self.entry(path)[0]}\n".encode())
        return h.hexdigest()[:16]


def _digest_name(path: Path) -> str:
    """The name a file is hashed under: its module name, its path in the package, or a script's file name."""
    name = _module_name(path) if path.suffix == ".py" else None
    if name is None:
        try:
            name = str(path.resolve().relative_to(PACKAGE_DIR))
        except ValueError:
            name = path.name  # a workflow script: its name, not where the clone lives
    return name


def module_files(roots) -> list[Path]:
    """The files :func:`code_digest` hashes for ``roots`` (no cache)."""
    return CodeIndex().files(roots)


def code_digest(roots, cache: str | Path | None = None) -> str:
    """The content digest of the code ``roots`` (workflow script paths and/or module names) run.

    Parameters
    ----------
    roots : iterable of str or Path
        Script files (``workflow/scripts/x.py``), dotted module names (``paperrepro.present.figures``)
        or functions in them (``paperrepro.present.figures.figure_05``) a job runs; imports are
        followed from them.
    cache : str or Path, optional
        A JSON file caching each file's digest and imports by (mtime, size).

    Returns
    -------
    str
        16 hex digits; equal for equal content whatever the files' times or the clone's location.
    """
    index = CodeIndex(cache)
    try:
        return index.digest(roots)
    finally:
        index.save()


def _stamp(paths) -> list:
    """``[path, size, mtime_ns]`` of each path (``None`` for one that does not exist)."""
    out = []
    for path in paths:
        try:
            st = os.stat(path)
        except OSError:
            out.append([str(path), None, None])
            continue
        out.append([str(path), st.st_size, st.st_mtime_ns])
    return out


def memo(cache: str | Path, name: str, paths, compute) -> str:
    """``compute()``, kept in the JSON file ``cache`` under ``name`` until one of ``paths`` changes.

    A path changes when its size or modification time does (a folder's when an entry in it is
    added, removed or renamed). For values the workflow computes at every parse from files that
    rarely change, such as the installed distributions' versions.

    Parameters
    ----------
    cache : str or Path
        The JSON file (written atomically; an unreadable one is recomputed).
    name : str
        The value's key in it.
    paths : iterable of str or Path
        The files and folders the value is derived from.
    compute : callable
        Returns the value (a JSON-serialisable string).
    """
    cache = Path(cache)
    stamp = _stamp(paths)
    try:
        stored = json.loads(cache.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        stored = {}
    entry = stored.get(name) if isinstance(stored, dict) else None
    if isinstance(entry, dict) and entry.get("stamp") == stamp:
        return entry["value"]
    value = compute()
    stored = stored if isinstance(stored, dict) else {}
    stored[name] = {"stamp": stamp, "value": value}
    try:
        cache.parent.mkdir(parents=True, exist_ok=True)
        tmp = cache.with_name(f".{cache.name}.{os.getpid()}.tmp")
        tmp.write_text(json.dumps(stored), encoding="utf-8")
        os.replace(tmp, cache)
    except OSError:
        pass  # a read-only folder: computed again next time
    return value
