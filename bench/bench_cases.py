# SPDX-License-Identifier: GPL-2.0-only
"""The benchmark cases against stock LAMMPS (beam, contact, crumple, scaling, parallel), their
sizes and the performance targets; the parallel ones (hybrid, costmodel, profile) are in
bench_parallel.py."""

import os
import re

from bench_harness import _div, compared, cpu_scaled, measure, stats

CASES = ["beam", "contact", "crumple", "neighbor", "relax", "scaling", "parallel", "hybrid",
         "costmodel", "profile"]

FULL = {
    "beam": {"W": 80, "steps": 1000},
    "contact": {"natoms": 20000, "steps": 500},
    "crumple": {"W": 80, "nprep": 4000, "steps": 1000, "ratio_X1": 0.6},
    # the neighbor list at the schedule's rate: the crumple state (X = 49.2 of 82) continued at
    # the wall speed of the full fig. 4 W = 80 run at that side (quadratic schedule 84 -> 16.9
    # in 7e6 steps: dX/dstep = 2 (X0 - X1)(1 - s)/nsteps = 1.33e-5 d per step at X = 49.2,
    # 1/620 of the crumple case's), with the full runs' damping and beams (potentials/
    # calibrated.membrane: gamma_t 500, gamma_r 50, h 0.5; the prep's own motion then decays in
    # m/gamma_t = 2e-3 tau = 20 steps), after `settle` untimed steps; skins in d
    "neighbor": {"speed": 1.33e-5, "settle": 20000, "steps": 20000,
                 "skins": [0.1, 0.2, 0.3, 0.5],
                 "set": {"membrane_gamma_t": 500.0, "membrane_gamma_r": 50.0,
                         "membrane_h": 0.5}},
    # FIRE against damped dynamics on a crumpled W = 40 state (phi 0.14), to 1e-4 of the mean
    # contact force; gamma_t 1.18 = 2 m omega_1, the lowest bending mode of the W = 40 sheet
    # of paper.membrane (omega_1 = 0.59, potentials/calibrated.membrane's header)
    "relax": {"W": 40, "nprep": 20000, "steps": 1000, "ratio_X1": 0.45, "tol": 1e-4,
              "maxsteps": 200000, "gamma_critical": 1.18},
    # every size runs the same steps: the same stage of the same ramp (see the table text)
    "scaling": {"sizes": [20, 40, 80, 160], "steps": 500},
    "parallel": {"sizes": [80, 160], "ranks": 2},
    # hybrid and costmodel use the crumple case's state
    "costmodel": {"natoms": 20000, "W_sheet": 80, "ranks": [1, 2, 4], "ghost_steps": 200,
                  "W_large": 320, "large_steps": 2000},
}
TINY = {
    "beam": {"W": 6, "steps": 20},
    "contact": {"natoms": 200, "steps": 20},
    "crumple": {"W": 6, "nprep": 100, "steps": 20, "ratio_X1": 0.6},
    "neighbor": {"speed": 1.33e-5, "settle": 20, "steps": 20, "skins": [0.1, 0.3],
                 "set": {"membrane_gamma_t": 500.0, "membrane_gamma_r": 50.0,
                         "membrane_h": 0.5}},
    "relax": {"W": 6, "nprep": 200, "steps": 20, "ratio_X1": 0.6, "tol": 1e-2, "maxsteps": 2000,
              "gamma_critical": 1.18},
    "scaling": {"sizes": [6, 8], "steps": 20},
    "parallel": {"sizes": [6, 8], "ranks": 2},
    "costmodel": {"natoms": 300, "W_sheet": 8, "ranks": [1, 2, 4], "ghost_steps": 10,
                  "W_large": 12, "large_steps": 20},
}
# the performance issue's targets: beam <= 0.3 x bpm/rotational, the crumple step <= 0.25 x
# the stock set-up and <= 130 ns per atom-step on one core, parallel efficiency >= 0.9 at
# W = 160; contact and scaling from the first benchmarks
TARGETS = {"beam": 0.3, "contact": 0.8, "crumple": 0.25, "scaling": 0.2, "parallel": 0.9,
           "crumple_ns": 130.0,
           # the second performance issue's: fix membrane/nve, every 1 and every 4
           "fused": 0.20, "fused_ns": 130.0, "fused_every4": 0.12, "fused_every4_ns": 80.0,
           # and its sections, ns per atom-step: Modify (the fixes), Neigh (the list builds)
           "modify_ns": 20.0, "neigh_ns": 15.0}


def case_beam(run, p, repeat):
    var = {"W": p["W"], "steps": p["steps"]}
    setups = [("bpm/rotational", "in.beam", dict(var, style="bpm")),
              ("membrane/beam", "in.beam", dict(var, style="membrane"))]
    key = "ns_per_bond_step"
    res, r = measure(run, setups, repeat,
                     lambda r: r["sections"]["Bond"] * 1e9 / (r["bonds"] * r["steps"]), key)
    return {"what": "Bond time per bond and step (ns)", "atoms": r["atoms"], "bonds": r["bonds"],
            "steps": r["steps"], "runs": res, "compared": "membrane/beam / bpm/rotational",
            **compared(res, "membrane/beam", "bpm/rotational", key),
            "target": "<= %g" % TARGETS["beam"], "holds": None}


def case_contact(run, p, repeat):
    var = {"natoms": p["natoms"], "steps": p["steps"]}
    setups = [("granular hertz/material", "in.contact.granular", var),
              ("membrane/contact hertz", "in.contact.membrane", dict(var, law="hertz")),
              ("gran/hooke", "in.contact.granhooke", var),
              ("membrane/contact hooke", "in.contact.membrane", dict(var, law="hooke"))]
    key = "ns_per_atom_step"
    res, r = measure(run, setups, repeat,
                     lambda r: r["sections"]["Pair"] * 1e9 / (r["atoms"] * r["steps"]), key)
    hooke = compared(res, "membrane/contact hooke", "gran/hooke", key)
    return {"what": "Pair time per atom and step (ns)", "atoms": r["atoms"], "steps": r["steps"],
            "neighbors": r.get("neighbors"), "runs": res,
            "compared": "membrane/contact hertz / granular hertz/material; "
                        "membrane/contact hooke / gran/hooke",
            **compared(res, "membrane/contact hertz", "granular hertz/material", key),
            "ratio_hooke": hooke["ratio"], "ratio_hooke_cpu": hooke["ratio_cpu"],
            "target": "<= %g" % TARGETS["contact"]}


EVERY4 = "MEMBRANE, beams every 4"
FUSED = "MEMBRANE, fix membrane/nve"
FUSED4 = "MEMBRANE, fix membrane/nve, beams every 4"


def loop_ns_per_atom_step(r):
    """The loop time per atom and step of a parsed log (ns)."""
    return r["loop"] * 1e9 / (r["atoms"] * r["steps"])


def crumple_state(run, p):
    """The crumple case's state, made once per bench run: the W sheet crumpled from X0 to X1
    (write_data), and the variables of in.crumple.membrane that continue the compression
    at the same rate (mode time)."""
    key = ("crumple", p["W"], p["nprep"], p["steps"], p["ratio_X1"])
    if key not in run.states:
        data = os.path.join(run.workdir, "crumple.W%d.data" % p["W"])
        X0 = p["W"] + 2.0
        prep = run.run("in.crumple.membrane", {"mode": "prep", "W": p["W"],
                                               "nprep": p["nprep"], "data": data,
                                               "X1": p["ratio_X1"] * X0},
                       "crumple_prep_W%d" % p["W"])
        X1, cx, cy, cz = prep["crumple"]
        X2 = X1 - (X0 - X1) * p["steps"] / p["nprep"]    # the same compression rate
        var = {"mode": "time", "data": data, "steps": p["steps"], "X1": X1, "X2": X2,
               "cx": cx, "cy": cy, "cz": cz}
        run.states[key] = (prep, X0, var)
    return run.states[key]


def case_crumple(run, p, repeat):
    prep, X0, var = crumple_state(run, p)
    # every 4: the beams on the outer level of multiple time stepping (bond_style keyword every)
    # fused: fix membrane/nve (integration and damping in one set of passes, rotate cayley)
    setups = [("stock", "in.crumple.stock", var), ("MEMBRANE", "in.crumple.membrane", var),
              (EVERY4, "in.crumple.membrane", {**var, "membrane_beam_every": 4}),
              (FUSED, "in.crumple.membrane", {**var, "integrator": "fused"}),
              (FUSED4, "in.crumple.membrane",
               {**var, "integrator": "fused", "membrane_beam_every": 4})]
    key = "ns_per_atom_step"
    res, r = measure(run, setups, repeat, loop_ns_per_atom_step, key)
    return {"what": "Loop time per atom and step (ns)", "atoms": r["atoms"],
            "bonds": r.get("bonds"), "steps": r["steps"], "neighbors": r.get("neighbors"),
            "prep": {"steps": prep["steps"], "X0": X0, "X1": var["X1"], "X2": var["X2"]},
            "runs": res, "compared": "MEMBRANE / stock",
            **compared(res, "MEMBRANE", "stock", key), "target": "<= %g" % TARGETS["crumple"],
            "every4": compared(res, EVERY4, "stock", key),
            "fused": compared(res, FUSED, "stock", key),
            "fused_every4": compared(res, FUSED4, "stock", key)}


def skin_name(skin):
    return "skin %g" % skin


def case_neighbor(run, pc, p, repeat):
    """Neighbor list builds and their cost in a crumple at the schedule's rate (issue 33, item
    2): the crumple state continued at p["speed"] (d per step) with each skin of p["skins"], the
    fast set-up (fix membrane/nve, beams every 4) and neigh_modify every 1 delay 0 check yes
    (potentials/paper.membrane); builds and dangerous builds as LAMMPS counts them."""
    prep, X0, var = crumple_state(run, pc)
    Xs = var["X1"] - p["speed"] * p["settle"]
    base = {**var, "steps": p["steps"], "settle": p["settle"], "Xs": Xs,
            "X2": Xs - p["speed"] * p["steps"], "integrator": "fused", "membrane_beam_every": 4,
            **p["set"]}
    setups = [(skin_name(k), "in.crumple.membrane", {**base, "membrane_skin": k})
              for k in p["skins"]]
    key = "ns_per_atom_step"
    builds = {}
    res, r = measure(run, setups, repeat, loop_ns_per_atom_step, key,
                     on_run=lambda name, r: builds.setdefault(name, (
                         r.get("neighbor_builds"), r.get("dangerous_builds"),
                         r.get("neighbors"))))
    for name, (n, bad, pairs) in builds.items():
        res[name].update(builds=n, dangerous_builds=bad, neighbors=pairs,
                         steps_per_build=p["steps"] / n if n else None)
    return {"what": "Loop time per atom and step (ns) and neighbor builds at the schedule's rate",
            "atoms": r["atoms"], "steps": p["steps"], "settle": p["settle"],
            "speed": p["speed"], "X": var["X1"], "set": p["set"], "runs": res,
            "compared": "none",
            "target": "none", "holds": None}


RELAX_SETUPS = ("FIRE", "damped, critical", "damped, gamma_t 500")


def case_relax(run, p, repeat):
    """Steps and time to rest (largest force and torque <= tol x the mean contact force) of a
    crumpled state, walls held: fix membrane/fire, and damped dynamics at the lowest mode's
    critical damping and at gamma_t = 500 (the calibrated set's), at most maxsteps."""
    prep, X0, var = crumple_state(run, p)
    base = {"data": var["data"], "X1": var["X1"], "cx": var["cx"], "cy": var["cy"],
            "cz": var["cz"], "tol": p["tol"], "maxsteps": p["maxsteps"]}
    g = p["gamma_critical"]
    variables = [{"relax": "fire"}, {"relax": "damped", "gamma_t": g, "gamma_r": g / 10.0},
                 {"relax": "damped", "gamma_t": 500.0, "gamma_r": 50.0}]
    runs = {}
    for _ in range(repeat):
        for name, v in zip(RELAX_SETUPS, variables):
            r = run.run("in.relax", {**base, **v}, re.sub(r"\W", "_", name))
            x = r["relax"]
            row = runs.setdefault(name, {"steps": x["steps"], "residual": x["residual"],
                                         "ftol": x["ftol"], "converged": x["residual"] <= x["ftol"],
                                         "gamma_t": v.get("gamma_t"), "loop_s": []})
            row["loop_s"].append(max(r["loops"], key=lambda loop: loop[1])[0])    # the relaxation
    for row in runs.values():
        row["loop_s"] = stats(row["loop_s"])
    fire, crit = runs["FIRE"], runs["damped, critical"]
    return {"what": "Steps and loop time to rest of a crumpled state", "atoms": prep["atoms"],
            "phi": prep["atoms"] * 3.141592653589793 / 6.0 / var["X1"] ** 3, "X1": var["X1"],
            "runs": runs, "compared": "FIRE loop time / critically damped loop time",
            "ratio": {"min": fire["loop_s"]["min"] / crit["loop_s"]["min"]},
            "steps_ratio": fire["steps"] / crit["steps"], "target": "none", "holds": None}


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
        if name in ("hybrid", "costmodel", "profile", "relax", "neighbor"):    # no ratio target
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
                c["every4"]["holds"] = c["every4"]["ratio"]["min"] <= TARGETS[name]
                c["every4"]["holds_ns"] = (c["runs"][EVERY4]["ns_per_atom_step"]["min"]
                                           <= TARGETS["crumple_ns"])
                for key, setup in (("fused", FUSED), ("fused_every4", FUSED4)):
                    sec = c["runs"][setup]["sections_ns_per_atom_step_of_fastest"]
                    c[key]["holds_modify"] = sec["Modify"] <= TARGETS["modify_ns"]
                    c[key]["holds_neigh"] = sec["Neigh"] <= TARGETS["neigh_ns"]
                    c[key]["holds"] = c[key]["ratio"]["min"] <= TARGETS[key]
                    c[key]["holds_ns"] = (c["runs"][setup]["ns_per_atom_step"]["min"]
                                          <= TARGETS[key + "_ns"])
    if "hybrid" in cases:
        h = cases["hybrid"]
        h["holds_ns"] = h["runs"]["1 x 1 omp"]["ns_per_atom_step"]["min"] <= TARGETS["crumple_ns"]
