# SPDX-License-Identifier: GPL-2.0-only
"""Distributions of measured values: the histogram of energies scaled by their mean (Fig. 6).

Units: x = E/<E> is a pure number; ``mean`` is in the energy unit of the input.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class Histogram(NamedTuple):
    x: np.ndarray        # bin centres of E/<E>
    density: np.ndarray  # normalised: sum(density * diff(edges)) = 1
    mean: float          # <E> over E > 0 [energy units]
    edges: np.ndarray


def scaled_histogram(energies, bins: int = 30, xmax: float = 8.0) -> Histogram:
    """Histogram of x = E/<E> over E > 0: ``bins`` equal bins on [0, xmax] and, if any x is
    larger, one wide last bin up to max x; the density integrates to 1."""
    e = np.asarray(energies, float)
    e = e[np.isfinite(e) & (e > 0)]
    if e.size == 0:
        raise ValueError("no contact with positive energy")
    mean = float(e.mean())
    x = e / mean
    top = max(xmax, float(x.max()))
    # uniform bins up to xmax, one wide last bin for the tail so nothing is dropped
    edges = np.linspace(0.0, xmax, bins + 1)
    if top > xmax:
        edges = np.append(edges, top * (1 + 1e-12))
    hist, edges = np.histogram(x, bins=edges, density=True)
    centres = 0.5 * (edges[1:] + edges[:-1])
    return Histogram(centres, hist, mean, edges)
