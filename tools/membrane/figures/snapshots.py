# SPDX-License-Identifier: GPL-2.0-only
"""Snapshots of the crumpling membrane (Fig. 1 of the paper): a contact sheet.

The pictures themselves come from LAMMPS ``dump image`` (PNG files written by
``examples/fig1/in.fig1``: ``write_dump all image snap<k>_<view>_<stage>.png v_pcolor type view
0 0 zoom Z ... amap 0.4 1.0 ca 0.0 2 min red max lightblue``, top views k = 1-3, side views
``view 90 -90`` k = 4-6); this module arranges the PNGs found in a folder into one figure, in
file-name order (the step number, if present, orders numerically). The paper shows t = 200,
500, 700, top (above) and side (below) views.

With the run's log (``--log``, plain or .gz) every panel is placed in lengths of d, all panels on
one scale, with the cube drawn and a title from the deck's ``FIG1 STAGE`` line (t = step × dt,
X, φ = ``f_box[11]`` of the thermo row at that step) and a colour bar of p (the deck's colour map,
read from the echoed ``write_dump`` line). The scale: LAMMPS's orthographic image (image.cpp,
``persp 0``) has a pixel of width 2 L_max / (H zoom) (L_max the largest side of the box, H the
height in pixels), centred on the box's centre; the deck's box is shrink-wrapped (``boundary s
s s``: the extent of the sphere centres) and its zoom is ``Z = c L_max/(L_max + 1)`` (the echoed
``variable zoom equal c*v_L/(v_L+1.0)``), so L_max = Z/(c − Z), read back from the zoom of each
echoed ``write_dump`` line. The cube (side X, centred on the origin) is drawn centred on the
picture's centre (the centre of the spheres' extent): exact along an axis over which the sheet
spans the cube (extent ≥ X − 1.5 d: the sheet touches both walls), solid there; dashed along an
axis over which it does not (the log does not record where the sheet sits between those walls).
Without a log (or without these lines in it): the pictures as they are, file names as titles.

Command line::

    python3 -m membrane.figures.snapshots FOLDER --out DIR [--pattern "snap*.png"] [--columns 3]
        [--log LOG]
"""

from __future__ import annotations

import argparse
import glob
import os
import re
import sys
from typing import Dict, List, Optional

import matplotlib.image as mpimg
import numpy as np
from matplotlib import colors
from matplotlib.patches import Rectangle

from ..io import params, thermo
from ..io.output import number, plt, run_cli, save_figure, write_json

_STAGE = re.compile(r"^FIG1 STAGE (\w+) step (\d+) X (\S+) A/lambda \S+ minp (\S+) frac (\S+)(.*)$",
                    re.M)
# the stage line's counts over all sites and over the bulk (compute membrane/bending sites bulk)
_BULK = re.compile(r"\bsites (\S+) bulk_minp (\S+) bulk_frac (\S+) bulk_sites (\S+) band (\S+)")
THRESHOLD = 0.6   # the deck's compute membrane/bending threshold (the paper's Fig. 3A p < 0.6)
_DUMP = re.compile(r"^\s*write_dump\s+\S+\s+image\s+([^\s$]+\.png)\s.*?\bzoom\s+([0-9.eE+-]+)\s"
                   r".*?\bamap\s+(\S+)\s+(\S+)\s+ca\s+\S+\s+2\s+min\s+(\S+)\s+max\s+(\S+)", re.M)
_ZOOM = re.compile(r"^\s*variable\s+zoom\s+equal\s+([0-9.eE+-]+)\*v_L/\(v_L\+1(?:\.0*)?\)", re.M)
SPAN_TOL = 1.5   # d: an axis over which the sheet's extent is at least X - SPAN_TOL is spanned


def find(folder: str, pattern: str = "*.png") -> List[str]:
    """PNG files of ``folder`` matching ``pattern``, ordered by the numbers in their names."""
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"snapshot folder not found: {folder}")

    def key(path):
        name = os.path.basename(path)
        return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]

    return sorted(glob.glob(os.path.join(folder, pattern)), key=key)


def read_log(log: str) -> Dict[str, dict]:
    """Per picture file name (``snap1_top_wrinkle.png``): its stage, step, t, X, φ, min p, the
    fraction p < 0.6, the zoom, d per pixel, and the colour map (pmin, pmax, colours), from the
    deck's echoed lines in ``log``; empty if the log has none of them."""
    text = params.read_text(log)
    zoom_rule = _ZOOM.search(text)
    stages = {m.group(1): {"stage": m.group(1), "step": int(m.group(2)), "X": float(m.group(3)),
                           "minp": float(m.group(4)), "frac": float(m.group(5)),
                           **stage_counts(m.group(6), float(m.group(5)))}
              for m in _STAGE.finditer(text)}
    if not zoom_rule or not stages:
        return {}
    c = float(zoom_rule.group(1))
    try:
        dt = float(params.parse_params(text, log)["dt"])
    except (ValueError, KeyError):
        dt = None
    phi = {}
    try:
        table = thermo.read_series(log, allow_incomplete=True)
        if "Step" in table and "f_box[11]" in table:
            phi = dict(zip(np.asarray(table["Step"], int).tolist(),
                           np.asarray(table["f_box[11]"], float).tolist()))
    except ValueError:
        pass
    out = {}
    for m in _DUMP.finditer(text):
        name = m.group(1)
        stage = re.match(r"snap\d+_\w+?_(\w+)\.png$", name)
        if not stage or stage.group(1) not in stages:
            continue
        s = dict(stages[stage.group(1)])
        zoom = float(m.group(2))
        L = zoom / (c - zoom)
        s.update(file=name, zoom=zoom, L_max=L, t=s["step"] * dt if dt else None,
                 phi=phi.get(s["step"]), pmin=float(m.group(3)), pmax=float(m.group(4)),
                 cmin=m.group(5), cmax=m.group(6))
        out[name] = s    # the last echo of a file: the one with the numbers substituted
    return out


def stage_counts(rest: str, frac: float) -> Dict[str, float]:
    """The counts at the end of a ``FIG1 STAGE`` line: ``sites`` (the sites of the global
    values: those with a pair), the bulk's min p, fraction p < 0.6 and number of sites, the
    band (d): the bulk is the sites at least ``band`` from every wall at that step; the number
    of sites p < 0.6 overall (``low``, the line's ``frac`` x sites) and in the bulk
    (``bulk_low``). Empty for a log without them (a run before the deck printed them)."""
    m = _BULK.search(rest)
    if not m:
        return {}
    sites, bminp, bfrac, bsites, band = (float(v) for v in m.groups())
    return {"sites": sites, "bulk_minp": bminp, "bulk_frac": bfrac, "bulk_sites": bsites,
            "band": band, "low": int(round(frac * sites)), "bulk_low": int(round(bfrac * bsites))}


def stage_numbers(info: Dict[str, dict]) -> Dict[str, dict]:
    """fig1.json's numbers: per stage, the lowest p and the number of sites p < 0.6 over all
    sites and over the bulk (≥ band from every wall), where the log has the bulk counts."""
    out = {}
    seen = set()
    for s in sorted(info.values(), key=lambda s: s["step"]):
        if s["stage"] in seen or "bulk_sites" not in s:
            continue
        seen.add(s["stage"])
        when = f"t = {s['t']:g}" if s.get("t") is not None else f"step {s['step']}"
        key = f"{s['stage']} ({when})"
        out[f"{key}: min p, all sites"] = number(s["minp"], note=f"{s['sites']:.0f} sites")
        out[f"{key}: sites p<{THRESHOLD:g}, all"] = number(
            s["low"], note=f"of {s['sites']:.0f}")
        out[f"{key}: min p, bulk"] = number(
            s["bulk_minp"], note=f"sites ≥ {s['band']:g} d from every wall: {s['bulk_sites']:.0f}")
        out[f"{key}: sites p<{THRESHOLD:g}, bulk"] = number(
            s["bulk_low"],
            note=f"of {s['bulk_sites']:.0f} in the bulk; the rest of the sites p<{THRESHOLD:g} "
                 f"are in the wall band")
    return out


def _extent(img: np.ndarray) -> np.ndarray:
    """(width, height, x0, x1, y0, y1) in pixels of the non-white part of a picture."""
    rgb = img[..., :3].astype(float)
    if rgb.max() > 1.0:
        rgb = rgb / 255.0
    rows, cols = np.where(np.any(rgb < 0.97, axis=2))
    if rows.size == 0:
        return np.zeros(6)
    return np.array([cols.max() - cols.min() + 1, rows.max() - rows.min() + 1,
                     cols.min(), cols.max() + 1, rows.min(), rows.max() + 1], float)


def contact_sheet(paths: List[str], out: str, name: str = "fig1", columns: int = 3,
                  log: Optional[str] = None) -> dict:
    if not paths:
        raise FileNotFoundError("no snapshot PNG found")
    info = read_log(log) if log else {}
    placed = bool(info) and all(os.path.basename(p) in info for p in paths)
    columns = max(1, min(columns, len(paths)))
    rows = (len(paths) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns + (0.9 if placed else 0),
                                                     3.2 * rows), squeeze=False)
    panels = []
    images = [mpimg.imread(p) for p in paths]
    half = max(info[os.path.basename(p)]["X"] for p in paths) / 2 + 1.0 if placed else None
    for ax in axes.ravel():
        ax.axis("off")
    for ax, path, img in zip(axes.ravel(), paths, images):
        base = os.path.basename(path)
        if not placed:
            ax.imshow(img)
            ax.set_title(base, fontsize=8)
            panels.append({"file": base})
            continue
        s = info[base]
        h, w = img.shape[:2]
        px = 2.0 * s["L_max"] / (h * s["zoom"])          # d per pixel (image.cpp, persp 0)
        ax.axis("on")
        ax.imshow(img, extent=[-w * px / 2, w * px / 2, -h * px / 2, h * px / 2])
        ext = _extent(img)
        span = ext[:2] * px                              # the spheres' extent, d
        X = s["X"]
        spanned = [bool(e >= X - SPAN_TOL) for e in span]
        for k, (lo, hi) in enumerate(((-X / 2, X / 2),) * 2):
            style = "-" if spanned[k] else "--"
            if k == 0:
                ax.plot([lo, lo], [-X / 2, X / 2], style, color="k", lw=1.0, label="_cube")
                ax.plot([hi, hi], [-X / 2, X / 2], style, color="k", lw=1.0, label="_cube")
            else:
                ax.plot([-X / 2, X / 2], [lo, lo], style, color="k", lw=1.0, label="_cube")
                ax.plot([-X / 2, X / 2], [hi, hi], style, color="k", lw=1.0, label="_cube")
        ax.add_patch(Rectangle((-X / 2, -X / 2), X, X, fill=False, lw=0, gid="cube"))
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=6)
        view = "top" if "_top_" in base else "side" if "_side_" in base else ""
        t = f"t = {s['t']:.0f}, " if s["t"] is not None else f"step {s['step']}, "
        phi = f", φ = {s['phi']:.3f}" if s["phi"] is not None else ""
        low = (f"; p<{THRESHOLD:g}: {s['low']} sites, {s['bulk_low']} in the bulk"
               if "bulk_sites" in s else "")
        ax.set_title(f"{t}X = {X:.1f} d{phi}\n{s['stage']}, {view} view{low}", fontsize=8)
        panels.append({"file": base, "stage": s["stage"], "view": view, "step": s["step"],
                       "t": s["t"], "X": X, "phi": s["phi"], "d_per_pixel": px,
                       "extent": span.tolist(), "spans_cube": spanned})
    if placed:
        for ax in axes[:, 0]:
            ax.set_ylabel("d", fontsize=7)
        for ax in axes[-1, :]:
            ax.set_xlabel("d", fontsize=7)
        s0 = info[os.path.basename(paths[0])]
        cmap = colors.LinearSegmentedColormap.from_list(
            "pcolor", [colors.to_rgb(s0["cmin"]), colors.to_rgb(s0["cmax"])])
        sm = plt.cm.ScalarMappable(norm=colors.Normalize(s0["pmin"], s0["pmax"]), cmap=cmap)
        fig.tight_layout(rect=(0, 0, 0.9, 1))
        cax = fig.add_axes([0.92, 0.15, 0.02, 0.7])
        bar = fig.colorbar(sm, cax=cax, extend="min")
        bar.set_label(f"local bending p (Eq. 1; ≤ {s0['pmin']:g}: {s0['cmin']}, folded; "
                      f"1: flat)", fontsize=7)
    else:
        fig.tight_layout()
    files = save_figure(fig, out, name)
    notes = ["pictures from LAMMPS dump image"]
    checks = {}
    if placed:
        notes.append("placed in d on one scale (d per pixel = 2 L_max/(H zoom), L_max from the "
                     "deck's zoom); the cube drawn centred on the picture's centre: solid along "
                     "an axis the sheet spans, dashed where the log does not locate the walls")
        for p in panels:
            if p["view"] == "top":
                # the spheres' extent over the side: 1 when the sheet touches two opposite
                # walls (it does in every top view of the committed run): checks the scale
                checks[f"top-view extent / X at t = {p['t']:g}"] = max(p["extent"]) / p["X"]
    else:
        notes.append("arranged only (no run log: file names as titles)")
    data = {"figure": name, "inputs": {"snapshots": [os.path.abspath(p) for p in paths],
                                       **({"log": os.path.abspath(log)} if log else {})},
            "numbers": stage_numbers(info) if placed else {}, "fits": {}, "panels": panels, "checks": checks, "files": files, "notes": notes}
    write_json(data, out, name)
    return data


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--pattern", default="*.png")
    parser.add_argument("--columns", type=int, default=3)
    parser.add_argument("--log", default=None,
                        help="the run's log (titles, one scale, the cube, the colour bar)")
    parser.add_argument("--out", default=".")
    parser.add_argument("--name", default="fig1")
    args = parser.parse_args(argv)

    def body():
        paths = [p for p in find(args.folder, args.pattern)
                 if os.path.abspath(os.path.dirname(p)) != os.path.abspath(args.out)
                 or not os.path.basename(p).startswith(args.name + ".")]
        if args.log:
            params.read_text(args.log)   # a missing log: an error, not a silent fallback
        data = contact_sheet(paths, args.out, args.name, args.columns, args.log)
        print(f"{args.name}: {len(data['inputs']['snapshots'])} snapshots")

    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
