"""Developer benchmarks: our engine against per-point baselines (:mod:`.speed`), the sweep's scaling (:mod:`.scaling`).

Tooling for the developers, not a step of the paper's reproduction: the target ``benchmarks``
(rule ``run_benchmarks``) and ``benchmarks/run_benchmarks.py`` run it; the report shows its
tables through :mod:`paperrepro.present.bench_plots` when they exist.
"""
