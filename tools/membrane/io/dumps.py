# SPDX-License-Identifier: GPL-2.0-only
"""Read LAMMPS dump headers, local dumps and data files (atom dumps: :mod:`membrane.mda`).

- Dump headers, atom and local alike: :func:`read_header` (the package's one reader of them,
  used by :mod:`membrane.io.dumpreader` and :mod:`membrane.workflow.runs`), then
  :func:`read_rows` or :func:`skip_rows`; :func:`dump_kind` tells the kind of a file.
- Local dumps (``dump local`` of e.g. ``compute pair/local eng``): ``ITEM: NUMBER OF ENTRIES``
  / ``ITEM: ENTRIES c_pl ...``: :func:`read_local_dump`, one :class:`Frame` per snapshot
  (MDAnalysis reads no local dump).
- Data files written by ``write_data`` for ``atom_style bpm/sphere``: ``Atoms`` lines are
  ``id molecule type diameter density x y z [ix iy iz]``, then ``Velocities``
  (``id vx vy vz wx wy wz``) and ``Bonds`` (``id type atom1 atom2``): :func:`read_data`;
  :func:`mda_copy` writes a copy with only the sections MDAnalysis 2.4's DATA parser knows
  (for :func:`membrane.io.universe.universe`, which reads atom dumps with the MEMBRANEDUMP
  reader).
  Lengths in the deck's units (``units lj``: d).

Command line::

    python3 -m membrane.io.dumps dump.contacts         # list snapshots and columns of a local dump
    python3 -m membrane.io.dumps data.sheet --data     # atoms, bonds, box of a data file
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


class DumpCutShort(LogFormatError):
    """A dump that ends inside a frame (its header or its rows): a run killed while writing."""


class Header:
    """The ITEM lines of one dump frame: ``step``, ``kind`` ("atoms" for ``dump custom``,
    "local" for ``dump local``), ``count`` (atoms or entries), ``box`` (3 x 2 lo/hi, or 3 x 3
    with the tilt factors of a triclinic box), ``boundary`` (e.g. ``"ss ss ss"``) and the
    ``columns`` of the rows; ``units`` and ``time`` where the dump has them (``dump_modify
    units yes`` / ``time yes``), else None."""

    def __init__(self, step: int, kind: str, count: int, box: np.ndarray, boundary: str,
                 columns: List[str], units: Optional[str] = None, time: Optional[float] = None):
        self.step, self.kind, self.count, self.box = step, kind, count, box
        self.boundary, self.columns = boundary, columns
        self.units, self.time = units, time

    @property
    def n_atoms(self) -> int:
        return self.count

    @property
    def triclinic(self) -> bool:
        return self.box.shape[1] == 3

    def edges(self):
        """(lo, box vectors a, b, c as rows) of the box, from the dump's bounds."""
        if not self.triclinic:
            lo = self.box[:, 0].copy()
            return lo, np.diag(self.box[:, 1] - self.box[:, 0])
        (xlo_b, xhi_b, xy), (ylo_b, yhi_b, xz), (zlo, zhi, yz) = self.box
        xlo = xlo_b - min(0.0, xy, xz, xy + xz)
        xhi = xhi_b - max(0.0, xy, xz, xy + xz)
        ylo = ylo_b - min(0.0, yz)
        yhi = yhi_b - max(0.0, yz)
        vectors = np.array([[xhi - xlo, 0, 0], [xy, yhi - ylo, 0], [xz, yz, zhi - zlo]])
        return np.array([xlo, ylo, zlo]), vectors


_COUNTS = {b"ITEM: NUMBER OF ATOMS": "atoms", b"ITEM: NUMBER OF ENTRIES": "local"}
_ROWS = {"atoms": b"ITEM: ATOMS", "local": b"ITEM: ENTRIES"}


def read_header(handle, where: str) -> Optional[Header]:
    """The header of the next frame of the binary file ``handle`` (at its first ITEM line,
    blank lines skipped), leaving it at the first row; None at the end of the file.

    This is the package's one reader of dump headers (atom dumps through
    :mod:`membrane.io.dumpreader`, local dumps through :func:`read_local_dump`, the cuts of
    :func:`membrane.workflow.runs.truncate_dump`). A frame is, as LAMMPS writes it (DumpCustom and
    DumpLocal ``header_item``): ``ITEM: UNITS`` and its value (first frame only, ``dump_modify
    units yes``), ``ITEM: TIME`` and its value (``dump_modify time yes``), ``ITEM: TIMESTEP``
    and the step, then in any order ``ITEM: NUMBER OF ATOMS`` or ``ENTRIES`` and its count, ``ITEM: BOX BOUNDS [xy xz yz] <flags>`` and three lines of
    two (orthogonal) or three (triclinic) numbers, and last ``ITEM: ATOMS`` or ``ITEM: ENTRIES``
    with the column names. A file ending inside a header is :class:`DumpCutShort`, anything
    else out of place a :class:`LogFormatError`, both naming ``where`` and the step."""
    line = handle.readline()
    while line and not line.strip():
        line = handle.readline()
    if not line:
        return None

    def need(what: str) -> bytes:
        text = handle.readline()
        if not text:
            raise DumpCutShort(f"{where}: dump ends early (expected {what})")
        return text

    units, time = None, None
    while line.startswith((b"ITEM: UNITS", b"ITEM: TIME\n", b"ITEM: TIME\r")):
        value = need("its value").decode(errors="replace").strip()
        if line.startswith(b"ITEM: UNITS"):
            units = value
        else:
            try:
                time = float(value)
            except ValueError:
                raise LogFormatError(f"{where}: time is not a number") from None
        line = need("'ITEM: TIMESTEP'")
    if not line.startswith(b"ITEM: TIMESTEP"):
        raise LogFormatError(f"{where}: expected 'ITEM: TIMESTEP', found "
                             f"{line.strip().decode(errors='replace')!r}")
    text = need("the timestep")
    try:
        step = int(text.split()[0])
    except (ValueError, IndexError):
        raise LogFormatError(f"{where}: timestep is not an integer") from None
    kind, count, box, boundary = None, None, None, ""
    while True:
        line = need("'ITEM: ATOMS' or 'ITEM: ENTRIES'")
        if line.strip() in _COUNTS:
            kind = _COUNTS[line.strip()]
            text = need("the count")
            try:
                count = int(text.split()[0])
            except (ValueError, IndexError):
                raise LogFormatError(f"{where}: count is not an integer at step {step}") \
                    from None
        elif line.startswith(b"ITEM: BOX BOUNDS"):
            words = line.decode(errors="replace").split()[3:]
            boundary = " ".join(w for w in words if w not in ("xy", "xz", "yz"))
            rows = [need("box bounds") for _ in range(3)]
            try:
                box = np.array([[float(v) for v in r.split()] for r in rows])
            except ValueError:
                raise LogFormatError(f"{where}: bad box bounds at step {step}") from None
            if box.ndim != 2 or box.shape[1] not in (2, 3):
                raise LogFormatError(f"{where}: bad box bounds at step {step}")
        elif line.startswith((b"ITEM: ATOMS", b"ITEM: ENTRIES")):
            columns = line.decode(errors="replace").split()[2:]
            break
        else:
            raise LogFormatError(f"{where}: unexpected "
                                 f"{line.strip().decode(errors='replace')!r} at step {step}")
    if count is None or box is None:
        raise LogFormatError(f"{where}: frame at step {step} lacks NUMBER OF ATOMS (or "
                             "ENTRIES) or BOX BOUNDS")
    if not line.startswith(_ROWS[kind]):
        raise LogFormatError(f"{where}: frame at step {step} has a count of {kind} rows but "
                             f"{line.split()[1].decode(errors='replace')} columns")
    return Header(step, kind, count, box, boundary, columns, units, time)


def skip_rows(handle, head: Header, where: str) -> None:
    """Read past the rows of the frame whose header was just read."""
    for k in range(head.count):
        if not handle.readline():
            raise DumpCutShort(f"{where}: dump ends inside the frame at step {head.step} "
                               f"({k} of {head.count} rows)")


def read_rows(handle, head: Header, where: str) -> np.ndarray:
    """The rows of the frame whose header was just read, (count, columns) float64, in file
    order."""
    lines = [handle.readline() for _ in range(head.count)]
    if head.count and not lines[-1]:
        got = sum(1 for r in lines if r)
        raise DumpCutShort(f"{where}: dump ends inside the frame at step {head.step} "
                           f"({got} of {head.count} rows)")
    block = b"".join(lines)
    ncol = len(head.columns)
    try:
        values = np.array(block.split(), dtype=np.float64)
    except ValueError:
        raise LogFormatError(f"{where}: non-number in the rows at step {head.step}") from None
    if values.size != head.count * ncol:
        widths = sorted({len(r.split()) for r in block.splitlines()})
        raise LogFormatError(f"{where}: rows at step {head.step} have {widths} fields, "
                             f"the header {ncol}")
    return values.reshape(head.count, ncol)


def dump_kind(path: str) -> Optional[str]:
    """What a file is, from its first frame's header (:func:`read_header`): "atoms"
    (``dump custom``), "local" (``dump local``), or None (no dump, e.g. a log: its first line
    is not an ITEM line of a frame's start). A pattern with ``*`` or a list (one file per snapshot) is
    "atoms"."""
    if isinstance(path, (list, tuple)) or "*" in os.fspath(path):
        return "atoms"
    if not os.path.isfile(path):
        raise FileNotFoundError(f"LAMMPS dump not found: {path}")
    with open_dump(path) as handle:
        line = handle.readline()
        while line and not line.strip():
            line = handle.readline()
        if not line.startswith((b"ITEM: TIMESTEP", b"ITEM: UNITS", b"ITEM: TIME")):
            return None
        handle.seek(0)
        head = read_header(handle, path)
    return head.kind if head else None


def read_local_dump(path: str) -> List[Frame]:
    """Snapshots of a ``dump local`` text file (``ITEM: ENTRIES`` columns, in file order;
    ``box`` the lo/hi columns of the bounds)."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"LAMMPS dump not found: {path}")
    frames: List[Frame] = []
    with open_dump(path) as handle:
        while True:
            where = f"{path}: frame {len(frames)}"
            head = read_header(handle, where)
            if head is None:
                return frames
            if head.kind != "local":
                raise LogFormatError(f"{where}: an atom dump, not a dump local (read it with "
                                     "membrane.mda)")
            data = read_rows(handle, head, where)
            frames.append(Frame(step=head.step, box=head.box[:, :2].copy(),
                                columns={n: data[:, k] for k, n in enumerate(head.columns)}))


def _read_lines(path: str, what: str) -> List[str]:
    """The lines of a text file; a FileNotFoundError naming ``what`` if there is none."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{what} not found: {path}")
    with open(path, encoding="utf-8", errors="replace") as handle:
        return handle.read().splitlines()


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
