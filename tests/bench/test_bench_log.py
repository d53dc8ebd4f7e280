# SPDX-License-Identifier: GPL-2.0-only
"""bench_harness.parse_log takes a run's size from the Loop time lines as membrane.io.thermo reads
them (the package's one reader of LAMMPS logs) and the timing breakdown after the last one."""

import os
import pathlib
import sys

import pytest

SOURCE = pathlib.Path(os.environ.get("MEMBRANE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
sys.path.insert(0, str(SOURCE / "bench"))

import bench_harness  # noqa: E402  (bench/ is not a package)

TIMING = """
MPI task timing breakdown:
Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 0.5        | 0.6        | 0.7        |   1.0 | 60.00
Bond    | 0.1        | 0.2        | 0.3        |   1.0 | 20.00

Nlocal:            100 ave         110 max          90 min
Total # of neighbors = 1234
"""

LOG = ("LAMMPS (4 Feb 2025)\nAdded 300 bonds\n"
       "   Step          Temp          E_pair\n"
       "         0   0             -1\n"
       "        10   0.5           -2\n"
       "Loop time of 0.5 on 1 procs for 10 steps with 200 atoms\n" + TIMING.replace("0.6", "9") +
       "   Step          Temp          E_pair\n"
       "        10   0.5           -2\n"
       "WARNING: a beam is stretched (src/x.cpp:1)\n"
       "        30   0.25          -3\n"
       "Loop time of 1.5 on 2 procs for 20 steps with 200 atoms\n" + TIMING)


def test_the_last_run_and_its_timing():
    out = bench_harness.parse_log(LOG)
    assert (out["loop"], out["procs"], out["steps"], out["atoms"]) == (1.5, 2, 20, 200)
    assert out["sections"] == {"Pair": 0.6, "Bond": 0.2}
    assert out["bonds"] == 300 and out["neighbors"] == 1234
    assert out["lammps_version"] == "4 Feb 2025"


@pytest.mark.parametrize("text", ["LAMMPS (4 Feb 2025)\n",
                                  "Step A\n0 1\n1 2\n"],              # a run cut short
                         ids=["no_run", "no_loop_line"])
def test_a_log_without_a_loop_line_is_an_error(text):
    with pytest.raises(bench_harness.RunError, match="no Loop time line"):
        bench_harness.parse_log(text)
