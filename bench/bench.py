#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""MEMBRANE benchmark harness: every MEMBRANE style against the stock LAMMPS set-up it replaces.

Runs the cases below with build/lmp, REPEAT times each (interleaved between the compared
set-ups, so that load from other processes on a shared machine hits both alike), parses
LAMMPS's "Loop time" line and its MPI task timing breakdown, and writes results.md and
results.json (machine, LAMMPS version, date, git commit, load average, and per case the time
per atom-step or bond-step, min / median / max over the repeats, and the ratio).

  beam      bond_style membrane/beam vs bpm/rotational, deformed W = 80 sheet: Bond time
            per bond-step (target ratio <= 0.5)
  contact   pair_style membrane/contact hertz vs granular hertz/material and membrane/contact
            hooke vs gran/hooke, 2e4-sphere dense random packing: Pair time per atom-step
            (target ratio <= 0.8)
  crumple   the quickstart step mix (membrane/beam, membrane/contact, fix membrane/box,
            membrane/damping, nve/bpm/sphere) vs the closest stock set-up (bpm/rotational,
            granular hooke, fix wall/harmonic on six faces, fix viscous + viscous/sphere), both
            from the same moderately crumpled state (written once by the MEMBRANE set-up),
            over the same compression window: loop time per atom-step (target ratio <= 0.5)
  neighbor  the crumple state continued at the full runs' wall speed with several neighbor
            skins: builds, steps per build, and the sections per atom-step
  relax     fix membrane/fire against damped dynamics: steps and time to rest
  scaling   the MEMBRANE step mix on W = 20, 40, 80, 160 sheets: loop time per atom-step
            (flat within 20 %) and peak RSS per atom
  parallel  the MEMBRANE step mix on W = 80, 160 with 1 and 2 MPI ranks: efficiency
            t1 / (2 t2) (target >= 0.85 for W = 160)

Usage: bench/bench.py [--build DIR | --lmp LMP] [--repeat N] [--out DIR] [--tiny]
                      [--only CASE[,CASE]] [--keep-logs] [--update]
--update keeps the other cases of the results.json in --out (bench/run.sh --only crumple
--update re-measures one case; the report names the earlier runs it kept).
--tiny runs every case on tiny systems (W = 6 sheets, 200 spheres, 20 steps, 1 repeat) so that
the test suite can check the harness; it writes to a temporary directory unless --out is given.
Standard library only (run it with /usr/bin/python3).
"""


import argparse
import datetime
import json
import os
import shutil
import sys
import tempfile

import bench_parallel
from bench_cases import (CASES, FULL, TINY, case_beam, case_contact, case_crumple, case_neighbor,
                         case_relax,
                         case_scaling_parallel, crumple_state, judge)
from bench_harness import ROOT, HERE, RunError, Runner, git_commit, loadavg, machine_info
from bench_harness import stats
from bench_report import write_markdown


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"),
                    help="plugin build directory with lmp (default: build)")
    ap.add_argument("--lmp", default=os.environ.get("MEMBRANE_LMP"),
                    help="the lmp to run (default: $MEMBRANE_LMP or BUILD/lmp)")
    ap.add_argument("--repeat", type=int, default=None,
                    help="repeats per set-up (default: $REPEAT or 3; 1 with --tiny)")
    ap.add_argument("--out", default=None, help="where results.md/json go (default: bench/)")
    ap.add_argument("--tiny", action="store_true", help="tiny systems, for the test suite")
    ap.add_argument("--only", default=",".join(CASES), help="comma-separated cases")
    ap.add_argument("--keep-logs", action="store_true", help="keep the LAMMPS logs")
    ap.add_argument("--update", action="store_true",
                    help="keep the cases of the results.json already in --out that this run "
                         "does not measure (each case records the run that measured it)")
    args = ap.parse_args(argv)

    lmp = os.path.abspath(args.lmp or os.path.join(args.build, "lmp"))
    if not os.access(lmp, os.X_OK):
        sys.exit("bench.py: no %s: build the plugin first" % lmp)
    only = [c.strip() for c in args.only.split(",") if c.strip()]
    for c in only:
        if c not in CASES:
            sys.exit("bench.py: unknown case %s (cases: %s)" % (c, ", ".join(CASES)))
    repeat = args.repeat or (1 if args.tiny else int(os.environ.get("REPEAT", "3")))
    params = TINY if args.tiny else FULL
    out = args.out or (tempfile.mkdtemp(prefix="membrane-bench-") if args.tiny else HERE)
    os.makedirs(out, exist_ok=True)
    mpiexec = os.environ.get("MEMBRANE_MPIEXEC", "mpirun").split() + ["--bind-to", "none",
        "--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader"]
    workdir = tempfile.mkdtemp(prefix="membrane-bench-logs-")
    run = Runner(lmp, workdir, mpiexec)

    res = {"tiny": args.tiny, "repeat": repeat, "machine": machine_info(),
           "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
           "git_commit": git_commit(), "load_before": loadavg(),
           "lmp": os.path.relpath(lmp, out)}    # relative to the results folder
    start = datetime.datetime.now()
    cases = {}
    try:
        for name in only:
            run.cpu_use = []
            if name in ("beam", "contact", "crumple", "neighbor", "relax", "hybrid", "costmodel",
                        "profile"):
                print("bench: %s ..." % name, flush=True)
            if name == "beam":
                cases["beam"] = case_beam(run, params["beam"], repeat)
            elif name == "contact":
                cases["contact"] = case_contact(run, params["contact"], repeat)
            elif name == "crumple":
                cases["crumple"] = case_crumple(run, params["crumple"], repeat)
            elif name == "neighbor":
                cases["neighbor"] = case_neighbor(run, params["crumple"], params["neighbor"],
                                                  repeat)
            elif name == "relax":
                cases["relax"] = case_relax(run, params["relax"], repeat)
            elif name == "hybrid":
                cases["hybrid"] = bench_parallel.case_hybrid(
                    run, crumple_state(run, params["crumple"]), repeat)
            elif name == "profile":
                fastest = {}    # the unprofiled set-ups' times, where measured before
                if "crumple" in cases:
                    fastest["plain"] = cases["crumple"]["runs"]["MEMBRANE"][
                        "ns_per_atom_step"]["min"]
                if "hybrid" in cases:
                    fastest["omp, 1 thread"] = cases["hybrid"]["runs"]["1 x 1 omp"][
                        "ns_per_atom_step"]["min"]
                cases["profile"] = bench_parallel.case_profile(
                    run, crumple_state(run, params["crumple"]), os.environ.get("PERF", "perf"),
                    fastest)
            elif name == "costmodel":
                cases["costmodel"] = bench_parallel.case_costmodel(
                    run, crumple_state(run, params["crumple"]), params["costmodel"])
            if name in cases and run.cpu_use:
                cases[name]["cpu_use_percent"] = stats(run.cpu_use)
        do_s, do_p = "scaling" in only, "parallel" in only
        if do_s or do_p:
            print("bench: %s ..." % " + ".join(n for n in ("scaling", "parallel") if n in only),
                  flush=True)
            run.cpu_use = []
            cases.update(case_scaling_parallel(run, params["scaling"], params["parallel"],
                                               repeat, do_s, do_p))
            for name in ("scaling", "parallel"):
                if name in cases and run.cpu_use:
                    cases[name]["cpu_use_percent"] = stats(run.cpu_use)
    except RunError as err:
        print("bench: %s\nlogs in %s" % (err, workdir), file=sys.stderr)
        return 1
    judge(cases)
    res.update(lammps_version=run.version, load_after=loadavg(),
               wall_s=(datetime.datetime.now() - start).total_seconds())
    stamp = {k: res[k] for k in ("date", "git_commit", "load_before", "load_after", "repeat")}
    for c in cases.values():
        c["bench_run"] = stamp
    old_path = os.path.join(out, "results.json")
    if args.update and os.path.exists(old_path):
        with open(old_path) as f:
            old = json.load(f)
        for k, c in old.get("cases", {}).items():
            if k not in cases:
                c.setdefault("bench_run", {key: old.get(key) for key in stamp})
                cases[k] = c
    res.update(cases={k: cases[k] for k in CASES if k in cases})
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(res, f, indent=1, default=str)
        f.write("\n")
    write_markdown(os.path.join(out, "results.md"), res)
    if args.keep_logs:
        print("bench: logs in %s" % workdir)
    else:
        shutil.rmtree(workdir, ignore_errors=True)
    sys.stdout.write(open(os.path.join(out, "results.md")).read())
    print("\nbench: wrote %s and %s" % (os.path.join(out, "results.md"),
                                        os.path.join(out, "results.json")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
