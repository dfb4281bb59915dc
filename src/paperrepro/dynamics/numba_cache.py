"""numba's on-disk cache, checked before a kernel is compiled or loaded from it.

numba reads a cached kernel's index (``*.nbi``) and data (``*.nbc``) with ``pickle`` and lets
any error through, so one truncated file (a full disk, a compile killed midway) makes every
later call of that kernel fail, in every run, until the file is deleted by hand.
:func:`check_cache` reads each entry as numba will and removes a damaged one, so numba
compiles that kernel again and rewrites it; one warning line names what was replaced.
"""

from __future__ import annotations

import glob
import os
import sys

__all__ = ["check_cache", "njit_cached"]


def _entry_files(cache_file) -> list[str]:
    """The index and every data file of one function's cache entry."""
    base = cache_file._index_path[: -len(".nbi")]
    return [cache_file._index_path, *sorted(glob.glob(glob.escape(base) + ".*.nbc"))]


def _damage(cache_file) -> str | None:
    """Why the entry cannot be loaded (exception name), or None if it loads or does not exist.

    The reading goes through numba's cache-file methods, which numba does not document: where a
    numba release lacks them, nothing is checked (None), so a change in numba can cost the check,
    never a cache entry.
    """
    load_index = getattr(cache_file, "_load_index", None)
    load_data = getattr(cache_file, "_load_data", None)
    if load_index is None or load_data is None:
        return None
    try:
        overloads = load_index()  # {} when absent, from another numba version or stale
        for name in overloads.values():
            try:
                load_data(name)
            except FileNotFoundError:  # numba recompiles a missing data file itself
                continue
    except Exception as exc:  # noqa: BLE001 - whatever unpickling a damaged file raises
        return exc.__class__.__name__
    return None


def check_cache(*py_funcs) -> list[str]:
    """Remove the numba cache entries of ``py_funcs`` that cannot be read, warning once per entry.

    Call it before ``njit(cache=True)`` / ``cfunc(cache=True)`` of the functions (a ``cfunc``
    is compiled, or loaded, when it is decorated).

    Returns
    -------
    list of str
        The files removed.
    """
    try:
        from numba.core.caching import FunctionCache
    except ImportError:  # pragma: no cover - no numba: nothing is cached
        return []
    removed = []
    for func in py_funcs:
        try:
            cache_file = FunctionCache(func)._cache_file
        except Exception:  # noqa: BLE001 - numba finds no usable cache folder: it caches nothing either
            continue
        why = _damage(cache_file)
        if why is None:
            continue
        files = _entry_files(cache_file)
        for path in files:
            try:
                os.unlink(path)
            except FileNotFoundError:
                continue
            removed.append(path)
        print(
            f"paperrepro: warning: numba cache entry {cache_file._index_path} was damaged ({why}); "
            f"removed {len(files)} file(s), {func.__name__} is compiled again",
            file=sys.stderr,
        )
    return removed


def njit_cached(*py_funcs) -> tuple | None:
    """``numba.njit(cache=True)`` of each of ``py_funcs``, in order, after :func:`check_cache`.

    Returns
    -------
    tuple or None
        The compiled functions; None without numba (the callers keep the interpreted code). A
        kernel that calls another resolves that global at its first call, so callers rebind
        every name before calling any.
    """
    try:
        from numba import njit
    except ImportError:  # pragma: no cover - same code, interpreted
        return None
    check_cache(*py_funcs)  # a damaged cache file would fail every call
    return tuple(njit(cache=True)(f) for f in py_funcs)
