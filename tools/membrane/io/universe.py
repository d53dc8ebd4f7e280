# SPDX-License-Identifier: GPL-2.0-only
"""An MDAnalysis Universe of a sheet from its dumps (the paper's measures: :mod:`membrane.mda`).

``universe(dump, data=None)`` gives an MDAnalysis Universe whose trajectory is a ``dump custom``
text file (plain or .gz; or one file per snapshot: a pattern with ``*`` or a list) read by :class:`membrane.io.dumpreader.MembraneDumpReader` (format
``MEMBRANEDUMP``: true positions, every other column in ``ts.data[name]``, frames streamed) and
whose topology is

- a ``write_data`` file of the sheet (``data=``, ``atom_style bpm/sphere``): atoms, bonds,
  radii = diameter/2, masses = density (pi/6) d^3 (``resid`` = molecule ID); or
- without one, the first frame's lattice: ids and types from the dump, bonds between the atoms
  closer than ``bond_cutoff`` in the first frame (default 1.2 times the median distance to
  the nearest neighbour: between the spacing a and the next-nearest sqrt(3) a of a
  triangular sheet, so on a flat sheet made by ``membrane/sheet`` the bonds of the sheet);
  radii from a ``radius`` or ``diameter`` column, or ``diameter=`` (a number, all atoms).

Units: those of the deck (``units lj``: lengths in d, energies in the deck's energy unit).

Command line::

    python3 -m membrane.io.universe dump.atoms[.gz] [--data data.sheet]    # atoms, bonds, frames
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from typing import List, Optional

import numpy as np

from .dumpreader import FORMAT, MembraneDumpReader, dump_files, frame_positions, positions
from .dumps import BPM_SPHERE_STYLE, mda_copy, read_data
from .thermo import LogFormatError

with warnings.catch_warnings():
    warnings.simplefilter("ignore", DeprecationWarning)  # xdrlib, inside MDAnalysis 2.4
    import MDAnalysis as mda

__all__ = ["universe", "lattice_bonds", "positions", "frame_positions", "MembraneDumpReader",
           "FORMAT"]

LATTICE_CUTOFF = 1.2  # bond cutoff / median nearest-neighbour distance (a < cut < sqrt(3) a)


def lattice_bonds(xyz: np.ndarray, cutoff: Optional[float] = None) -> np.ndarray:
    """Index pairs (i < j) of the atoms closer than ``cutoff`` (default: LATTICE_CUTOFF times
    the median nearest-neighbour distance), sorted: the bonds of a flat lattice."""
    from scipy.spatial import cKDTree
    tree = cKDTree(xyz)
    if cutoff is None:
        if len(xyz) < 2:
            return np.zeros((0, 2), dtype=np.int64)
        nearest = tree.query(xyz, k=2)[0][:, 1]
        cutoff = LATTICE_CUTOFF * float(np.median(nearest))
    pairs = tree.query_pairs(cutoff, output_type="ndarray")
    pairs = np.sort(pairs, axis=1)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def _from_data(dump: str, data: str, atom_style: str, **reader):
    parsed = read_data(data)
    copy = mda_copy(data)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # mass guessing: masses are set below
            u = mda.Universe(copy, format="DATA", topology_format="DATA", atom_style=atom_style)
    finally:
        os.unlink(copy)
    traj = MembraneDumpReader(dump, **reader)  # a list of files too (no ChainReader)
    if traj.n_atoms != len(u.atoms):
        raise LogFormatError(f"{dump}: {traj.n_atoms} atoms, {data} {len(u.atoms)}")
    u.trajectory = traj
    atoms = parsed.atoms
    if len(u.atoms) != len(atoms["id"]) or len(u.bonds) != len(parsed.bonds):
        raise LogFormatError(f"{data}: MDAnalysis read {len(u.atoms)} atoms and {len(u.bonds)} "
                             f"bonds, the file has {len(atoms['id'])} and {len(parsed.bonds)}")
    if "diameter" in atoms and "density" in atoms:
        # bpm/sphere: mass = density * (pi/6) d^3 (a point particle, d = 0, has mass = density)
        d = atoms["diameter"]
        u.atoms.masses = np.where(d > 0, atoms["density"] * np.pi / 6 * d ** 3, atoms["density"])
        u.add_TopologyAttr("radii", d / 2)
    return u


def _from_lattice(dump: str, bond_cutoff: Optional[float], diameter: Optional[float],
                  **reader):
    traj = MembraneDumpReader(dump, **reader)
    n = traj.n_atoms
    u = mda.Universe.empty(n, n_residues=1, atom_resindex=np.zeros(n, dtype=int),
                           trajectory=False)
    u.trajectory = traj
    u.add_TopologyAttr("ids", traj.ids)
    ts = traj[0]
    types = ts.data.get("type")
    u.add_TopologyAttr("types", (types if types is not None else np.ones(n, int)).astype(str))
    radii = None
    if "radius" in ts.data:
        radii = ts.data["radius"]
    elif "diameter" in ts.data:
        radii = ts.data["diameter"] / 2
    elif diameter is not None:
        radii = np.full(n, diameter / 2.0)
    if radii is not None:
        u.add_TopologyAttr("radii", np.asarray(radii, float))
    u.add_TopologyAttr("bonds", [tuple(b) for b in lattice_bonds(positions(u.atoms, ts),
                                                                 bond_cutoff)])
    return u


def universe(dump: str, data: Optional[str] = None, *, bond_cutoff: Optional[float] = None,
             diameter: Optional[float] = None, atom_style: str = BPM_SPHERE_STYLE, **reader):
    """MDAnalysis Universe of a sheet: the trajectory of ``dump`` (MEMBRANEDUMP reader; its
    options ``coordinates``, ``unwrap_images``, ``timestep`` may be given), the topology of
    ``data`` or of the first frame's lattice (module docstring)."""
    dump = dump if isinstance(dump, (list, tuple)) else os.fspath(dump)
    for path in dump_files(dump):
        if not os.path.isfile(path):
            raise FileNotFoundError(f"LAMMPS dump not found: {path}")
    if data is not None:
        u = _from_data(dump, os.fspath(data), atom_style, **reader)
    else:
        u = _from_lattice(dump, bond_cutoff, diameter, **reader)
    if not np.array_equal(u.atoms.ids, u.trajectory.ids):
        raise LogFormatError(f"{dump}: the dump's atom ids are not those of "
                             f"{data or 'its first frame'}")
    return u


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump")
    parser.add_argument("--data", default=None, help="write_data file of the sheet")
    args = parser.parse_args(argv)
    try:
        u = universe(args.dump, args.data)
    except (OSError, ValueError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    t = u.trajectory
    print(f"{len(u.atoms)} atoms, {len(u.bonds)} bonds ({'data file' if args.data else 'lattice'}"
          f"), {t.n_frames} frames, steps {t.steps[0]} .. {t.steps[-1]}; ts.data: "
          f"{' '.join(k for k in t.ts.data if k not in ('dt', 'time_offset'))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
