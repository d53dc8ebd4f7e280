# SPDX-License-Identifier: GPL-2.0-only
"""Fig. 4 quick deck: the stiffness of crumpled sheets diverges, then saturates.

Runs examples/fig4/in.fig4 (quick: W = 8 and 12, 3e5 steps each, to phi = 0.80) and checks,
per width: no bond lost; the time-averaged wall force F rises by more than 100x from first
contact to the end; phi ends at the deck's 0.80. Then membrane.measures.stiffness on both logs: the
figure and its JSON are written. The fitted numbers are chaotic (one trajectory's round-off
moves the exponent by more than its fit's CI), so they are asserted on an ensemble of
ENSEMBLE_SEEDS runs (run_figure.sh --seeds: the 95% CI of the mean over the seeds, Student t):
(A) the CI of the exponent p of F ~ (X - X_c)^p lies below -1 (a divergence), the CI of the
solid fraction at X_c inside (0.6, 0.9) (paper: 0.76) and that of the saturation onset inside
(0, 0.2) (paper: 0.03); (B) the CI of the granular exponent lies above 0 (the granular regime
grows with phi). Measured over the committed 8 seeds (examples/fig4/results/ensemble): p =
-2.94 [-3.07, -2.80] (W = 8) and -2.60 [-2.68, -2.53] (W = 12), phi at X_c 0.757 and 0.735,
saturation 0.039 and 0.027, granular exponent 0.95 and 1.00. W = 8 and 12 are far from the
paper's W = 40 and 80, hence the wide bounds.
"""

import json
import os
import subprocess

import numpy as np
import pytest

from conftest import SOURCE, assert_force_rises, run_lmp
from membrane.measures import stiffness
from membrane.io.params import sheet_grid
from membrane.io.thermo import read_thermo

DECK = SOURCE / "examples" / "fig4" / "in.fig4"
RUNNER = SOURCE / "examples" / "run_figure.sh"
WIDTHS = (8, 12)
ENSEMBLE_SEEDS = ("4928459", "11", "22")


def natoms(W):
    nx, ny = sheet_grid(W)
    return nx * ny


@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    out = tmp_path_factory.mktemp("fig4")
    run_lmp([lmp, "-in", str(DECK), "-var", "membrane_dir", str(SOURCE / "potentials"),
             "-log", "log.lammps"], cwd=out, timeout=900)
    return out


@pytest.mark.parametrize("W", WIDTHS)
def test_force_rises_and_nothing_lost(run, W):
    t = read_thermo(str(run / f"log.W{W}.lammps"))[-1]
    nx, ny = W, natoms(W) // W
    np.testing.assert_array_equal(t["Bonds"], 3 * nx * ny - 2 * nx - 2 * ny + 1)
    assert t["f_box[11]"][-1] == pytest.approx(0.80, rel=1e-3)
    assert_force_rises(t["f_favg"], 40, what=f"W={W}")


def test_stiffness_figure(run):
    argv = [a for W in WIDTHS for a in ("--log", str(run / f"log.W{W}.lammps"), str(W))]
    assert stiffness.main(argv + ["--F", "f_favg", "--out", str(run), "--name", "fig4"]) == 0
    for ext in ("png", "svg", "json"):
        assert (run / f"fig4.{ext}").stat().st_size > 1000
    num = json.loads((run / "fig4.json").read_text())["numbers"]
    for W in WIDTHS:
        assert f"W={W}: exponent p of (X-X_c)" in num


@pytest.fixture(scope="module")
def ensemble_folder(lmp, tmp_path_factory):
    out = tmp_path_factory.mktemp("fig4_ensemble")
    env = dict(os.environ, LMP=lmp, MEMBRANE_RUNS=str(out / "runs"), PYTHON="/usr/bin/python3")
    proc = subprocess.run(["sh", str(RUNNER), "fig4", "--seeds", " ".join(ENSEMBLE_SEEDS),
                           "--out", str(out / "out")], env=env, capture_output=True, text=True,
                          timeout=900)
    assert proc.returncode == 0, proc.stderr[-4000:]
    return out / "out" / "fig4"


@pytest.fixture(scope="module")
def ensemble(ensemble_folder):
    data = json.loads((ensemble_folder / "fig4.json").read_text())
    assert data["ensemble"]["n"] == len(ENSEMBLE_SEEDS)
    return data["numbers"]


def test_ensemble_has_every_seeds_curve(ensemble_folder):
    """run_figure.sh --seeds also writes the runs' F/(Y_s W) against phi on one grid
    (curves.json, membrane.workflow.runs curves), which the ensemble's figure draws."""
    data = json.loads((ensemble_folder / "fig4.json").read_text())
    assert data["curves"]["file"] == "curves.json"
    cur = json.loads((ensemble_folder / "curves.json").read_text())
    assert cur["members"] == [f"seed-{s}" for s in ENSEMBLE_SEEDS] == data["ensemble"]["members"]
    assert list(cur["curves"]) == [f"W={W}" for W in WIDTHS]
    for entry in cur["curves"].values():
        assert list(entry["y"]) == cur["members"]
        assert all(len(y) == len(entry["x"]) for y in entry["y"].values())
        assert entry["x"][-1] == pytest.approx(0.80) and entry["x"][0] < 0.1


@pytest.mark.parametrize("W", WIDTHS)
def test_ensemble_diverges_near_the_papers_critical_fraction(ensemble, W):
    p = ensemble[f"W={W}: exponent p of (X-X_c)"]
    assert p["ci"][1] < -1.0, f"W={W}: the CI of p includes no divergence: {p}"
    phi = ensemble[f"W={W}: φ at X_c (fit A)"]
    assert 0.6 < phi["ci"][0] and phi["ci"][1] < 0.9, phi
    sat = ensemble[f"W={W}: saturation onset (X-X_c)/X_c"]
    assert 0.0 < sat["ci"][0] and sat["ci"][1] < 0.2, sat
    granular = ensemble[f"W={W}: granular exponent"]
    assert granular["ci"][0] > 0.0, granular
