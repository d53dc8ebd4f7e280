"""Fig. 6 quick deck: contact-energy distributions at the paper's solid fractions.

Runs examples/fig6/in.fig6 (quick: W = 10, 3e5 steps, to phi = 0.80, 200 snapshots of every
touching pair) and checks: each snapshot of dump.contacts sums to the thermo E_s (evdwl) at
that step, so the dump holds every contact, bonded neighbours included, as the deck documents;
the IDs of every pair are atoms of the sheet; membrane.contacts picks snapshots within 0.02 of
phi = 0.04, 0.37, 0.57, 0.76, each histogram of E_s/<E_s> is normalised (integral 1) and has
mean 1; <E_s> grows with phi; the figure is written.
"""

import json

import numpy as np
import pytest

from conftest import example_thermo
from membrane import contacts
from membrane.dumps import read_local_dump

TARGETS = [0.04, 0.37, 0.57, 0.76]


@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    return example_thermo(lmp, tmp_path_factory, "fig6")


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


def test_distributions_normalised(run):
    out, _ = run
    assert contacts.main([str(out / "dump.contacts"), str(out / "log.lammps"), "--out", str(out),
                          "--name", "fig6"]) == 0
    assert (out / "fig6.png").stat().st_size > 1000
    data = json.loads((out / "fig6.json").read_text())
    hists = data["histograms"]
    assert [h["target"] for h in hists] == TARGETS
    for h in hists:
        assert abs(h["phi"] - h["target"]) < 0.02
        x, d = np.asarray(h["x"]), np.asarray(h["density"])
        # recover the bin edges from the centres (uniform bins, then one wide tail bin)
        width = x[1] - x[0]
        widths = np.full(x.size, width)
        widths[-1] = 2 * (x[-1] - (x[-2] + width / 2)) if x.size > 1 else width
        assert np.sum(d * widths) == pytest.approx(1.0, rel=1e-6)
        assert np.sum(d * widths * x) == pytest.approx(1.0, rel=0.05)  # <E/<E>> = 1
    means = [r["mean"] for r in data["series"] if r["mean"] is not None and r["contacts"] >= 10]
    assert means[-1] > 100 * means[0]
