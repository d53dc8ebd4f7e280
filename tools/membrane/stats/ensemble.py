# SPDX-License-Identifier: GPL-2.0-only
"""One figure's numbers over an ensemble of runs (seeds): mean, spread and 95% CI of the mean.

A crumple is chaotic: one trajectory of a small sheet settles no number (its round-off moves
fig4's exponent by more than its fit's CI). ``examples/run_figure.sh figN quick --seeds "..."``
runs the deck once per seed (``-var seed S``, the z noise of membrane/sheet) and makes the
figure of each; this module reads those figure JSONs (``figN.json`` of :mod:`membrane.figures.make`)
and writes the ensemble's:

- for every number that all members have: ``value`` = the mean over the n members,
  ``ci`` = the 95% confidence interval of the mean, mean ± t(0.975, n - 1) s / √n (Student t;
  s the sample standard deviation), ``sd`` = s, ``values`` = the members' values in order, and
  the paper's value as the members give it;
- numbers that some member lacks are listed in ``missing`` (a fit that failed on a seed);
- members whose labels carry a measured value (fig6: ``<x²> at φ = 0.05 (target 0.04)``) are
  matched by the target: the label becomes ``<x²> at φ ≈ 0.04``.

The plot shows each number in its own panel: the members (dots), the mean and its 95% CI (a
band), and the paper's value (a dashed line). With ``--curves`` (the members' curves on one grid,
:mod:`membrane.stats.curves`; ``python3 -m membrane.workflow.runs curves`` writes them from the
runs, examples/run_figure.sh --seeds does so for fig4: F/(Y_s W) against φ per W) a first row
shows, per curve, every member's curve, their median and their 16–84 % band; the JSON then
names the curves file (``curves``).

Command line::

    python3 -m membrane.stats.ensemble fig4 seeds/*/fig4/fig4.json --out results/ensemble \
        [--curves results/ensemble/curves.json]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from typing import Dict, List, Optional, Sequence

import numpy as np
from scipy import stats

from ..io.output import plt, run_cli, save_figure, write_json
from . import curves as ensemble_curves

_TARGET = re.compile(r" = [-+0-9.eE]+ \(target ([-+0-9.eE]+)\)")


def label(name: str) -> str:
    """A number's label with a measured value in it replaced by its target (see above)."""
    return _TARGET.sub(r" ≈ \1", name)


def mean_ci(values: Sequence[float], level: float = 0.95) -> Dict[str, object]:
    """Mean, sample standard deviation and the Student-t CI of the mean of ``values``."""
    x = np.asarray(values, float)
    n = x.size
    mean = float(x.mean())
    if n < 2:
        return {"value": mean, "sd": None, "ci": None, "n": n}
    sd = float(x.std(ddof=1))
    half = float(stats.t.ppf(0.5 + level / 2.0, n - 1)) * sd / math.sqrt(n)
    return {"value": mean, "sd": sd, "ci": [mean - half, mean + half], "n": n}


def aggregate(members: Sequence[dict], names: Optional[Sequence[str]] = None) -> dict:
    """The ensemble JSON of figure JSONs ``members`` (``names``: how to call each member)."""
    if not members:
        raise ValueError("an ensemble needs at least one member")
    numbers = [{label(k): v for k, v in (m.get("numbers") or {}).items()} for m in members]
    keys = [k for k in numbers[0] if all(k in n for n in numbers)]
    missing = sorted({k for n in numbers for k in n} - set(keys))
    out: Dict[str, dict] = {}
    for k in keys:
        vals = [n[k].get("value") for n in numbers]
        if any(v is None or not np.isfinite(v) for v in vals):
            missing.append(k)
            continue
        first = numbers[0][k]
        entry = mean_ci(vals)
        entry.update(values=[float(v) for v in vals], paper=first.get("paper"),
                     unit=first.get("unit", ""),
                     note=f"mean of {len(vals)} runs (seeds), 95% CI of the mean (Student t)")
        out[k] = entry
    return {"figure": members[0].get("figure"),
            "ensemble": {"n": len(members),
                         "members": list(names) if names else list(range(len(members)))},
            "numbers": out, "missing": missing,
            "notes": ["ensemble over seeds: see membrane.stats.ensemble"]}


def figure(data: dict, out: str, name: str, curves: Optional[dict] = None) -> List[str]:
    """One panel per number: members, mean with its 95% CI band, the paper's value; with
    ``curves`` (a curves file of :mod:`membrane.stats.curves`) a first row with one panel per
    curve: every member's curve, their median and 16–84 % band."""
    nums = data["numbers"]
    k = max(len(nums), 1)
    cols = min(4, k)
    rows = (k + cols - 1) // cols
    labels = list(curves["curves"]) if curves else []
    top = 1 if labels else 0
    cols = max(cols, len(labels))
    fig = plt.figure(figsize=(3.2 * cols, 2.4 * rows + 3.6 * top))
    grid = fig.add_gridspec(rows + top, cols, height_ratios=[1.5] * top + [1.0] * rows)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    span = cols // max(len(labels), 1)
    for j, lab in enumerate(labels):
        ax = fig.add_subplot(grid[0, j * span:(j + 1) * span])
        entry = curves["curves"][lab]
        ensemble_curves.draw(ax, entry, colors[j % len(colors)], curves.get("y", ""))
        ax.set_title(f"{lab}: {curves.get('y', 'y')} of every run, "
                     f"{ensemble_curves.BAND_TEXT} (grid {curves.get('step', '')})", fontsize=8)
        ax.set_xlabel(curves.get("x", "x"), fontsize=7)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=6, loc="upper left")
    axes = np.array([[fig.add_subplot(grid[top + r, c]) for c in range(cols)]
                     for r in range(rows)])
    for ax, (key, n) in zip(axes.flat, nums.items()):
        vals = np.asarray(n["values"], float)
        ax.plot(np.arange(vals.size), vals, "o", color="0.3", ms=4, label="runs")
        ax.axhline(n["value"], color="C0", label="mean")
        if n.get("ci"):
            ax.axhspan(n["ci"][0], n["ci"][1], color="C0", alpha=0.25, label="95% CI")
        if isinstance(n.get("paper"), (int, float)):
            ax.axhline(n["paper"], color="C3", ls="--", label="paper")
        ax.set_title(key, fontsize=8)
        ax.set_xticks(np.arange(vals.size))
        ax.set_xlabel("run (seed)", fontsize=7)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(nums):]:
        ax.axis("off")
    if nums:
        axes.flat[0].legend(fontsize=6)
    fig.suptitle(f"{data.get('figure')}: {data['ensemble']['n']} runs", fontsize=9)
    fig.tight_layout()
    return save_figure(fig, out, name)


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("fig", help="the figure, e.g. fig4 (the output's name)")
    parser.add_argument("json", nargs="+", help="the members' figure JSONs")
    parser.add_argument("--out", required=True)
    parser.add_argument("--curves", default=None,
                        help="the members' curves (membrane.stats.curves; e.g. curves.json of "
                             "python3 -m membrane.workflow.runs curves): drawn in a first row")
    args = parser.parse_args(argv)

    def body():
        members = []
        for path in args.json:
            with open(path, encoding="utf-8") as handle:
                members.append(json.load(handle))
        names = [os.path.basename(os.path.dirname(os.path.dirname(os.path.abspath(p))))
                 for p in args.json]
        data = aggregate(members, names)
        curves = None
        if args.curves:
            with open(args.curves, encoding="utf-8") as handle:
                curves = json.load(handle)
            if curves.get("members") != names:
                raise ValueError(f"{args.curves}: its members {curves.get('members')} are not "
                                 f"the ensemble's {names}")
        data["files"] = [os.path.basename(f) for f in figure(data, args.out, args.fig, curves)]
        if curves:
            data["curves"] = {"file": os.path.relpath(os.path.abspath(args.curves),
                                                      os.path.abspath(args.out)),
                              "band": ensemble_curves.BAND_TEXT}
        write_json(data, args.out, args.fig)
        for k, n in data["numbers"].items():
            ci = n["ci"]
            print(f"{k}: {n['value']:.4g}" + (f" [{ci[0]:.4g}, {ci[1]:.4g}]" if ci else "") +
                  f" (n = {n['n']})")
        return data

    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
