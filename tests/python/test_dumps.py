# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.io.dumps: local dumps and data files (atom dumps: test_mda.py)."""

import numpy as np
import pytest

from membrane.io import dumps
from membrane.io.thermo import LogFormatError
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


# The one reader of dump headers (dumps.read_header): atom dumps (membrane.io.dumpreader), local
# dumps (read_local_dump) and the cuts of membrane.workflow.runs.truncate_dump all go through it.
HEADERS = {
    "atoms": ("ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ss ss ss\n"
              "-1 1\n-2 2\n-3 3\nITEM: ATOMS id x y z\n"),
    "units_time": ("ITEM: UNITS\nlj\nITEM: TIME\n0.5\nITEM: TIMESTEP\n100\n"
                   "ITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n-1 1\n-2 2\n-3 3\n"
                   "ITEM: ATOMS id x y z\n"),
    "triclinic": ("ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\n"
                  "ITEM: BOX BOUNDS xy xz yz pp pp pp\n-1 1.5 0.5\n-2 2 0\n-3 3 0\n"
                  "ITEM: ATOMS id x y z\n"),
    "local": ("ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS ff ff ff\n"
              "-1 1\n-2 2\n-3 3\nITEM: ENTRIES c_pl[1] c_pl[2] c_pl[3] c_pl[4]\n"),
}


@pytest.mark.parametrize("name, kind, boundary, width, columns", [
    ("atoms", "atoms", "ss ss ss", 2, ["id", "x", "y", "z"]),
    ("units_time", "atoms", "pp pp ff", 2, ["id", "x", "y", "z"]),
    ("triclinic", "atoms", "pp pp pp", 3, ["id", "x", "y", "z"]),
    ("local", "local", "ff ff ff", 2, ["c_pl[1]", "c_pl[2]", "c_pl[3]", "c_pl[4]"]),
])
def test_read_header_of_every_kind(tmp_path, name, kind, boundary, width, columns):
    path = tmp_path / "dump"
    path.write_text(("\n" + HEADERS[name] + "1 0 0 0\n2 1 1 1\n") * 2)
    with open(path, "rb") as handle:
        for _ in range(2):
            head = dumps.read_header(handle, "dump")
            assert (head.step, head.kind, head.count, head.boundary, head.columns) == \
                (100, kind, 2, boundary, columns)
            assert head.box.shape == (3, width) and head.box[2, 1] == 3
            assert (head.units, head.time) == (("lj", 0.5) if name == "units_time" else
                                               (None, None))
            np.testing.assert_array_equal(dumps.read_rows(handle, head, "dump"),
                                          [[1, 0, 0, 0], [2, 1, 1, 1]])
        assert dumps.read_header(handle, "dump") is None
    assert dumps.dump_kind(str(path)) == kind


@pytest.mark.parametrize("text, error, message", [
    (HEADERS["atoms"][:40], dumps.DumpCutShort, "dump ends early"),
    (HEADERS["atoms"] + "1 0 0 0\n", dumps.DumpCutShort,
     "dump ends inside the frame at step 100 \\(1 of 2 rows\\)"),
    (HEADERS["atoms"] + "1 0 0 0\n2 1 1\n", LogFormatError, "have \\[3, 4\\] fields"),
    (HEADERS["atoms"] + "1 0 0 0\n2 1 1 x\n", LogFormatError, "non-number"),
    (HEADERS["atoms"].replace("ITEM: NUMBER OF ATOMS\n2\n", ""), LogFormatError,
     "lacks NUMBER OF ATOMS"),
    (HEADERS["atoms"].replace("ATOMS id", "ENTRIES id"), LogFormatError,
     "count of atoms rows but ENTRIES"),
    (HEADERS["atoms"].replace("ITEM: BOX", "ITEM: BOXES"), LogFormatError, "unexpected"),
    ("LAMMPS (4 Feb 2025)\n", LogFormatError, "expected 'ITEM: TIMESTEP'"),
], ids=["cut_in_header", "cut_in_rows", "short_row", "non_number", "no_count", "mixed",
        "unknown_item", "a_log"])
def test_bad_headers_and_rows(tmp_path, text, error, message):
    path = tmp_path / "dump"
    path.write_text(text)
    with open(path, "rb") as handle, pytest.raises(error, match=message):
        head = dumps.read_header(handle, "dump")
        dumps.read_rows(handle, head, "dump")


def test_local_reader_refuses_an_atom_dump_and_kind_of_a_log(tmp_path):
    path = tmp_path / "dump.atoms"
    path.write_text(HEADERS["atoms"] + "1 0 0 0\n2 1 1 1\n")
    with pytest.raises(LogFormatError, match="an atom dump, not a dump local"):
        dumps.read_local_dump(str(path))
    log = tmp_path / "log.lammps"
    log.write_text("LAMMPS (4 Feb 2025)\n")
    assert dumps.dump_kind(str(log)) is None
