"""The package's structure (ARCHITECTURE.md): no private names cross a module boundary.

The layer contracts themselves are checked by ``lint-imports`` (pyproject.toml); this test adds
what import-linter cannot see: ``from paperrepro.x import _name`` makes a private helper part of
another module's interface.
"""

import ast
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
