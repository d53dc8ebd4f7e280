# SPDX-License-Identifier: GPL-2.0-only
"""Snapshots of the crumpling membrane (Fig. 1 of the paper): a contact sheet.

The pictures themselves come from LAMMPS ``dump image`` (PNG files, e.g.
``dump img all image 2000000 snap.*.png type diameter view 0 0`` for top views and
``view 90 0`` for side views); this module only arranges the PNGs found in a folder into one
figure (``matplotlib.image``), in file-name order (the step number, if present, orders
numerically), with the file names as captions. The paper shows t = 200, 500, 700, top (above)
and side (below) views.

Command line::

    python3 -m membrane.figures.snapshots FOLDER --out DIR [--pattern "snap*.png"] [--columns 3]
"""

from __future__ import annotations

import argparse
import glob
import os
import re
import sys
from typing import List

import matplotlib.image as mpimg

from ..io.output import plt, run_cli, save_figure, write_json


def find(folder: str, pattern: str = "*.png") -> List[str]:
    """PNG files of ``folder`` matching ``pattern``, ordered by the numbers in their names."""
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"snapshot folder not found: {folder}")

    def key(path):
        name = os.path.basename(path)
        return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]

    return sorted(glob.glob(os.path.join(folder, pattern)), key=key)


def contact_sheet(paths: List[str], out: str, name: str = "fig1", columns: int = 3) -> dict:
    if not paths:
        raise FileNotFoundError("no snapshot PNG found")
    columns = max(1, min(columns, len(paths)))
    rows = (len(paths) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 3.2 * rows), squeeze=False)
    for ax in axes.ravel():
        ax.axis("off")
    for ax, path in zip(axes.ravel(), paths):
        ax.imshow(mpimg.imread(path))
        ax.set_title(os.path.basename(path), fontsize=8)
    fig.tight_layout()
    files = save_figure(fig, out, name)
    data = {"figure": name, "inputs": {"snapshots": [os.path.abspath(p) for p in paths]},
            "numbers": {}, "fits": {}, "files": files,
            "notes": ["pictures from LAMMPS dump image; arranged only"]}
    write_json(data, out, name)
    return data


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--pattern", default="*.png")
    parser.add_argument("--columns", type=int, default=3)
    parser.add_argument("--out", default=".")
    parser.add_argument("--name", default="fig1")
    args = parser.parse_args(argv)

    def body():
        paths = [p for p in find(args.folder, args.pattern)
                 if os.path.abspath(os.path.dirname(p)) != os.path.abspath(args.out)
                 or not os.path.basename(p).startswith(args.name + ".")]
        data = contact_sheet(paths, args.out, args.name, args.columns)
        print(f"{args.name}: {len(data['inputs']['snapshots'])} snapshots")

    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
