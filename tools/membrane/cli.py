# SPDX-License-Identifier: GPL-2.0-only
"""The ``membrane`` command: one entry point with a subcommand per figure of the registry and
per command module of the package.

    membrane fig4 FOLDER [--out DIR] [--variant quick] [--analysis DIR]   # one figure (REGISTRY)
    membrane stiffness --log log.W40.lammps 40 ...       # a module's own command line
    membrane --help                                      # every subcommand, one line each

The figure subcommands are generated from :data:`membrane.figures.make.REGISTRY` (id, title):
each makes that figure from a folder of run outputs with the inputs its registry entry plans
(the folder's ``analysis[.variant].json``), into ``FOLDER/results`` by default. The other
subcommands hand the rest of the command line to the module's ``main(argv)`` (:data:`COMMANDS`);
the console scripts ``membrane-<name>`` of tools/pyproject.toml remain as their aliases. The
top layer of the package (tests/static/check_layers.py): it may import every layer.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import os
import sys
from typing import Dict, List, Optional

# subcommand -> module with main(argv); loaded only when it runs (matplotlib and MDAnalysis
# are slow to import)
COMMANDS: Dict[str, str] = {
    "mda": "membrane.mda",
    "thermo": "membrane.io.thermo",
    "params": "membrane.io.params",
    "dumps": "membrane.io.dumps",
    "dumpreader": "membrane.io.dumpreader",
    "fits": "membrane.stats.fits",
    "ensemble": "membrane.stats.ensemble",
    "ensemble-compare": "membrane.stats.ensemble_compare",
    "bending": "membrane.measures.bending",
    "heightfield": "membrane.measures.heightfield",
    "contact-energies": "membrane.measures.contact_energies",
    "ridges": "membrane.measures.ridges",
    "ridge-network": "membrane.measures.ridge_network",
    "contacts": "membrane.measures.contacts",
    "wrinkles": "membrane.measures.wrinkles",
    "stiffness": "membrane.measures.stiffness",
    "energy": "membrane.measures.energy",
    "work-split": "membrane.measures.work_split",
    "figures": "membrane.figures.make",
    "snapshots": "membrane.figures.snapshots",
    "runs": "membrane.workflow.runs",
    "report": "membrane.workflow.report",
    "calibration": "membrane.workflow.calibration",
    "ratescan": "membrane.workflow.ratescan",
    "qs-ensemble": "membrane.workflow.qsensemble",
    "runlog": "membrane.io.runlog",
    "run-cost": "membrane.workflow.runcost",
}


def _summary(module: str) -> str:
    """The first line of a module's docstring, read from its file (no import)."""
    spec = importlib.util.find_spec(module)
    if spec is None or not spec.origin:
        return ""
    with open(spec.origin, encoding="utf-8") as handle:
        text = handle.read()
    start = text.find('"""')
    return text[start + 3:].split("\n", 1)[0].strip() if start >= 0 else ""


def figure_command(fig: str, argv: List[str]) -> int:
    """``membrane <fig> FOLDER [--out DIR] [--variant V] [--analysis DIR]``: make one figure
    of the registry (its analysis files from DIR, by default from FOLDER)."""
    from .figures import make

    entry = make.REGISTRY[fig]
    parser = argparse.ArgumentParser(prog=f"membrane {fig}", description=f"{entry.title} "
                                     f"(paper: {entry.claim}). Inputs: {entry.inputs}.")
    parser.add_argument("folder", help="the run's outputs (and the figure's analysis*.json)")
    parser.add_argument("--out", default=None, help="default: FOLDER/results")
    parser.add_argument("--variant", default=None, help="e.g. quick: analysis.quick.json first")
    parser.add_argument("--analysis", default=None, metavar="DIR",
                        help="take analysis*.json from DIR (e.g. examples/fig2), not FOLDER")
    args = parser.parse_args(argv)
    out = args.out or os.path.join(args.folder, "results")
    try:
        cfg = make.config(args.analysis, args.variant) if args.analysis else None
        data = entry.make(args.folder, out, cfg, variant=args.variant)
    except make.FigureSkipped as why:
        print(f"{fig}: skipped: {why}", file=sys.stderr)
        return 1
    except (OSError, ValueError, RuntimeError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    for name, n in (data.get("numbers") or {}).items():
        print(f"{name}: {n.get('value')}")
    return 0


def subcommands() -> Dict[str, str]:
    """Every subcommand and its one-line help: the registry's figures, then COMMANDS."""
    from .figures.make import REGISTRY

    out = {fig: f"make {fig}: {entry.title}" for fig, entry in REGISTRY.items()}
    out.update({name: _summary(module) for name, module in COMMANDS.items()})
    return out


def main(argv: Optional[List[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    names = subcommands()
    if not argv or argv[0] in ("-h", "--help"):
        width = max(len(n) for n in names)
        print(__doc__.strip().splitlines()[0] + "\n\nsubcommands:")
        for name, summary in names.items():
            print(f"  {name:<{width}}  {summary}")
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in names:
        print(f"membrane: unknown subcommand {name!r} (membrane --help lists them)",
              file=sys.stderr)
        return 2
    if name not in COMMANDS:
        return figure_command(name, rest)
    module = importlib.import_module(COMMANDS[name])
    return int(module.main(rest) or 0)


if __name__ == "__main__":
    sys.exit(main())
