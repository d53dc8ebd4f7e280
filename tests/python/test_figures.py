# SPDX-License-Identifier: GPL-2.0-only
"""Each figure command writes PNG, SVG and JSON from synthetic inputs; the all-figures entry."""

import json

import matplotlib.image as mpimg
import numpy as np
import pytest

from membrane.figures import make as figures, snapshots

from membrane.measures import ridges, stiffness
from synthetic import (DATA_FILE, atom_dump_text, contact_files, energy_log, ridge_dump,
                       stiffness_log, wrinkle_log)


def _outputs(folder, name):
    return [(folder / f"{name}.{ext}").stat().st_size > 0 for ext in ("png", "svg", "json")]


def test_stiffness_recovers_exponent_and_saturation(tmp_path):
    logs = []
    for W, Xc in ((40.0, 20.0), (80.0, 32.0)):
        p = tmp_path / f"log.W{W:g}.lammps"
        p.write_text(stiffness_log(W=W, Xc=Xc, seed=int(W)))
        logs += ["--log", str(p), str(W)]
    out = tmp_path / "out"
    assert stiffness.main(logs + ["--out", str(out)]) == 0
    assert all(_outputs(out, "fig4"))
    data = json.loads((out / "fig4.json").read_text())
    for W, Xc in ((40, 20.0), (80, 32.0)):
        p = data["numbers"][f"W={W}: exponent p of (X-X_c)"]
        assert p["ci"][0] <= -1.85 <= p["ci"][1] and p["paper"] == -1.85
        xc = data["numbers"][f"W={W}: X_c"]
        assert xc["ci"][0] <= Xc <= xc["ci"][1]
        sat = data["numbers"][f"W={W}: saturation onset (X-X_c)/X_c"]["value"]
        assert 0.015 < sat < 0.05
        assert f"W={W}: φ̂_c (membrane, exponent free)" in data["numbers"]


def test_ridges_overlap_of_top_sets(tmp_path):
    dump, ridge = ridge_dump(tmp_path)
    data = tmp_path / "data.sheet"
    data.write_text(DATA_FILE)
    out = tmp_path / "out"
    assert ridges.main([str(dump), "--step", "4000", "--out", str(out)]) == 0
    assert all(_outputs(out, "fig3"))
    res = json.loads((out / "fig3.json").read_text())
    assert res["inputs"]["step"] == 4000
    assert res["numbers"]["top-set size / sites (p<0.6 fraction by default)"]["value"] == \
        pytest.approx(ridge.mean())
    for key in ("p&E_b", "p&E_s", "E_b&E_s"):
        assert res["overlap"][key]["of_first"] == 1.0
        assert res["overlap"][key]["chance"] == pytest.approx(ridge.mean())


def test_ridges_count_and_compare_the_interior_apart(tmp_path):
    # a triangular sheet (membrane/sheet's lattice): p is low on an interior ridge, where E_b
    # and E_s are high, and on the whole edge, where they are not (an edge folding against a
    # wall); inside, the three sets coincide, over all sites (A) is mostly edge
    W, rows = 14, 13
    xy = np.array([(i + 0.5 * (j % 2), j * np.sqrt(3) / 2) for j in range(rows)
                   for i in range(W)])
    n = len(xy)
    ids = np.arange(1, n + 1)
    j, i = np.divmod(np.arange(n), W)
    edge = (i == 0) | (i == W - 1) | (j == 0) | (j == rows - 1)
    ridge = ~edge & (np.abs(xy[:, 0] - 0.5 * W) < 0.6)            # one column inside
    rng = np.random.default_rng(5)
    p = np.where(ridge | edge, 0.4 + 0.1 * rng.random(n), 0.9 + 0.1 * rng.random(n))
    eb = np.where(ridge, 2 + rng.random(n), rng.random(n))
    es = np.where(ridge, 2 + rng.random(n), rng.random(n))
    flat = np.column_stack([ids, np.ones(n), xy, np.zeros(n), np.ones(n), 0 * p, 0 * p])
    bent = np.column_stack([ids, np.ones(n), 0.9 * xy, np.zeros(n), p, eb, es])
    dump = tmp_path / "dump.ridges"
    dump.write_text(atom_dump_text([(0, flat), (4000, bent)]))
    out = tmp_path / "out"
    assert ridges.main([str(dump), "--out", str(out)]) == 0
    num = json.loads((out / "fig3.json").read_text())["numbers"]
    assert num["sites p<0.6 inside the sheet"]["value"] == ridge.sum() > 0
    assert num["sites p<0.6 at the edge"]["value"] == edge.sum()
    assert num["inside: overlap p<0.6 with top E_b"]["value"] == 1.0
    assert num["inside: overlap p<0.6 with top E_s"]["value"] == 1.0
    # over all sites the top E_b set (as large as A) holds the ridge and random edge sites
    everywhere = num["overlap p<0.6 with top E_b"]["value"]
    assert everywhere < (ridge.sum() + 0.5 * edge.sum()) / (ridge.sum() + edge.sum())


def test_ridges_unrelated_sets_overlap_at_chance():
    rng = np.random.default_rng(0)
    n = 4000
    sets = {"a": rng.random(n) < 0.2, "b": ridges.top_set(rng.random(n), 800)}
    ov = ridges.overlaps(sets)["a&b"]
    assert ov["of_first"] == pytest.approx(0.2, abs=0.04)


def test_snapshots_contact_sheet(tmp_path):
    for k in (500, 200, 700):
        mpimg.imsave(tmp_path / f"snap.{k}.png", np.random.default_rng(k).random((8, 8, 3)))
    assert [p.split("snap.")[1] for p in snapshots.find(str(tmp_path), "snap*.png")] == \
        ["200.png", "500.png", "700.png"]
    assert snapshots.main([str(tmp_path), "--pattern", "snap*.png", "--out",
                           str(tmp_path / "o")]) == 0
    assert all(_outputs(tmp_path / "o", "fig1"))


def _examples(tmp_path):
    root = tmp_path / "examples"
    for k in range(1, 7):
        (root / f"fig{k}").mkdir(parents=True)
    mpimg.imsave(root / "fig1" / "snap.100.png", np.zeros((4, 4, 3)))
    (root / "fig2" / "log.lammps").write_text(wrinkle_log())
    ridge_dump(root / "fig3")
    (root / "fig4" / "log.W40.lammps").write_text(stiffness_log(W=40.0))
    (root / "fig4" / "analysis.json").write_text(json.dumps({"args": ["--Ys", "1e7"]}))
    (root / "fig5" / "log.lammps").write_text(energy_log())
    contact_files(root / "fig6")
    return root


def test_all_figures(tmp_path):
    root = _examples(tmp_path)
    assert figures.main([str(root)]) == 0
    for k in range(1, 7):
        assert all(_outputs(root / f"fig{k}" / "results", f"fig{k}")), k


def test_all_figures_skips_missing(tmp_path, capsys):
    root = _examples(tmp_path)
    (root / "fig5" / "log.lammps").unlink()
    (root / "fig6" / "dump.contacts").unlink()
    status = figures.make_all(str(root), out=str(tmp_path / "out"), only=["fig5", "fig6", "fig2"])
    assert status["fig2"] == "made"
    assert status["fig5"].startswith("skipped: no ") and "log.lammps" in status["fig5"]
    assert status["fig6"].startswith("skipped") and "dump.contacts" in status["fig6"]
    assert (tmp_path / "out" / "fig2" / "fig2.png").is_file()


def test_all_figures_reports_broken_input(tmp_path):
    root = _examples(tmp_path)
    (root / "fig5" / "log.lammps").write_text("Step ebond\n0 1\n1")  # truncated
    status = figures.make_all(str(root), only=["fig5"])
    assert status["fig5"] == "failed"


def test_plan_prefers_the_atom_dump(tmp_path):
    """fig2 and fig6 read dump.atoms (membrane.mda) when there is one, with data.sheet; else
    the log (fig2) or dump.contacts (fig6)."""
    root = _examples(tmp_path)
    for fig in ("fig2", "fig6"):
        folder = root / fig
        _, argv, _ = figures.plan(fig, str(folder), "out", {})
        assert argv[0] == str(folder / ("log.lammps" if fig == "fig2" else "dump.contacts"))
        (folder / "dump.atoms").write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n0\n")
        (folder / "data.sheet").write_text(DATA_FILE)
        _, argv, _ = figures.plan(fig, str(folder), "out", {})
        assert argv[0] == str(folder / "dump.atoms")
        assert argv[argv.index("--data") + 1] == str(folder / "data.sheet")
        assert str(folder / "log.lammps") in argv
