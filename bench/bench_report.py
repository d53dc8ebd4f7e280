"""bench/results.md from the cases' results (bench.py writes results.json beside it)."""

import bench_parallel
from bench_cases import CASES, EVERY4, FULL, TARGETS, TINY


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
            e, t4 = x["every4"], x["runs"][EVERY4]["ns_per_atom_step"]
            L.append("| crumple, beams every 4 | MEMBRANE every 4 / stock | %.3f (%.3f) | %s "
                     "| %s | - | %s |" % (e["ratio"]["min"], e["ratio"]["median"], x["target"],
                                         yes(e["holds"]), cpu))
            L.append("| crumple (time), beams every 4 | MEMBRANE every 4 ns per atom-step, "
                     "1 rank | %.1f (%.1f) | <= %g | %s | - | %s |" % (
                         t4["min"], t4["median"], TARGETS["crumple_ns"], yes(e["holds_ns"]), cpu))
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
              "membrane/damping; both with fix nve/bpm/sphere. \"%s\": the MEMBRANE set-up with "
              "bond_style membrane/beam every 4 (multiple time stepping, "
              "doc/bond_membrane_beam.rst). Section columns: ns per atom-step of the fastest "
              "repeat." % EVERY4, ""]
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
