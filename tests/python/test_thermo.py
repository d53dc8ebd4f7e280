"""Tests of membrane.thermo: LAMMPS log tables."""

import numpy as np
import pytest

from membrane.thermo import main, parse_thermo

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
        15   0.5            -2              2.5
WARNING: something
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


def test_command_line(tmp_path, capsys):
    log = tmp_path / "log.lammps"
    log.write_text(LOG)
    assert main([str(log), "--run", "1", "--columns", "Step", "f_box[1]"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == ["Step f_box[1]", "10 3", "15 2.5"]
