"""Atomic, deterministic writing and checked reading: a damaged intermediate stops with one line."""

import errno
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from paperrepro.io import (
    DamagedFile,
    OutputError,
    logged,
    read_csv,
    read_meta,
    read_simulation,
    rebuild_command,
    remove_temporaries,
    set_provenance,
    verify,
    write_csv,
    write_meta,
)


def _simulation(n=301, dt=0.01):
    t = np.round(np.arange(n) * dt, 10)
    return pd.DataFrame({"t": t, "x": np.sin(t), "y": np.cos(t), "theta": t / 3, "phi": t**2})


# one table of each kind of intermediate, with the columns its reader needs
KINDS = {
    "simulate/y_gait.csv": (_simulation(), ("t", "x", "y", "theta", "phi")),
    "sweep/y_gait_chunk0.csv": (
        pd.DataFrame(
            {"point": range(40), "dL": np.linspace(-2, 2, 40), "ratio": 1.0, "x": 0.1, "y": 0.2, "theta": 0.0}
        ),
        ("point", "dL", "ratio", "x", "y", "theta"),
    ),
    "analyse/claims.csv": (
        pd.DataFrame({"claim_id": [f"c{i}" for i in range(30)], "status": "reproduced", "reproduced_value": 0.5}),
        ("claim_id", "status", "reproduced_value"),
    ),
    "analyse/symmetry.csv": (
        pd.DataFrame(
            {"choice": [f"({i})" for i in range(20)], "valid": [i == 3 for i in range(20)], "residual": 1e-12}
        ),
        ("choice", "valid", "residual"),
    ),
}


def _truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


@pytest.mark.parametrize("name", sorted(KINDS))
def test_truncated_intermediate_is_caught(tmp_path, name):
    df, columns = KINDS[name]
    path = tmp_path / "results" / "k1" / name
    write_csv(df, path)
    pd.testing.assert_frame_equal(read_csv(path, columns=columns, rows=len(df)), df, check_dtype=False)
    _truncate(path)
    with pytest.raises(
        DamagedFile, match=rf"{path}: damaged .*; rebuild it with: snakemake --cores 2 --forcerun {path}"
    ) as info:
        read_csv(path, columns=columns, rows=len(df))
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("name", sorted(KINDS))
def test_file_without_its_record_is_refused(tmp_path, name):
    df, columns = KINDS[name]
    path = tmp_path / name.replace("/", "_")
    df.to_csv(path, index=False)  # written by something else: no sidecar, so nothing says it is whole
    with pytest.raises(DamagedFile, match=r"has no record of how it was written .*; rebuild it with") as info:
        read_csv(path, columns=columns)
    assert "\n" not in str(info.value)


def test_garbled_record_is_refused(tmp_path):
    path = tmp_path / "results" / "k1" / "simulate" / "y_gait.csv"
    write_csv(_simulation(), path)
    meta = path.with_name(".y_gait.csv.meta.json")
    for garbled in ("{not json", "[]", '{"rows": 3}', "\xff\xfe"):
        meta.write_text(garbled, encoding="latin-1")
        with pytest.raises(DamagedFile, match=r"y_gait.csv: its record .y_gait.csv.meta.json is not readable"):
            read_csv(path)


def test_edited_file_is_refused_even_with_the_same_row_count(tmp_path):
    path = tmp_path / "sim.csv"
    write_csv(_simulation(), path)
    text = path.read_text(encoding="utf-8")
    path.write_text(text.replace("0.01,", "0.02,", 1), encoding="utf-8")
    with pytest.raises(DamagedFile, match="damaged .its bytes differ from those written, 301 rows"):
        read_csv(path)


def test_folder_and_path_outside_are_refused(tmp_path):
    run = tmp_path / "results" / "k1"
    write_csv(_simulation(), run / "analyse" / "claims.csv")
    (run / "simulate" / "y_gait.csv").mkdir(parents=True)
    with pytest.raises(DamagedFile, match="y_gait.csv: a folder, not a file"):
        read_csv(run / "simulate" / "y_gait.csv")
    with pytest.raises(DamagedFile, match="outside .*simulate; name a file of that folder"):
        read_csv(run / "simulate" / ".." / "analyse" / "claims.csv", within=run / "simulate")
    assert len(verify(run / "analyse" / "claims.csv", within=run)["sha256"]) == 64


def test_record_names_the_code_and_commit(tmp_path):
    path = tmp_path / "x.csv"
    set_provenance({"digest": "0123456789abcdef", "roots": ["workflow/scripts/x.py"]}, "c0ffee")
    try:
        write_csv(_simulation(), path)
    finally:
        set_provenance()
    meta = read_meta(path)
    assert (meta["code"], meta["roots"], meta["commit"], meta["rows"]) == (
        "0123456789abcdef",
        ["workflow/scripts/x.py"],
        "c0ffee",
        301,
    )


def test_simulation_rows_columns_and_finite_values(tmp_path):
    path = tmp_path / "sim.csv"
    write_csv(_simulation(), path)
    assert len(read_simulation(path, duration=3.0, dt=0.01)) == 301
    with pytest.raises(DamagedFile, match="301 rows, expected 401"):
        read_simulation(path, duration=4.0, dt=0.01)
    bad = _simulation()
    bad.loc[10, "y"] = np.nan
    write_csv(bad, path)
    with pytest.raises(DamagedFile, match="column y has 1 non-finite"):
        read_simulation(path)
    write_csv(_simulation().drop(columns="theta"), path)
    with pytest.raises(DamagedFile, match="missing columns theta"):
        read_simulation(path)


def test_missing_and_unreadable_files(tmp_path):
    with pytest.raises(DamagedFile, match="missing; rebuild it with"):
        read_csv(tmp_path / "nope.csv")
    path = tmp_path / "empty.csv"
    path.write_text("")
    write_meta(path)  # recorded as written, and still not a table
    with pytest.raises(DamagedFile, match="not a readable CSV"):
        read_csv(path)


def test_rebuild_command_uses_the_runs_recorded_config(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "results" / "soft" / "analyse").mkdir(parents=True)
    (tmp_path / "results" / "soft" / "analyse" / "run_config.yaml").write_text("run: soft\nmu: 0.3\n")
    assert rebuild_command("results/soft/simulate/y_gait.csv") == (
        "snakemake --cores 2 --forcerun results/soft/simulate/y_gait.csv "
        "--configfile results/soft/analyse/run_config.yaml"
    )
    assert rebuild_command("results/other/simulate/y_gait.csv").endswith("--config run=other")
    assert rebuild_command("results/paper/simulate/y_gait.csv") == (
        "snakemake --cores 2 --forcerun results/paper/simulate/y_gait.csv"
    )


def test_writes_are_byte_identical(tmp_path):
    a, b = tmp_path / "a" / "x.csv", tmp_path / "b" / "x.csv"
    write_csv(_simulation(), a)
    write_csv(_simulation(), b)
    assert a.read_bytes() == b.read_bytes()
    assert (a.parent / ".x.csv.meta.json").read_bytes() == (b.parent / ".x.csv.meta.json").read_bytes()
    assert sorted(p.name for p in a.parent.iterdir()) == [".x.csv.meta.json", "x.csv"]  # no temporary left


def test_logged_prints_a_damaged_file_as_one_line(tmp_path, capfd):
    log = tmp_path / "rule.log"
    with pytest.raises(SystemExit), logged(log):
        read_csv(tmp_path / "nope.csv")
    text = log.read_text()
    assert text.startswith("paperrepro: ") and text.count("\n") == 1 and "Traceback" not in text
    assert "Traceback" not in capfd.readouterr().err


def test_files_are_written_with_the_umask_permissions(tmp_path):
    """mkstemp creates 0600; outputs are shared files (0644 under the usual umask 022)."""
    import os

    old = os.umask(0o022)
    try:
        write_csv(pd.DataFrame({"t": [0.0]}), tmp_path / "a.csv")
    finally:
        os.umask(old)
    assert (tmp_path / "a.csv").stat().st_mode & 0o777 == 0o644


def _frames():
    from hypothesis import strategies as st
    from hypothesis.extra.pandas import column, data_frames

    floats = st.floats(allow_nan=True, allow_infinity=True, width=64)
    return data_frames(
        [
            column("t", elements=floats, dtype=float),
            column("x", elements=st.floats(-1e300, 1e300) | st.sampled_from([0.0, -0.0, 1e-320]), dtype=float),
            column("n", elements=st.integers(-(2**62), 2**62), dtype=int),
            column("ok", elements=st.booleans(), dtype=bool),
        ]
    )


def test_fast_csv_writer_writes_what_pandas_writes():
    """The list-based writer of numeric tables is pandas' ``to_csv`` byte for byte (NaN, inf, -0, ints, bools)."""
    from hypothesis import given, settings

    from paperrepro.io import FLOAT_FORMAT
    from paperrepro.io.csv_tables import _numeric_csv

    @settings(max_examples=200, deadline=None)
    @given(_frames())
    def check(df):
        assert _numeric_csv(df) == df.to_csv(index=False, float_format=FLOAT_FORMAT, lineterminator="\n")

    check()


def test_fast_csv_writer_on_narrow_tables():
    """One or two columns, NaN-heavy: a lone empty field is where csv writers differ (pandas writes "")."""
    from hypothesis import given, settings
    from hypothesis import strategies as st
    from hypothesis.extra.pandas import column, data_frames

    from paperrepro.io import FLOAT_FORMAT
    from paperrepro.io.csv_tables import _numeric_csv

    nan_or = st.sampled_from([float("nan"), 1.0, -0.0])
    frames = st.integers(1, 2).flatmap(
        lambda k: data_frames([column(f"c{i}", elements=nan_or, dtype=float) for i in range(k)])
    )

    @settings(max_examples=60, deadline=None)
    @given(frames)
    def check(df):
        text = _numeric_csv(df)
        assert text is None or text == df.to_csv(index=False, float_format=FLOAT_FORMAT, lineterminator="\n")

    check()
    assert _numeric_csv(pd.DataFrame({"a": [np.nan, 1.0]})) is None  # one column: left to pandas


@pytest.mark.parametrize(
    "df",
    [
        pd.DataFrame({"label": ["a,b", 'say "x"'], "v": [1.0, 2.0]}),  # strings: quoting is pandas' job
        pd.DataFrame({"a,b": [1.0]}),  # a name that needs quoting
        pd.DataFrame({"v": pd.array([1, None], dtype="Int64")}),  # nullable
        pd.DataFrame({"v": np.array([0.1], dtype=np.float32), "w": [1.0]}),  # float32 prints differently
        pd.DataFrame([[1.0, 2.0]], columns=["a", "a"]),  # duplicated names
        pd.DataFrame([[1.0, 2.0]], columns=["", "b"]),  # an empty name pandas writes as ""
        pd.DataFrame([[1.0, 2.0]], columns=[float("nan"), "b"]),  # a NaN label
    ],
)
def test_other_tables_go_through_pandas(tmp_path, df):
    from paperrepro.io import FLOAT_FORMAT, write_csv
    from paperrepro.io.csv_tables import _numeric_csv

    assert _numeric_csv(df) is None
    write_csv(df, tmp_path / "t.csv")
    assert (tmp_path / "t.csv").read_text() == df.to_csv(index=False, float_format=FLOAT_FORMAT, lineterminator="\n")


def test_save_figure_draws_a_laid_out_figure_once(tmp_path):
    """tight_layout leaves a placeholder layout engine, which made savefig draw twice (a dry run first)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from paperrepro.io import save_figure

    fig, ax = plt.subplots()
    ax.plot([0, 1], [1, 0])
    fig.tight_layout()
    draws = []
    fig.canvas.mpl_connect("draw_event", lambda event: draws.append(event))
    save_figure(fig, tmp_path / "f.png")
    assert len(draws) == 1
    assert (tmp_path / "f.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _fail_on(monkeypatch, errno_value, nth: int):
    """``os.replace`` of paperrepro.io raises ``errno_value`` on its ``nth`` call (0: the first)."""
    import os as _os

    calls = []
    real = _os.replace

    def replace(src, dst):
        calls.append(dst)
        if len(calls) - 1 == nth:
            raise OSError(errno_value, _os.strerror(errno_value), str(dst))
        return real(src, dst)

    monkeypatch.setattr("paperrepro.io.atomic.os.replace", replace)


@pytest.mark.parametrize("nth", [0, 1])
@pytest.mark.parametrize("code, name", [(errno.ENOSPC, "ENOSPC"), (errno.EACCES, "EACCES")])
def test_a_failed_write_keeps_neither_file_and_says_so_in_one_line(tmp_path, monkeypatch, nth, code, name):
    path = tmp_path / "out.csv"
    write_csv(pd.DataFrame({"a": [1.0, 2.0], "b": [3, 4]}), path)  # an earlier output, replaced below
    _fail_on(monkeypatch, code, nth)  # 0: the CSV's rename fails, 1: the sidecar's (after the CSV's)
    with pytest.raises(OutputError) as info:
        write_csv(pd.DataFrame({"a": [5.0], "b": [6]}), path)
    message = str(info.value)
    assert "\n" not in message and f"({name})" in message and message.startswith("[Errno") is False
    assert "cannot write" in message and "out.csv" in message
    assert getattr(info.value, "one_line", False)
    left = sorted(p.name for p in tmp_path.iterdir())
    if nth == 0:  # nothing was replaced: the earlier pair is kept, and still reads back
        assert left == [".out.csv.meta.json", "out.csv"]
        assert read_csv(path)["a"].tolist() == [1.0, 2.0]
    else:  # the CSV was replaced but not its sidecar: neither is kept, so a rerun rebuilds both
        assert left == []


def test_a_write_that_fills_the_disk_leaves_no_temporary_file(tmp_path, monkeypatch):
    def full(self, *args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr("pandas.DataFrame.to_csv", full)
    with pytest.raises(OutputError, match=r"^cannot write .*t\.csv: No space left on device \(ENOSPC\); nothing"):
        write_csv(pd.DataFrame({"a": ["x"]}), tmp_path / "t.csv")
    assert list(tmp_path.iterdir()) == []


def test_a_full_disk_inside_a_job_is_one_line_on_stderr_and_in_the_log(tmp_path, capfd):
    """A write outside atomic_paths (a library's own file) meeting ENOSPC: one line, no traceback, exit 1."""
    log = tmp_path / "rule.log"
    with pytest.raises(SystemExit, match="1"), logged(log):
        raise OSError(errno.ENOSPC, "No space left on device", str(tmp_path / "cache.nbi"))
    err = capfd.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert re.match(r"paperrepro: cannot write .*cache\.nbi: No space left on device \(ENOSPC\)", err)
    assert log.read_text() == err


def test_a_written_csv_with_a_write_through_sidecar_needs_both(tmp_path, monkeypatch):
    """The sidecar's own write failing (ENOSPC after the CSV was written): neither file, one OutputError."""
    real = Path.write_text

    def write_text(self, *args, **kwargs):
        if ".meta.json" in self.name:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(self, *args, **kwargs)

    monkeypatch.setattr(Path, "write_text", write_text)
    with pytest.raises(
        OutputError, match=r"cannot write .*s\.csv: No space left on device \(ENOSPC\)"
    ):  # the output, not its sidecar
        write_csv(pd.DataFrame({"a": [1.0]}), tmp_path / "s.csv")
    assert list(tmp_path.iterdir()) == []


def test_ctrl_c_inside_a_job_is_one_line_and_exit_130(tmp_path, capfd):
    log = tmp_path / "build_report.log"
    with pytest.raises(SystemExit, match="130"), logged(log):
        raise KeyboardInterrupt
    err = capfd.readouterr().err
    assert err == "paperrepro: interrupted in build_report; its outputs are not kept; run the same command again\n"
    assert log.read_text() == err


def test_a_defect_prints_its_traceback_once(tmp_path, capfd):
    """A bug is not a user's fault: the traceback stays, once on stderr and once in the log, and the job exits 1."""
    log = tmp_path / "rule.log"
    with pytest.raises(SystemExit, match="1"), logged(log):
        raise ZeroDivisionError("a defect")
    err = capfd.readouterr().err
    assert err.count("Traceback") == 1 and err.rstrip().endswith("ZeroDivisionError: a defect")
    assert log.read_text().count("Traceback") == 1


def test_a_killed_writers_temporaries_are_removed_and_nothing_else(tmp_path):
    """SIGKILL inside atomic_paths leaves ``.<name>.<random>.tmp``; the next run (holding the lock) removes it."""
    write_csv(pd.DataFrame({"a": [1.0]}), tmp_path / "sim" / "x.csv")
    left = tmp_path / "sim" / ".y.csv.abc123.tmp"
    left.write_text("t,x\n0,")
    assert remove_temporaries(tmp_path, tmp_path / "absent") == [left]
    assert sorted(p.name for p in (tmp_path / "sim").iterdir()) == [".x.csv.meta.json", "x.csv"]
