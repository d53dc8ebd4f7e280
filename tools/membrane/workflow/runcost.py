# SPDX-License-Identifier: GPL-2.0-only
"""The cost of the committed runs, read from their logs (examples/README.md's cost table).

For every log of ``examples/*/results/full/`` (or the logs given), the runs of the log with
steps (:mod:`membrane.io.runlog`, one summary per ``run``) are summed:

- steps S, loop time T (s of wall time), ranks P, atoms N (of the last run);
- cost c = P T / (N S), in ns per atom-step of one core (the machine's total core time per
  atom and step: 2 ranks that wait on each other count twice);
- the share of each of LAMMPS's timer sections in T (Pair, Bond, Neigh, Comm, Modify, the
  rest), the steps per neighbor list build S / builds, the dangerous builds;
- CPU use: LAMMPS's own per-rank figure, weighted by loop time (below 100 the run shared its
  core with other processes: its wall time is then not the machine's cost).

A log holds the pieces of a run that went into it: a run continued from a restart file has
the later pieces' logs beside it (``log.resume1.lammps``), each read on its own; cmd.txt has
the commands and the wall time of the whole run.

Command line::

    python3 -m membrane.workflow.runcost [--root examples] [LOG ...]   # the markdown table
    python3 -m membrane.workflow.runcost --check examples/README.md   # is its table this one?
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Dict, List, Optional

from membrane.io.runlog import open_log, run_summaries

SECTIONS = ["Pair", "Bond", "Neigh", "Comm", "Modify"]
BEGIN = "<!-- runcost: begin (python3 -m membrane.workflow.runcost; do not edit by hand) -->"
END = "<!-- runcost: end -->"


def log_cost(path: str) -> Optional[Dict]:
    """The summed cost of the runs with steps in one log (the module's list); None if it
    has none."""
    runs = [r for r in run_summaries(open_log(path)) if r["steps"] > 0 and "sections" in r]
    if not runs:
        return None
    steps = sum(r["steps"] for r in runs)
    loop = sum(r["loop_time"] for r in runs)
    procs = runs[-1]["procs"]
    atoms = runs[-1]["atoms"]
    threads = runs[-1].get("threads", 1)
    sections = {name: sum(r["sections"].get(name, 0.0) for r in runs) for name in SECTIONS}
    builds = sum(r.get("neighbor_builds", 0) for r in runs)
    cpu = [(r["cpu_use"], r["loop_time"]) for r in runs if "cpu_use" in r]
    return {"log": path, "steps": steps, "loop_time": loop, "procs": procs, "threads": threads,
            "atoms": atoms, "ns_per_atom_step_core": procs * threads * loop * 1e9 / (atoms * steps),
            "share": {k: v / loop for k, v in sections.items()},
            "steps_per_build": steps / builds if builds else None,
            "dangerous_builds": sum(r.get("dangerous_builds", 0) for r in runs),
            "cpu_use": sum(c * t for c, t in cpu) / sum(t for _, t in cpu) if cpu else None}


def committed_logs(root: str) -> List[str]:
    """The logs of the committed full runs below root (examples/): results/full/*log*."""
    out = []
    for fig in sorted(os.listdir(root)):
        full = os.path.join(root, fig, "results", "full")
        if not os.path.isdir(full):
            continue
        for name in sorted(os.listdir(full)):
            if "log" in name and (name.endswith(".lammps") or name.endswith(".lammps.gz")):
                out.append(os.path.join(full, name))
    return out


def table(costs: List[Dict], root: str) -> str:
    """The markdown table of the costs (paths relative to root's parent)."""
    base = os.path.dirname(os.path.abspath(root))
    head = ("| log | ranks x threads | atoms | steps | loop time [s] | ns per atom-step, core "
            "| " + " | ".join(SECTIONS) + " | rest | steps per build | dangerous builds | "
            "CPU use % |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for c in costs:
        share = c["share"]
        rest = 1.0 - sum(share.values())
        lines.append("| %s | %d x %d | %d | %d | %.0f | %.0f | %s | %.0f %% | %s | %d | %s |" % (
            os.path.relpath(os.path.abspath(c["log"]), base), c["procs"], c["threads"],
            c["atoms"], c["steps"], c["loop_time"], c["ns_per_atom_step_core"],
            " | ".join("%.1f %%" % (100 * share[k]) for k in SECTIONS), 100 * rest,
            "-" if c["steps_per_build"] is None else "%.0f" % c["steps_per_build"],
            c["dangerous_builds"], "-" if c["cpu_use"] is None else "%.1f" % c["cpu_use"]))
    return "\n".join(lines) + "\n"


def block(root: str) -> str:
    costs = [c for c in (log_cost(p) for p in committed_logs(root)) if c]
    return BEGIN + "\n" + table(costs, root) + END


def embedded(text: str) -> Optional[str]:
    """The table between the markers of a document, or None."""
    if BEGIN not in text or END not in text:
        return None
    return text[text.index(BEGIN):text.index(END) + len(END)]


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="membrane.workflow.runcost",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("logs", nargs="*", help="logs (default: the committed full runs of --root)")
    ap.add_argument("--root", default="examples")
    ap.add_argument("--check", metavar="DOC",
                    help="exit 1 unless DOC's table (between the markers) is today's")
    ap.add_argument("--write", metavar="DOC", help="replace DOC's table (between the markers)")
    args = ap.parse_args(argv)
    if args.logs:
        print(table([c for c in (log_cost(p) for p in args.logs) if c], args.root), end="")
        return 0
    new = block(args.root)
    for doc in (args.check, args.write):
        if doc is None:
            continue
        with open(doc, encoding="utf-8") as handle:
            text = handle.read()
        old = embedded(text)
        if old is None:
            print("runcost: %s has no table between the markers %s ... %s" % (doc, BEGIN, END),
                  file=sys.stderr)
            return 2
        if doc == args.check:
            if old != new:
                print("runcost: the cost table of %s is not the logs' (regenerate it with "
                      "--write)" % doc, file=sys.stderr)
                return 1
        else:
            with open(doc, "w", encoding="utf-8") as handle:
                handle.write(text.replace(old, new))
        return 0
    print(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
