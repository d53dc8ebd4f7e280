"""Tests of membrane.dumps: atom and local dumps, data files, MDAnalysis Universe."""

import numpy as np
import pytest

from membrane import dumps
from membrane.thermo import LogFormatError
from synthetic import DATA_FILE, atom_dump_text, local_dump_text

ATOMS = atom_dump_text([(100, [[2, 1, 1.0, 0.1, 0, 0.5, 2.0, 0.0],
                               [1, 1, 0.0, 0.0, 0, 1.0, 1.0, 0.0],
                               [3, 1, 2.0, 0.0, 0.3, 0.9, 0.5, 1.0]]),
                        (200, [[1, 1, 0, 0, 0, 1, 0, 0], [2, 1, 1, 0, 0, 1, 0, 0],
                               [3, 1, 2, 0, 0, 1, 0, 0]])])


def test_atom_dump_parses_sorted_by_id(tmp_path):
    path = tmp_path / "dump.atoms"
    path.write_text(ATOMS)
    frames = dumps.read_atom_dump(str(path))
    assert [f.step for f in frames] == [100, 200]
    np.testing.assert_array_equal(frames[0]["id"], [1, 2, 3])
    np.testing.assert_array_equal(frames[0]["c_bend"], [1.0, 0.5, 0.9])
    np.testing.assert_array_equal(frames[0].box[0], [-30, 30])
    with pytest.raises(KeyError, match="no column 'c_nope'"):
        frames[0]["c_nope"]


def test_local_dump_parses(tmp_path):
    path = tmp_path / "dump.local"
    path.write_text(local_dump_text([(5, [1.0, 2.0]), (10, []), (15, [3.0])]))
    frames = dumps.read_local_dump(str(path))
    assert [f.step for f in frames] == [5, 10, 15]
    assert [len(f) for f in frames] == [2, 0, 1]
    np.testing.assert_array_equal(frames[0]["c_pl"], [1.0, 2.0])


@pytest.mark.parametrize("cut, message", [(-1, "dump ends inside the snapshot at step 200"),
                                          (15, "dump ends early")])
def test_truncated_dump_is_an_error(tmp_path, cut, message):
    path = tmp_path / "dump.atoms"
    path.write_text("\n".join(ATOMS.splitlines()[:cut]) + "\n")
    with pytest.raises(LogFormatError, match=message):
        dumps.read_atom_dump(str(path))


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


def test_universe_from_data_file_with_bonds(tmp_path):
    path = tmp_path / "data.sheet"
    path.write_text(DATA_FILE)
    u = dumps.universe(str(path))
    assert len(u.atoms) == 4 and len(u.bonds) == 3
    assert sorted(map(tuple, u.atoms.ids[u.bonds.indices])) == [(1, 2), (2, 3), (2, 4)]
    np.testing.assert_allclose(u.atoms.positions[:, 0], [0, 1, 2, 0.5], atol=1e-6)
    np.testing.assert_array_equal(u.atoms.resids, [1, 1, 1, 2])   # molecule ID
    np.testing.assert_allclose(u.atoms.masses, [1, 1, 1, 0.125], rtol=1e-6)


def test_universe_with_dump_frames(tmp_path):
    data = tmp_path / "data.sheet"
    data.write_text(DATA_FILE)
    text = atom_dump_text([(s, [[i, 1, i + s / 100, 0, 0] for i in (4, 3, 2, 1)])
                           for s in (0, 100)], columns=("id", "type", "x", "y", "z"))
    dump = tmp_path / "dump.atoms"
    dump.write_text(text)
    u = dumps.universe(str(data), str(dump))
    assert len(u.trajectory) == 2
    u.trajectory[1]
    # LAMMPSDUMP positions are relative to the box's lower corner (-30)
    np.testing.assert_allclose(u.atoms.positions[:, 0], np.array([1, 2, 3, 4]) + 1 + 30,
                               atol=1e-4)
