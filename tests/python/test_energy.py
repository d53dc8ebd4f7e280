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
