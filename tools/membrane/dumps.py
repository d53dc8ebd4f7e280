"""Read LAMMPS local dumps and data files (atom dumps: :mod:`membrane.mda`).

- Local dumps (``dump local`` of e.g. ``compute pair/local eng``): ``ITEM: NUMBER OF ENTRIES``
  / ``ITEM: ENTRIES c_pl ...``: :func:`read_local_dump`, one :class:`Frame` per snapshot
  (MDAnalysis reads no local dump).
- Data files written by ``write_data`` for ``atom_style bpm/sphere``: ``Atoms`` lines are
  ``id molecule type diameter density x y z [ix iy iz]``, then ``Velocities``
  (``id vx vy vz wx wy wz``) and ``Bonds`` (``id type atom1 atom2``): :func:`read_data`;
  :func:`mda_copy` writes a copy with only the sections MDAnalysis 2.4's DATA parser knows
  (for :func:`membrane.mda.universe`, which reads atom dumps with the MEMBRANEDUMP reader).
  Lengths in the deck's units (``units lj``: d).

Command line::

    python3 -m membrane.dumps dump.contacts         # list snapshots and columns of a local dump
    python3 -m membrane.dumps data.sheet --data     # atoms, bonds, box of a data file
"""

from __future__ import annotations

import argparse
import bz2
import gzip
import os
import sys
import tempfile
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from .thermo import LogFormatError

BPM_SPHERE_STYLE = "id resid type diameter density x y z"
_DATA_SECTIONS = {
    "Atoms", "Velocities", "Masses", "Ellipsoids", "Lines", "Triangles", "Bodies", "Bonds",
    "Angles", "Dihedrals", "Impropers", "Pair Coeffs", "PairIJ Coeffs", "Bond Coeffs",
    "Angle Coeffs", "Dihedral Coeffs", "Improper Coeffs", "BondBond Coeffs",
    "BondAngle Coeffs", "MiddleBondTorsion Coeffs", "EndBondTorsion Coeffs",
    "AngleTorsion Coeffs", "AngleAngleTorsion Coeffs", "BondBond13 Coeffs",
    "AngleAngle Coeffs"}


@dataclass
class Frame:
    """One dump snapshot: ``step``, ``box`` (3x2 lo/hi), ``columns`` name -> array."""

    step: int
    box: np.ndarray
    columns: Dict[str, np.ndarray] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.columns:
            raise KeyError(f"dump snapshot at step {self.step} has no column {name!r} "
                           f"(columns: {' '.join(self.columns)})")
        return self.columns[name]

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0


def open_dump(path: str):
    """Binary file object of a dump: gzip or bz2 by the name's ending, else plain."""
    path = str(path)
    if path.endswith(".gz"):
        return gzip.open(path, "rb")
    if path.endswith(".bz2"):
        return bz2.open(path, "rb")
    return open(path, "rb")


def dump_kind(path: str) -> Optional[str]:
    """What a file is, from its first ITEM lines: "atoms" (``dump custom``: ``ITEM: NUMBER
    OF ATOMS``), "local" (``dump local``: ``ITEM: NUMBER OF ENTRIES``), or None (no dump,
    e.g. a log). A pattern with ``*`` or a list (one file per snapshot) is "atoms"."""
    if isinstance(path, (list, tuple)) or "*" in os.fspath(path):
        return "atoms"
    if not os.path.isfile(path):
        raise FileNotFoundError(f"LAMMPS dump not found: {path}")
    with open_dump(path) as handle:
        for _ in range(4):
            line = handle.readline().strip()
            if line == b"ITEM: NUMBER OF ATOMS":
                return "atoms"
            if line == b"ITEM: NUMBER OF ENTRIES":
                return "local"
    return None


def _read_lines(path: str, what: str) -> List[str]:
    """The lines of a text file; a FileNotFoundError naming ``what`` if there is none."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{what} not found: {path}")
    with open(path, encoding="utf-8", errors="replace") as handle:
        return handle.read().splitlines()


def _read_dump(path: str, count_item: str, rows_item: str) -> List[Frame]:
    lines = _read_lines(path, "LAMMPS dump")
    frames: List[Frame] = []
    i = 0
    n = len(lines)

    def need(k: int, what: str) -> str:
        if k >= n:
            raise LogFormatError(f"{path}:{n}: dump ends early (expected {what})")
        return lines[k]

    while i < n:
        if not lines[i].strip():
            i += 1
            continue
        if not lines[i].startswith("ITEM: TIMESTEP"):
            raise LogFormatError(f"{path}:{i + 1}: expected 'ITEM: TIMESTEP', found "
                                 f"{lines[i].strip()!r}")
        text = need(i + 1, "the timestep")
        try:
            step = int(text.split()[0])
        except (ValueError, IndexError):
            raise LogFormatError(f"{path}:{i + 2}: timestep is not an integer") from None
        i += 2
        count = None
        box = np.zeros((3, 2))
        while True:
            line = need(i, f"'ITEM: {rows_item}'")
            if line.startswith(f"ITEM: {count_item}"):
                text = need(i + 1, "a count")
                try:
                    count = int(text.split()[0])
                except (ValueError, IndexError):
                    raise LogFormatError(f"{path}:{i + 2}: count is not an integer") from None
                i += 2
            elif line.startswith("ITEM: BOX BOUNDS"):
                for k in range(3):
                    words = need(i + 1 + k, "box bounds").split()
                    try:
                        box[k] = [float(words[0]), float(words[1])]
                    except (ValueError, IndexError):
                        raise LogFormatError(f"{path}:{i + 2 + k}: bad box bounds") from None
                i += 4
            elif line.startswith(f"ITEM: {rows_item}"):
                names = line.split()[2:]
                i += 1
                break
            elif line.startswith("ITEM:"):
                raise LogFormatError(f"{path}:{i + 1}: unexpected {line.strip()!r}")
            else:
                raise LogFormatError(f"{path}:{i + 1}: expected an ITEM line, found "
                                     f"{line.strip()!r}")
        if count is None:
            raise LogFormatError(f"{path}:{i}: snapshot at step {step} has no "
                                 f"'ITEM: {count_item}'")
        if i + count > n:
            raise LogFormatError(f"{path}:{n}: dump ends inside the snapshot at step {step} "
                                 f"({n - i} of {count} rows)")
        block = lines[i:i + count]
        try:
            data = np.array([[float(w) for w in row.split()] for row in block], dtype=float)
        except ValueError:
            for k, row in enumerate(block):
                try:
                    [float(w) for w in row.split()]
                except ValueError:
                    raise LogFormatError(f"{path}:{i + k + 1}: non-number in dump row "
                                         f"{row.strip()!r}") from None
            raise
        if count == 0:
            data = np.zeros((0, len(names)))
        if data.ndim != 2 or data.shape[1] != len(names):
            widths = {len(r.split()) for r in block}
            raise LogFormatError(f"{path}:{i + 1}: rows of the snapshot at step {step} have "
                                 f"{sorted(widths)} fields, the header {len(names)}")
        columns = {name: data[:, k] for k, name in enumerate(names)}
        frames.append(Frame(step=step, box=box, columns=columns))
        i += count
    return frames


def read_local_dump(path: str) -> List[Frame]:
    """Snapshots of a ``dump local`` text file (``ITEM: ENTRIES`` columns, in file order)."""
    return _read_dump(path, "NUMBER OF ENTRIES", "ENTRIES")


@dataclass
class DataFile:
    """The parts of a LAMMPS data file the analysis uses."""

    atoms: Dict[str, np.ndarray]
    bonds: np.ndarray  # (nbonds, 3): type, atom1 id, atom2 id
    box: np.ndarray
    header: Dict[str, str]


def _data_sections(path: str):
    lines = _read_lines(path, "LAMMPS data file")
    header: List[tuple] = []
    sections: Dict[str, List[tuple]] = {}
    current = None
    for lineno, raw in enumerate(lines[1:], start=2):  # line 1 is the title
        text = raw.partition("#")[0].strip()
        if not text:
            continue
        if text in _DATA_SECTIONS:
            current = text
            sections[current] = []
            continue
        if current is None:
            header.append((lineno, raw))
        else:
            sections[current].append((lineno, text))
    return lines, header, sections


def read_data(path: str, atom_style: str = "id molecule type diameter density x y z") -> DataFile:
    """Parse a data file's header (counts, box), ``Atoms`` (named by ``atom_style``) and
    ``Bonds``; counts that disagree with the header are an error naming the file."""
    lines, header, sections = _data_sections(path)
    head: Dict[str, str] = {}
    box = np.zeros((3, 2))
    for _, raw in header:
        text = raw.partition("#")[0].split()
        for k, axis in enumerate("xyz"):
            if text[-2:] == [f"{axis}lo", f"{axis}hi"]:
                box[k] = [float(text[0]), float(text[1])]
        if len(text) >= 2 and text[0].lstrip("-").isdigit():
            head[" ".join(text[1:])] = text[0]
    if "Atoms" not in sections:
        raise LogFormatError(f"{path}: data file has no Atoms section")
    names = atom_style.split()
    rows = []
    for lineno, text in sections["Atoms"]:
        words = text.split()
        if len(words) < len(names):
            raise LogFormatError(f"{path}:{lineno}: Atoms line has {len(words)} fields, "
                                 f"atom_style '{atom_style}' needs {len(names)}")
        try:
            rows.append([float(w) for w in words[:len(names)]])
        except ValueError:
            raise LogFormatError(f"{path}:{lineno}: non-number in Atoms line") from None
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    atoms = {n: data[:, k] for k, n in enumerate(names)}
    order = np.argsort(atoms["id"])
    atoms = {k: v[order] for k, v in atoms.items()}
    for key in ("id", "type", "molecule"):
        if key in atoms:
            atoms[key] = atoms[key].astype(int)
    bonds = np.zeros((0, 3), dtype=int)
    if "Bonds" in sections:
        try:
            bonds = np.array([[int(w) for w in t.split()[1:4]] for _, t in sections["Bonds"]],
                             dtype=int).reshape(-1, 3)
        except ValueError:
            raise LogFormatError(f"{path}: non-integer in the Bonds section") from None
    for key, count in (("atoms", len(atoms["id"])), ("bonds", len(bonds))):
        if key in head and int(head[key]) != count:
            raise LogFormatError(f"{path}: header says {head[key]} {key}, file has {count} "
                                 f"(truncated?)")
    return DataFile(atoms=atoms, bonds=bonds, box=box, header=head)


def mda_copy(path: str) -> str:
    """Copy of a data file with only the header and the sections MDAnalysis 2.4 parses."""
    lines, header, sections = _data_sections(path)
    out = [lines[0] if lines else "LAMMPS data file", ""]
    out += [raw.partition("#")[0] for _, raw in header]
    for name in ("Masses", "Atoms", "Bonds", "Angles", "Dihedrals", "Impropers"):
        if name in sections:
            out += ["", name, ""] + [t for _, t in sections[name]]
    handle = tempfile.NamedTemporaryFile("w", suffix=".data", delete=False)
    with handle:
        handle.write("\n".join(out) + "\n")
    return handle.name


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file")
    parser.add_argument("--data", action="store_true", help="a data file")
    args = parser.parse_args(argv)
    try:
        if args.data:
            d = read_data(args.file)
            print(f"{len(d.atoms['id'])} atoms, {len(d.bonds)} bonds, box {d.box.tolist()}")
            return 0
        frames = read_local_dump(args.file)
    except (OSError, ValueError, KeyError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    for f in frames:
        print(f"step {f.step}: {len(f)} rows: {' '.join(f.columns)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
