"""Tests of membrane.dumps: local dumps and data files (atom dumps: test_mda.py)."""

import numpy as np
import pytest

from membrane import dumps
from membrane.thermo import LogFormatError
from synthetic import DATA_FILE, local_dump_text


def test_local_dump_parses(tmp_path):
    path = tmp_path / "dump.local"
    path.write_text(local_dump_text([(5, [1.0, 2.0]), (10, []), (15, [3.0])]))
    frames = dumps.read_local_dump(str(path))
    assert [f.step for f in frames] == [5, 10, 15]
    assert [len(f) for f in frames] == [2, 0, 1]
    np.testing.assert_array_equal(frames[0]["c_pl"], [1.0, 2.0])


def test_missing_dump(tmp_path):
    with pytest.raises(FileNotFoundError, match="LAMMPS dump not found"):
        dumps.read_local_dump(str(tmp_path / "none"))


def test_read_data_bpm_sphere(tmp_path):
    path = tmp_path / "data.sheet"
    path.write_text(DATA_FILE)
    d = dumps.read_data(str(path))
    np.testing.assert_array_equal(d.atoms["id"], [1, 2, 3, 4])
    np.testing.assert_array_equal(d.atoms["x"], [0, 1, 2, 0.5])
    np.testing.assert_array_equal(d.bonds[:, 1:], [[1, 2], [2, 3], [2, 4]])
    np.testing.assert_array_equal(d.box[2], [-5, 5])


def test_read_data_truncated_count(tmp_path):
    path = tmp_path / "data.sheet"
    path.write_text(DATA_FILE.replace("3 bonds", "4 bonds"))
    with pytest.raises(LogFormatError, match="header says 4 bonds, file has 3"):
        dumps.read_data(str(path))
