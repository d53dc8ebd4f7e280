"""Fig. 4 quick deck: the stiffness of crumpled sheets diverges, then saturates.

Runs examples/fig4/in.fig4 (quick: W = 8 and 12, 3e5 steps each, to phi = 0.80) and checks,
per width: no bond lost; the time-averaged wall force F rises by more than 100x from first
contact to the end; phi ends at the deck's 0.80. Then membrane.stiffness on both logs: the
figure and its JSON are written; (A) the fitted law F ~ (X - X_c)^p diverges (p < -1), its
critical point X_c is at a solid fraction between 0.6 and 0.9 (paper: 0.76) and the data
saturate below (X - X_c)/X_c = 0.2 (paper: 0.03); (B) the granular regime grows with phi
(positive exponent). Loose on purpose: W = 8 and 12 are far from the paper's W = 40 and 80.
"""

import json
import math

import numpy as np
import pytest

from conftest import SOURCE, assert_force_rises, run_lmp
from membrane import stiffness
from membrane.thermo import read_thermo

DECK = SOURCE / "examples" / "fig4" / "in.fig4"
WIDTHS = (8, 12)


def natoms(W):
    ny = int((W - 1.0) / (math.sqrt(3) / 2)) + 1
    return W * ny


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


def test_stiffness_figure_and_fits(run):
    argv = [a for W in WIDTHS for a in ("--log", str(run / f"log.W{W}.lammps"), str(W))]
    assert stiffness.main(argv + ["--F", "f_favg", "--out", str(run), "--name", "fig4"]) == 0
    for ext in ("png", "svg", "json"):
        assert (run / f"fig4.{ext}").stat().st_size > 1000
    data = json.loads((run / "fig4.json").read_text())
    for W in WIDTHS:
        num = data["numbers"]
        p = num[f"W={W}: exponent p of (X-X_c)"]["value"]
        assert p < -1.0, f"W={W}: no divergence (p = {p})"
        assert 0.6 < num[f"W={W}: φ at X_c (fit A)"]["value"] < 0.9
        sat = num[f"W={W}: saturation onset (X-X_c)/X_c"]["value"]
        assert sat is not None and 0 < sat < 0.2
        assert num[f"W={W}: granular exponent"]["value"] > 0
