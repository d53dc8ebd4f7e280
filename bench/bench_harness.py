# SPDX-License-Identifier: GPL-2.0-only
"""The benchmark harness: running LAMMPS decks (Runner), parsing their logs, the statistics
of repeats and the machine's description. Used by bench.py and its cases."""

import os
import platform
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
TOOLS = os.path.join(ROOT, "tools")    # the membrane package the bench reads logs with
sys.path.insert(0, TOOLS)

from membrane.io.thermo import parse_thermo  # noqa: E402  (the package's one log reader)
from membrane.io.runlog import run_summaries  # noqa: E402  (its run summaries)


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
    """Loop time, steps, atoms, procs (of the last run, from its ``Loop time`` line as
    membrane.io.thermo reads it); the avg column of the timing breakdown that follows it, CPU
    use, neighbor counts and builds, atoms per rank (membrane.io.runlog: its run summary)."""
    out = {}
    m = re.search(r"^LAMMPS \((.*?)\)", text, re.M)
    if m:
        out["lammps_version"] = m.group(1)
    info = []
    parse_thermo(text, allow_incomplete=True, info=info)
    loops = [run for run in info if "loop_time" in run]
    if not loops:
        raise RunError("no Loop time line in the log")
    last = loops[-1]
    out.update(loop=last["loop_time"], procs=last["procs"], steps=last["steps"],
               atoms=last["atoms"])
    out["loops"] = [(run["loop_time"], run["steps"]) for run in loops]    # every run: time, steps
    summary = run_summaries(text)[-1]    # the last run's summary (membrane.io.runlog)
    out["sections"] = dict(summary.get("sections", {}))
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
    m = re.findall(r"(\d+) by (\d+) by (\d+) MPI processor grid", text)
    if m:
        out["grid"] = [int(v) for v in m[-1]]
    for key in ("cpu_use", "neighbors", "nlocal", "nghost", "neighbor_builds",
                "dangerous_builds"):
        if key in summary:
            out[key] = summary[key]
    m = re.search(r"^GHOSTS BOX (\S+) (\S+) (\S+) ATOMS (\d+)", text, re.M)
    if m:
        out["ghost_box"] = [float(v) for v in m.groups()]
    m = re.search(r"^CRUMPLE X1 (\S+) CENTER (\S+) (\S+) (\S+)", text, re.M)
    if m:
        out["crumple"] = [float(v) for v in m.groups()]
    m = re.search(r"^RELAX STEPS (\S+) RESIDUAL (\S+) FTOL (\S+)", text, re.M)
    if m:
        out["relax"] = {k: float(v) for k, v in zip(("steps", "residual", "ftol"), m.groups())}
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


def measure(run, setups, repeat, per, key, on_run=None):
    """Every set-up of `setups` (name, deck, variables[, run() keywords: ranks, threads]) run
    `repeat` times, interleaved; per(r) is the time per unit (ns) of a run's parsed log. Returns
    ({name: {key: stats, "cpu_" + key: stats of the CPU-scaled times,
    "sections_ns_per_atom_step_of_fastest": LAMMPS's timer sections of the fastest repeat}},
    the last run's parsed log); on_run(name, parsed log), if given, sees every run."""
    times = {s[0]: [] for s in setups}
    cpu = {s[0]: [] for s in setups}
    sections = {s[0]: [] for s in setups}
    last = None
    for _ in range(repeat):
        for name, deck, variables, *options in setups:
            r = run.run(deck, variables, re.sub(r"\W", "_", name), **(options[0] if options else {}))
            times[name].append(per(r))
            if on_run:
                on_run(name, r)
            cpu[name].append(cpu_scaled(times[name][-1], r))
            n = r["atoms"] * max(r["steps"], 1)
            sections[name].append({k: v * 1e9 / n for k, v in r["sections"].items()})
            last = r
    res = {}
    for name in times:
        best = min(range(len(times[name])), key=times[name].__getitem__)
        res[name] = {key: stats(times[name]), "cpu_" + key: stats(cpu[name]),
                     "sections_ns_per_atom_step_of_fastest": sections[name][best]}
    return res, last


def compared(res, a, b, key):
    """The ratios of set-up a to set-up b: of the times and of the CPU-scaled times."""
    return {"ratio": ratio(res[a][key], res[b][key]),
            "ratio_cpu": ratio(res[a]["cpu_" + key], res[b]["cpu_" + key])}


def ratio(a, b):
    """Ratio of two stats dicts: of the minima (the headline) and of the medians."""
    return {"min": _div(a["min"], b["min"]), "median": _div(a["median"], b["median"])}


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
            elif line.startswith("flags"):
                # the widest vector unit: the beam lanes run in the x86-64-v4 clone (8 doubles,
                # AVX-512) or the v3 one (4, AVX2); the same CPU name can come with either
                flags = set(line.split(":", 1)[1].split())
                info["simd"] = next((f for f in ("avx512f", "avx2", "sse2") if f in flags), "-")
            if "cpu" in info and "simd" in info:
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
