# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.measures.work_split: the increments of W_ext over phi windows split into
those of E_b, E_s, E_ext, E_d, E_m, E_p, and the dissipated fraction over phi 0.02-0.3."""

import pathlib

import numpy as np
import pytest

from membrane.io import thermo
from membrane.measures import work_split
from synthetic import log_text

SOURCE = pathlib.Path(__file__).resolve().parents[2]

# the synthetic crumple: phi on rows 0.01, 0.02, ..., 0.80; each energy piecewise linear in phi
# with these rates dE/dphi on [0.01, 0.1], [0.1, 0.3] and [0.3, 0.8] (breakpoints on rows, so
# the rows' linear interpolation is exact everywhere)
BREAKS = (0.01, 0.1, 0.3, 0.8)
RATES = {"E_b": (1.0, 2.0, 30.0), "E_s": (0.0, 0.5, 40.0), "E_ext": (0.0, 0.0, 20.0),
         "E_d": (9.0, 6.0, 9.0), "E_m": (0.0, 1.5, 1.0), "E_p": (0.0, 0.0, 0.0)}
COLUMN = {"E_b": "v_Eb", "E_s": "v_Es", "E_ext": "f_box[9]", "E_d": "f_damp", "E_m": "v_Em",
          "E_p": "v_Ep"}


def _integral(rates, phi):
    """E(phi) = int_{0.01}^{phi} rate, the rates constant between BREAKS."""
    out = np.zeros_like(phi)
    for (a, b), r in zip(zip(BREAKS, BREAKS[1:]), rates):
        out += r * (np.clip(phi, a, b) - a)
    return out


def _table(residual_rate=0.0, drop=(), extra=None):
    phi = np.round(np.arange(1, 81) * 0.01, 10)
    terms = {k: _integral(RATES[k], phi) for k in RATES}
    W = sum(terms.values()) + residual_rate * (phi - phi[0])
    table = {"Step": np.arange(phi.size) * 100.0, "f_box[11]": phi, "f_box[10]": W}
    table.update({COLUMN[k]: v for k, v in terms.items() if k not in drop})
    table.update(extra or {})
    return table


def _rate(key, lo, hi):
    """The increment of E_key over [lo, hi] from the rates (by hand)."""
    return float(_integral(RATES[key], np.array([hi]))[0] - _integral(RATES[key],
                                                                    np.array([lo]))[0])


@pytest.mark.parametrize("lo, hi, dW, fd, fb, fs, fm", [
    # inside the first segment: W rises at 10 per unit phi, 90 % of it into E_d
    (0.02, 0.05, 0.3, 0.9, 0.1, 0.0, 0.0),
    # edges between rows (0.025, 0.052): the interpolation, not a row next to the edge
    (0.025, 0.052, 0.27, 0.9, 0.1, 0.0, 0.0),
    # inside the second segment: rate 10 = 2 + 0.5 + 6 + 1.5
    (0.1, 0.2, 1.0, 0.6, 0.2, 0.05, 0.15),
    # across the break at 0.1: 0.08 * 10 + 0.2 * 10 = 2.8, E_d 0.72 + 1.2
    (0.02, 0.3, 2.8, 1.92 / 2.8, 0.48 / 2.8, 0.1 / 2.8, 0.3 / 2.8),
    # the stiff stage: rate 100
    (0.5, 0.8, 30.0, 0.09, 0.3, 0.4, 0.01),
])
def test_window_increments_and_fractions(lo, hi, dW, fd, fb, fs, fm):
    res = work_split.from_table(_table(), edges=(lo, hi), headline=(lo, hi))
    (w,) = res["windows"]
    assert w["dW_ext"] == pytest.approx(dW, rel=1e-9)
    f = w["fraction"]
    for key, want in (("E_d", fd), ("E_b", fb), ("E_s", fs), ("E_m", fm)):
        assert f[key] == pytest.approx(want, abs=1e-9), key
        assert w["dE"][key] == pytest.approx(_rate(key, lo, hi), abs=1e-9), key
    assert f["E_p"] == pytest.approx(0.0, abs=1e-12)
    assert w["residual"] == pytest.approx(0.0, abs=1e-9)
    assert res["dissipated_fraction"] == pytest.approx(fd, abs=1e-9)


@pytest.mark.parametrize("rate, lo, hi, want", [
    (0.5, 0.02, 0.05, 0.5 / 10.5),      # W gains 0.5 per unit phi the terms do not have
    (-1.0, 0.1, 0.2, -1.0 / 9.0),
    (2.0, 0.4, 0.6, 2.0 / 102.0),
])
def test_residual_is_what_the_terms_miss(rate, lo, hi, want):
    res = work_split.from_table(_table(residual_rate=rate), edges=(lo, hi))
    (w,) = res["windows"]
    assert w["residual_fraction"] == pytest.approx(want, rel=1e-9)
    assert sum(w["fraction"].values()) + w["residual_fraction"] == pytest.approx(1.0)


def test_default_windows_headline_and_left_out():
    res = work_split.from_table(_table())
    assert [w["phi"] for w in res["windows"]] == [list(p) for p in zip(work_split.EDGES,
                                                                       work_split.EDGES[1:])]
    assert res["headline"]["phi"] == [0.02, 0.3]
    assert res["dissipated_fraction"] == pytest.approx(1.92 / 2.8, abs=1e-9)
    # a run that stops at phi 0.25: the windows above and the headline are left out
    short = {k: v[:25] for k, v in _table().items()}
    res = work_split.from_table(short)
    assert [w["phi"] for w in res["windows"]] == [[0.02, 0.05], [0.05, 0.1], [0.1, 0.2]]
    assert [w["phi"] for w in res["left_out"]][0] == [0.2, 0.3]
    assert res["headline"] is None and res["dissipated_fraction"] is None


def test_lower_edge_below_the_first_row_moves_up_to_it():
    table = {k: v[3:] for k, v in _table().items()}        # starts at phi = 0.04
    table = {k: (v if k in ("Step", "f_box[11]") else v - v[0]) for k, v in table.items()}
    res = work_split.from_table(table, edges=(0.02, 0.05, 0.1), headline=(0.02, 0.1))
    assert res["windows"][0]["phi_used"] == [pytest.approx(0.04), 0.05]
    assert res["windows"][0]["dW_ext"] == pytest.approx(0.1)
    assert res["headline"]["phi_used"] == [pytest.approx(0.04), 0.1]
    assert res["dissipated_fraction"] == pytest.approx(0.9)
    # a headline window that ends before the run starts says nothing
    res = work_split.from_table(table, headline=(0.01, 0.03))
    assert res["headline"] is None and res["dissipated_fraction"] is None


def test_window_below_the_run_is_left_out():
    table = {k: v[9:] for k, v in _table().items()}        # starts at phi = 0.10
    res = work_split.from_table(table, edges=(0.02, 0.05, 0.2))
    assert res["left_out"] == [{"phi": [0.02, 0.05], "why": "below the run's first phi"}]
    assert res["windows"][0]["phi_used"] == [pytest.approx(0.1), 0.2]


def test_absent_and_present_plastic_work():
    res = work_split.from_table(_table(drop=("E_p",)), edges=(0.1, 0.2))
    assert res["absent"] == ["E_p"] and res["windows"][0]["dE"]["E_p"] == 0.0
    phi = _table()["f_box[11]"]
    ep = np.where(phi > 0.1, phi - 0.1, 0.0) * 4.0                 # yielding from phi 0.1 on
    t = _table(drop=("E_p",))
    t["f_box[10]"] = t["f_box[10]"] + ep
    res = work_split.from_table(dict(t, **{"v_Ep": ep}), edges=(0.1, 0.2))
    w = res["windows"][0]
    assert res["absent"] == [] and w["fraction"]["E_p"] == pytest.approx(0.4 / 1.4)
    assert w["residual"] == pytest.approx(0.0, abs=1e-12)


def test_columns_of_the_lammps_keywords_and_two_kinetic_columns():
    t = _table()
    keyed = {"Step": t["Step"], "f_box[11]": t["f_box[11]"], "f_box[10]": t["f_box[10]"],
             "ebond": t["v_Eb"], "evdwl": t["v_Es"], "f_box[9]": t["f_box[9]"],
             "f_damp": t["f_damp"], "ke": 0.25 * t["v_Em"], "c_rke": 0.75 * t["v_Em"]}
    a = work_split.from_table(t, edges=(0.1, 0.2))["windows"][0]
    b = work_split.from_table(keyed, edges=(0.1, 0.2))["windows"][0]
    assert b["fraction"]["E_m"] == pytest.approx(a["fraction"]["E_m"]) == pytest.approx(0.15)
    assert b["fraction"]["E_b"] == pytest.approx(0.2)


def test_phi_that_falls_is_an_error_but_a_release_after_the_top_is_cut():
    t = _table()
    back = {k: np.concatenate([v, v[::-1][1:10]]) for k, v in t.items()}   # release after 0.8
    res = work_split.from_table(back, edges=(0.5, 0.8))
    assert res["rows"] == 80 and res["windows"][0]["dW_ext"] == pytest.approx(30.0)
    t["f_box[11]"] = t["f_box[11]"].copy()
    t["f_box[11]"][40] = 0.3                                   # falls inside the compression
    with pytest.raises(ValueError, match="phi falls"):
        work_split.from_table(t)


def test_no_dissipation_column_is_named():
    t = _table()
    del t["f_damp"]
    with pytest.raises(KeyError, match="E_d"):
        work_split.from_table(t)


def test_command_line_on_a_log(tmp_path, capsys):
    t = _table()
    cols = list(t)
    path = tmp_path / "log.lammps"
    path.write_text(log_text(cols, np.column_stack([t[c] for c in cols]), runs=2))
    assert work_split.main([str(path), "--json", str(tmp_path / "s.json")]) == 0
    out = capsys.readouterr().out
    assert "(headline)" in out and "68.6%" in out                     # 1.92 / 2.8


def test_committed_full_run_w40():
    """The committed W = 40 full run (calibrated set, gamma_t 500): the headline against
    np.interp of the log's own columns (phi strictly increasing there), and the issue's
    measurement that most of each W_ext increment below phi 0.3 is viscous."""
    log = SOURCE / "examples" / "fig5" / "results" / "full" / "log.lammps.gz"
    table = thermo.read_series(str(log))
    res = work_split.from_table(table)
    phi = table["f_box[11]"]
    assert np.all(np.diff(phi) > 0)
    dW = np.diff(np.interp([0.02, 0.3], phi, table["f_box[10]"]))[0]
    dEd = np.diff(np.interp([0.02, 0.3], phi, table["f_damp"]))[0]
    assert res["dissipated_fraction"] == pytest.approx(dEd / dW, rel=1e-12)
    assert res["absent"] == ["E_p"]
    low = [w["fraction"]["E_d"] for w in res["windows"] if w["phi"][1] <= 0.3]
    assert len(low) == 4 and 0.75 < min(low) and max(low) < 0.95
    for w in res["windows"]:
        assert abs(w["residual_fraction"]) < 0.01


def test_balance_takes_plastic_work_when_the_log_prints_it():
    from membrane.measures import energy
    t = _table(drop=("E_p",))
    keyed = {"Step": t["Step"], "ebond": t["v_Eb"], "evdwl": t["v_Es"], "f_box[9]": t["f_box[9]"],
             "f_damp": t["f_damp"], "ke": t["v_Em"], "c_rke": 0 * t["v_Em"],
             "f_box[10]": t["f_box[10]"] + 2.0 * t["f_box[11]"]}
    assert "E_p" not in energy.balance(keyed).terms
    bal = energy.balance(dict(keyed, v_Ep=2.0 * t["f_box[11]"]))
    assert "E_p" in bal.terms and np.max(np.abs(bal.residual)) < 1e-12


def test_fig4_gains_the_dissipated_fraction_per_width(tmp_path, monkeypatch):
    """fig4.json: the number per width whose log has the energies, the split in per_log, a note
    for a log without them (the fits are stubbed out: they are test_fig4's and cost a minute)."""
    from membrane.measures import stiffness
    monkeypatch.setattr(stiffness, "analyse", lambda *a, **k: {"notes": []})
    from synthetic import stiffness_rows
    X, F, _ = stiffness_rows(n=80)
    t = _table()
    cols = ["Step", "f_box[1]", "f_box[2]"] + [c for c in t if c != "Step"]
    rows = np.column_stack([t["Step"], X, F] + [t[c] for c in cols[3:]])
    with_energies = tmp_path / "log.W40.lammps"
    with_energies.write_text(log_text(cols, rows, runs=2))
    bare = tmp_path / "log.W80.lammps"
    bare.write_text(log_text(cols[:3] + ["f_box[11]"], rows[:, [0, 1, 2, cols.index("f_box[11]")]]))
    out = tmp_path / "out"
    assert stiffness.main(["--log", str(with_energies), "40", "--log", str(bare), "80",
                           "--out", str(out)]) == 0
    import json
    data = json.loads((out / "fig4.json").read_text())
    head = work_split.headline_label()
    assert data["numbers"][f"W=40: {head}"]["value"] == pytest.approx(1.92 / 2.8, abs=1e-9)
    assert f"W=80: {head}" not in data["numbers"]
    assert data["per_log"][0]["work_split"]["windows"][0]["phi"] == [0.02, 0.05]
    assert data["per_log"][1]["work_split"] is None
    assert any(n.startswith("W=80: no work split") for n in data["notes"])
