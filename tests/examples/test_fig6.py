# SPDX-License-Identifier: GPL-2.0-only
"""Fig. 6 quick deck: contact-energy distributions at the paper's solid fractions.

Runs examples/fig6/in.fig6 (quick: W = 10, 3e5 steps, to phi = 0.80, 200 snapshots of every
touching pair) and checks: each snapshot of dump.contacts sums to the thermo E_s (evdwl) at
that step, so the dump holds every contact, bonded neighbours included, as the deck documents;
the IDs of every pair are atoms of the sheet; membrane.measures.contacts picks snapshots within 0.02 of
phi = 0.04, 0.37, 0.57, 0.76, each histogram of E_s/<E_s> is normalised (integral 1) and has
mean 1; <E_s> grows with phi; the figure is written.

The figure's path (membrane.figures.make with examples/fig6/analysis.json: dump.atoms and data.sheet
through membrane.mda.ContactEnergies) against the dump local of the same run: the same pairs,
every energy equal to its c_pl to 1e-9 relative (c_pl is written at %.10g: 5e-10), and the same
figure JSON (histograms, series, numbers) to 1e-9.
"""

import json

import numpy as np
import pytest

from conftest import figure_root, run_example
from membrane import mda
from membrane.figures import make as figures
from membrane.measures import contacts
from membrane.io.dumps import read_local_dump
from membrane.io.thermo import read_thermo

TARGETS = [0.04, 0.37, 0.57, 0.76]
RTOL = 1e-9  # c_pl at %.10g: 5e-10 per energy, x = E/<E> twice that


@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    root, out = figure_root(tmp_path_factory, "fig6")
    run_example(lmp, "fig6", out)
    return out, read_thermo(str(out / "log.lammps"))[-1]


@pytest.fixture(scope="module")
def figure_json(run):
    """fig6.json by membrane.figures.make (the examples' config: the atom dump path)."""
    out, _ = run
    status = figures.make_all(str(out.parents[1]), only=["fig6"], variant="quick")
    assert status == {"fig6": "made"}, status
    return json.loads((out / "fig6.json").read_text())


def test_dump_holds_every_contact(run):
    out, t = run
    frames = read_local_dump(str(out / "dump.contacts"))
    assert len(frames) > 100
    es = dict(zip(t["Step"].astype(int), t["v_Es"]))
    natoms = 110
    checked = 0
    for f in frames:
        e = np.asarray(f["c_pl"], float) if len(f["c_pl"]) else np.zeros(0)
        assert f.step in es
        assert e.sum() == pytest.approx(es[f.step], rel=1e-6, abs=1e-9)
        if len(e):
            ids = np.asarray([f["c_pp[1]"], f["c_pp[2]"]], float)
            assert ids.min() >= 1 and ids.max() <= natoms
            checked += 1
    assert checked > 100


def bin_widths(x):
    """Bin widths from the centres: uniform bins, then one wide tail bin."""
    width = x[1] - x[0]
    widths = np.full(x.size, width)
    widths[-1] = 2 * (x[-1] - (x[-2] + width / 2)) if x.size > 1 else width
    return widths


def bin_counts(h):
    """Contacts per bin of a histogram of the JSON (density * width * contacts, integers)."""
    x, d = np.asarray(h["x"]), np.asarray(h["density"])
    counts = d * bin_widths(x) * h["contacts"]
    np.testing.assert_allclose(counts, np.round(counts), atol=1e-6)
    return np.round(counts).astype(int)


def test_distributions_normalised(run, figure_json):
    out, _ = run
    assert (out / "fig6.png").stat().st_size > 1000
    data = figure_json
    hists = data["histograms"]
    assert [h["target"] for h in hists] == TARGETS
    for h in hists:
        assert abs(h["phi"] - h["target"]) < 0.02
        x, d = np.asarray(h["x"]), np.asarray(h["density"])
        widths = bin_widths(x)
        assert np.sum(d * widths) == pytest.approx(1.0, rel=1e-6)
        assert np.sum(d * widths * x) == pytest.approx(1.0, rel=0.05)  # <E/<E>> = 1
    means = [r["mean"] for r in data["series"] if r["mean"] is not None and r["contacts"] >= 10]
    assert means[-1] > 100 * means[0]


def test_contact_energies_equal_pair_local(run):
    out, _ = run
    u = mda.universe(str(out / "dump.atoms"), str(out / "data.sheet"))
    ce = mda.ContactEnergies(u.atoms, 1e7, "hooke", (1, 1, 1)).run()
    frames = read_local_dump(str(out / "dump.contacts"))
    assert list(ce.results.steps) == [f.step for f in frames]
    compared = 0
    for k, f in enumerate(frames):
        local = {}
        if len(f["c_pl"]):
            ids = np.sort(np.column_stack([f["c_pp[1]"], f["c_pp[2]"]]).astype(int), axis=1)
            local = dict(zip(map(tuple, ids), np.asarray(f["c_pl"], float)))
        mine = dict(zip(map(tuple, np.sort(ce.results.pairs[k], axis=1)),
                        ce.results.energies[k]))
        assert mine.keys() == local.keys(), f"step {f.step}: other pairs"
        for pair, e in mine.items():
            assert e == pytest.approx(local[pair], rel=RTOL, abs=0), (f.step, pair)
        compared += len(mine)
    assert compared > 1000


def test_figure_from_universe_equals_local_dump(run, figure_json, tmp_path):
    out, _ = run
    assert figure_json["inputs"]["energies"] == "membrane.mda.ContactEnergies"
    assert contacts.main([str(out / "dump.contacts"), str(out / "log.lammps"), "--out",
                          str(tmp_path), "--name", "fig6"]) == 0
    local = json.loads((tmp_path / "fig6.json").read_text())
    assert local["inputs"]["energies"] == "dump local c_pl"
    assert len(figure_json["series"]) == len(local["series"]) > 100
    for a, b in zip(figure_json["series"], local["series"]):
        assert (a["step"], a["phi"], a["contacts"]) == (b["step"], b["phi"], b["contacts"])
        for key in ("mean", "total", "second_moment"):
            if b[key] is None:
                assert a[key] is None
            else:
                assert a[key] == pytest.approx(b[key], rel=2 * RTOL, abs=0), (a["step"], key)
    for a, b in zip(figure_json["histograms"], local["histograms"], strict=True):
        assert (a["target"], a["step"], a["contacts"]) == (b["target"], b["step"], b["contacts"])
        np.testing.assert_allclose(a["x"], b["x"], rtol=2 * RTOL, atol=0)
        # the same contacts in every bin (the density of the wide tail bin also carries the
        # round-off of its upper edge, max x, over its width)
        np.testing.assert_array_equal(bin_counts(a), bin_counts(b))
    assert figure_json["numbers"].keys() == local["numbers"].keys()
    for key, n in figure_json["numbers"].items():
        assert n["value"] == pytest.approx(local["numbers"][key]["value"], rel=4 * RTOL)
