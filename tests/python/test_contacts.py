# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.measures.contacts: normalised histograms of scaled contact energies (Fig. 6)."""

import json

import numpy as np
import pytest

from membrane.measures import contacts
from membrane.io.dumps import dump_kind
from synthetic import atom_dump_text, contact_files, log_text


@pytest.mark.parametrize("scale, bins, xmax", [(1.0, 30, 8.0), (1e-6, 10, 8.0),
                                              (5e3, 60, 3.0), (2.0, 20, 4.0)])
def test_histogram_is_normalised(scale, bins, xmax):
    e = np.random.default_rng(0).gamma(2.0, scale, 5000)
    hist = contacts.scaled_histogram(e, bins=bins, xmax=xmax)
    assert np.sum(hist.density * np.diff(hist.edges)) == pytest.approx(1.0, abs=1e-12)
    assert hist.mean == pytest.approx(e.mean())
    assert hist.edges[-1] >= (e / e.mean()).max()  # nothing dropped


def test_exponential_sample_matches_exp():
    e = np.random.default_rng(2).exponential(3.7, 200000)
    x, h, _, _ = contacts.scaled_histogram(e, bins=20, xmax=4.0)
    centres, dens = x[:-1], h[:-1]     # drop the wide tail bin
    # bin-averaged exp(-x) over each bin of width 0.2
    w = 0.2
    expected = (np.exp(-(centres - w / 2)) - np.exp(-(centres + w / 2))) / w
    np.testing.assert_allclose(dens, expected, rtol=0.05)


def test_non_exponential_sample_does_not_match():
    e = np.random.default_rng(3).gamma(4.0, 1.0, 100000)
    x, h, _, _ = contacts.scaled_histogram(e, bins=20, xmax=4.0)
    assert np.max(np.abs(h[:-1] / np.exp(-x[:-1]) - 1)) > 0.5


def test_zero_energies_are_not_contacts():
    x, h, mean, _ = contacts.scaled_histogram([0, 0, 1.0, 3.0])
    assert mean == 2.0


def test_command_matches_phi_and_writes_outputs(tmp_path):
    dump, log = contact_files(tmp_path)
    out = tmp_path / "out"
    assert contacts.main([str(dump), str(log), "--out", str(out)]) == 0
    data = json.loads((out / "fig6.json").read_text())
    assert [round(h["phi"], 2) for h in data["histograms"]] == [0.04, 0.37, 0.57, 0.76]
    assert [h["contacts"] for h in data["histograms"]] == [3600] * 4  # zeros dropped
    for n in data["numbers"].values():
        assert n["value"] == pytest.approx(2.0, rel=0.1)  # <x^2> = 2 for exp(-x)
    for ext in ("png", "svg"):
        assert (out / f"fig6.{ext}").stat().st_size > 0


def test_command_missing_column(tmp_path, capsys):
    dump, log = contact_files(tmp_path)
    assert contacts.main([str(dump), str(log), "--phi", "v_phi", "--out", str(tmp_path)]) == 2
    assert "v_phi" in capsys.readouterr().err


def _pair_files(tmp_path, deltas=(0.0, 1e-3, 2e-3, 4e-3)):
    """An atom dump of two spheres (radius 0.5) overlapping by ``deltas`` (one frame each) and
    a log with phi at the same steps."""
    frames = [(1000 * k, np.array([[1, 1, 0.0, 0.0, 0.0, 0.5], [2, 1, 1.0 - d, 0.0, 0.0, 0.5]]))
              for k, d in enumerate(deltas)]
    dump = tmp_path / "dump.atoms"
    dump.write_text(atom_dump_text(frames, ("id", "type", "x", "y", "z", "radius")))
    log = tmp_path / "log.lammps"
    steps = 1000 * np.arange(len(deltas))
    log.write_text(log_text(["Step", "f_box[11]"], np.column_stack([steps, 0.1 * steps / 1000])))
    return dump, log


def test_atom_dump_gives_hooke_energies(tmp_path):
    dump, log = _pair_files(tmp_path)
    assert dump_kind(str(dump)) == "atoms" and dump_kind(str(log)) is None
    out = tmp_path / "out"
    assert contacts.main([str(dump), str(log), "--Ys", "1e7", "--out", str(out),
                          "--targets", "0.3"]) == 0
    data = json.loads((out / "fig6.json").read_text())
    assert data["inputs"]["energies"] == "membrane.mda.ContactEnergies"
    series = data["series"]
    assert [r["contacts"] for r in series] == [0, 1, 1, 1]
    assert [r["phi"] for r in series] == pytest.approx([0.0, 0.1, 0.2, 0.3])
    for r, d in zip(series[1:], (1e-3, 2e-3, 4e-3)):
        assert r["total"] == pytest.approx(0.5 * 1e7 * d * d, rel=1e-9)


def test_atom_dump_needs_Ys(tmp_path, capsys):
    dump, log = _pair_files(tmp_path)
    assert contacts.main([str(dump), str(log), "--out", str(tmp_path)]) == 2
    assert "--Ys" in capsys.readouterr().err
