# SPDX-License-Identifier: GPL-2.0-only
"""Wrinkles of a sheet from its height field (the paper's Fig. 2), as an MDAnalysis analysis.

The measure of ``compute membrane/wrinkle`` (doc/compute_membrane_wrinkle.rst,
src/MEMBRANE/membrane_wrinkle_kernel.h), from the dump's positions:

- height h_i = z_i - z_ref,i (reference: the trajectory's first frame, default, or given),
  binned by the *reference* in-plane coordinates: along an axis with reference coordinates of
  the group in [lo, hi] and N cells, cell c is centred on lo + c delta, delta = (hi - lo)/(N-1)
  (atom in the nearest cell), periodic length L = N delta [d];
- each cell holds the mean height of its atoms; empty cells are filled by linear interpolation
  along the line (the nearest value beyond the ends); in 2D first along y within each x row,
  then along x for rows without any atom;
- real FFT H_k of the N cells (``axis="x"``: h(x) averaged across y, N = Nx; ``"y"``; or
  ``"both"``: Nx x Ny); each independent mode has
  lambda = [(kx/Lx)^2 + (ky/Ly)^2]^(-1/2), A = 2|H_k|/N (|H_k|/N self-conjugate), P = A^2/2
  (A^2 self-conjugate); the dominant mode is the first of largest A, k != 0;
- extents: max - min of the current x and y over the group.

Results (``.run()``): ``wavelength``, ``amplitude`` (d), ``ratio`` = A/lambda (dimensionless),
``extent`` (n_frames x 2: x, y, d), ``period`` (Lx, Ly: d), ``modes`` (n_modes x 3: kx, ky,
lambda, the compute's array columns 1-3) and ``power`` (n_frames x n_modes, d^2), ``steps``.

Command line::

    python3 -m membrane.measures.heightfield dump.atoms [--grid 32 32] [--axis both] [--out w.json]
"""

from __future__ import annotations

import sys
from typing import List, Optional, Sequence

import numpy as np

from .analysis import MembraneAnalysis, analysis_cli
from ..io.dumpreader import frame_positions, positions

AXES = ("x", "y", "both")


def cell_size(lo: float, hi: float, n: int) -> float:
    """delta = (hi - lo)/(N - 1): first and last cell centres on the extreme atoms."""
    return (hi - lo) / (n - 1)


def cells(x: np.ndarray, lo: float, delta: float, n: int) -> np.ndarray:
    """Nearest cell centre lo + c delta of each coordinate, clamped to 0..n-1."""
    if n <= 1 or not delta > 0:
        return np.zeros(len(x), dtype=np.int64)
    return np.clip(np.floor((x - lo) / delta + 0.5).astype(np.int64), 0, n - 1)


def fill_line(h: np.ndarray, filled: np.ndarray) -> bool:
    """Fill the empty cells (``filled`` False) of one line of ``h`` in place: linear between
    the nearest filled cells, constant beyond the ends. False if the line is all empty."""
    full = np.flatnonzero(filled)
    if full.size == 0:
        return False
    h[:] = np.interp(np.arange(h.size), full, h[full])
    return True


def height_grid(sums: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """(nx x ny) cell means, empty cells filled along y in each x row, then along x for rows
    without any atom."""
    h = np.divide(sums, counts, out=np.zeros_like(sums), where=counts > 0)
    rows = np.array([fill_line(h[ix], counts[ix] > 0) for ix in range(h.shape[0])])
    if not rows.any():
        raise ValueError("the wrinkle grid has no atom")
    for iy in range(h.shape[1]):
        fill_line(h[:, iy], rows)
    return h


def mode_table(nx: int, ny: int, lx: float, ly: float):
    """(stored-bin indices ix, ky, signed kx, wavelength, weight) of the independent modes of a
    real nx x ny grid, in the compute's order: ix = 0..nx-1, then ky = 0..ny//2; without
    (0, 0) and, on self-conjugate ky columns, without the negative kx. weight = 1 for the
    self-conjugate modes, 2 otherwise."""
    rows = []
    for ix in range(nx):
        for ky in range(ny // 2 + 1):
            ky_self = ky == 0 or (ny % 2 == 0 and 2 * ky == ny)
            if (ix == 0 and ky == 0) or (ky_self and ix > nx // 2):
                continue
            kx = ix if ix <= nx // 2 else ix - nx
            qx, qy = kx / lx, (ky / ly if ny > 1 else 0.0)
            self_conj = ky_self and (ix == 0 or (nx % 2 == 0 and 2 * ix == nx))
            rows.append((ix, ky, kx, 1.0 / np.sqrt(qx * qx + qy * qy), 1.0 if self_conj else 2.0))
    ix, ky, kx, wl, weight = (np.array(c) for c in zip(*rows))
    return ix.astype(int), ky.astype(int), kx.astype(int), wl, weight


class Wrinkles(MembraneAnalysis):
    """Dominant wrinkle of the height field of ``atomgroup`` per frame (module docstring).

    ``grid``: (Nx, Ny) cells (default 64 64, the compute's); ``axis``: "x", "y" or "both";
    ``reference``: positions of the group for the reference (default: frame 0).
    """

    def __init__(self, atomgroup, grid: Sequence[int] = (64, 64), axis: str = "x",
                 reference: Optional[np.ndarray] = None, **kwargs):
        super().__init__(atomgroup, **kwargs)
        if axis not in AXES:
            raise ValueError(f"axis must be one of {AXES}, not {axis!r}")
        if min(grid) < 2:
            raise ValueError(f"grid cells must be >= 2, got {list(grid)}")
        self.grid, self.axis = (int(grid[0]), int(grid[1])), axis
        self._reference = reference

    def _prepare(self):
        ref = self._reference if self._reference is not None else frame_positions(self._ag, 0)
        ref = np.asarray(ref, float)
        lo, hi = ref[:, :2].min(axis=0), ref[:, :2].max(axis=0)
        used = {"x": (0,), "y": (1,), "both": (0, 1)}[self.axis]
        for k in used:
            if not hi[k] > lo[k]:
                raise ValueError(f"the atom group has no reference extent along {'xy'[k]}")
        period = [self.grid[k] * cell_size(lo[k], hi[k], self.grid[k]) if hi[k] > lo[k]
                  else 0.0 for k in range(2)]
        c = [cells(ref[:, k], lo[k], cell_size(lo[k], hi[k], self.grid[k])
                   if hi[k] > lo[k] else 0.0, self.grid[k]) for k in range(2)]
        if self.axis == "x":
            self._shape, self._cell = (self.grid[0], 1), c[0]
            lengths = (period[0], 1.0)
        elif self.axis == "y":
            self._shape, self._cell = (self.grid[1], 1), c[1]
            lengths = (period[1], 1.0)
        else:
            self._shape, self._cell = self.grid, c[0] * self.grid[1] + c[1]
            lengths = (period[0], period[1])
        self._zref = ref[:, 2]
        ix, ky, kx, wl, self._weight = mode_table(*self._shape, *lengths)
        self._bins = (ix, ky)
        kcol = np.zeros_like(kx) if self.axis == "y" else kx
        lcol = kx if self.axis == "y" else ky
        self.results.modes = np.column_stack([kcol, lcol, wl])
        self.results.period = np.array(period)
        self._rows = []

    def _single_frame(self):
        xyz = positions(self._ag, self._ts)
        ncell = self._shape[0] * self._shape[1]
        sums = np.bincount(self._cell, xyz[:, 2] - self._zref, ncell).reshape(self._shape)
        counts = np.bincount(self._cell, None, ncell).reshape(self._shape).astype(float)
        h = height_grid(sums, counts)
        spectrum = np.fft.rfft2(h) if self._shape[1] > 1 else np.fft.rfft(h[:, 0])[:, None]
        amp = self._weight * np.abs(spectrum[self._bins]) / ncell
        k = int(np.argmax(amp))  # first of the largest, as the compute
        wl = self.results.modes[k, 2]
        extent = xyz[:, :2].max(axis=0) - xyz[:, :2].min(axis=0)
        self._rows.append((self._ts.data.get("step", self._ts.frame), wl, amp[k], amp[k] / wl,
                           extent, amp * amp / self._weight))

    def _conclude(self):
        steps, wl, amp, ratio, extent, power = zip(*self._rows) if self._rows else ([],) * 6
        self.results.steps = np.array(steps)
        self.results.wavelength = np.array(wl)
        self.results.amplitude = np.array(amp)
        self.results.ratio = np.array(ratio)
        self.results.extent = np.array(extent).reshape(-1, 2)
        self.results.power = np.array(power).reshape(len(steps), -1)


def main(argv: List[str] | None = None) -> int:
    def add(parser):
        parser.add_argument("--grid", type=int, nargs=2, default=[64, 64])
        parser.add_argument("--axis", choices=AXES, default="x")

    return analysis_cli(__doc__, argv, add,
                        lambda u, a: Wrinkles(u.atoms, tuple(a.grid), a.axis),
                        ("wavelength", "amplitude", "ratio"), per_atom=("power",))


if __name__ == "__main__":
    sys.exit(main())
