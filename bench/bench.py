#!/usr/bin/python3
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
  scaling   the MEMBRANE step mix on W = 20, 40, 80, 160 sheets: loop time per atom-step
            (flat within 20 %) and peak RSS per atom
  parallel  the MEMBRANE step mix on W = 80, 160 with 1 and 2 MPI ranks: efficiency
            t1 / (2 t2) (target >= 0.85 for W = 160)

Usage: bench/bench.py [--build DIR | --lmp LMP] [--repeat N] [--out DIR] [--tiny]
                      [--only CASE[,CASE]] [--keep-logs]
--tiny runs every case on tiny systems (W = 6 sheets, 200 spheres, 20 steps, 1 repeat) so that
the test suite can check the harness; it writes to a temporary directory unless --out is given.
Standard library only (run it with /usr/bin/python3).
"""

import argparse
import datetime
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

import bench_parallel

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASES = ["beam", "contact", "crumple", "scaling", "parallel", "hybrid", "costmodel", "profile"]

FULL = {
    "beam": {"W": 80, "steps": 1000},
    "contact": {"natoms": 20000, "steps": 500},
    "crumple": {"W": 80, "nprep": 4000, "steps": 1000, "ratio_X1": 0.6},
    # every size runs the same steps: the same stage of the same ramp (see the table text)
    "scaling": {"sizes": [20, 40, 80, 160], "steps": 500},
    "parallel": {"sizes": [80, 160], "ranks": 2},
    # hybrid and costmodel use the crumple case's state
    "costmodel": {"natoms": 20000, "W_sheet": 80, "ranks": [1, 2, 4], "ghost_steps": 200},
}
TINY = {
    "beam": {"W": 6, "steps": 20},
    "contact": {"natoms": 200, "steps": 20},
    "crumple": {"W": 6, "nprep": 100, "steps": 20, "ratio_X1": 0.6},
    "scaling": {"sizes": [6, 8], "steps": 20},
    "parallel": {"sizes": [6, 8], "ranks": 2},
    "costmodel": {"natoms": 300, "W_sheet": 8, "ranks": [1, 2, 4], "ghost_steps": 10},
}
# the performance issue's targets: beam <= 0.3 x bpm/rotational, the crumple step <= 0.25 x
# the stock set-up and <= 130 ns per atom-step on one core, parallel efficiency >= 0.9 at
# W = 160; contact and scaling from the first benchmarks
TARGETS = {"beam": 0.3, "contact": 0.8, "crumple": 0.25, "scaling": 0.2, "parallel": 0.9,
           "crumple_ns": 130.0}


class RunError(RuntimeError):
    pass


# ----------------------------------------------------------------------------- running LAMMPS

class Runner:
    def __init__(self, lmp, workdir, mpiexec):
        self.lmp = lmp
        self.workdir = workdir
        self.mpiexec = mpiexec
        self.count = 0
        self.version = None
        self.cpu_use = []    # LAMMPS's "% CPU use" of each run since the last reset
        self.states = {}     # prepared states (data files) shared by the cases

    def run(self, deck, variables, tag, ranks=1, threads=0, wrapper=()):
        """Run one deck; return the parsed log (timings, counts) plus peak RSS (1 rank).
        threads > 0: the /omp styles on that many OpenMP threads per rank (-sf omp -pk omp);
        wrapper: a command that runs lmp (e.g. perf record ...)."""
        self.count += 1
        log = os.path.join(self.workdir, "log.%03d.%s" % (self.count, tag))
        cmd = [self.lmp, "-nocite", "-screen", "none", "-log", log,
               "-in", os.path.join(HERE, deck), "-var", "bdir", HERE]
        for name, value in variables.items():
            cmd += ["-var", name, str(value)]
        if threads:
            cmd += ["-sf", "omp", "-pk", "omp", str(threads)]
        cmd = list(wrapper) + cmd
        if ranks > 1:
            cmd = self.mpiexec + ["-np", str(ranks)] + cmd
        env = dict(os.environ, OMP_NUM_THREADS=str(max(threads, 1)))
        proc = subprocess.Popen(cmd, cwd=self.workdir, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, env=env)
        output = proc.stdout.read().decode(errors="replace")
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        text = open(log, errors="replace").read() if os.path.exists(log) else ""
        if proc.returncode != 0 or "ERROR" in text:
            tail = "\n".join((text or output).splitlines()[-25:])
            raise RunError("%s failed (exit %d): %s\n%s" % (tag, proc.returncode,
                                                           " ".join(cmd), tail))
        result = parse_log(text)
        result["log"] = log
        if "cpu_use" in result:
            self.cpu_use.append(result["cpu_use"])
        result["maxrss_kb"] = usage.ru_maxrss if ranks == 1 else None
        if self.version is None:
            self.version = result.get("lammps_version")
        return result


def parse_log(text):
    """Loop time, steps, atoms, procs, the avg column of the timing breakdown (last run)."""
    out = {}
    m = re.search(r"^LAMMPS \((.*?)\)", text, re.M)
    if m:
        out["lammps_version"] = m.group(1)
    loops = re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                       text, re.M)
    if not loops:
        raise RunError("no Loop time line in the log")
    loop, procs, steps, atoms = loops[-1]
    out.update(loop=float(loop), procs=int(procs), steps=int(steps), atoms=int(atoms))
    last = text[text.rfind("Loop time of"):]
    sections = {}
    for name, avg in re.findall(r"^(\w+)\s+\|\s*\S+\s*\|\s*(\S+)\s*\|", last, re.M):
        if name != "Section":
            sections[name] = float(avg)
    out["sections"] = sections
    m = re.findall(r"^Added (\d+) bonds", text, re.M)
    if m:
        out["bonds"] = int(m[-1])
    m = re.findall(r"^\s*(\d+) bonds\s*$", text, re.M)    # read_data
    if "bonds" not in out and m:
        out["bonds"] = int(m[-1])
    m = re.findall(r"binsize = \S+, bins = +(\d+) +(\d+) +(\d+)", text)
    if m:    # the bins of the last run's neighbor list: one int per bin (NBinStandard binhead)
        out["bins"] = int(m[-1][0]) * int(m[-1][1]) * int(m[-1][2])
    m = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \|", text)
    if m:
        out["lammps_mb"] = float(m[-1])
    m = re.findall(r"^(\S+)% CPU use with", last, re.M)
    if m:
        out["cpu_use"] = float(m[-1])
    m = re.findall(r"^Total # of neighbors = (\d+)", last, re.M)
    if m:
        out["neighbors"] = int(m[-1])
    for name in ("Nlocal", "Nghost"):    # per-rank counts of the last run: ave, max, min
        m = re.findall(r"^%s:\s+(\S+) ave\s+(\S+) max\s+(\S+) min" % name, last, re.M)
        if m:
            out[name.lower()] = {k: float(v) for k, v in zip(("ave", "max", "min"), m[-1])}
    m = re.findall(r"(\d+) by (\d+) by (\d+) MPI processor grid", text)
    if m:
        out["grid"] = [int(v) for v in m[-1]]
    m = re.findall(r"^Neighbor list builds = (\d+)", last, re.M)
    if m:
        out["neighbor_builds"] = int(m[-1])
    m = re.search(r"^GHOSTS BOX (\S+) (\S+) (\S+) ATOMS (\d+)", text, re.M)
    if m:
        out["ghost_box"] = [float(v) for v in m.groups()]
    m = re.search(r"^CRUMPLE X1 (\S+) CENTER (\S+) (\S+) (\S+)", text, re.M)
    if m:
        out["crumple"] = [float(v) for v in m.groups()]
    return out


def cpu_scaled(value, r):
    """value x LAMMPS's CPU use / 100: the time the run was actually on a core (a shared
    machine deschedules it); only a load-robust cross-check of the wall-clock value."""
    return value * min(r.get("cpu_use", 100.0), 100.0) / 100.0


def stats(values):
    return {"min": min(values), "median": statistics.median(values), "max": max(values),
            "n": len(values)}


def _div(x, y):
    """x / y, or None where y is 0 (a CPU-scaled time of a run shorter than LAMMPS's CPU
    clock resolves: it prints "0.0% CPU use", as bench --tiny can)."""
    return x / y if y else None


def ratio(a, b):
    """Ratio of two stats dicts: of the minima (the headline) and of the medians."""
    return {"min": _div(a["min"], b["min"]), "median": _div(a["median"], b["median"])}


# ----------------------------------------------------------------------------- the cases

def case_beam(run, p, repeat):
    setups = [("bpm/rotational", {"style": "bpm"}), ("membrane/beam", {"style": "membrane"})]
    times = {name: [] for name, _ in setups}
    cpu = {name: [] for name, _ in setups}
    info = {}
    for _ in range(repeat):
        for name, var in setups:
            r = run.run("in.beam", dict(var, W=p["W"], steps=p["steps"]), name.replace("/", "_"))
            bonds = r["bonds"]
            times[name].append(r["sections"]["Bond"] * 1e9 / (bonds * r["steps"]))
            cpu[name].append(cpu_scaled(times[name][-1], r))
            info = {"atoms": r["atoms"], "bonds": bonds, "steps": r["steps"]}
    res = {name: {"ns_per_bond_step": stats(v), "cpu_ns_per_bond_step": stats(cpu[name])}
           for name, v in times.items()}
    return {"what": "Bond time per bond and step (ns)", **info, "runs": res,
            "compared": "membrane/beam / bpm/rotational",
            "ratio": ratio(res["membrane/beam"]["ns_per_bond_step"],
                           res["bpm/rotational"]["ns_per_bond_step"]),
            "ratio_cpu": ratio(res["membrane/beam"]["cpu_ns_per_bond_step"],
                               res["bpm/rotational"]["cpu_ns_per_bond_step"]),
            "target": "<= %g" % TARGETS["beam"],
            "holds": None}


def case_contact(run, p, repeat):
    setups = [("granular hertz/material", "in.contact.granular", {}),
              ("membrane/contact hertz", "in.contact.membrane", {"law": "hertz"}),
              ("gran/hooke", "in.contact.granhooke", {}),
              ("membrane/contact hooke", "in.contact.membrane", {"law": "hooke"})]
    times = {s[0]: [] for s in setups}
    cpu = {s[0]: [] for s in setups}
    info = {}
    for _ in range(repeat):
        for name, deck, var in setups:
            r = run.run(deck, dict(var, natoms=p["natoms"], steps=p["steps"]),
                        re.sub(r"\W", "_", name))
            times[name].append(r["sections"]["Pair"] * 1e9 / (r["atoms"] * r["steps"]))
            cpu[name].append(cpu_scaled(times[name][-1], r))
            info = {"atoms": r["atoms"], "steps": r["steps"], "neighbors": r.get("neighbors")}
    res = {name: {"ns_per_atom_step": stats(v), "cpu_ns_per_atom_step": stats(cpu[name])}
           for name, v in times.items()}
    key = "ns_per_atom_step"
    return {"what": "Pair time per atom and step (ns)", **info, "runs": res,
            "compared": "membrane/contact hertz / granular hertz/material; "
                        "membrane/contact hooke / gran/hooke",
            "ratio": ratio(res["membrane/contact hertz"][key],
                           res["granular hertz/material"][key]),
            "ratio_hooke": ratio(res["membrane/contact hooke"][key], res["gran/hooke"][key]),
            "ratio_cpu": ratio(res["membrane/contact hertz"]["cpu_" + key],
                               res["granular hertz/material"]["cpu_" + key]),
            "ratio_hooke_cpu": ratio(res["membrane/contact hooke"]["cpu_" + key],
                                     res["gran/hooke"]["cpu_" + key]),
            "target": "<= %g" % TARGETS["contact"]}


def crumple_state(run, p):
    """The crumple case's state, made once per bench run: the W sheet crumpled from X0 to X1
    (write_data), and the variables of in.crumple.membrane that continue the compression
    at the same rate (mode time)."""
    key = ("crumple", p["W"], p["nprep"], p["steps"])
    if key not in run.states:
        data = os.path.join(run.workdir, "crumple.W%d.data" % p["W"])
        prep = run.run("in.crumple.membrane", {"mode": "prep", "W": p["W"],
                                               "nprep": p["nprep"], "data": data},
                       "crumple_prep")
        X1, cx, cy, cz = prep["crumple"]
        X0 = p["W"] + 2.0
        X2 = X1 - (X0 - X1) * p["steps"] / p["nprep"]    # the same compression rate
        var = {"mode": "time", "data": data, "steps": p["steps"], "X1": X1, "X2": X2,
               "cx": cx, "cy": cy, "cz": cz}
        run.states[key] = (prep, X0, var)
    return run.states[key]


def case_crumple(run, p, repeat):
    prep, X0, var = crumple_state(run, p)
    X1, X2 = var["X1"], var["X2"]
    setups = [("stock", "in.crumple.stock"), ("MEMBRANE", "in.crumple.membrane")]
    times = {name: [] for name, _ in setups}
    cpu = {name: [] for name, _ in setups}
    sections = {name: [] for name, _ in setups}
    info = {}
    for _ in range(repeat):
        for name, deck in setups:
            r = run.run(deck, var, "crumple_" + name)
            n = r["atoms"] * r["steps"]
            times[name].append(r["loop"] * 1e9 / n)
            cpu[name].append(cpu_scaled(times[name][-1], r))
            sections[name].append({k: v * 1e9 / n for k, v in r["sections"].items()})
            info = {"atoms": r["atoms"], "bonds": r.get("bonds"), "steps": r["steps"],
                    "neighbors": r.get("neighbors")}
    res = {}
    for name in times:
        best = min(range(len(times[name])), key=times[name].__getitem__)
        res[name] = {"ns_per_atom_step": stats(times[name]),
                     "cpu_ns_per_atom_step": stats(cpu[name]),
                     "sections_ns_per_atom_step_of_fastest": sections[name][best]}
    return {"what": "Loop time per atom and step (ns)", **info,
            "prep": {"steps": prep["steps"], "X0": X0, "X1": X1, "X2": X2},
            "runs": res, "compared": "MEMBRANE / stock",
            "ratio": ratio(res["MEMBRANE"]["ns_per_atom_step"],
                           res["stock"]["ns_per_atom_step"]),
            "ratio_cpu": ratio(res["MEMBRANE"]["cpu_ns_per_atom_step"],
                               res["stock"]["cpu_ns_per_atom_step"]),
            "target": "<= %g" % TARGETS["crumple"]}


def case_scaling_parallel(run, ps, pp, repeat, do_scaling, do_parallel):
    sizes = sorted(set((ps["sizes"] if do_scaling else []) + (pp["sizes"] if do_parallel else [])))
    ranks = pp["ranks"]
    t1 = {W: [] for W in sizes}
    c1 = {W: [] for W in sizes}
    t2 = {W: [] for W in pp["sizes"]} if do_parallel else {}
    c2 = {W: [] for W in t2}
    info = {}
    for _ in range(repeat):
        for W in sizes:
            steps = ps["steps"]
            var = {"mode": "flat", "W": W, "steps": steps}
            r = run.run("in.crumple.membrane", var, "mix_W%d_np1" % W)
            t1[W].append(r["loop"] * 1e9 / (r["atoms"] * r["steps"]))
            c1[W].append(cpu_scaled(t1[W][-1], r))
            old = info.get(W, {})
            rss = max(old.get("maxrss_kb", 0), r["maxrss_kb"] or 0)
            info[W] = {"atoms": r["atoms"], "bonds": r.get("bonds"), "steps": r["steps"],
                       "maxrss_kb": rss, "lammps_mb": r.get("lammps_mb"),
                       "neighbor_bins": r.get("bins", 0)}
            if W in t2:
                r = run.run("in.crumple.membrane", var, "mix_W%d_np%d" % (W, ranks), ranks)
                t2[W].append(r["loop"] * 1e9 / (r["atoms"] * r["steps"]))
                c2[W].append(cpu_scaled(t2[W][-1], r))
    out = {}
    if do_scaling:
        rows = {}
        for W in ps["sizes"]:
            rss = info[W]["maxrss_kb"] * 1024.0
            bins = 4.0 * info[W]["neighbor_bins"]
            rows[str(W)] = dict(info[W], ns_per_atom_step=stats(t1[W]),
                                cpu_ns_per_atom_step=stats(c1[W]),
                                rss_bytes_per_atom=rss / info[W]["atoms"],
                                bins_bytes=bins,
                                rss_without_bins_bytes_per_atom=(rss - bins) / info[W]["atoms"],
                                alloc_without_bins_bytes_per_atom=(
                                    (info[W]["lammps_mb"] or 0) * 2.0 ** 20 - bins)
                                / info[W]["atoms"])
        mins = [rows[str(W)]["ns_per_atom_step"]["min"] for W in ps["sizes"]]
        cmins = [rows[str(W)]["cpu_ns_per_atom_step"]["min"] for W in ps["sizes"]]
        big, small = ps["sizes"][-1], ps["sizes"][-2]
        marginal = ((info[big]["maxrss_kb"] - info[small]["maxrss_kb"]) * 1024.0
                    / (info[big]["atoms"] - info[small]["atoms"]))
        marginal_alloc = ((info[big]["lammps_mb"] - info[small]["lammps_mb"]) * 2.0 ** 20
                          - 4.0 * (info[big]["neighbor_bins"] - info[small]["neighbor_bins"])) / (
                              info[big]["atoms"] - info[small]["atoms"])
        marginal_nobins = marginal - 4.0 * (info[big]["neighbor_bins"] - info[small][
            "neighbor_bins"]) / (info[big]["atoms"] - info[small]["atoms"])
        out["scaling"] = {
            "what": "MEMBRANE step mix on the deformed flat sheet in the cube, 1 rank: loop "
                    "time per atom and step (ns), peak RSS",
            "runs": rows, "spread": max(mins) / min(mins) - 1.0,
            "ratio": {"min": max(mins) / min(mins)},
            "ratio_cpu": {"min": _div(max(cmins), min(cmins))},
            "compared": "largest / smallest time per atom-step (min over repeats)",
            "marginal_rss_bytes_per_atom": marginal,
            "marginal_rss_without_bins_bytes_per_atom": marginal_nobins,
            "marginal_alloc_without_bins_bytes_per_atom": marginal_alloc,
            "target": "spread <= %g" % TARGETS["scaling"]}
    if do_parallel:
        rows = {}
        for W in pp["sizes"]:
            s1, s2 = stats(t1[W]), stats(t2[W])
            k1, k2 = stats(c1[W]), stats(c2[W])
            # per atom-step times: t_loop(n ranks) = s * N * steps, efficiency t1 / (n t_n)
            rows[str(W)] = {"atoms": info[W]["atoms"], "steps": info[W]["steps"],
                            "ns_per_atom_step_np1": s1,
                            "ns_per_atom_step_np%d" % ranks: s2,
                            "efficiency": {"min": s1["min"] / (ranks * s2["min"]),
                                           "median": s1["median"] / (ranks * s2["median"])},
                            # CPU time instead of wall time: total work of the ranks, blind to
                            # waiting for a descheduled rank (a cross-check on a shared machine)
                            "efficiency_cpu": {"min": _div(k1["min"], ranks * k2["min"]),
                                               "median": _div(k1["median"],
                                                              ranks * k2["median"])}}
        big = str(pp["sizes"][-1])
        out["parallel"] = {
            "what": "MEMBRANE step mix, 1 and %d MPI ranks: efficiency t1 / (%d t%d)"
                    % (ranks, ranks, ranks),
            "ranks": ranks, "runs": rows, "ratio": rows[big]["efficiency"],
            "ratio_cpu": rows[big]["efficiency_cpu"],
            "compared": "parallel efficiency at W = %s" % big,
            "target": ">= %g" % TARGETS["parallel"]}
    return out


def judge(cases):
    for name, c in cases.items():
        if name in ("hybrid", "costmodel", "profile"):    # measured and modelled, no target
            continue
        r = c["ratio"]["min"]
        if name == "scaling":
            c["holds"] = c["spread"] <= TARGETS[name]
        elif name == "parallel":
            c["holds"] = r >= TARGETS[name]
        else:
            c["holds"] = r <= TARGETS[name]
            if name == "contact":
                c["holds_hooke"] = c["ratio_hooke"]["min"] <= TARGETS[name]
            if name == "crumple":
                c["holds_ns"] = (c["runs"]["MEMBRANE"]["ns_per_atom_step"]["min"]
                                 <= TARGETS["crumple_ns"])
    if "hybrid" in cases:
        h = cases["hybrid"]
        h["holds_ns"] = h["runs"]["1 x 1 omp"]["ns_per_atom_step"]["min"] <= TARGETS["crumple_ns"]


# ----------------------------------------------------------------------------- reporting

def machine_info():
    info = {"nproc": os.cpu_count(), "platform": platform.platform(),
            "hostname": platform.node()}
    try:
        info["nproc"] = int(subprocess.check_output(["nproc"], text=True).strip())
    except (OSError, subprocess.CalledProcessError, ValueError):
        pass
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                info["cpu"] = line.split(":", 1)[1].strip()
                break
        for line in open("/proc/meminfo"):
            if line.startswith("MemTotal"):
                info["memory_gb"] = round(int(line.split()[1]) / 1024.0 ** 2, 1)
    except OSError:
        pass
    return info


def git_commit():
    try:
        commit = subprocess.check_output(["git", "-C", ROOT, "rev-parse", "HEAD"], text=True,
                                         stderr=subprocess.DEVNULL).strip()
        dirty = subprocess.check_output(["git", "-C", ROOT, "status", "--porcelain",
                                         "--untracked-files=no"], text=True).strip()
        return commit + ("+dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def loadavg():
    try:
        return [float(v) for v in open("/proc/loadavg").read().split()[:3]]
    except OSError:
        return None


def fmt(s):
    return "%.1f / %.1f / %.1f" % (s["min"], s["median"], s["max"])


def yes(flag):
    return "-" if flag is None else ("yes" if flag else "**no**")


def write_markdown(path, res):
    m = res["machine"]
    L = ["# MEMBRANE benchmarks", "",
         "Written by `bench/run.sh` (bench/bench.py%s). Times are min / median / max over %d "
         "repeat(s), interleaved between the compared set-ups; ratios are of the minima "
         "(median ratio in brackets)." % (" --tiny" if res["tiny"] else "", res["repeat"]), "",
         "| | |", "|---|---|",
         "| machine | %s, %s cores, %s GB |" % (m.get("cpu", "?"), m.get("nproc"),
                                               m.get("memory_gb", "?")),
         "| LAMMPS | %s |" % res["lammps_version"],
         "| date | %s |" % res["date"],
         "| git commit | %s |" % res["git_commit"],
         "| load average before / after | %s / %s |" % (res["load_before"], res["load_after"]),
         "| wall time of the benchmark | %.0f s |" % res["wall_s"], ""]
    c = res["cases"]
    L += ["## Summary", "",
          "| case | compared | ratio | target | holds | ratio of CPU-scaled times | LAMMPS CPU "
          "use % (min / median / max) |", "|---|---|---|---|---|---|---|"]
    for name in CASES:
        if name not in c or "ratio" not in c[name]:
            continue
        x = c[name]
        rr = x["ratio"]
        med = " (%.3f)" % rr["median"] if "median" in rr else ""
        cpu = fmt(x["cpu_use_percent"]) if "cpu_use_percent" in x else "-"
        rcv = (x.get("ratio_cpu") or {}).get("min")
        rc = "%.3f" % rcv if rcv is not None else "-"
        L.append("| %s | %s | %.3f%s | %s | %s | %s | %s |" % (
            name, x["compared"].split(";")[0], rr["min"], med, x["target"], yes(x["holds"]),
            rc, cpu))
        if name == "crumple":
            t = x["runs"]["MEMBRANE"]["ns_per_atom_step"]
            L.append("| crumple (time) | MEMBRANE ns per atom-step, 1 rank | %.1f (%.1f) | <= %g "
                     "| %s | - | %s |" % (t["min"], t["median"], TARGETS["crumple_ns"],
                                         yes(x["holds_ns"]), cpu))
        if name == "hybrid":
            t = x["runs"]["1 x 1 omp"]["ns_per_atom_step"]
            L.append("| crumple (time, -sf omp) | MEMBRANE ns per atom-step, 1 rank x 1 thread "
                     "| %.1f (%.1f) | <= %g | %s | - | %s |" % (
                         t["min"], t["median"], TARGETS["crumple_ns"], yes(x["holds_ns"]), cpu))
        if name == "contact":
            rh = x["ratio_hooke"]
            L.append("| contact (hooke) | membrane/contact hooke / gran/hooke | %.3f (%.3f) | %s "
                     "| %s | %.3f | %s |" % (rh["min"], rh["median"], x["target"],
                                             yes(x["holds_hooke"]),
                                             x["ratio_hooke_cpu"]["min"], cpu))
    L += ["", "CPU use is LAMMPS's own figure per run (CPU time / wall time of the loop, per "
          "rank): below 100 the run was sharing its core with other processes. The "
          "CPU-scaled ratio multiplies each time by its run's CPU use / 100 before taking the "
          "minima: a cross-check that is less sensitive to that load (the headline ratio and "
          "the verdict use the wall-clock times, as LAMMPS reports them).", ""]
    def style_table(title, intro, column, unit, runs, key):
        """A section with one row per compared style: its time per step (min/median/max)."""
        rows = ["| %s | %s |" % (name, fmt(r[key])) for name, r in runs.items()]
        return ["## " + title, "", intro, "",
                "| %s | %s (min / median / max) |" % (column, unit), "|---|---|", *rows, ""]

    if "beam" in c:
        x = c["beam"]
        L += style_table(
            "Beam: Bond time per bond-step",
            "W = %d sheet after a small random deformation: %d spheres, %d bonds, %d steps, "
            "1 rank." % (FULL_OR(res, "beam")["W"], x["atoms"], x["bonds"], x["steps"]),
            "bond style", "ns per bond-step", x["runs"], "ns_per_bond_step")
    if "contact" in c:
        x = c["contact"]
        L += style_table(
            "Contact: Pair time per atom-step",
            "Dense random packing of %d polydisperse spheres (d = 0.8 .. 1.2), %d steps, "
            "1 rank, zero damping and friction." % (x["atoms"], x["steps"]),
            "pair style", "ns per atom-step", x["runs"], "ns_per_atom_step")
    if "crumple" in c:
        x = c["crumple"]
        pr = x["prep"]
        L += ["## Crumple: loop time per atom-step", "",
              "The MEMBRANE set-up crumples the W = %d sheet (%d spheres, %d bonds) from cube "
              "side %.1f to %.1f in %d steps (write_data); both set-ups then read that state and "
              "continue the compression to %.2f in %d steps, 1 rank. Both take the read state "
              "as the bonds' reference state." % (FULL_OR(res, "crumple")["W"], x["atoms"],
                                                  x["bonds"] or 0, pr["X0"], pr["X1"],
                                                  pr["steps"], pr["X2"], x["steps"]), ""]
        L += bench_parallel.section_table("set-up", x["runs"], fmt)
        L += ["", "stock = bpm/rotational + granular hooke (zero damping, no friction) + fix "
              "wall/harmonic (six faces, variable positions) + fix viscous + fix viscous/sphere; "
              "MEMBRANE = membrane/beam + membrane/contact + fix membrane/box + fix "
              "membrane/damping; both with fix nve/bpm/sphere. Section columns: ns per "
              "atom-step of the fastest repeat.", ""]
    if "scaling" in c:
        x = c["scaling"]
        L += ["## Scaling with size (1 rank)", "",
              "MEMBRANE step mix on the deformed flat sheet in the cube (ramping from W + 2 to "
              "0.99 (W + 2)). Every size runs the same steps, so each is timed at the same stage "
              "of the same ramp: the first steps after the random deformation move the spheres "
              "fastest and rebuild the neighbor lists most often (measured: every 12 steps in "
              "the first 200 at W = 160, every 38 over 5000 at W = 20), which equal atom-steps "
              "per size would mix into the comparison.", "",
              "| W | spheres | bonds | steps | ns per atom-step (min / median / max) | peak RSS "
              "[MB] | LAMMPS alloc. [MB] | neighbor bins [MB] | peak RSS per atom [kB] | "
              "(RSS - bins) per atom [kB] | (LAMMPS alloc. - bins) per atom [kB] |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
        for W, r in x["runs"].items():
            L.append("| %s | %d | %s | %d | %s | %.1f | %s | %.1f | %.2f | %.2f | %.2f |" % (
                W, r["atoms"], r["bonds"], r["steps"], fmt(r["ns_per_atom_step"]),
                r["maxrss_kb"] / 1024.0, r["lammps_mb"], r["bins_bytes"] / 2.0 ** 20,
                r["rss_bytes_per_atom"] / 1024.0, r["rss_without_bins_bytes_per_atom"] / 1024.0,
                r["alloc_without_bins_bytes_per_atom"] / 1024.0))
        L += ["", "Spread of the time per atom-step (largest / smallest - 1): %.1f %% (target "
              "<= 20 %%). Marginal memory between the two largest sheets: %.0f bytes per atom, "
              "%.0f bytes per atom without the neighbor bins; LAMMPS's allocation without the "
              "bins: %.0f bytes per atom. Peak RSS includes the fixed cost "
              "of LAMMPS, MPI and the plugin, and the neighbor bins (one int per bin of the "
              "simulation box, at the start of the run; boundary s s m: the box is the sheet's "
              "bounding box, so they grow as the atoms do, W^2, not as the cube, W^3) and, "
              "as a peak, the set-up (create_bonds builds its own binned list). LAMMPS alloc. is "
              "LAMMPS's own estimate for the run (\"Per MPI rank memory allocation\")."
              % (100 * x["spread"], x["marginal_rss_bytes_per_atom"],
                 x["marginal_rss_without_bins_bytes_per_atom"],
                 x["marginal_alloc_without_bins_bytes_per_atom"]), ""]
    if "parallel" in c:
        x = c["parallel"]
        n = x["ranks"]
        L += ["## Parallel (MPI)", "",
              "Same step mix, 1 and %d ranks (mpirun); OpenMP: the next section." % n, "",
              "| W | spheres | steps | ns per atom-step, 1 rank | ns per atom-step, %d ranks | "
              "efficiency t1/(%d t%d) | same with CPU-scaled times |" % (n, n, n),
              "|---|---|---|---|---|---|---|"]
        for W, r in x["runs"].items():
            cpu = r["efficiency_cpu"]
            cpu = ("%.2f (%.2f)" % (cpu["min"], cpu["median"])
                   if None not in (cpu["min"], cpu["median"]) else "-")
            L.append("| %s | %d | %d | %s | %s | %.2f (%.2f) | %s |" % (
                W, r["atoms"], r["steps"], fmt(r["ns_per_atom_step_np1"]),
                fmt(r["ns_per_atom_step_np%d" % n]), r["efficiency"]["min"],
                r["efficiency"]["median"], cpu))
        L.append("")
    if "hybrid" in c:
        L += bench_parallel.markdown_hybrid(c["hybrid"], fmt)
    if "profile" in c:
        L += bench_parallel.markdown_profile(c["profile"])
    if "costmodel" in c:
        L += bench_parallel.markdown_costmodel(c["costmodel"])
    with open(path, "w") as f:
        f.write("\n".join(L))


def FULL_OR(res, name):
    return (TINY if res["tiny"] else FULL)[name]


# ----------------------------------------------------------------------------- main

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
            if name in ("beam", "contact", "crumple", "hybrid", "costmodel", "profile"):
                print("bench: %s ..." % name, flush=True)
            if name == "beam":
                cases["beam"] = case_beam(run, params["beam"], repeat)
            elif name == "contact":
                cases["contact"] = case_contact(run, params["contact"], repeat)
            elif name == "crumple":
                cases["crumple"] = case_crumple(run, params["crumple"], repeat)
            elif name == "hybrid":
                cases["hybrid"] = bench_parallel.case_hybrid(
                    run, crumple_state(run, params["crumple"]), repeat, stats, ratio)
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
    res.update(cases={k: cases[k] for k in CASES if k in cases}, lammps_version=run.version,
               load_after=loadavg(), wall_s=(datetime.datetime.now() - start).total_seconds())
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
