# SPDX-License-Identifier: GPL-2.0-only
"""MDAnalysis reader of LAMMPS ``dump custom`` text files, plain or compressed: format MEMBRANEDUMP.

Importing this module registers :class:`MembraneDumpReader` with MDAnalysis under the format
name ``MEMBRANEDUMP``, so that ``mda.Universe(data, dump, format="MEMBRANEDUMP")`` works.
What it does that MDAnalysis 2.4's LAMMPSDUMP reader does not:

- **true positions**: the numbers of the dump, with no shift to the box's lower corner (which
  on a shrink-wrapped box, ``boundary s s s``, moves the sheet every frame). From, in this
  order of preference, ``xu yu zu``, ``x y z``, ``xsu ysu zsu``, ``xs ys zs`` (scaled:
  x = xlo + xs l_x + ys xy + zs xz, y = ylo + ys l_y + zs yz, z = zlo + zs l_z), or the
  columns named by ``coordinates=``; ``unwrap_images=True`` adds ``ix iy iz`` box vectors.
- **every other column** (``c_bend``, ``c_eb``, ``type``, ``vx`` ...) in ``ts.data[name]``, an
  array in the Universe's atom order (ascending atom id, the order of MDAnalysis's DATA
  parser) -- the convention of MDAnalysis >= 2.8's additional columns;
- **double precision**: MDAnalysis 2.4's Timestep holds float32 positions (about 1e-6 d at
  |x| ~ 10); the float64 numbers of the file are in ``ts.data["positions64"]``
  (:func:`membrane.mda.positions` picks them);
- **streaming**: one pass over the file at open records the byte offset of every frame
  (``reader.offsets``) and its step (``reader.steps``); a frame is parsed when it is read;
- the frame headers are read by :func:`membrane.io.dumps.read_header` (the package's one reader of
  dump headers, also for local dumps and the cuts of :mod:`membrane.workflow.runs`);
- ``.gz`` and ``.bz2`` files are read through :mod:`gzip` / :mod:`bz2` (same numbers);
- one file per snapshot (``dump ... dump.quickstart.*``): give the pattern with ``*`` or a
  list of files; the files are read in the order of the numbers in their names.

Per frame also: ``ts.data["step"]``, ``ts.data["time"] = step * timestep`` (``timestep=``,
default 1: time in steps), ``ts.data["box"]`` (3 x 2 lo/hi of the dump, or 3 x 3 with the
tilt for a triclinic box), ``ts.data["boundary"]`` (e.g. ``"ss ss ss"``). ``ts.dimensions``
is the box (lengths, angles) only when every boundary is periodic (``pp pp pp``), ``None``
otherwise, so that MDAnalysis applies no periodic image to a shrink-wrapped box.
Lengths in the deck's units (``units lj``: d); nothing is converted.

Command line::

    python3 -m membrane.io.dumpreader dump.atoms[.gz]     # frames, steps, columns
"""

from __future__ import annotations

import argparse
import sys
import warnings
from typing import Dict, List, Optional, Tuple

import numpy as np

with warnings.catch_warnings():
    warnings.simplefilter("ignore", DeprecationWarning)  # xdrlib, inside MDAnalysis 2.4
    from MDAnalysis.coordinates import base

from .dumps import Header, open_dump, read_header, read_rows, skip_rows
from .thermo import LogFormatError

FORMAT = "MEMBRANEDUMP"
COORDINATE_COLUMNS = {"xu": ("xu", "yu", "zu"), "x": ("x", "y", "z"),
                      "xsu": ("xsu", "ysu", "zsu"), "xs": ("xs", "ys", "zs")}
_SCALED = {"xs", "xsu"}


def index_dump(path: str) -> Tuple[List[int], List[int], Header]:
    """(byte offsets, steps, first header) of every frame; checks that each is complete."""
    offsets, steps, first = [], [], None
    with open_dump(path) as handle:
        while True:
            offset = handle.tell()
            where = f"{path}: frame {len(offsets)}"
            head = read_header(handle, where)
            if head is None:
                break
            if head.kind != "atoms":
                raise LogFormatError(f"{where}: a dump local, not an atom dump (read it with "
                                     "membrane.io.dumps.read_local_dump)")
            skip_rows(handle, head, where)
            offsets.append(offset)
            steps.append(head.step)
            first = first or head
    if first is None:
        raise LogFormatError(f"{path}: no frame in the dump")
    return offsets, steps, first


def dump_files(filename) -> List[str]:
    """The files of a dump: a path, a list of paths, or a pattern with ``*`` (files in the
    order of the numbers in their names, e.g. the steps of ``dump.quickstart.*``)."""
    import glob
    import re
    if isinstance(filename, (list, tuple)):
        files = [str(f) for f in filename]
    elif "*" in str(filename):
        def natural(path):
            return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", path)]
        files = sorted(glob.glob(str(filename)), key=natural)
    else:
        files = [str(filename)]
    if not files:
        raise FileNotFoundError(f"LAMMPS dump not found: {filename}")
    return files


def coordinate_columns(names: List[str], choice: str = "auto") -> Tuple[str, ...]:
    """The three position columns: ``choice`` ("xu", "x", "xsu", "xs") or the first present."""
    order = list(COORDINATE_COLUMNS) if choice == "auto" else [choice]
    for key in order:
        if key not in COORDINATE_COLUMNS:
            raise ValueError(f"coordinates must be auto, {', '.join(COORDINATE_COLUMNS)}; "
                             f"not {choice!r}")
        if all(c in names for c in COORDINATE_COLUMNS[key]):
            return COORDINATE_COLUMNS[key]
    raise ValueError(f"dump has no {' or '.join(order)} position columns (columns: "
                     f"{' '.join(names)})")


class MembraneDumpReader(base.ReaderBase):
    """Streaming reader of a ``dump custom`` text file (see the module docstring)."""

    format = FORMAT
    units = {"time": None, "length": None}

    def __init__(self, filename, coordinates: str = "auto", unwrap_images: bool = False,
                 timestep: float = 1.0, **kwargs):
        self.filenames = dump_files(filename)
        super().__init__(self.filenames[0], **kwargs)
        self.offsets, self.steps, head = [], [], None
        for k, path in enumerate(self.filenames):
            offsets, steps, first = index_dump(path)
            self.offsets += [(k, off) for off in offsets]
            self.steps += steps
            head = head or first
        self.columns = head.columns
        self._xyz = coordinate_columns(head.columns, coordinates)
        if unwrap_images and not all(c in head.columns for c in ("ix", "iy", "iz")):
            raise ValueError(f"{self.filename}: unwrap_images needs ix iy iz columns")
        self._unwrap = unwrap_images
        self._timestep = float(timestep)
        self._n_atoms = head.n_atoms
        self._ids: Optional[np.ndarray] = None
        self._file, self._open = None, None
        self._reopen()
        self._read_next_timestep()
        self._ids = self._frame_ids

    @property
    def n_atoms(self) -> int:
        return self._n_atoms

    @property
    def n_frames(self) -> int:
        return len(self.offsets)

    @property
    def ids(self) -> np.ndarray:
        """Atom ids of every frame, ascending (the atom order of ``ts`` and ``ts.data``)."""
        return self._ids

    def _reopen(self):
        self.close()
        self._open_file(0)
        self.ts = self._Timestep(self.n_atoms, **self._ts_kwargs)
        self.ts.frame = -1

    def _open_file(self, k: int):
        self.close()
        self._file, self._open = open_dump(self.filenames[k]), k

    def close(self):
        if getattr(self, "_file", None) is not None:
            self._file.close()
            self._file, self._open = None, None

    def _read_frame(self, frame: int):
        k, offset = self.offsets[frame]
        if k != self._open:
            self._open_file(k)
        self._file.seek(offset)
        self.ts.frame = frame - 1
        return self._read_next_timestep()

    def _read_next_timestep(self, ts=None):
        ts = self.ts if ts is None else ts
        frame = ts.frame + 1
        if frame >= self.n_frames:
            raise EOFError
        k, offset = self.offsets[frame]
        if k != self._open:    # the next file of a dump written one file per snapshot
            self._open_file(k)
            self._file.seek(offset)
        where = f"{self.filenames[k]}: frame {frame}"
        head = read_header(self._file, where)
        if head.n_atoms != self.n_atoms:
            raise ValueError(f"{where}: {head.n_atoms} atoms, the first frame "
                             f"{self.n_atoms} (MDAnalysis needs a fixed number)")
        if head.columns != self.columns:
            raise ValueError(f"{where}: columns {head.columns} differ from the first "
                             f"frame's {self.columns}")
        columns = self._parse_rows(head, where)
        self._fill(ts, head, columns, frame)
        return ts

    def _parse_rows(self, head: Header, where: str) -> Dict[str, np.ndarray]:
        table = read_rows(self._file, head, where)
        order = np.argsort(table[:, head.columns.index("id")], kind="stable") \
            if "id" in head.columns else np.arange(head.n_atoms)
        return {name: table[order, k] for k, name in enumerate(head.columns)}

    def _fill(self, ts, head: Header, columns: Dict[str, np.ndarray], frame: int):
        ids = columns["id"].astype(np.int64) if "id" in columns else \
            np.arange(1, head.n_atoms + 1)
        if self._ids is not None and not np.array_equal(ids, self._ids):
            raise ValueError(f"{self.filename}: frame {frame} has other atom ids than the "
                             "first")
        self._frame_ids = ids
        lo, vectors = head.edges()
        xyz = np.column_stack([columns[c] for c in self._xyz])
        if self._xyz[0] in _SCALED:
            xyz = lo + xyz @ vectors
        if self._unwrap:
            xyz = xyz + np.column_stack([columns[c] for c in ("ix", "iy", "iz")]) @ vectors
        ts.frame = frame
        for name in getattr(self, "_data_keys", ()):
            ts.data.pop(name, None)    # the last frame's columns (not dt, time_offset)
        ts.positions = xyz
        for name, values in columns.items():
            if name == "id" or name in self._xyz:
                continue
            ts.data[name] = values.astype(np.int64) if name in ("type", "ix", "iy", "iz",
                                                                "mol", "proc") else values
        if all(c in columns for c in ("vx", "vy", "vz")):
            ts.has_velocities = True
            ts.velocities = np.column_stack([columns[c] for c in ("vx", "vy", "vz")])
        if all(c in columns for c in ("fx", "fy", "fz")):
            ts.has_forces = True
            ts.forces = np.column_stack([columns[c] for c in ("fx", "fy", "fz")])
        ts.data["positions64"] = xyz
        ts.data["step"] = head.step
        ts.data["time"] = head.step * self._timestep
        ts.data["box"] = head.box
        ts.data["boundary"] = head.boundary
        self._data_keys = [n for n in columns if n != "id" and n not in self._xyz] + \
            ["positions64", "step", "time", "box", "boundary"]
        periodic = head.boundary.split() == ["pp", "pp", "pp"]
        if periodic:
            from MDAnalysis.lib.mdamath import triclinic_box
            ts.dimensions = triclinic_box(*vectors)
        else:
            ts.dimensions = None


def positions(atomgroup, ts=None) -> np.ndarray:
    """Float64 positions of ``atomgroup`` in the current frame (or ``ts``): the dump's numbers
    from ``ts.data["positions64"]`` when this reader filled it, else MDAnalysis's float32."""
    ts = atomgroup.universe.trajectory.ts if ts is None else ts
    exact = ts.data.get("positions64")
    if exact is not None:
        return exact[atomgroup.ix]
    return ts.positions[atomgroup.ix].astype(np.float64)


def frame_positions(atomgroup, frame: int = 0) -> np.ndarray:
    """Float64 positions of ``atomgroup`` at ``frame`` (the trajectory is put back where it
    was)."""
    trajectory = atomgroup.universe.trajectory
    current = trajectory.ts.frame
    try:
        return positions(atomgroup, trajectory[frame])
    finally:
        trajectory[current]


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump")
    parser.add_argument("--coordinates", default="auto")
    args = parser.parse_args(argv)
    try:
        reader = MembraneDumpReader(args.dump, coordinates=args.coordinates)
    except (OSError, ValueError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    extra = [c for c in reader.columns if c != "id" and c not in reader._xyz]
    print(f"{reader.n_frames} frames of {reader.n_atoms} atoms, steps {reader.steps[0]} .. "
          f"{reader.steps[-1]}; positions {' '.join(reader._xyz)}; ts.data: {' '.join(extra)}")
    reader.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
