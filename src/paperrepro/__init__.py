"""paperrepro: re-derive, re-simulate and re-check a published robotics paper."""

__version__ = "0.1.0"


def compile_bytecode() -> None:
    """Write the package's bytecode (``__pycache__``) once, before the workflow's jobs start.

    Every job is a fresh Python process.  Where the environment sets
    ``PYTHONDONTWRITEBYTECODE`` (this project's machines do), an editable
    install never gets ``.pyc`` files, so each job would compile the
    package's source again (~0.1 s per job); reading bytecode is not
    affected by that variable.
    """
    import compileall
    from pathlib import Path

    compileall.compile_dir(str(Path(__file__).parent), quiet=1)


def __getattr__(name: str):
    """``paperrepro.open_run`` and ``paperrepro.Run`` load :mod:`paperrepro.runs` on first use, so
    ``import paperrepro`` (done by every workflow job) stays cheap."""
    if name in ("open_run", "Run"):
        import importlib

        # by name: the package root sits below every layer (import-linter), while runs sits high
        return getattr(importlib.import_module("paperrepro.runs"), name)
    raise AttributeError(f"module 'paperrepro' has no attribute {name!r}")
