"""Tests of paperrepro.bench.speed's workflow helpers (the timings themselves are benchmarks)."""

from paperrepro.bench.speed import _copy_workflow


def test_copy_workflow_copies_what_a_clone_has_and_skips_what_is_missing(tmp_path):
    src = tmp_path / "src"
    (src / "workflow" / "rules").mkdir(parents=True)
    (src / "config").mkdir()
    (src / "Snakefile").write_text("include: x\n")
    (src / "workflow" / "rules" / "r.smk").write_text("rule r\n")
    (src / "config" / "config.yaml").write_text("mu: 1\n")
    (src / "requirements.lock").write_text("numpy==2.0 --hash=sha256:00\n")
    (src / "results").mkdir()
    _copy_workflow(src, tmp_path / "work")
    copied = sorted(p.relative_to(tmp_path / "work").as_posix() for p in (tmp_path / "work").rglob("*"))
    assert copied == [
        "Snakefile",
        "config",
        "config/config.yaml",
        "requirements.lock",
        "workflow",
        "workflow/rules",
        "workflow/rules/r.smk",
    ]
