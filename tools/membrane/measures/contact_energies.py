# SPDX-License-Identifier: GPL-2.0-only
"""Energies of the sphere contacts, from positions and radii, as an MDAnalysis analysis (Fig. 6).

The law of ``pair_style membrane/contact`` (doc/pair_membrane_contact.rst): spheres i, j with
radii r_i, r_j at centre distance r overlap by delta = r_i + r_j - r and, when delta > 0,
store the energy

- ``law="hooke"``: E = (1/2) Y delta^2   (Y = Y_s, the paper's law);
- ``law="hertz"``: E = (8/15) E* sqrt(R*) delta^(5/2), R* = r_i r_j/(r_i + r_j)  (Y = E*),

in the deck's energy units (``units lj``), times the ``special_bonds lj`` factor of the pair:
``special=(f12, f13, f14)`` for bonded neighbours, neighbours of neighbours and the next shell
(the Universe's bonds; 1 1 1 keeps every contact, as potentials/paper.membrane; 0 removes the
pair). Both spheres must be in the atom group. On a box with every boundary periodic
(``ts.dimensions`` set, orthogonal) the nearest image is used; otherwise none.

The sum over the contacts of a frame is the thermo ``evdwl`` of that step; half of each E goes
to each sphere (``per_atom``, as ``compute pe/atom pair``). The scaled distribution is that of
x = E/<E> over the contacts (membrane.stats.distributions.scaled_histogram: density, integral 1).

Results (``.run()``): ``total``, ``count``, ``mean`` (<E> over E > 0; NaN without contact),
``second_moment`` (<x^2>, 2 for exp(-x)) per frame; ``energies`` and ``pairs`` (atom ids)
per frame (lists of arrays); ``per_atom`` (n_frames x n_atoms); ``histograms`` (per frame, a
membrane.stats.distributions.Histogram or None below ``min_contacts``); ``steps``.

Command line::

    python3 -m membrane.measures.contact_energies dump.atoms --Ys 1e7 [--law hooke] [--special 1 1 1]
        [--data data.sheet | --diameter 1] [--out e.json]
"""

from __future__ import annotations

import sys
from typing import List, Optional, Sequence

import numpy as np
from scipy import sparse
from scipy.spatial import cKDTree

from .analysis import MembraneAnalysis, analysis_cli
from ..stats.distributions import scaled_histogram
from ..io.dumpreader import positions

LAWS = ("hooke", "hertz")


def contact_energy(delta: np.ndarray, ri: np.ndarray, rj: np.ndarray, Y: float,
                   law: str) -> np.ndarray:
    """E of overlaps ``delta`` > 0 (module docstring); energy units."""
    if law == "hooke":
        return 0.5 * Y * delta * delta
    if law == "hertz":
        rstar = ri * rj / (ri + rj)
        return 8.0 / 15.0 * Y * np.sqrt(rstar) * delta ** 2.5
    raise ValueError(f"law must be one of {LAWS}, not {law!r}")


def special_factors(universe, idx: np.ndarray, pairs: np.ndarray,
                    special: Sequence[float]) -> np.ndarray:
    """special_bonds lj factor of each pair (rows: positions in ``idx``, Universe indices) from
    the bond graph: f12 for bonded atoms, f13 for atoms two bonds apart, f14 three; else 1."""
    factor = np.ones(len(pairs))
    if all(f == 1.0 for f in special) or not len(pairs):
        return factor
    n = len(universe.atoms)
    b = universe.bonds.indices
    a1 = sparse.coo_matrix((np.ones(len(b)), (b[:, 0], b[:, 1])), shape=(n, n)).tocsr()
    a1 = ((a1 + a1.T) > 0).astype(np.int64)
    shells = [a1]
    reach = a1 + sparse.identity(n, dtype=np.int64, format="csr")
    for _ in range(2):
        nxt = ((shells[-1] @ a1) > 0).astype(np.int64)
        nxt = ((nxt - nxt.multiply(reach > 0)) > 0).astype(np.int64)
        shells.append(nxt)
        reach = reach + nxt
    i, j = idx[pairs[:, 0]], idx[pairs[:, 1]]
    for shell, f in zip(reversed(shells), reversed(list(special))):
        hit = np.asarray(shell[i, j]).ravel() > 0
        factor[hit] = f
    return factor


def touching_pairs(xyz: np.ndarray, radii: np.ndarray, dimensions=None):
    """(pairs i < j, delta) of the overlapping spheres, delta = r_i + r_j - r > 0; with
    ``dimensions`` (orthogonal, all periodic) by the nearest image."""
    if len(xyz) < 2:
        return np.zeros((0, 2), dtype=np.int64), np.zeros(0)
    cut = 2.0 * float(radii.max())
    if dimensions is not None:
        if not np.allclose(dimensions[3:], 90.0):
            raise NotImplementedError("contacts on a triclinic periodic box")
        box = np.asarray(dimensions[:3], float)
        pairs = cKDTree(np.mod(xyz, box), boxsize=box).query_pairs(cut, output_type="ndarray")
        d = xyz[pairs[:, 1]] - xyz[pairs[:, 0]]
        d -= box * np.round(d / box)
    else:
        pairs = cKDTree(xyz).query_pairs(cut, output_type="ndarray")
        d = xyz[pairs[:, 1]] - xyz[pairs[:, 0]]
    delta = radii[pairs[:, 0]] + radii[pairs[:, 1]] - np.sqrt(np.einsum("ij,ij->i", d, d))
    keep = delta > 0
    return pairs[keep], delta[keep]


class ContactEnergies(MembraneAnalysis):
    """E_s of every contact within ``atomgroup`` per frame (module docstring).

    ``Ys``: Y of the law; ``law``: "hooke" or "hertz"; ``special``: lj factors (f12, f13,
    f14); ``radii``: per atom of the group (default: the Universe's radii, else a ``radius``
    or ``diameter`` dump column); ``bins``, ``xmax``, ``min_contacts``: the histograms.
    """

    def __init__(self, atomgroup, Ys: float, law: str = "hooke",
                 special: Sequence[float] = (1.0, 1.0, 1.0), radii: Optional[np.ndarray] = None,
                 bins: int = 30, xmax: float = 8.0, min_contacts: int = 1, **kwargs):
        super().__init__(atomgroup, **kwargs)
        if law not in LAWS:
            raise ValueError(f"law must be one of {LAWS}, not {law!r}")
        if len(special) != 3:
            raise ValueError("special needs the three lj factors f12 f13 f14")
        self.Ys, self.law, self.special = float(Ys), law, tuple(float(f) for f in special)
        self._radii = None if radii is None else np.asarray(radii, float)
        self.bins, self.xmax, self.min_contacts = bins, xmax, min_contacts

    def _frame_radii(self) -> np.ndarray:
        if self._radii is not None:
            return self._radii
        if hasattr(self._universe.atoms, "radii"):
            return self._ag.radii.astype(float)
        for name, scale in (("radius", 1.0), ("diameter", 0.5)):
            if name in self._ts.data:
                return scale * np.asarray(self._ts.data[name], float)[self._ag.ix]
        raise ValueError("no radii: give radii=, a data file, a radius/diameter column, or "
                         "universe(..., diameter=)")

    def _prepare(self):
        self._frames = []

    def _single_frame(self):
        radii = self._frame_radii()
        pairs, delta = touching_pairs(positions(self._ag, self._ts), radii, self._ts.dimensions)
        e = contact_energy(delta, radii[pairs[:, 0]], radii[pairs[:, 1]], self.Ys, self.law)
        f = special_factors(self._universe, self._ag.ix, pairs, self.special)
        keep = f != 0
        pairs, e = pairs[keep], e[keep] * f[keep]
        self._frames.append((self._ts.data.get("step", self._ts.frame), pairs, e))

    def _conclude(self):
        ids = self._ag.ids
        n = len(self._ag)
        res = self.results
        res.steps = np.array([s for s, _, _ in self._frames])
        res.energies = [e for _, _, e in self._frames]
        res.pairs = [ids[p] for _, p, _ in self._frames]
        res.total = np.array([e.sum() for e in res.energies])
        res.count = np.array([e.size for e in res.energies])
        res.per_atom = np.zeros((len(self._frames), n))
        res.mean = np.full(len(self._frames), np.nan)
        res.second_moment = np.full(len(self._frames), np.nan)
        res.histograms = []
        for k, (_, p, e) in enumerate(self._frames):
            res.per_atom[k] = 0.5 * (np.bincount(p[:, 0], e, n) + np.bincount(p[:, 1], e, n))
            pos = e[e > 0]
            if pos.size:
                res.mean[k] = pos.mean()
                res.second_moment[k] = np.mean((pos / pos.mean()) ** 2)
            res.histograms.append(scaled_histogram(e, self.bins, self.xmax)
                                  if pos.size >= max(self.min_contacts, 1) else None)


def main(argv: List[str] | None = None) -> int:
    def add(parser):
        parser.add_argument("--Ys", type=float, required=True, help="Y of the law")
        parser.add_argument("--law", choices=LAWS, default="hooke")
        parser.add_argument("--special", type=float, nargs=3, default=[1.0, 1.0, 1.0],
                            help="special_bonds lj factors f12 f13 f14")

    return analysis_cli(__doc__, argv, add,
                        lambda u, a: ContactEnergies(u.atoms, a.Ys, a.law, a.special),
                        ("total", "count", "mean", "second_moment"), per_atom=("per_atom",))


if __name__ == "__main__":
    sys.exit(main())
