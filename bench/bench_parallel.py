# SPDX-License-Identifier: GPL-2.0-only
"""The benchmark cases of parallel runs beyond the MPI efficiency: OpenMP against MPI on the
crumple state (hybrid), and the cost model of a cluster run (costmodel, bench/cost_model.py).
Called by bench.py, which owns the runner, the statistics and the report."""

import math
import os

import cost_model
from bench_cases import loop_ns_per_atom_step
from bench_harness import measure, ratio    # puts tools/ on sys.path
from membrane.io.params import set_number

POTENTIALS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "potentials")


def ghost_cutoff(potential):
    """membrane_comm_cutoff of potentials/<potential>.membrane, as a deck sees it (the first
    definition of the index variable; membrane.io.params, the one reader of parameter files)."""
    return set_number(POTENTIALS, potential, "membrane_comm_cutoff")

# hybrid: (label, MPI ranks, OpenMP threads per rank; 0 = the plain styles)
HYBRID_SETUPS = [("1 x 1 plain", 1, 0), ("1 x 1 omp", 1, 1), ("1 x 2 omp", 1, 2),
                 ("2 x 1 plain", 2, 0), ("2 x 1 omp", 2, 1)]

# costmodel assumptions (written beside the model in results.md)
ALPHA_NS = 2000.0             # MPI latency per message between nodes (InfiniBand class)
BETA_BYTES_PER_NS = 5.0       # per-rank bandwidth, 5 GB/s
TARGET_N_DOF = 1.0e6          # 6 degrees of freedom per sphere
TARGET_STEPS = 7.0e6          # t = 700 at dt = 1e-4, as the W = 40 and 80 full runs
TARGET_CORES = [64, 512]
CUTOFF_POTENTIALS = ["paper", "paper-tethered"]    # their ghost cutoffs (beams to 3 d; tethers)
CRUMPLED_PHI = [0.5, 0.8]
# this machine's shared memory, for the large-sheet check of (M1) at 2 ranks here (assumed, stated)
ALPHA_NS_LOCAL = 500.0
BETA_BYTES_PER_NS_LOCAL = 5.0


def case_hybrid(run, state, repeat):
    """ns per atom-step of the crumple state for each of HYBRID_SETUPS (wall time)."""
    _, _, var = state
    setups = [(label, "in.crumple.membrane", var, {"ranks": ranks, "threads": threads})
              for label, ranks, threads in HYBRID_SETUPS]
    key = "ns_per_atom_step"
    runs, r = measure(run, setups, repeat, loop_ns_per_atom_step, key)
    t = {label: x[key] for label, x in runs.items()}
    return {"what": "crumple state, loop time per atom-step (ns) by ranks x threads",
            "atoms": r["atoms"], "steps": r["steps"], "runs": runs,
            "compared": "1 x 2 omp / 2 x 1 plain (time)",
            "ratio": ratio(t["1 x 2 omp"], t["2 x 1 plain"]),
            "omp_overhead": ratio(t["1 x 1 omp"], t["1 x 1 plain"]),
            "thread_speedup": ratio(t["1 x 1 plain"], t["1 x 2 omp"]),
            "target": "measured (no target)", "holds": None}


def _counts(run, deck, var, ranks, tag):
    r = run.run(deck, var, tag, ranks)
    steps = max(r["steps"], 1)
    return {"ranks": ranks, "grid": r.get("grid"), "nlocal": r.get("nlocal"),
            "nghost": r.get("nghost"), "box": r.get("ghost_box"), "atoms": r["atoms"],
            "loop_ns_per_step": r["loop"] * 1e9 / steps,
            "comm_ns_per_step": r["sections"].get("Comm", 0.0) * 1e9 / steps, "steps": r["steps"],
            "lammps_mb": r.get("lammps_mb"), "maxrss_kb": r.get("maxrss_kb"),
            "cpu_use": r.get("cpu_use")}


# the new profile: the fastest set-up of the crumple case (fix membrane/nve, beams every 4)
FAST = {"integrator": "fused", "membrane_beam_every": 4}


def large_sheet_check(run, p, t_ghost, cutoff):
    """Issue 33, item 5: a flat W = p["W_large"] sheet (about 1.2e5 spheres at 320) for
    p["large_steps"] steps at 1 and 2 ranks, the fast set-up; (M1) at 2 ranks from the 1-rank
    time per atom-step of the same sheet and t_ghost, against the measured step; and the
    memory per atom (LAMMPS's allocation per rank / local atoms) at both."""
    var = {"mode": "flat", "W": p["W_large"], "steps": p["large_steps"], **FAST}
    one = _counts(run, "in.crumple.membrane", var, 1, "large_np1")
    two = _counts(run, "in.crumple.membrane", var, 2, "large_np2")
    N, lengths, density = cost_model.sheet_state(p["W_large"])
    t_atom = one["loop_ns_per_step"] / one["atoms"]
    model = cost_model.step_ns(2, one["atoms"], lengths, density, cutoff, t_atom, t_ghost,
                               ALPHA_NS_LOCAL, BETA_BYTES_PER_NS_LOCAL)
    return {"W": p["W_large"], "atoms": one["atoms"], "steps": one["steps"],
            "t_atom_ns": t_atom, "np1": one, "np2": two,
            "model_step_ns": model["step_ns"], "model_ghosts": model["ghosts"],
            "measured_step_ns": two["loop_ns_per_step"],
            "measured_ghosts": (two["nghost"] or {}).get("ave"),
            "bytes_per_atom": {str(r["ranks"]): r["lammps_mb"] * 2.0 ** 20 / (r["atoms"] / r["ranks"])
                               for r in (one, two) if r["lammps_mb"]}}


def case_costmodel(run, state, p, hybrid=None):
    """Counts at 1, 2, 4 ranks (4 oversubscribed: counts only), t_atom and t_ghost from the
    crumple state at 1 and 2 ranks, (M3) checked against the counts, and the predictions."""
    _, _, var = state
    checks = []
    cutoff = ghost_cutoff("paper")    # what in.crumple.membrane uses
    # (M3) on a dense random packing (periodic) and on the flat sheet (shrink-wrapped)
    for ranks in p["ranks"]:
        c = _counts(run, "in.ghosts", {"natoms": p["natoms"], "cutoff": cutoff}, ranks,
                    "ghosts_np%d" % ranks)
        lx, ly, lz = c["box"][:3]
        model = cost_model.ghosts(ranks, (lx, ly, lz), c["atoms"] / (lx * ly * lz), cutoff,
                                  tuple(c["grid"]), periodic=True)
        checks.append({"state": "dense packing (periodic, phi 0.6)", "ranks": ranks,
                       "grid": c["grid"], "measured": c["nghost"]["ave"], "model": model})
    N_sheet, lengths, density = cost_model.sheet_state(p["W_sheet"])
    for ranks in p["ranks"][1:]:
        c = _counts(run, "in.crumple.membrane", {"mode": "flat", "W": p["W_sheet"], "steps": 0},
                    ranks, "sheet_np%d" % ranks)
        model = cost_model.ghosts(ranks, lengths, density, cutoff, tuple(c["grid"]))
        checks.append({"state": "flat sheet W = %d" % p["W_sheet"], "ranks": ranks,
                       "grid": c["grid"], "measured": c["nghost"]["ave"], "model": model})

    # t_atom from the crumple state; t_ghost from the dense packing at 2 ranks (the machine's
    # 2 cores), whose ~1e4 ghosts per rank make its Comm time the ghosts' (per-message
    # latencies and waiting for the other rank are what the sheet's few hundred measure)
    one = _counts(run, "in.crumple.membrane", {**var, **FAST}, 1, "cost_np1")
    two = _counts(run, "in.crumple.membrane", {**var, **FAST}, 2, "cost_np2")
    dense = _counts(run, "in.ghosts", {"natoms": p["natoms"], "cutoff": cutoff,
                                       "steps": p["ghost_steps"]}, 2, "ghost_time_np2")
    t_atom = one["loop_ns_per_step"] / one["atoms"]
    t_ghost = dense["comm_ns_per_step"] / max(dense["nghost"]["ave"], 1.0)
    imbalance = {str(two["ranks"]): two["nlocal"]["max"] / two["nlocal"]["ave"]}

    # predictions for the target size
    N = int(round(TARGET_N_DOF / 6.0))
    W = int(round(math.sqrt(N * math.sqrt(3.0) / 2.0)))    # a square sheet of N spheres
    N_t, sheet_lengths, sheet_density = cost_model.sheet_state(W)
    states = [("flat sheet", sheet_lengths, sheet_density)]
    for phi in CRUMPLED_PHI:
        lengths_c, density_c = cost_model.crumpled_state(N_t, phi)
        states.append(("crumpled, phi %.1f" % phi, lengths_c, density_c))
    rows = []
    for cutoff in [ghost_cutoff(name) for name in CUTOFF_POTENTIALS]:
        for P in [1] + TARGET_CORES:
            per_state = [cost_model.step_ns(P, N_t, L, rho, cutoff, t_atom, t_ghost,
                                            ALPHA_NS, BETA_BYTES_PER_NS)
                         for _, L, rho in states]
            mean_step = sum(s["step_ns"] for s in per_state) / len(per_state)
            rows.append({"cutoff": cutoff, "cores": P,
                         "states": [dict(s, state=name) for s, (name, _, _) in
                                    zip(per_state, states)],
                         "hours": mean_step * TARGET_STEPS * 1e-9 / 3600.0})
    # the deck's own ghost cutoff (the loop above rebinds `cutoff` to each set's)
    large = large_sheet_check(run, p, t_ghost, ghost_cutoff("paper"))
    return {"what": "cost model of a %.0e-DOF crumple" % TARGET_N_DOF, "checks": checks,
            "large": large, "t_atom_setup": "fix membrane/nve and beams every 4: the fastest "
                                            "set-up of the crumple case",
            "t_atom_ns": t_atom, "t_ghost_ns": t_ghost, "imbalance": imbalance,
            "measured": {"np1": one, "np2": two, "dense_np2": dense},
            "prediction": {"W": W, "spheres": N_t, "steps": TARGET_STEPS, "alpha_ns": ALPHA_NS,
                           "beta_GB_per_s": BETA_BYTES_PER_NS, "phi": CRUMPLED_PHI},
            "rows": rows,
            "compared": "predicted hours of the 1e6-DOF run, %d cores, ghost cutoff %g"
                        % (rows[-1]["cores"], rows[-1]["cutoff"]),
            "ratio": {"min": rows[-1]["hours"]}, "target": "model (no target)", "holds": None}


SECTIONS = ["Pair", "Bond", "Neigh", "Comm", "Modify"]


# profile: perf samples of the crumple step by what they are spent on (the first matching
# pattern of the symbol names perf reports)
PROFILE_GROUPS = [
    ("beam (membrane/beam: gather, kernel, apply)", ("BondMembraneBeam",)),
    ("contacts (membrane/contact)", ("PairMembraneContact",)),
    ("integrator (nve/bpm/sphere)", ("FixNVEBPMSphere", "richardson")),
    ("damping (membrane/damping)", ("FixMembraneDamping",)),
    ("walls (membrane/box)", ("FixMembraneBox",)),
    ("neighbor lists, bond list, bond history", ("NPair", "NBin", "Neighbor::", "NTopo",
                                                "FixBondHistory", "closest_image",
                                                "Special::", "NStencil")),
    ("communication", ("Comm", "AtomVec")),
    ("memory (memset, memmove, page faults)", ("memset", "memmove", "memcpy", "[k]")),
]
PROFILE_FREQUENCY = 4000    # samples per second


def perf_group_samples(report_text):
    """Samples by PROFILE_GROUPS (and "other") of a `perf report --no-children --sort symbol
    --stdio --show-nr-samples` text: lines "  47.03%   4731  [.] Symbol"."""
    samples = {name: 0 for name, _ in PROFILE_GROUPS}
    samples["other"] = 0
    for line in report_text.splitlines():
        parts = line.split(None, 2)
        if len(parts) < 3 or not parts[0].endswith("%") or not parts[1].isdigit():
            continue
        name = next((n for n, patterns in PROFILE_GROUPS if any(p in parts[2] for p in patterns)),
                    "other")
        samples[name] += int(parts[1])
    return samples


def case_profile(run, state, perf, reference_ns=None):
    """perf record of the crumple state (1 rank; plain styles and -sf omp -pk omp 1), the
    loop's samples by PROFILE_GROUPS: a run of the same set-up with 0 steps is subtracted
    (read_data and set-up), at the same sampling frequency. The shares are scaled to
    reference_ns[label] (the unprofiled runs' ns per atom-step: perf slows the recorded run),
    or to the recorded run's own loop time where there is none."""
    import shutil
    import subprocess
    if not shutil.which(perf):
        return {"available": False, "what": "no %s on this machine" % perf}
    _, _, var = state
    out = {"available": True, "frequency": PROFILE_FREQUENCY, "runs": {}}
    for label, threads in (("plain", 0), ("omp, 1 thread", 1)):
        samples = {}
        for steps in (0, var["steps"]):
            data = "%s/perf.%d.%d.data" % (run.workdir, threads, steps)
            r = run.run("in.crumple.membrane", dict(var, steps=steps),
                        "profile_%d_%d" % (threads, steps), threads=threads,
                        wrapper=[perf, "record", "-q", "-F", str(PROFILE_FREQUENCY), "-o", data])
            report = subprocess.run([perf, "report", "-i", data, "--no-children", "--sort",
                                     "symbol", "--stdio", "--show-nr-samples"],
                                    capture_output=True, text=True).stdout
            samples[steps] = perf_group_samples(report)
        # the loop's samples by part, as shares of the recorded run's own loop time (perf's
        # sample count per second is only nominal in a virtual machine)
        loop = {k: max(samples[var["steps"]][k] - samples[0][k], 0) for k in samples[0]}
        total = max(sum(loop.values()), 1)
        recorded = r["loop"] * 1e9 / (r["atoms"] * var["steps"])
        ns = (reference_ns or {}).get(label) or recorded
        out["runs"][label] = {k: v / total * ns for k, v in loop.items()}
        out.setdefault("recorded_ns", {})[label] = recorded
        out.setdefault("scaled_to_ns", {})[label] = ns
    return out
