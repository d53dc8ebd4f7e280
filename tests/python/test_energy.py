# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.measures.energy: the balance W_ext = E_b + E_s + E_ext + E_d + E_m."""

import json

import numpy as np
import pytest

from membrane.io import thermo

from membrane.measures import energy
from synthetic import energy_log


@pytest.mark.parametrize("residual", [0.0, 0.01, -0.05])
def test_balance_closes_or_reports_injected_residual(tmp_path, residual):
    path = tmp_path / "log.lammps"
    path.write_text(energy_log(residual=residual))
    table = thermo.read_series(str(path))
    assert len(table["Step"]) == 60  # duplicates at the two run boundaries removed
    bal = energy.balance(table, dt=1e-4)
    rel = bal.relative[np.isfinite(bal.relative)]
    np.testing.assert_allclose(rel, residual, atol=1e-9)
    assert bal.summary()["max_abs_relative_residual"] == pytest.approx(abs(residual), abs=1e-9)
    np.testing.assert_allclose(bal.time[-1], 59 * 100 * 1e-4)


def test_balance_sums_em_from_two_columns():
    table = {"Step": np.array([0.0, 1.0]), "ebond": np.zeros(2), "evdwl": np.zeros(2),
             "f_box[9]": np.zeros(2), "f_damp": np.zeros(2), "ke": np.array([0.0, 1.0]),
             "c_rke": np.array([0.0, 2.0]), "f_box[10]": np.array([0.0, 3.0])}
    bal = energy.balance(table)
    assert bal.terms["E_m"][-1] == 3.0 and bal.residual[-1] == 0.0


def test_missing_column_is_named():
    with pytest.raises(KeyError, match="f_box\\[10\\]"):
        energy.balance({"Step": np.zeros(1), "ebond": np.zeros(1)})


def test_command_writes_png_svg_json(tmp_path):
    path = tmp_path / "log.lammps"
    path.write_text(energy_log(residual=0.02))
    assert energy.main([str(path), "--out", str(tmp_path / "out"), "--dt", "1e-4"]) == 0
    for ext in ("png", "svg", "json"):
        assert (tmp_path / "out" / f"fig5.{ext}").stat().st_size > 0
    data = json.loads((tmp_path / "out" / "fig5.json").read_text())
    assert data["numbers"]["max |residual|/W_ext"]["value"] == pytest.approx(0.02)
    assert data["inputs"]["atoms"] == 1800


def test_command_missing_log(tmp_path, capsys):
    assert energy.main([str(tmp_path / "nothing.log"), "--out", str(tmp_path)]) == 2
    assert "not found" in capsys.readouterr().err


def test_a_time_column_that_starts_again_is_refused_without_dt():
    """A stitched log of a continued run (membrane.workflow.runs): LAMMPS's Time starts at 0
    again after read_restart, so it is no time axis; with the time step t = Step × dt."""
    table = {"Step": np.array([0, 100, 200, 300]), "Time": np.array([0.0, 0.01, 0.0, 0.01]),
             "ebond": np.zeros(4), "evdwl": np.zeros(4), "f_box[9]": np.zeros(4),
             "f_damp": np.zeros(4), "ke": np.zeros(4), "c_rke": np.zeros(4),
             "f_box[10]": np.ones(4)}
    with pytest.raises(ValueError, match="starts again at 0"):
        energy.balance(table)
    assert energy.balance(table, dt=1e-4).time == pytest.approx([0.0, 0.01, 0.02, 0.03])


def small_start_table(residual):
    """A crumple's start: W_ext = 0 (the walls off the sheet) on the first rows, then 1e-3 of
    the end's work on the next ones, all with the same relative residual; E_p (v_Ep) nonzero."""
    W = np.array([0.0, 0.0, 2.0, 5.0, 10.0, 3e3, 1e4])
    Ep = 0.1 * W
    total = W * (1.0 - residual)
    return {"Step": np.arange(7.0) * 1000, "ebond": total - Ep, "evdwl": np.zeros(7),
            "f_box[9]": np.zeros(7), "f_damp": np.zeros(7), "ke": np.zeros(7),
            "c_rke": np.zeros(7), "f_box[10]": W, "v_Ep": Ep}


@pytest.mark.parametrize("floor, counted", [(None, 2), (1.0, 5)])
def test_floor_of_the_relative_residual(floor, counted):
    """The default relative floor (1e-3 max|W_ext|) leaves out the rows of small work; an
    absolute floor (the quickstart's 1 energy unit) counts every row with W_ext > 1."""
    terms = {**energy.DEFAULT_TERMS, "E_p": ["v_Ep"]}
    bal = energy.balance(small_start_table(0.02), terms, floor=floor)
    assert np.count_nonzero(np.isfinite(bal.relative)) == counted
    np.testing.assert_allclose(bal.relative[np.isfinite(bal.relative)], 0.02, rtol=1e-12)
    s = bal.summary()
    assert s["rows_below_floor"] == 7 - counted
    assert s["step_of_max"] in bal.step


def test_the_largest_residual_is_found_and_said(tmp_path, capsys):
    """One row of 3 % among rows of 0.5 %: the command prints it with its step (the line
    plot.sh shows) and the JSON has it; E_p (v_Ep, 10 % of W_ext) is in the sum (without it
    every row would be 10 % off)."""
    table = small_start_table(0.005)
    table["ebond"][3] -= 0.025 * table["f_box[10]"][3]    # row 3 (step 3000): 3 %
    cols = list(table)
    path = tmp_path / "log.lammps"
    from synthetic import log_text
    path.write_text(log_text(cols, np.column_stack([table[c] for c in cols]), runs=1,
                             atoms=100))
    args = [str(path), "--out", str(tmp_path), "--name", "energy", "--floor", "1"]
    assert energy.main(args) == 0
    assert ("energy: max |W_ext - sum E|/W_ext = 3 % at step 3000 (final 0.5 %)"
            in capsys.readouterr().out)
    data = json.loads((tmp_path / "energy.json").read_text())
    assert data["summary"]["max_abs_relative_residual"] == pytest.approx(0.03)
    assert data["summary"]["step_of_max"] == 3000
    assert energy.main(args + ["--Ep", "no_such_column"]) == 0    # E_p left out
    assert "= 13 % at step 3000" in capsys.readouterr().out
