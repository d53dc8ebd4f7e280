"""Ridges at an early stage of crumpling (Fig. 3 of the paper).

Three maps over the sheet's reference (flat) coordinates, at one snapshot (paper: t = 400):
(A) the sites of strong local bending, p < 0.6, with p = (1/3) sum_i (l_i^n . l_i^m)/(l_i^n l_i^m)
(Eq. 1, dimensionless; 1 on a flat sheet); (B) the sites of highest beam energy E_b (per-atom
bond energy); (C) the sites of highest contact energy E_s (per-atom pair energy). The top-sets
of (B) and (C) have as many sites as (A) (or ``--fraction`` of the sites). That they mark the
same ridges is measured by the overlap |A and B|/|A| (etc.) and the Jaccard index
|A and B|/|A or B|, against the value for unrelated sets of the same size (the set fraction f).

Inputs: an atom dump (``dump custom ... id type x y z c_bend c_eb c_es``; columns configurable),
``compute membrane/bending`` (p), ``compute pe/atom bond`` (E_b), ``compute pe/atom pair`` (E_s).
Reference coordinates: the first snapshot of the dump, or a data file (``--data``, through
MDAnalysis). Lengths in d.

Command line::

    python3 -m membrane.ridges dump.ridges --step 4000000 --out DIR [--data data.sheet]
        [--p c_bend] [--eb c_eb] [--es c_es] [--pmax 0.6]
"""

from __future__ import annotations

import argparse
import sys
from typing import Dict, List, Optional

import numpy as np

from .common import number, plt, run_cli, save_figure, write_json
from .dumps import read_atom_dump, read_data


def top_set(values: np.ndarray, size: int) -> np.ndarray:
    """Boolean mask of the ``size`` largest values (values <= 0 never included)."""
    mask = np.zeros(values.size, bool)
    if size <= 0:
        return mask
    order = np.argsort(values)[::-1][:size]
    order = order[values[order] > 0]
    mask[order] = True
    return mask


def overlaps(sets: Dict[str, np.ndarray]) -> Dict[str, Dict[str, float]]:
    """Pairwise |a and b|/|a|, Jaccard, and the chance level |b|/N for each pair of sets."""
    names = list(sets)
    out = {}
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            sa, sb = sets[a], sets[b]
            inter = int(np.sum(sa & sb))
            union = int(np.sum(sa | sb))
            out[f"{a}&{b}"] = {
                "of_first": inter / max(int(sa.sum()), 1),
                "jaccard": inter / max(union, 1),
                "chance": float(sb.sum()) / sb.size,
            }
    allthree = np.logical_and.reduce(list(sets.values()))
    out["all"] = {"of_first": float(allthree.sum()) / max(int(sets[names[0]].sum()), 1)}
    return out


def analyse(frame, reference, pcol="c_bend", ebcol="c_eb", escol="c_es", pmax=0.6,
            fraction: Optional[float] = None):
    p = frame[pcol]
    eb = frame[ebcol]
    es = frame[escol]
    n = p.size
    setA = p < pmax
    size = int(round(fraction * n)) if fraction else int(setA.sum())
    if fraction:
        setA = top_set(1.0 - p + 1e-300, size)
    sets = {"p": setA, "E_b": top_set(eb, size), "E_s": top_set(es, size)}
    return {"sets": sets, "size": size, "n": n, "overlap": overlaps(sets),
            "ref": reference, "p": p, "E_b": eb, "E_s": es}


def figure(res, out, name="fig3", inputs=None, step=None, pmax=0.6):
    x, y = res["ref"]
    # fixed margins: the equal-aspect panels shrink inside them, so the x labels stay in the
    # picture (tight_layout, and constrained layout depending on the dpi, cut them off)
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.6), sharex=True, sharey=True)
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.14, top=0.86, wspace=0.12)
    titles = {"p": f"(A) local bending p < {pmax}", "E_b": r"(B) highest beam energy $E_b$",
              "E_s": r"(C) highest contact energy $E_s$"}
    for ax, key, cmap in zip(axes, ("p", "E_b", "E_s"), ("viridis_r", "magma", "magma")):
        ax.scatter(x, y, s=2, color="0.88", linewidths=0)
        m = res["sets"][key]
        ax.scatter(x[m], y[m], s=6, c=res[key][m], cmap=cmap, linewidths=0)
        ax.set_title(titles[key], fontsize=10)
        ax.set_xlabel("reference x [d]")
        ax.set_aspect("equal")
    axes[0].set_ylabel("reference y [d]")
    ov = res["overlap"]
    fig.suptitle(f"step {step}: top-sets of {res['size']} of {res['n']} sites; overlap with (A): "
                 f"E_b {ov['p&E_b']['of_first']:.2f}, E_s {ov['p&E_s']['of_first']:.2f} "
                 f"(chance {ov['p&E_b']['chance']:.2f})", fontsize=9)
    paths = save_figure(fig, out, name)
    numbers = {
        "overlap p<0.6 with top E_b": number(ov["p&E_b"]["of_first"],
                                              note=f"chance {ov['p&E_b']['chance']:.3f}; paper: "
                                                   "same ridges (qualitative)"),
        "overlap p<0.6 with top E_s": number(ov["p&E_s"]["of_first"],
                                              note=f"chance {ov['p&E_s']['chance']:.3f}"),
        "overlap top E_b with top E_s": number(ov["E_b&E_s"]["of_first"]),
        "top-set size / sites (p<0.6 fraction by default)": number(res["size"] / max(res["n"], 1)),
    }
    data = {"figure": name, "inputs": {**(inputs or {}), "step": step, "sites": res["n"]},
            "numbers": numbers, "fits": {}, "overlap": ov, "files": paths, "notes": []}
    write_json(data, out, name)
    return data


def reference_xy(frames, data: Optional[str] = None):
    """Reference (flat) x, y per atom id: from a data file or the first dump snapshot."""
    if data:
        d = read_data(data)
        return d.atoms["id"], d.atoms["x"], d.atoms["y"]
    f0 = frames[0]
    return f0["id"], f0["x"], f0["y"]


def pick(frames, step: Optional[int]):
    if step is None:
        return frames[-1]
    return min(frames, key=lambda f: abs(f.step - step))


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump")
    parser.add_argument("--step", type=int, default=None, help="snapshot nearest this step "
                        "(default: the last)")
    parser.add_argument("--data", default=None, help="data file for reference coordinates")
    parser.add_argument("--p", default="c_bend")
    parser.add_argument("--eb", default="c_eb")
    parser.add_argument("--es", default="c_es")
    parser.add_argument("--pmax", type=float, default=0.6)
    parser.add_argument("--fraction", type=float, default=None,
                        help="top-set size as a fraction of the sites (default: |p < pmax|)")
    parser.add_argument("--out", default=".")
    parser.add_argument("--name", default="fig3")
    args = parser.parse_args(argv)

    def body():
        frames = read_atom_dump(args.dump)
        if not frames:
            raise ValueError(f"{args.dump}: no snapshot")
        frame = pick(frames, args.step)
        ids, rx, ry = reference_xy(frames, args.data)
        lookup = dict(zip(ids.tolist(), range(len(ids))))
        try:
            idx = np.array([lookup[i] for i in frame["id"].tolist()])
        except KeyError as err:
            raise ValueError(f"atom {err} of the dump is not in the reference") from None
        res = analyse(frame, (rx[idx], ry[idx]), args.p, args.eb, args.es, args.pmax,
                      args.fraction)
        data = figure(res, args.out, args.name, {"dump": args.dump}, frame.step, args.pmax)
        for k, v in data["numbers"].items():
            print(f"{k}: {v['value']}")

    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
