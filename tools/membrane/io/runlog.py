# SPDX-License-Identifier: GPL-2.0-only
"""The run summaries of a LAMMPS log: what LAMMPS prints after each ``run`` (its cost).

After the thermo table of a run LAMMPS prints a summary; this module reads one dict per run:

====================  ==============================================================
key                   from the log (units: seconds of wall time)
====================  ==============================================================
loop_time, procs,     ``Loop time of T on P procs for S steps with N atoms``
steps, atoms
cpu_use               ``C% CPU use with P MPI tasks x K OpenMP threads`` (per rank: CPU
                      time / wall time; below 100 the rank shared its core)
threads               K of that line
sections              the avg column of ``MPI task timing breakdown``: Pair, Bond, Neigh,
                      Comm, Output, Modify, Other (s, averaged over the ranks)
percent               its %total column
nlocal, nghost        ``Nlocal:``/``Nghost:`` ave, max, min (atoms per rank)
neighbors             ``Total # of neighbors``
neighbor_builds,      ``Neighbor list builds``, ``Dangerous builds`` (of this run)
dangerous_builds
====================  ==============================================================

A key is missing where the log does not print it (``timer off``, a 0-step run, a run that
was killed before its summary). The package's one reader of these lines: bench/bench_harness.py
and :mod:`membrane.workflow.runcost` read them here.

Command line::

    python3 -m membrane.io.runlog log.lammps[.gz]      # one line per run
"""

from __future__ import annotations

import argparse
import gzip
import re
import sys
from typing import Dict, List, Optional

LOOP = re.compile(r"^Loop time of\s+(\S+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+"
                  r"(\d+)\s+atoms", re.M)
CPU = re.compile(r"^(\S+)% CPU use with (\d+) MPI tasks x (\d+) OpenMP threads", re.M)
SECTION = re.compile(r"^(\w+)\s+\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S*)\s*\|\s*(\S+)\s*$",
                     re.M)
COUNTS = re.compile(r"^(Nlocal|Nghost):\s+(\S+) ave\s+(\S+) max\s+(\S+) min", re.M)
NEIGHBORS = re.compile(r"^Total # of neighbors = (\d+)", re.M)
BUILDS = re.compile(r"^Neighbor list builds = (\d+)", re.M)
DANGEROUS = re.compile(r"^Dangerous builds = (\d+)", re.M)


def open_log(path: str) -> str:
    """The text of a log, plain or gzipped."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", errors="replace") as handle:
        return handle.read()


def _first(pattern: re.Pattern, text: str) -> Optional[re.Match]:
    return pattern.search(text)


def run_summaries(text: str) -> List[Dict]:
    """One dict per run of the log (the module's table), in order."""
    loops = list(LOOP.finditer(text))
    out = []
    for n, m in enumerate(loops):
        # a run's summary ends where the next run's table begins, at the latest at the next
        # Loop time line
        end = loops[n + 1].start() if n + 1 < len(loops) else len(text)
        body = text[m.end():end]
        run: Dict = {"loop_time": float(m.group(1)), "procs": int(m.group(2)),
                     "steps": int(m.group(3)), "atoms": int(m.group(4))}
        c = _first(CPU, body)
        if c:
            run["cpu_use"] = float(c.group(1))
            run["threads"] = int(c.group(3))
        sections, percent = {}, {}
        for s in SECTION.finditer(body):
            name = s.group(1)
            if name == "Section" or name in sections:
                continue
            if name == "Other":    # "Other |            | avg |   |   | %total"
                continue
            sections[name] = float(s.group(3))
            percent[name] = float(s.group(6))
        other = re.search(r"^Other\s+\|\s*\|\s*(\S+)\s*\|\s*\|\s*\|\s*(\S+)\s*$", body, re.M)
        if other:
            sections["Other"] = float(other.group(1))
            percent["Other"] = float(other.group(2))
        if sections:
            run["sections"], run["percent"] = sections, percent
        for name, ave, mx, mn in COUNTS.findall(body):
            run.setdefault(name.lower(), {"ave": float(ave), "max": float(mx), "min": float(mn)})
        for key, pattern in (("neighbors", NEIGHBORS), ("neighbor_builds", BUILDS),
                             ("dangerous_builds", DANGEROUS)):
            found = _first(pattern, body)
            if found:
                run[key] = int(found.group(1))
        out.append(run)
    return out


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="membrane.io.runlog", description=__doc__.splitlines()[0])
    ap.add_argument("log")
    args = ap.parse_args(argv)
    for n, run in enumerate(run_summaries(open_log(args.log))):
        sec = " ".join("%s %.1f%%" % kv for kv in run.get("percent", {}).items())
        print("run %d: %d steps, %d atoms, %d procs, %.6g s, CPU %s%%, builds %s | %s"
              % (n, run["steps"], run["atoms"], run["procs"], run["loop_time"],
                 run.get("cpu_use", "?"), run.get("neighbor_builds", "?"), sec))
    return 0


if __name__ == "__main__":
    sys.exit(main())
