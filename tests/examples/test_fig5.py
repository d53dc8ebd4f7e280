# SPDX-License-Identifier: GPL-2.0-only
"""Fig. 5 quick deck: the energy balance W_ext = E_b + E_s + E_ext + E_d + E_m closes.

Runs examples/fig5/in.fig5 (quick: W = 10, 3e5 steps, to phi = 0.80) and checks: the deck's
residual equals W_ext minus the five terms; |residual| < 2% of W_ext over the whole run (and,
from membrane.measures.energy, wherever W_ext is above 5% of its final value); every term starts at
zero and ends non-negative; the diverging terms are E_s and E_ext (the paper's Fig. 5B): they
hold most of W_ext's growth over the last quarter of the run; the figure is written.
"""

import json

import numpy as np
import pytest

from conftest import assert_energy_balance, example_thermo
from membrane.measures import energy

ARGS = ["--dt", "1e-4", "--Eb", "v_Eb", "--Es", "v_Es", "--Em", "v_Em"]


@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    return example_thermo(lmp, tmp_path_factory, "fig5")


def test_balance_closes(run):
    _, t = run
    assert_energy_balance(t)
    wext = t["f_box[10]"]
    late = wext > 0.05 * wext[-1]
    assert np.all(np.abs(t["v_balance"][late]) < 0.02 * wext[late])


def test_terms_start_at_zero_and_diverging_terms(run):
    _, t = run
    for col in ("v_Eb", "v_Es", "f_box[9]", "f_damp", "v_Em", "f_box[10]"):
        assert abs(t[col][0]) < 1e-6 * max(1.0, abs(t["f_box[10]"][-1])), col
        assert t[col][-1] >= 0, col
    q = 3 * len(t["Step"]) // 4
    growth = t["f_box[10]"][-1] - t["f_box[10]"][q]
    diverging = (t["v_Es"][-1] + t["f_box[9]"][-1]) - (t["v_Es"][q] + t["f_box[9]"][q])
    assert diverging > 0.5 * growth


def test_energy_figure(run):
    out, _ = run
    assert energy.main([str(out / "log.lammps"), "--out", str(out), "--name", "fig5"] + ARGS) == 0
    data = json.loads((out / "fig5.json").read_text())
    assert (out / "fig5.png").stat().st_size > 1000
    assert data["summary"]["final_relative_residual"] is not None
    assert abs(data["summary"]["final_relative_residual"]) < 0.02
