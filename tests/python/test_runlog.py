# SPDX-License-Identifier: GPL-2.0-only
"""membrane.io.runlog (LAMMPS's run summaries) and membrane.workflow.runcost (the cost table of
examples/README.md, read from the committed logs).

- every field of a summary is read from a synthetic log of two runs (MPI and OpenMP tables,
  the Other row with its empty columns, a 0-step run without a breakdown);
- on a committed log the numbers equal an independent regular expression's;
- the cost of a log: core-ns per atom-step, section shares and steps per build by hand;
- examples/README.md's table is what the committed logs give (regenerated, compared).
"""

import gzip
import pathlib
import re

import pytest

from membrane.io import runlog
from membrane.workflow import runcost

SOURCE = pathlib.Path(__file__).resolve().parents[2]

TWO_RUNS = """\
   Step          Temp
         0   0
      1000   1
Loop time of 12.5 on 2 procs for 1000 steps with 400 atoms

Performance: 1.0 tau/day
95.5% CPU use with 2 MPI tasks x 1 OpenMP threads

MPI task timing breakdown:
Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 1.0        | 1.25       | 1.5        |   3.0 | 10.00
Bond    | 5.0        | 6.25       | 7.5        |   3.0 | 50.00
Neigh   | 0.1        | 0.125      | 0.15       |   0.0 |  1.00
Comm    | 2.0        | 2.5        | 3.0        |  10.0 | 20.00
Output  | 0.001      | 0.00125    | 0.0015     |   0.0 |  0.01
Modify  | 1.5        | 1.875      | 2.0        |   1.0 | 15.00
Other   |            | 0.49875    |            |       |  3.99

Thread timing breakdown (MPI rank 0):
Total threaded time 12.5 / 100.0%
Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 9.0        | 9.0        | 9.0        |   0.0 | 72.00

Nlocal:            200 ave         201 max         199 min
Histogram: 1 0 0 0 0 0 0 0 0 1
Nghost:            150 ave         160 max         140 min
Histogram: 1 0 0 0 0 0 0 0 0 1

Total # of neighbors = 1234
Neighbor list builds = 4
Dangerous builds = 1
   Step          Temp
      1000   1
Loop time of 2.2e-06 on 2 procs for 0 steps with 400 atoms
"""


def test_a_summary_has_every_field():
    first, second = runlog.run_summaries(TWO_RUNS)
    assert (first["loop_time"], first["procs"], first["steps"], first["atoms"]) == (12.5, 2, 1000,
                                                                                    400)
    assert (first["cpu_use"], first["threads"]) == (95.5, 1)
    assert first["sections"] == {"Pair": 1.25, "Bond": 6.25, "Neigh": 0.125, "Comm": 2.5,
                                 "Output": 0.00125, "Modify": 1.875, "Other": 0.49875}
    assert first["percent"]["Bond"] == 50.0 and first["percent"]["Other"] == 3.99
    assert first["nlocal"] == {"ave": 200.0, "max": 201.0, "min": 199.0}
    assert first["nghost"] == {"ave": 150.0, "max": 160.0, "min": 140.0}
    assert (first["neighbors"], first["neighbor_builds"], first["dangerous_builds"]) == (1234, 4, 1)
    # the second run printed no summary: nothing of the first leaks into it
    assert second["steps"] == 0 and "sections" not in second and "neighbor_builds" not in second


def test_a_committed_log_reads_as_a_regex_reads_it():
    path = SOURCE / "examples" / "fig4" / "results" / "full" / "log.W80.lammps.gz"
    text = gzip.open(path, "rt").read()
    runs = [r for r in runlog.run_summaries(text) if r["steps"] > 0]
    loops = [m for m in re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps", text,
                                   re.M) if int(m[2]) > 0]
    assert [(r["loop_time"], r["procs"], r["steps"]) for r in runs] == \
        [(float(a), int(b), int(c)) for a, b, c in loops]
    bond = [float(v) for v in re.findall(r"^Bond\s+\|\s*\S+\s*\|\s*(\S+)", text, re.M)]
    assert [r["sections"]["Bond"] for r in runs] == bond[:len(runs)]
    total = sum(runs[-1]["sections"].values())
    assert total == pytest.approx(runs[-1]["loop_time"], rel=1e-3)   # the sections fill the loop


def test_the_cost_of_a_log(tmp_path):
    log = tmp_path / "log.lammps"
    log.write_text(TWO_RUNS)
    c = runcost.log_cost(str(log))
    assert c["steps"] == 1000 and c["procs"] == 2 and c["atoms"] == 400
    assert c["ns_per_atom_step_core"] == pytest.approx(2 * 12.5e9 / (400 * 1000))
    assert c["share"]["Bond"] == pytest.approx(6.25 / 12.5)
    assert c["share"]["Comm"] == pytest.approx(0.2)
    assert c["steps_per_build"] == pytest.approx(250.0)
    assert c["dangerous_builds"] == 1 and c["cpu_use"] == pytest.approx(95.5)
    row = runcost.table([c], str(tmp_path)).splitlines()[-1]
    assert "| 2 x 1 | 400 | 1000 | 12 | 62500 | 10.0 % | 50.0 % | 1.0 % | 20.0 % | 15.0 % |" in row


def test_examples_readme_has_the_logs_table():
    text = (SOURCE / "examples" / "README.md").read_text()
    assert runcost.embedded(text) == runcost.block(str(SOURCE / "examples")), \
        "regenerate: python3 -m membrane.workflow.runcost --root examples --write examples/README.md"
    assert runcost.main(["--root", str(SOURCE / "examples"), "--check",
                         str(SOURCE / "examples" / "README.md")]) == 0
