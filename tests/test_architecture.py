"""The package's structure (ARCHITECTURE.md): no private names cross a module boundary, libraries
are used through their documented interfaces (the exceptions listed with their reasons), no module
grows past :data:`MAX_LINES`, no import cycle exists (not even through deferred imports), and an
import of the package's own modules inside a function says why it is there.

The layer contracts themselves are checked by ``lint-imports`` (pyproject.toml); this test adds
what import-linter cannot see: ``from paperrepro.x import _name`` makes a private helper part of
another module's interface.
"""

import ast
import io
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "src" / "paperrepro").rglob("*.py")) + sorted((ROOT / "workflow" / "scripts").glob("*.py"))


def private_imports(path: Path) -> list[str]:
    """``module._name`` for every private name imported from another paperrepro module."""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and (node.level or (node.module or "").startswith("paperrepro")):
            found += [f"{node.module}.{a.name}" for a in node.names if a.name.startswith("_")]
    return found


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_private_names_cross_modules(path):
    assert private_imports(path) == []


def test_the_check_sees_a_private_import(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("from paperrepro.model.trig import _hidden\n")
    assert private_imports(bad) == ["paperrepro.model.trig._hidden"]


_UNDOCUMENTED = {"fork", "_address", "cfunc", "intrinsic"}
"""Attributes that reach around a library's documented interface: a process forked from a job (instead of one
that Snakemake or ``subprocess`` starts), MuJoCo's struct addresses, numba functions called through raw pointers."""


def undocumented_uses(path: Path) -> list[str]:
    """``os.fork``, ``data._address``, ``numba.cfunc``/``intrinsic`` and ctypes/llvmlite imports in a file."""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Attribute) and node.attr in _UNDOCUMENTED:
            found.append(node.attr)
        elif isinstance(node, ast.ImportFrom):
            found += [a.name for a in node.names if a.name in _UNDOCUMENTED]
            found += [node.module] if (node.module or "").split(".")[0] in ("ctypes", "llvmlite") else []
        elif isinstance(node, ast.Import):
            found += [a.name for a in node.names if a.name.split(".")[0] in ("ctypes", "llvmlite")]
    return found


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_libraries_only_through_their_documented_interfaces(path):
    assert undocumented_uses(path) == []


def test_the_check_sees_a_fork_an_address_and_a_cfunc(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("import os, ctypes\nfrom numba import cfunc\nos.fork()\nx = data._address\n")
    assert sorted(undocumented_uses(bad)) == ["_address", "cfunc", "ctypes", "fork"]


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


_BY_NAME = {"_index_path"}
"""Private attributes of library objects that reach a module as arguments (a numba cache file), found by name."""


def library_private_uses(path: Path) -> list[str]:
    """Private names of a library a file uses: imported (``from sympy.x import _y``, ``scipy.integrate._ivp``),
    reached from an imported name (``sp.Add._from_args``, ``FunctionCache(f)._cache_file``) or by ``getattr``
    with a private name, plus the private attributes of library objects no import names (:data:`_BY_NAME`)."""
    tree = ast.parse(path.read_text())
    libraries, found = set(), []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if not a.name.startswith("paperrepro"):
                    libraries.add(a.asname or a.name.split(".")[0])
                    found += [part for part in a.name.split(".") if _private(part)]
        elif isinstance(node, ast.ImportFrom) and not node.level and not (node.module or "").startswith("paperrepro"):
            found += [part for part in (node.module or "").split(".") if _private(part)]
            found += [a.name for a in node.names if _private(a.name)]
            libraries.update(a.asname or a.name for a in node.names)
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr):
            root = node.value
            while isinstance(root, (ast.Attribute, ast.Call, ast.Subscript)):
                root = root.func if isinstance(root, ast.Call) else root.value
            if (isinstance(root, ast.Name) and root.id in libraries) or node.attr in _BY_NAME:
                found.append(node.attr)
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("getattr", "hasattr"):
            name = node.args[1] if len(node.args) > 1 else None
            if isinstance(name, ast.Constant) and isinstance(name.value, str) and _private(name.value):
                if not (isinstance(node.args[0], ast.Name) and node.args[0].id in ("self", "cls")):
                    found.append(name.value)
    return sorted(set(found))


_PRIVATE_USES = {
    "src/paperrepro/model/normal_forms.py": {
        "_keep_coeff": "sympy's coefficient distribution, so factor_terms' memoised copy builds what sympy does",
        "_from_args": "sympy's Add without re-flattening terms that are already canonical (the polynomial gcd step)",
    },
    "src/paperrepro/studies/planning.py": {
        "_numdiff": "least_squares' own 2-point differences (its steps, its bounds handling) of a function that "
        "integrates each stepped input from the segment the step changes (scipy documents no such hook)",
    },
    "src/paperrepro/io/script_job.py": {
        "_exit": "os._exit, documented (the underscore only says it skips the interpreter's clean-up): a finished "
        "job's process ends without tearing down its modules, 0.1-0.35 s of CPU per job",
        "_run_exitfuncs": "the exit handlers a normal exit runs (the job lock's file, logging, the libraries'), run "
        "before os._exit; atexit documents no public call for it",
    },
    "src/paperrepro/dynamics/numba_cache.py": {
        "_cache_file": "numba's cache entry of a function, to find a damaged one (numba documents no way)",
        "_index_path": "the entry's index file, removed with its data files when damaged",
        "_load_index": "reading the index as numba does, to see whether it loads",
        "_load_data": "reading the data as numba does, to see whether it loads",
    },
}
"""Every use of a library's private names, per file, with why no documented interface does the job.

Private interfaces may change in any release: each entry is a place to look at when a library is
upgraded, and a new one is a decision to write down here."""


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_library_private_names_only_where_listed(path):
    allowed = _PRIVATE_USES.get(str(path.relative_to(ROOT)), {})
    assert set(library_private_uses(path)) <= set(allowed)


@pytest.mark.parametrize("name", sorted(_PRIVATE_USES))
def test_every_listed_private_use_exists(name):
    """The list is the tree's: an entry whose use is gone is removed with it."""
    assert set(library_private_uses(ROOT / name)) == set(_PRIVATE_USES[name])


def test_the_check_sees_private_library_names(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text(
        "import sympy as sp\nfrom scipy.integrate._ivp import rk\nfrom sympy.core.mul import _keep_coeff\n"
        "sp.Add._from_args([])\ngetattr(cache, '_load_index')\ngetattr(self, '_own')\n"
    )
    assert library_private_uses(bad) == ["_from_args", "_ivp", "_keep_coeff", "_load_index"]


def _own(node: ast.Import | ast.ImportFrom) -> bool:
    if isinstance(node, ast.ImportFrom):
        return bool(node.level) or (node.module or "").split(".")[0] == "paperrepro"
    return any(a.name.split(".")[0] == "paperrepro" for a in node.names)


def unexplained_local_imports(path: Path) -> list[int]:
    """Lines of imports of the package's own modules inside a function body that carry no ``# reason``.

    A reason is a comment on the import's own lines, or a comment line directly above it or above the
    block of imports it belongs to (one reason for a group imported together)."""
    text = path.read_text()
    lines = text.splitlines()
    comments = {t.start[0] for t in tokenize.generate_tokens(io.StringIO(text).readline) if t.type == tokenize.COMMENT}
    found = set()
    for fn in ast.walk(ast.parse(text)):
        if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        imports = [n for n in ast.walk(fn) if isinstance(n, (ast.Import, ast.ImportFrom))]
        covered = {k for n in imports for k in range(n.lineno, n.end_lineno + 1)}
        for node in imports:
            if not _own(node) or any(k in comments for k in range(node.lineno, node.end_lineno + 1)):
                continue
            above = node.lineno - 1
            while above in covered and above not in comments:
                above -= 1
            if not (above in comments and lines[above - 1].lstrip().startswith("#")) and above not in covered:
                found.add(node.lineno)
    return sorted(found)


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_function_local_imports_of_the_package_say_why(path):
    """An import of the package's own modules inside a function hides a dependency: it is at the top of the
    module unless it defers a real start-up cost or breaks a cycle, and then it says which."""
    assert unexplained_local_imports(path) == []


def test_the_check_sees_an_unexplained_local_import(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text(
        "import os\n\n\ndef f():\n    import json\n    from paperrepro import io\n\n\n"
        "def g():\n    from .x import y  # the plots (~0.6 s): only here\n\n\n"
        "def h():\n    # sympy (~1 s): only for a derivation\n    from paperrepro.model import a\n"
        "    from paperrepro.model import (\n        b,\n    )\n\n\n"
        "def k():\n    x = 1\n    from paperrepro.model import c\n"
    )
    assert unexplained_local_imports(bad) == [6, 23]


MAX_LINES = 500
"""No module is longer than this: one concept per module."""

PACKAGE = sorted((ROOT / "src" / "paperrepro").rglob("*.py"))


@pytest.mark.parametrize("path", PACKAGE, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_module_longer_than_the_limit(path):
    lines = len(path.read_text().splitlines())
    assert lines <= MAX_LINES, f"{lines} lines"


def _module_name(path: Path, src: Path) -> str:
    parts = path.relative_to(src).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph(paths, src: Path = ROOT / "src") -> dict[str, set[str]]:
    """Module -> the package's modules it imports anywhere: at the top, in a function, under TYPE_CHECKING."""
    modules = {_module_name(p, src): p for p in paths}
    graph = {}
    for name, path in modules.items():
        package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
        deps = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    base = ".".join(package[: len(package) - node.level + 1] + ([node.module] if node.module else []))
                deps.update(f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names)
            elif isinstance(node, ast.Import):
                deps.update(a.name for a in node.names)
        graph[name] = {d for d in deps if d in modules and d != name}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The groups of modules that import each other, directly or through others (strongly connected)."""
    out, seen = [], set()
    reach = {}
    for start in graph:
        stack, found = [start], set()
        while stack:
            for nxt in graph[stack.pop()]:
                if nxt not in found:
                    found.add(nxt)
                    stack.append(nxt)
        reach[start] = found
    for m in graph:
        if m in seen or m not in reach[m]:
            continue
        group = sorted(o for o in graph if o == m or (o in reach[m] and m in reach[o]))
        seen.update(group)
        out.append(group)
    return out


def test_no_import_cycle_not_even_through_deferred_imports():
    assert cycles(import_graph(PACKAGE)) == []


def test_the_cycle_check_sees_a_deferred_cycle(tmp_path):
    pkg = tmp_path / "src" / "paperrepro"
    pkg.mkdir(parents=True)
    (pkg / "a.py").write_text("def f():\n    from paperrepro.b import g\n")
    (pkg / "b.py").write_text("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from paperrepro import a\n")
    (pkg / "c.py").write_text("from paperrepro.a import f\n")
    graph = import_graph(sorted(pkg.glob("*.py")), src=tmp_path / "src")
    assert cycles(graph) == [["paperrepro.a", "paperrepro.b"]]
