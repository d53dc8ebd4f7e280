# SPDX-License-Identifier: GPL-2.0-only
"""bench/results.md from the cases' results (bench.py writes results.json beside it).

The prose is bench/results.md.in, one block per case ("@@ name" lines); this module only
formats the numbers and the table rows of each block (Python str.format fields)."""

import os

import cost_model
from bench_cases import CASES, EVERY4, FULL, FUSED, FUSED4, TARGETS, TINY
import bench_parallel
from bench_parallel import CUTOFF_POTENTIALS, SECTIONS, TARGET_N_DOF, ghost_cutoff

TEMPLATE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results.md.in")


def fmt(s):
    return "%.1f / %.1f / %.1f" % (s["min"], s["median"], s["max"])


def yes(flag):
    return "-" if flag is None else ("yes" if flag else "**no**")


def blocks(path=TEMPLATE):
    """The template's blocks: name -> text (each ends with the blank line before the next)."""
    out, name = {}, None
    with open(path) as f:
        for line in f:
            if line.startswith("@@ "):
                name = line[3:].strip()
                out[name] = ""
            elif name is not None:
                out[name] += line
    return out


def section_table(first_column, runs):
    """Rows of a set-up's time per atom-step and its LAMMPS timer sections (of the fastest
    repeat), one per entry of runs."""
    L = ["| %s | ns per atom-step (min / median / max) | %s | Output + Other |"
         % (first_column, " | ".join(SECTIONS)), "|---|---|" + "---|" * (len(SECTIONS) + 1)]
    for label, r in runs.items():
        s = r["sections_ns_per_atom_step_of_fastest"]
        L.append("| %s | %s | %s | %.1f |" % (
            label, fmt(r["ns_per_atom_step"]), " | ".join("%.1f" % s.get(k, 0) for k in SECTIONS),
            s.get("Output", 0) + s.get("Other", 0)))
    return "\n".join(L)


def summary_rows(c):
    """The summary table's rows: each case's ratio and verdict, and the time targets."""
    L = []
    for name in CASES:
        if name not in c or ("ratio" not in c[name] and name != "neighbor"):
            continue
        x = c[name]
        cpu = fmt(x["cpu_use_percent"]) if "cpu_use_percent" in x else "-"
        if "ratio" in x:
            rr = x["ratio"]
            med = " (%.3f)" % rr["median"] if "median" in rr else ""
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
            e, t4 = x["every4"], x["runs"][EVERY4]["ns_per_atom_step"]
            L.append("| crumple, beams every 4 | MEMBRANE every 4 / stock | %.3f (%.3f) | %s "
                     "| %s | - | %s |" % (e["ratio"]["min"], e["ratio"]["median"], x["target"],
                                         yes(e["holds"]), cpu))
            L.append("| crumple (time), beams every 4 | MEMBRANE every 4 ns per atom-step, "
                     "1 rank | %.1f (%.1f) | <= %g | %s | - | %s |" % (
                         t4["min"], t4["median"], TARGETS["crumple_ns"], yes(e["holds_ns"]), cpu))
        if name == "crumple":
            for key, setup in (("fused", FUSED), ("fused_every4", FUSED4)):
                if key not in x:    # results from before fix membrane/nve
                    continue
                e, t = x[key], x["runs"][setup]["ns_per_atom_step"]
                L.append("| crumple, %s | %s / stock | %.3f (%.3f) | <= %g | %s | - | %s |" % (
                    setup[len("MEMBRANE, "):], setup, e["ratio"]["min"], e["ratio"]["median"],
                    TARGETS[key], yes(e["holds"]), cpu))
                L.append("| crumple (time), %s | %s ns per atom-step, 1 rank | %.1f (%.1f) | "
                         "<= %g | %s | - | %s |" % (setup[len("MEMBRANE, "):], setup, t["min"],
                                                    t["median"], TARGETS[key + "_ns"],
                                                    yes(e["holds_ns"]), cpu))
                sec = x["runs"][setup]["sections_ns_per_atom_step_of_fastest"]
                short = setup[len("MEMBRANE, "):]
                if "holds_modify" in e:
                    for part, tkey, flag in (("Modify", "modify_ns", "holds_modify"),
                                             ("Neigh", "neigh_ns", "holds_neigh")):
                        L.append("| crumple (%s), %s | %s ns per atom-step of the fastest repeat "
                                 "| %.1f | <= %g | %s | - | %s |" % (
                                     part, short, part, sec[part], TARGETS[tkey],
                                     yes(e[flag]), cpu))
                kernels = sec["Pair"] + sec["Bond"]
                total = sum(sec.values())
                L.append("| crumple (floor), %s | Pair + Bond ns per atom-step; the step's share "
                         "outside them | %.1f; %.0f %% | measured (no target) | - | - | %s |" % (
                             short, kernels, 100.0 * (1.0 - kernels / total), cpu))
        if name == "hybrid":
            t = x["runs"]["1 x 1 omp"]["ns_per_atom_step"]
            L.append("| crumple (time, -sf omp) | MEMBRANE ns per atom-step, 1 rank x 1 thread "
                     "| %.1f (%.1f) | <= %g | %s | - | %s |" % (
                         t["min"], t["median"], TARGETS["crumple_ns"], yes(x["holds_ns"]), cpu))
        if name == "neighbor" and "skin 0.3" in x["runs"]:
            r = x["runs"]["skin 0.3"]
            sec = r["sections_ns_per_atom_step_of_fastest"]
            L.append("| neighbor (schedule rate) | Neigh ns per atom-step, skin 0.3 (steps per "
                     "build) | %.2f (%s) | <= %g | %s | - | %s |" % (
                         sec["Neigh"], "-" if r["steps_per_build"] is None else
                         "%.0f" % r["steps_per_build"], TARGETS["neigh_ns"],
                         yes(sec["Neigh"] <= TARGETS["neigh_ns"]), cpu))
        if name == "contact":
            rh = x["ratio_hooke"]
            L.append("| contact (hooke) | membrane/contact hooke / gran/hooke | %.3f (%.3f) | %s "
                     "| %s | %.3f | %s |" % (rh["min"], rh["median"], x["target"],
                                             yes(x["holds_hooke"]),
                                             x["ratio_hooke_cpu"]["min"], cpu))
    return "\n".join(L)


def style_rows(runs, key):
    return "\n".join("| %s | %s |" % (name, fmt(r[key])) for name, r in runs.items())


def header(res):
    m = res["machine"]
    return {"tiny": " --tiny" if res["tiny"] else "", "repeat": res["repeat"],
            "cpu": m.get("cpu", "?"), "nproc": m.get("nproc"),
            "simd": m.get("simd", "not recorded"),
            "memory_gb": m.get("memory_gb", "?"), "lammps_version": res["lammps_version"],
            "date": res["date"], "git_commit": res["git_commit"],
            "load_before": res["load_before"], "load_after": res["load_after"],
            "wall_s": res["wall_s"], "summary": summary_rows(res["cases"]),
            "older": older_cases(res)}


def older_cases(res):
    """The cases an --update run kept from earlier runs: one line per earlier run."""
    runs = {}
    for name, c in res["cases"].items():
        m = c.get("bench_run")
        if m and m.get("date") != res["date"]:
            runs.setdefault((m.get("date"), m.get("git_commit"), str(m.get("load_before")),
                             str(m.get("load_after"))), []).append(name)
    if not runs:
        return ""
    lines = ["| earlier run (bench/run.sh --update kept its cases) | %s on %s, commit %s, load "
             "%s / %s |" % (", ".join(names), date, commit, lb, la)
             for (date, commit, lb, la), names in sorted(runs.items(), key=str)]
    return "\n" + "\n".join(lines)


def beam(x, size):
    return {"W": size["W"], "atoms": x["atoms"], "bonds": x["bonds"], "steps": x["steps"],
            "rows": style_rows(x["runs"], "ns_per_bond_step")}


def contact(x, size):
    return {"atoms": x["atoms"], "steps": x["steps"],
            "rows": style_rows(x["runs"], "ns_per_atom_step")}


FUSED_NOTE = (' "%s" and "%s": fix membrane/nve (doc/fix_membrane_nve.rst: velocity Verlet with '
              'the damping in the same two passes over the atoms, orientation update cayley) in '
              'place of fix nve/bpm/sphere + fix membrane/damping.')


def crumple(x, size):
    pr = x["prep"]
    return {"W": size["W"], "atoms": x["atoms"], "bonds": x["bonds"] or 0, "X0": pr["X0"],
            "X1": pr["X1"], "prep_steps": pr["steps"], "X2": pr["X2"], "steps": x["steps"],
            "sections": section_table("set-up", x["runs"]), "every4": EVERY4,
            "fused_note": FUSED_NOTE % (FUSED, FUSED4) if FUSED in x["runs"] else ""}


def neighbor(x, size):
    rows = ["| %s | %s | %s | %s | %s | %s |" % (
        name, r["builds"], "-" if r["steps_per_build"] is None else "%.0f" % r["steps_per_build"],
        r["dangerous_builds"], r["neighbors"], fmt(r["ns_per_atom_step"]))
        for name, r in x["runs"].items()]
    damping = ", ".join("%s %g" % (k[len("membrane_"):], v) for k, v in x.get("set", {}).items())
    return {"X": x["X"], "atoms": x["atoms"], "speed": x["speed"], "settle": x["settle"],
            "set": damping or "paper.membrane's",
            "steps": x["steps"], "rows": "\n".join(rows),
            "sections": section_table("skin", x["runs"])}


def relax(x, size):
    rows = ["| %s | %s | %d | %s | %.3g | %.3g | %s |" % (
        name, "-" if r["gamma_t"] is None else "%g" % r["gamma_t"], r["steps"],
        "yes" if r["converged"] else "**no** (at the cap)", r["residual"], r["ftol"],
        "%.3g / %.3g / %.3g" % (r["loop_s"]["min"], r["loop_s"]["median"], r["loop_s"]["max"]))
        for name, r in x["runs"].items()]
    return {"W": size["W"], "atoms": x["atoms"], "phi": x["phi"], "tol": size["tol"],
            "maxsteps": size["maxsteps"], "rows": "\n".join(rows), "steps_ratio": x["steps_ratio"],
            "ratio": x["ratio"]["min"]}


def scaling(x, size):
    rows = ["| %s | %d | %s | %d | %s | %.1f | %s | %.1f | %.2f | %.2f | %.2f |" % (
        W, r["atoms"], r["bonds"], r["steps"], fmt(r["ns_per_atom_step"]),
        r["maxrss_kb"] / 1024.0, r["lammps_mb"], r["bins_bytes"] / 2.0 ** 20,
        r["rss_bytes_per_atom"] / 1024.0, r["rss_without_bins_bytes_per_atom"] / 1024.0,
        r["alloc_without_bins_bytes_per_atom"] / 1024.0) for W, r in x["runs"].items()]
    return {"rows": "\n".join(rows), "spread": 100 * x["spread"],
            "rss": x["marginal_rss_bytes_per_atom"],
            "rss_without_bins": x["marginal_rss_without_bins_bytes_per_atom"],
            "alloc_without_bins": x["marginal_alloc_without_bins_bytes_per_atom"]}


def parallel(x, size):
    n = x["ranks"]
    rows = []
    for W, r in x["runs"].items():
        cpu = r["efficiency_cpu"]
        cpu = ("%.2f (%.2f)" % (cpu["min"], cpu["median"])
               if None not in (cpu["min"], cpu["median"]) else "-")
        rows.append("| %s | %d | %d | %s | %s | %.2f (%.2f) | %s |" % (
            W, r["atoms"], r["steps"], fmt(r["ns_per_atom_step_np1"]),
            fmt(r["ns_per_atom_step_np%d" % n]), r["efficiency"]["min"],
            r["efficiency"]["median"], cpu))
    return {"n": n, "rows": "\n".join(rows)}


def hybrid(x, size):
    return {"atoms": x["atoms"], "steps": x["steps"],
            "sections": section_table("ranks x threads", x["runs"]),
            "ratio": x["ratio"]["min"], "ratio_median": x["ratio"]["median"],
            "omp_overhead": x["omp_overhead"]["min"],
            "thread_speedup": x["thread_speedup"]["min"]}


def profile(x, size):
    labels = list(x["runs"])
    names = list(next(iter(x["runs"].values())))
    L = ["| part | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for name in names:
        L.append("| %s | %s |" % (name, " | ".join("%.1f" % x["runs"][lab][name]
                                                   for lab in labels)))
    L.append("| total | %s |" % " | ".join("%.1f" % sum(x["runs"][lab].values())
                                           for lab in labels))
    return {"frequency": x["frequency"],
            "scaled_to": ", ".join("%s %.1f" % kv for kv in x["scaled_to_ns"].items()),
            "recorded": ", ".join("%.1f" % v for v in x["recorded_ns"].values()),
            "table": "\n".join(L)}


def costmodel(x, size):
    t = x["prediction"]
    checks = ["| %s | %d | %s | %.0f | %.0f | %.2f |" % (
        c["state"], c["ranks"], " x ".join(str(g) for g in c["grid"]), c["measured"],
        c["model"], c["model"] / c["measured"] if c["measured"] else float("nan"))
        for c in x["checks"]]
    rows = []
    for row in x["rows"]:
        for i, s in enumerate(row["states"]):
            rows.append("| %s | %d | %s | %s | %.0f | %.0f | %.1f | %.1f | %.1f | %.1f | %.2f | %s |"
                        % (row["cutoff"], row["cores"], s["state"],
                           " x ".join(str(g) for g in s["grid"]), s["local"], s["ghosts"],
                           s["atoms_ns"] / 1e3, s["ghosts_ns"] / 1e3, s["network_ns"] / 1e3,
                           s["step_ns"] / 1e3, s["efficiency"],
                           "%.1f" % row["hours"] if i == 0 else ""))
    g = x.get("large")
    if g:
        bpa = g["bytes_per_atom"]
        large = ("\n\nCheck at scale (issue 33, item 5): a flat W = %d sheet, %d spheres, %d steps "
                 "with the same set-up: %.1f ns per atom-step at 1 rank; at 2 ranks a step took "
                 "%.0f us against %.0f us from (M1) with that time, t_ghost and this machine's "
                 "assumed latency %.1f us and %.0f GB/s (model / measured %.2f); ghosts per rank "
                 "%s measured, %.0f from (M3). LAMMPS's allocation per local atom: %s."
                 % (g["W"], g["atoms"], g["steps"], g["t_atom_ns"], g["measured_step_ns"] / 1e3,
                    g["model_step_ns"] / 1e3, bench_parallel.ALPHA_NS_LOCAL / 1e3,
                    bench_parallel.BETA_BYTES_PER_NS_LOCAL,
                    g["model_step_ns"] / g["measured_step_ns"],
                    "%.0f" % g["measured_ghosts"] if g["measured_ghosts"] else "-",
                    g["model_ghosts"],
                    ", ".join("%s rank(s) %.0f bytes" % kv for kv in bpa.items()) or "-"))
    else:
        large = ""
    return {"large": large,
            "t_atom_setup": x.get("t_atom_setup", "fix nve/bpm/sphere + fix membrane/damping, "
                                                  "beams every step"),
            "bytes_per_ghost": cost_model.BYTES_PER_GHOST, "t_atom_ns": x["t_atom_ns"],
            "t_ghost_ns": x["t_ghost_ns"],
            "imbalance": ", ".join("%s ranks %.2f" % kv for kv in x["imbalance"].items()),
            "checks": "\n".join(checks), "n_dof": TARGET_N_DOF, "W": t["W"],
            "spheres": t["spheres"], "steps": t["steps"], "alpha_us": t["alpha_ns"] / 1000.0,
            "beta": t["beta_GB_per_s"], "phi": " and ".join("%.1f" % v for v in t["phi"]),
            "rows": "\n".join(rows),
            "cutoffs": ", ".join("%g for %s" % (ghost_cutoff(n), n) for n in CUTOFF_POTENTIALS)}


# the template's blocks after the header, in order: case -> its fields
BLOCKS = [("beam", beam), ("contact", contact), ("crumple", crumple), ("neighbor", neighbor),
          ("relax", relax),
          ("scaling", scaling),
          ("parallel", parallel), ("hybrid", hybrid), ("profile", profile),
          ("costmodel", costmodel)]


def render(res, path=TEMPLATE):
    """results.md's text: the header, then the block of every case that was measured."""
    text = blocks(path)
    c = res["cases"]
    size = TINY if res["tiny"] else FULL
    out = [text["header"].format(**header(res))]
    for name, fields in BLOCKS:
        if name not in c:
            continue
        if name == "profile" and not c[name].get("available"):
            out.append(text["profile_missing"].format(what=c[name]["what"]))
            continue
        out.append(text[name].format(**fields(c[name], size.get(name, {}))))
    return "".join(out).rstrip("\n") + "\n"


def write_markdown(path, res):
    with open(path, "w") as f:
        f.write(render(res))
