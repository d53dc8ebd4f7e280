# SPDX-License-Identifier: GPL-2.0-only
"""The curves of an ensemble's runs (seeds) on one grid, and their band.

An ensemble (:mod:`membrane.stats.ensemble`) sums each run up in numbers; a figure's curves show
what those numbers come from. Each member (one run, one seed) gives, per curve (fig4: one per
sheet width W), y at its thermo rows x (fig4: x = φ, y = F/(Y_s W), both dimensionless).

- :func:`collect` puts every member's curve of one label on a common grid: x from the largest
  of the members' first x to the smallest of their last x (the range every member covers) in
  steps of ``step``, the grid's points at multiples of ``step``; y interpolated linearly in x
  between the member's rows (``numpy.interp``; rows with a non-finite x or y left out) and
  rounded to ``digits`` significant digits, so that the committed file stays small (fig4's
  quick ensemble: 8 seeds, 2 widths, step 0.005 in φ, 3 digits).
- :func:`band`: at each grid point the median and the 16th and 84th percentiles of the members'
  y (``numpy.percentile``, linear between order statistics: with 8 members the 16th lies between
  the 2nd and 3rd lowest): the central 68 % of the seeds, what ±1 standard deviation covers for
  a normal spread.
- :func:`draw`: on one panel every member's curve (a thin line), the median (a thick line) and
  the 16–84 % band (shaded), log y.

The curves file (``curves.json`` beside the ensemble's ``figN.json``): ``figure``, ``x`` and
``y`` (what the axes are), ``step``, ``digits``, ``members`` (their names, in order) and
``curves``: label -> {``x``: the grid, ``y``: member -> its y on the grid}. :func:`dumps` writes
it one curve per line.
"""

from __future__ import annotations

import json
from typing import Dict, List, Mapping, Sequence, Tuple

import numpy as np

BAND = (16.0, 84.0)       # percentiles of the members' spread (the central 68 %)
BAND_TEXT = "median and 16–84 % of the seeds"


def _round(values: np.ndarray, digits: int) -> List[float]:
    return [float(f"{v:.{digits}g}") for v in values]


def collect(members: Mapping[str, Mapping[str, Tuple[Sequence[float], Sequence[float]]]],
            step: float, digits: int = 4) -> Dict[str, Dict]:
    """label -> {"x": grid, "y": {member: y on the grid}} of ``members`` (member -> label ->
    (x, y)); a label that some member lacks is left out. See the module docstring."""
    names = list(members)
    if not names:
        raise ValueError("an ensemble's curves need at least one member")
    labels = [k for k in members[names[0]] if all(k in members[n] for n in names)]
    out: Dict[str, Dict] = {}
    for label in labels:
        rows = {}
        for n in names:
            x, y = (np.asarray(v, float) for v in members[n][label])
            ok = np.isfinite(x) & np.isfinite(y)
            order = np.argsort(x[ok], kind="stable")
            rows[n] = (x[ok][order], y[ok][order])
        lo = max(r[0][0] for r in rows.values())
        hi = min(r[0][-1] for r in rows.values())
        k0, k1 = int(np.ceil(lo / step - 1e-9)), int(np.floor(hi / step + 1e-9))
        if k1 <= k0:
            raise ValueError(f"{label}: the members' x ranges do not overlap")
        grid = np.round(np.arange(k0, k1 + 1) * step, 10)
        out[label] = {"x": [float(v) for v in grid],
                      "y": {n: _round(np.interp(grid, *rows[n]), digits) for n in names}}
    return out


def band(entry: Mapping) -> Dict[str, np.ndarray]:
    """The median and the 16th and 84th percentiles over the members of one curve entry
    ({"x", "y": member -> values}) at each grid point."""
    y = np.array([entry["y"][n] for n in entry["y"]], float)
    lo, hi = np.percentile(y, BAND, axis=0)
    return {"x": np.asarray(entry["x"], float), "median": np.median(y, axis=0), "lo": lo,
            "hi": hi}


def draw(ax, entry: Mapping, color: str, ylabel: str = "") -> None:
    """Every member's curve thin, the median thick, the 16–84 % band shaded (log y; values
    <= 0, no contact yet, are not drawn)."""
    b = band(entry)
    x = b["x"]
    n = len(entry["y"])
    for k, name in enumerate(entry["y"]):
        ax.plot(x, entry["y"][name], "-", color="0.45", lw=0.6, alpha=0.8,
                label=f"each seed ({n} runs)" if k == 0 else "_nolegend_")
    ax.fill_between(x, b["lo"], b["hi"], color=color, alpha=0.3, lw=0,
                    label="16–84 % of the seeds")
    ax.plot(x, b["median"], "-", color=color, lw=2.0, label="median of the seeds")
    ax.set_yscale("log")
    if ylabel:
        ax.set_ylabel(ylabel, fontsize=7)


def dumps(data: Mapping) -> str:
    """The curves file's text: its fields, then one line per grid and per member's curve."""
    head = {k: v for k, v in data.items() if k != "curves"}
    lines = ["{" + json.dumps(head, ensure_ascii=False)[1:-1] + ', "curves": {']
    labels = list(data["curves"])
    for i, label in enumerate(labels):
        entry = data["curves"][label]
        lines.append(f'  {json.dumps(label, ensure_ascii=False)}: {{"x": {json.dumps(entry["x"])},')
        lines.append('   "y": {')
        names = list(entry["y"])
        for j, n in enumerate(names):
            end = "," if j + 1 < len(names) else ""
            lines.append(f'    {json.dumps(n)}: {json.dumps(entry["y"][n])}{end}')
        lines.append("  }}" + ("," if i + 1 < len(labels) else ""))
    lines.append("}}")
    return "\n".join(lines) + "\n"
