# SPDX-License-Identifier: GPL-2.0-only
"""The benchmark harness (bench/run.sh -> bench/bench.py) runs end to end on tiny systems.

No timing is asserted: this only keeps the harness, its decks and its parsing from rotting.
"""

import json
import math
import os
import pathlib
import subprocess

SOURCE = pathlib.Path(os.environ.get("MEMBRANE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
CASES = ["beam", "contact", "crumple", "neighbor", "relax", "scaling", "parallel", "hybrid",
         "costmodel", "profile"]
MEASURED_ONLY = {"hybrid", "costmodel", "profile", "relax", "neighbor"}  # no target: holds None


def numbers(tree):
    """Every number in a JSON tree (dicts and lists), for a finiteness check."""
    if isinstance(tree, bool) or tree is None or isinstance(tree, str):
        return []
    if isinstance(tree, (int, float)):
        return [tree]
    items = tree.values() if isinstance(tree, dict) else tree
    return [x for item in items for x in numbers(item)]


def test_tiny_harness_writes_every_case(tmp_path):
    committed = [SOURCE / "bench" / name for name in ("results.md", "results.json")]
    before = {p: p.stat().st_mtime_ns for p in committed if p.exists()}
    env = dict(os.environ, REPEAT="1")
    proc = subprocess.run([str(SOURCE / "bench" / "run.sh"), "--tiny", "--out", str(tmp_path)],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]

    res = json.loads((tmp_path / "results.json").read_text())
    assert res["tiny"] is True and res["repeat"] == 1
    for key in ("machine", "lammps_version", "date", "git_commit", "load_before", "load_after"):
        assert res[key], key
    assert res["machine"]["nproc"] >= 1
    assert list(res["cases"]) == CASES
    for name, case in res["cases"].items():
        if name == "profile":    # perf's samples by part (or "available": False without perf)
            if case["available"]:
                for shares in case["runs"].values():
                    assert all(v >= 0 for v in shares.values()) and sum(shares.values()) > 0
            continue
        if name == "neighbor":    # builds and times per skin, no ratio
            for skin, r in case["runs"].items():
                assert r["builds"] > 0 and r["steps_per_build"] > 0, skin
                assert r["dangerous_builds"] >= 0 and r["neighbors"] > 0, skin
        else:
            assert isinstance(case["ratio"]["min"], float) and case["ratio"]["min"] > 0, name
        if name in MEASURED_ONLY:
            assert case["holds"] is None, name
        else:
            assert isinstance(case["holds"], bool), name
        values = numbers(case["runs" if "runs" in case else "rows"])
        assert values and all(math.isfinite(v) for v in values), name
    beam = res["cases"]["beam"]
    assert set(beam["runs"]) == {"bpm/rotational", "membrane/beam"}
    assert beam["bonds"] > beam["atoms"] > 0
    contact = res["cases"]["contact"]
    assert set(contact["runs"]) == {"granular hertz/material", "membrane/contact hertz",
                                    "gran/hooke", "membrane/contact hooke"}
    assert contact["atoms"] == 200 and contact["steps"] == 20
    crumple = res["cases"]["crumple"]
    assert set(crumple["runs"]) == {"stock", "MEMBRANE", "MEMBRANE, beams every 4",
                                    "MEMBRANE, fix membrane/nve",
                                    "MEMBRANE, fix membrane/nve, beams every 4"}
    assert isinstance(crumple["every4"]["holds"], bool)
    for key in ("fused", "fused_every4"):
        assert isinstance(crumple[key]["holds"], bool) and isinstance(crumple[key]["holds_ns"], bool)
    relax = res["cases"]["relax"]
    assert set(relax["runs"]) == {"FIRE", "damped, critical", "damped, gamma_t 500"}
    fire = relax["runs"]["FIRE"]
    assert fire["converged"] and 0 < fire["steps"] <= 2000 and fire["residual"] <= fire["ftol"]
    assert crumple["prep"]["X2"] < crumple["prep"]["X1"] < crumple["prep"]["X0"]
    for row in res["cases"]["scaling"]["runs"].values():
        assert row["maxrss_kb"] > 0 and row["rss_bytes_per_atom"] > 0
    for row in res["cases"]["parallel"]["runs"].values():
        assert row["efficiency"]["min"] > 0
    hybrid = res["cases"]["hybrid"]
    assert set(hybrid["runs"]) == {"1 x 1 plain", "1 x 1 omp", "1 x 2 omp", "2 x 1 plain",
                                   "2 x 1 omp"}
    cost = res["cases"]["costmodel"]
    # the ghost formula (M3) against LAMMPS's counts at 1, 2, 4 ranks
    assert [c["ranks"] for c in cost["checks"]] == [1, 2, 4, 2, 4]
    for check in cost["checks"]:
        assert check["measured"] > 0 and abs(check["model"] / check["measured"] - 1) < 0.15, check
    assert {row["cores"] for row in cost["rows"]} == {1, 64, 512}

    md = (tmp_path / "results.md").read_text()
    for heading in ("## Summary", "## Beam", "## Contact", "## Crumple", "## Scaling",
                    "## Parallel", "## Hybrid", "## Cost model"):
        assert heading in md, heading
    assert res["lammps_version"] in md
    # the tiny run never overwrites the committed full results
    assert before == {p: p.stat().st_mtime_ns for p in committed if p.exists()}


def test_ratio_of_a_time_below_the_cpu_clock_is_none():
    # a --tiny run can print "0.0% CPU use": its CPU-scaled time is 0 (a CI run divided by it)
    import sys
    sys.path.insert(0, str(SOURCE / "bench"))    # bench.py's own modules
    import bench_harness
    assert bench_harness.ratio({"min": 1.0, "median": 3.0}, {"min": 0.0, "median": 2.0}) == \
        {"min": None, "median": 1.5}


def test_perf_report_lines_go_to_their_part():
    import sys
    sys.path.insert(0, str(SOURCE / "bench"))
    import bench_parallel
    report = """# Samples: 10K of event 'cpu-clock'
#
    47.03%          4731  [.] LAMMPS_NS::BondMembraneBeam::compute_bonds
     8.59%           864  [.] LAMMPS_NS::NPairBinOmp<1, 1, 0, 1, 0>::build
     2.92%           294  [.] (anonymous namespace)::richardson_lanes
     1.35%           136  [.] LAMMPS_NS::FixNVEBPMSphereOMP::final_integrate
     1.58%           159  [.] __memset_avx512_unaligned_erms
     0.33%            33  [.] do_lookup_x
"""
    samples = bench_parallel.perf_group_samples(report)
    assert samples["beam (membrane/beam: gather, kernel, apply)"] == 4731
    assert samples["neighbor lists, bond list, bond history"] == 864
    assert samples["integrator (nve/bpm/sphere)"] == 294 + 136
    assert samples["memory (memset, memmove, page faults)"] == 159
    assert samples["other"] == 33
    assert sum(samples.values()) == 4731 + 864 + 294 + 136 + 159 + 33


def test_update_keeps_the_other_cases_and_names_their_run(tmp_path):
    """bench/run.sh --only CASE --update re-measures one case into an existing results.json:
    the other cases stay as they were, and the report says which earlier run they come from."""
    committed = json.loads((SOURCE / "bench" / "results.json").read_text())
    (tmp_path / "results.json").write_text(json.dumps(committed))
    env = dict(os.environ, REPEAT="1")
    proc = subprocess.run([str(SOURCE / "bench" / "run.sh"), "--tiny", "--only", "neighbor",
                           "--update", "--out", str(tmp_path)],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    res = json.loads((tmp_path / "results.json").read_text())
    assert res["cases"]["neighbor"]["bench_run"]["date"] == res["date"]
    for name, case in committed["cases"].items():
        if name == "neighbor":
            continue
        kept, case = dict(res["cases"][name]), dict(case)
        run = kept.pop("bench_run")
        case.pop("bench_run", None)
        assert kept == case, name                       # unchanged, only stamped
        assert run["date"] != res["date"], name
    text = (tmp_path / "results.md").read_text()
    assert "earlier run (bench/run.sh --update kept its cases) | beam, contact" in text
