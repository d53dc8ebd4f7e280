# SPDX-License-Identifier: GPL-2.0-only
"""membrane.mda against the styles, on the dumps of a crumple run by build/lmp.

tests/python/decks/in.mda_crumple squeezes the W = 10 sheet of the quick quickstart to
phi = 0.55 on a shrink-wrapped box (boundary s s s) and writes, at %.17g, the dump (id type x y z
c_bend c_eb c_es), thermo at the dump steps (evdwl, compute membrane/bending's global values,
two compute membrane/wrinkle vectors) and data.sheet. Checked here: the reader gives the dump's
numbers (positions and every column), the .gz copy the same; LocalBending = c_bend per atom
(1e-8); Wrinkles = compute membrane/wrinkle; the sum of ContactEnergies = evdwl of the frame,
its per-atom halves = c_es (compute pe/atom pair), for Hooke, Hertz and special_bonds lj 0 1 1.
"""

import gzip
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

from membrane import mda
from membrane.io.thermo import read_thermo

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parents[1]
DECK = HERE / "decks" / "in.mda_crumple"


def lmp_path():
    path = os.environ.get("MEMBRANE_LMP", str(SOURCE / "build" / "lmp"))
    if not os.access(path, os.X_OK):
        pytest.fail(f"{path} is not executable: run ./membrane setup")
    return path


def crumple(tmp_path_factory, name, *variables):
    """Run the deck in a fresh folder with -var pairs; (folder, thermo table)."""
    out = tmp_path_factory.mktemp(name)
    cmd = [lmp_path(), "-in", str(DECK), "-var", "membrane_dir", str(SOURCE / "potentials"),
           "-log", "log.lammps", *variables]
    proc = subprocess.run(cmd, cwd=out, capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} exited {proc.returncode}\n{proc.stdout[-3000:]}"
                    f"\n{proc.stderr[-3000:]}")
    return out, read_thermo(str(out / "log.lammps"))[-1]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return crumple(tmp_path_factory, "mda_hooke")


def dump_numbers(path):
    """Per frame (step, box lines, {column: numbers}) straight from the text, rows as written."""
    lines = pathlib.Path(path).read_text().splitlines()
    frames, i = [], 0
    while i < len(lines):
        step, n = int(lines[i + 1]), int(lines[i + 3])
        box = np.array([[float(w) for w in lines[i + 5 + k].split()] for k in range(3)])
        names = lines[i + 8].split()[2:]
        rows = np.array([[float(w) for w in r.split()] for r in lines[i + 9:i + 9 + n]])
        frames.append((step, box, dict(zip(names, rows.T))))
        i += 9 + n
    return frames


def test_positions_and_columns_are_the_dumps_numbers(run):
    out, _ = run
    u = mda.universe(str(out / "dump.crumple"), str(out / "data.sheet"))
    frames = dump_numbers(out / "dump.crumple")
    assert u.trajectory.n_frames == len(frames) == 21
    moved = 0.0
    for ts, (step, box, cols) in zip(u.trajectory, frames):
        assert ts.data["step"] == step
        np.testing.assert_array_equal(ts.data["box"], box)
        assert ts.data["boundary"] == "ss ss ss" and ts.dimensions is None
        xyz = np.column_stack([cols["x"], cols["y"], cols["z"]])
        np.testing.assert_array_equal(u.atoms.ids, cols["id"])  # the deck sorts by id
        np.testing.assert_array_equal(ts.data["positions64"], xyz)
        np.testing.assert_array_equal(ts.positions, xyz.astype(np.float32))
        np.testing.assert_array_equal(mda.positions(u.atoms), xyz)
        for name in ("c_bend", "c_eb", "c_es"):
            np.testing.assert_array_equal(ts.data[name], cols[name])
        np.testing.assert_array_equal(ts.data["type"], cols["type"])
        moved = max(moved, float(np.abs(xyz.mean(axis=0) - frames[0][2]["x"].mean()).max()))
    assert moved > 0.01  # the box shrink-wraps a moving sheet; the positions are not shifted


def test_random_access_equals_sequential(run):
    out, _ = run
    u = mda.universe(str(out / "dump.crumple"))
    seq = [mda.positions(u.atoms).copy() for _ in u.trajectory]
    for k in (20, 3, 0, 11):
        u.trajectory[k]
        np.testing.assert_array_equal(mda.positions(u.atoms), seq[k])
        assert u.trajectory.ts.frame == k


def test_lattice_topology_equals_the_data_file(run):
    out, _ = run
    from_data = mda.universe(str(out / "dump.crumple"), str(out / "data.sheet"))
    lattice = mda.universe(str(out / "dump.crumple"), diameter=1.0)
    pairs = lambda u: sorted(tuple(sorted(b)) for b in u.atoms.ids[u.bonds.indices].tolist())  # noqa: E731
    assert len(from_data.bonds) == 289  # data.sheet: W = 10, 110 atoms, 289 bonds
    assert pairs(lattice) == pairs(from_data)
    np.testing.assert_array_equal(from_data.atoms.radii, 0.5)
    np.testing.assert_array_equal(lattice.atoms.radii, 0.5)


def test_local_bending_equals_compute(run):
    out, t = run
    u = mda.universe(str(out / "dump.crumple"), str(out / "data.sheet"))
    lb = mda.LocalBending(u.atoms).run()
    c_bend = np.array([ts.data["c_bend"] for ts in u.trajectory])
    np.testing.assert_allclose(lb.results.p, c_bend, rtol=0, atol=1e-8)
    assert lb.results.min[-1] < 0  # crumpled: the comparison covers folds
    np.testing.assert_allclose(lb.results.mean, t["c_bend[1]"], rtol=0, atol=1e-8)
    np.testing.assert_allclose(lb.results.min, t["c_bend[2]"], rtol=0, atol=1e-8)
    np.testing.assert_array_equal(lb.results.fraction_below, t["c_bend[3]"])
    np.testing.assert_array_equal(lb.results.steps, t["Step"])


@pytest.mark.parametrize("compute, grid, axis", [("c_w2", (10, 11), "both"),
                                                 ("c_wx", (20, 64), "x")])
def test_wrinkles_equal_compute(run, compute, grid, axis):
    out, t = run
    u = mda.universe(str(out / "dump.crumple"))
    w = mda.Wrinkles(u.atoms, grid=grid, axis=axis).run()
    r = w.results
    np.testing.assert_allclose(r.amplitude, t[f"{compute}[2]"], rtol=1e-9, atol=1e-14)
    wavy = r.amplitude > 1e-9   # the flat frames: every mode is round-off, no dominant one
    assert wavy.sum() >= 15
    np.testing.assert_allclose(r.wavelength[wavy], t[f"{compute}[1]"][wavy], rtol=1e-12)
    np.testing.assert_allclose(r.ratio[wavy], t[f"{compute}[3]"][wavy], rtol=1e-9)
    assert r.period[0] == pytest.approx(t[f"{compute}[6]"][0], rel=1e-14)
    if axis == "both":
        np.testing.assert_allclose(r.extent[:, 0], t["c_w2[4]"], rtol=1e-14)
        np.testing.assert_allclose(r.extent[:, 1], t["c_w2[5]"], rtol=1e-14)
        assert r.period[1] == pytest.approx(t["c_w2[7]"][0], rel=1e-14)


@pytest.mark.parametrize("variables, law, special, contacts", [
    ((), "hooke", (1, 1, 1), 50),
    (("-var", "law", "hertz"), "hertz", (1, 1, 1), 50),
    # without the bonded contacts the sheet gives way (potentials/paper.membrane): few left
    (("-var", "lj12", "0.0"), "hooke", (0, 1, 1), 2),
])
def test_contact_energies_sum_to_evdwl(run, tmp_path_factory, variables, law, special, contacts):
    out, t = run if not variables else crumple(tmp_path_factory, "mda_" + law, *variables)
    u = mda.universe(str(out / "dump.crumple"), str(out / "data.sheet"))
    ce = mda.ContactEnergies(u.atoms, 1e7, law, special).run()
    evdwl = t["E_vdwl"]
    assert evdwl[-1] > 0 and ce.results.count[-1] >= contacts
    if special[0] == 0:  # the bonded contacts are there, and left out
        assert mda.ContactEnergies(u.atoms, 1e7, law).run().results.total[-1] > 2 * evdwl[-1]
    np.testing.assert_allclose(ce.results.total, evdwl, rtol=1e-9, atol=1e-12 * evdwl.max())
    c_es = np.array([ts.data["c_es"] for ts in u.trajectory])
    np.testing.assert_allclose(ce.results.per_atom, c_es, rtol=1e-9, atol=1e-12 * c_es.max())
    h = ce.results.histograms[-1]
    assert np.sum(h.density * np.diff(h.edges)) == pytest.approx(1.0, rel=1e-12)


def test_gzipped_dump_gives_the_same_results(run, tmp_path):
    out, _ = run
    gz = tmp_path / "dump.crumple.gz"
    with open(out / "dump.crumple", "rb") as src, gzip.open(gz, "wb") as dst:
        shutil.copyfileobj(src, dst)
    results = []
    for path in (out / "dump.crumple", gz):
        u = mda.universe(str(path), str(out / "data.sheet"))
        pos = [mda.positions(u.atoms).copy() for _ in u.trajectory]
        lb = mda.LocalBending(u.atoms).run(step=2)
        ce = mda.ContactEnergies(u.atoms, 1e7).run(start=4)
        u.trajectory[7]
        results.append((pos, lb.results.p, ce.results.total, mda.positions(u.atoms)))
    for a, b in zip(*results):
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


def test_one_file_per_snapshot_equals_one_file(run, tmp_path):
    out, _ = run
    text = (out / "dump.crumple").read_text()
    frames = text.split("ITEM: TIMESTEP\n")[1:]
    for f in frames[::-1]:   # written in reverse: the order comes from the names' numbers
        (tmp_path / f"dump.crumple.{int(f.split()[0])}").write_text("ITEM: TIMESTEP\n" + f)
    one = mda.universe(str(out / "dump.crumple"), str(out / "data.sheet"))
    many = mda.universe(str(tmp_path / "dump.crumple.*"), str(out / "data.sheet"))
    assert many.trajectory.n_frames == 21 and many.trajectory.steps == one.trajectory.steps
    np.testing.assert_array_equal(mda.LocalBending(many.atoms).run().results.p,
                                  mda.LocalBending(one.atoms).run().results.p)
    many.trajectory[13]
    one.trajectory[13]
    np.testing.assert_array_equal(mda.positions(many.atoms), mda.positions(one.atoms))
