"""Tests of membrane.thermo: LAMMPS log tables, truncated logs, runs joined."""

import numpy as np
import pytest

from membrane.thermo import (LogFormatError, concat_runs, main, parse_thermo, read_series,
                             read_thermo, run_info)

LOG = """LAMMPS (4 Feb 2025)
units lj
Per MPI rank memory allocation (min/avg/max) = 4.1 | 4.1 | 4.1 Mbytes
   Step          Temp          PotEng
         0   0              -1.5
        10   0.25           -1.25e-1
Loop time of 0.01 on 1 procs for 10 steps with 2 atoms
run 5
   Step          Temp          PotEng         f_box[1]
        10   0.25           -0.125          3
WARNING: something (../thermo.cpp:123)
        15   0.5            -2              2.5
Loop time of 0.02 on 2 procs for 5 steps with 2 atoms
"""


@pytest.mark.parametrize(
    "run, column, expected",
    [
        (0, "Step", [0, 10]),
        (0, "PotEng", [-1.5, -0.125]),
        (1, "f_box[1]", [3, 2.5]),
        (1, "Temp", [0.25, 0.5]),
    ],
)
def test_columns(run, column, expected):
    tables = parse_thermo(LOG)
    assert len(tables) == 2
    np.testing.assert_array_equal(tables[run][column], expected)


def test_no_table():
    assert parse_thermo("LAMMPS (4 Feb 2025)\nTotal wall time: 0:00:00\n") == []


def test_table_ends_at_non_numeric_row():
    tables = parse_thermo("Step A\n1 2\nERROR: lost atoms\n3 4\n")
    assert len(tables) == 1
    np.testing.assert_array_equal(tables[0]["A"], [2])


@pytest.mark.parametrize(
    "text, line, words",
    [
        ("Step A B\n1 2 3\n2 5\nLoop time of 1 on 1 procs for 1 steps with 1 atoms\n", 3,
         "2 fields, header has 3"),                                 # a missing column
        ("Step A B\n1 2 3\n2 x 4\n3 1 1\nLoop time of 1 on 1 procs for 1 steps with 1 atoms\n",
         3, "non-number field 'x'"),                                # a non-number mid-table
        ("Step A B\n1 2 3\n2 5 6\n", 3, "no 'Loop time of' line"),  # ends inside a table
        ("x\nStep A B\n1 2 3\n2 5 6\n3 4", 5, "2 fields"),          # last row cut short
    ],
)
def test_truncated_or_malformed_is_an_error_naming_the_line(tmp_path, text, line, words):
    path = tmp_path / "log.bad"
    path.write_text(text)
    with pytest.raises(LogFormatError) as err:
        read_thermo(str(path))
    assert f"{path}:{line}:" in str(err.value)
    assert words in str(err.value)


def test_allow_incomplete_keeps_the_complete_rows():
    tables = parse_thermo("Step A B\n1 2 3\n2 5 6\n3 4", allow_incomplete=True)
    np.testing.assert_array_equal(tables[0]["Step"], [1, 2])


def test_missing_file_is_a_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="LAMMPS log not found: .*nolog"):
        read_thermo(str(tmp_path / "nolog"))


def test_concat_removes_duplicate_step_at_run_boundary():
    series = concat_runs(parse_thermo(LOG))
    np.testing.assert_array_equal(series["Step"], [0, 10, 15])
    np.testing.assert_array_equal(series["PotEng"], [-1.5, -0.125, -2])
    assert "f_box[1]" not in series  # not in every run


def test_concat_missing_column_names_the_run():
    with pytest.raises(KeyError, match="run 0 has no thermo column 'f_box\\[1\\]'"):
        concat_runs(parse_thermo(LOG), ["Step", "f_box[1]"])


def test_read_series_and_run_info(tmp_path):
    path = tmp_path / "log.lammps"
    path.write_text(LOG)
    assert len(read_series(str(path))["Step"]) == 3
    info = run_info(str(path))
    assert [i["steps"] for i in info] == [10, 5]
    assert [i["procs"] for i in info] == [1, 2]


def test_command_line(tmp_path, capsys):
    log = tmp_path / "log.lammps"
    log.write_text(LOG)
    assert main([str(log), "--run", "1", "--columns", "Step", "f_box[1]"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == ["Step f_box[1]", "10 3", "15 2.5"]


def test_command_line_error(tmp_path, capsys):
    assert main([str(tmp_path / "missing.log")]) == 2
    assert "LAMMPS log not found" in capsys.readouterr().err
