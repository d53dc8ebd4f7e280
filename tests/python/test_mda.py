# SPDX-License-Identifier: GPL-2.0-only
"""membrane.mda on synthetic dumps with known answers: the reader, the Universe, the analyses.

(Against the styles on a real crumple: test_mda_lammps.py.)
"""

import subprocess
import sys

import numpy as np
import pytest

from membrane import mda
from membrane.measures.bending import opposite_pairs
from membrane.measures.contact_energies import special_factors
from membrane.io.dumpreader import MembraneDumpReader
from membrane.io.thermo import LogFormatError
from synthetic import DATA_FILE, atom_dump_text, ridge_dump

ATOMS = atom_dump_text([(100, [[2, 1, 1.0, 0.1, 0, 0.5, 2.0, 0.0],
                               [1, 1, 0.0, 0.0, 0, 1.0, 1.0, 0.0],
                               [3, 1, 2.0, 0.0, 0.3, 0.9, 0.5, 1.0]]),
                        (200, [[1, 1, 0, 0, 0, 1, 0, 0], [2, 1, 1, 0, 0, 1, 0, 0],
                               [3, 1, 2, 0, 0, 1, 0, 0]])])


def write(tmp_path, text, name="dump.atoms"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_reader_sorts_by_id_and_keeps_every_column(tmp_path):
    reader = MembraneDumpReader(write(tmp_path, ATOMS))
    assert reader.n_frames == 2 and reader.n_atoms == 3 and reader.steps == [100, 200]
    ts = reader[0]
    np.testing.assert_array_equal(reader.ids, [1, 2, 3])
    np.testing.assert_array_equal(ts.data["c_bend"], [1.0, 0.5, 0.9])
    np.testing.assert_array_equal(ts.data["positions64"][:, 2], [0, 0, 0.3])
    np.testing.assert_array_equal(ts.data["box"], [[-30, 30]] * 3)
    assert ts.data["step"] == 100 and ts.time == 100 and ts.dimensions is None
    assert set(ts.data) >= {"type", "c_bend", "c_eb", "c_es", "positions64", "step", "box"}


def test_registered_format_name(tmp_path):
    import MDAnalysis as MDA
    from membrane.io.dumps import mda_copy
    data = mda_copy(write(tmp_path, DATA_FILE, "data.sheet"))
    text = atom_dump_text([(0, [[i, 1, i, 2 * i, 0, 0.1 * i] for i in (4, 3, 2, 1)])],
                          columns=("id", "type", "x", "y", "z", "c_bend"))
    u = MDA.Universe(data, write(tmp_path, text), format="MEMBRANEDUMP", topology_format="DATA",
                     atom_style="id resid type diameter density x y z")
    assert isinstance(u.trajectory, MembraneDumpReader)
    np.testing.assert_array_equal(u.trajectory.ts.data["c_bend"], [0.1, 0.2, 0.3, 0.4])
    np.testing.assert_array_equal(u.atoms.positions[:, 1], [2, 4, 6, 8])


@pytest.mark.parametrize("cut, message", [(-1, "dump ends inside the frame at step 200"),
                                          (15, "dump ends early")])
def test_truncated_dump_is_an_error(tmp_path, cut, message):
    text = "\n".join(ATOMS.splitlines()[:cut]) + "\n"
    with pytest.raises(LogFormatError, match=message):
        MembraneDumpReader(write(tmp_path, text))


@pytest.mark.parametrize("change, message", [
    (lambda t: t.replace("ATOMS id type x y z c_bend c_eb c_es\n1 1 0",
                         "ATOMS id type x y z c_bend c_eb c_xx\n1 1 0"), "columns"),
    (lambda t: t.replace("1 1 0 0 0 1 0 0", "7 1 0 0 0 1 0 0"), "other atom ids"),
    (lambda t: t.replace("1 1 0 0 0 1 0 0", "1 1 0 0 0 1 0 zero"), "non-number"),
])
def test_inconsistent_frames_are_errors(tmp_path, change, message):
    reader = MembraneDumpReader(write(tmp_path, change(ATOMS)))
    with pytest.raises((ValueError, LogFormatError), match=message):
        reader[1]


# positions from each convention; box lo = (-2, -1, 0), lengths (4, 2, 1); tilt xy = 0.5
ORTHO = ("-2 2", "-1 1", "0 1")
TRI = ("-2 2.5 0.5", "-1 1 0", "0 1 0")   # xlo_bound = xlo, xhi_bound = xhi + xy


@pytest.mark.parametrize("columns, boundary, bounds, row, kwargs, expected", [
    (("id", "x", "y", "z"), "ss ss ss", ORTHO, [1, 0.5, 0.25, 0.1], {}, [0.5, 0.25, 0.1]),
    (("id", "x", "y", "z", "xu", "yu", "zu"), "pp pp pp", ORTHO, [1, 0.5, 0.2, 0.1, 4.5, 0.2, 0.1],
     {}, [4.5, 0.2, 0.1]),
    (("id", "x", "y", "z", "xu", "yu", "zu"), "pp pp pp", ORTHO, [1, 0.5, 0.2, 0.1, 4.5, 0.2, 0.1],
     {"coordinates": "x"}, [0.5, 0.2, 0.1]),
    (("id", "xs", "ys", "zs"), "pp pp pp", ORTHO, [1, 0.5, 0.25, 0.5], {}, [0.0, -0.5, 0.5]),
    (("id", "xsu", "ysu", "zsu"), "pp pp pp", ORTHO, [1, 1.5, 0, 0], {}, [4.0, -1.0, 0.0]),
    (("id", "xs", "ys", "zs"), "xy xz yz pp pp pp", TRI, [1, 0.5, 1.0, 0.0], {},
     [0.5, 1.0, 0.0]),
    (("id", "x", "y", "z", "ix", "iy", "iz"), "pp pp pp", ORTHO, [1, 0.5, 0.2, 0.1, 1, -1, 2],
     {"unwrap_images": True}, [4.5, -1.8, 2.1]),
])
def test_position_conventions(tmp_path, columns, boundary, bounds, row, kwargs, expected):
    text = atom_dump_text([(0, [row])], columns=columns, boundary=boundary, bounds=bounds)
    ts = MembraneDumpReader(write(tmp_path, text), **kwargs)[0]
    np.testing.assert_allclose(ts.data["positions64"][0], expected, rtol=0, atol=1e-12)
    if boundary.endswith("pp pp pp") and "xy" not in boundary:
        np.testing.assert_allclose(ts.dimensions, [4, 2, 1, 90, 90, 90])
    elif "xy" not in boundary:
        assert ts.dimensions is None


def test_universe_from_data_gives_true_positions(tmp_path):
    data = write(tmp_path, DATA_FILE, "data.sheet")
    text = atom_dump_text([(s, [[i, 1, i + s / 100, 0, 0] for i in (4, 3, 2, 1)])
                           for s in (0, 100)], columns=("id", "type", "x", "y", "z"))
    u = mda.universe(write(tmp_path, text), data)
    assert len(u.trajectory) == 2 and len(u.bonds) == 3
    assert sorted(map(tuple, u.atoms.ids[u.bonds.indices])) == [(1, 2), (2, 3), (2, 4)]
    u.trajectory[1]
    np.testing.assert_array_equal(mda.positions(u.atoms)[:, 0], [2, 3, 4, 5])  # not shifted
    np.testing.assert_array_equal(u.atoms.resids, [1, 1, 1, 2])   # molecule ID
    np.testing.assert_allclose(u.atoms.masses, [1, 1, 1, 0.125], rtol=1e-6)
    np.testing.assert_array_equal(u.atoms.radii, [0.5, 0.5, 0.5, 0.25])


def test_universe_with_other_atoms_is_an_error(tmp_path):
    data = write(tmp_path, DATA_FILE, "data.sheet")
    text = atom_dump_text([(0, [[i, 1, i, 0, 0] for i in (1, 2, 3, 5)])],
                          columns=("id", "type", "x", "y", "z"))
    with pytest.raises(LogFormatError, match="atom ids are not those"):
        mda.universe(write(tmp_path, text), data)


def triangular(nx, ny, a=1.0):
    """Sites of a triangular sheet (rows along x, odd rows shifted by a/2), row-major."""
    j, i = np.divmod(np.arange(nx * ny), nx)
    return np.column_stack([a * (i + 0.5 * (j % 2)), a * j * np.sqrt(3) / 2, 0 * i])


def lattice_dump(tmp_path, frames, columns=("id", "type", "x", "y", "z")):
    rows = [(k * 100, np.column_stack([np.arange(1, len(f) + 1), np.ones(len(f)), f]))
            for k, f in enumerate(frames)]
    text = atom_dump_text(rows, columns=columns)
    return mda.universe(write(tmp_path, text.replace("%.8g", "%.17g")), diameter=1.0)


def dump17(frames):
    """dump text at full precision (atom_dump_text writes 8 digits)."""
    out = []
    for k, f in enumerate(frames):
        out += ["ITEM: TIMESTEP", str(100 * k), "ITEM: NUMBER OF ATOMS", str(len(f)),
                "ITEM: BOX BOUNDS ss ss ss", "-30 30", "-30 30", "-30 30", "ITEM: ATOMS id x y z"]
        out += [f"{i + 1} {x!r} {y!r} {z!r}" for i, (x, y, z) in enumerate(f.tolist())]
    return "\n".join(out) + "\n"


@pytest.mark.parametrize("theta", [0.0, 0.3, 1.0, 2.0])
def test_local_bending_of_a_fold_along_a_lattice_line(tmp_path, theta):
    flat = triangular(8, 7)
    y0 = flat[3 * 8, 1]                       # the fold: the row j = 3
    folded = flat.copy()
    up = flat[:, 1] > y0 + 1e-9
    r = flat[up, 1] - y0
    folded[up, 1] = y0 + r * np.cos(theta)
    folded[up, 2] = r * np.sin(theta)
    u = mda.universe(write(tmp_path, dump17([flat, folded])))
    assert len(u.bonds) == 3 * 8 * 7 - 2 * 8 - 2 * 7 + 1    # nx ny sheet: 3 nx ny - 2nx - 2ny + 1
    lb = mda.LocalBending(u.atoms).run()
    p = lb.results.p
    has = lb.results.pairs[:, 0, 0] >= 0
    np.testing.assert_allclose(p[0][has], 1.0, atol=1e-15)
    fold = (np.abs(flat[:, 1] - y0) < 1e-9) & (flat[:, 0] > 0.6) & (flat[:, 0] < 6.6)
    np.testing.assert_allclose(p[1][fold], (1 + np.cos(theta)) / 2, atol=1e-12)
    assert not has[0] and p[1][0] == 1.0          # the corner: no pair, p = 1, left out
    # lowest: the fold row's edge atom, with one oblique pair only: 1/4 + 3/4 cos(theta)
    np.testing.assert_allclose(lb.results.min[1], (1 + 3 * np.cos(theta)) / 4, atol=1e-12)


def test_opposite_pairs_most_antiparallel_first():
    d = np.array([[1, 0, 0], [-1, 0.05, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], float)
    assert opposite_pairs(np.zeros(3), d) == [(0, 2), (3, 4)]


@pytest.mark.parametrize("axis, grid, k, A", [("x", (12, 8), 3, 0.2), ("x", (12, 8), 5, 0.05),
                                              ("y", (12, 8), 2, 0.1),
                                              ("both", (12, 8), 2, 0.3)])
def test_wrinkles_of_a_sinusoid(tmp_path, axis, grid, k, A):
    # a square 12 x 8 grid of sites at spacing 1: one site per cell, L = N, so exact
    i, j = np.meshgrid(np.arange(12.0), np.arange(8.0), indexing="ij")
    flat = np.column_stack([i.ravel(), j.ravel(), 0 * i.ravel()])
    s = flat[:, 1] if axis == "y" else flat[:, 0]
    L = grid[1] if axis == "y" else grid[0]
    wavy = flat.copy()
    wavy[:, 2] = A * np.sin(2 * np.pi * k * s / L + 0.4)
    u = lattice_dump(tmp_path, [flat, wavy])
    r = mda.Wrinkles(u.atoms, grid=grid, axis=axis).run().results
    assert r.wavelength[1] == pytest.approx(L / k, rel=1e-12)
    assert r.amplitude[1] == pytest.approx(A, rel=1e-6)   # the dump's 8 digits
    assert r.ratio[1] == pytest.approx(A * k / L, rel=1e-6)
    np.testing.assert_allclose(r.period, [12, 8])
    assert r.power[1].sum() == pytest.approx(np.var(wavy[:, 2]), rel=1e-5)   # Parseval


@pytest.mark.parametrize("law, r, radii, energy", [
    ("hooke", 0.9, (0.5, 0.5), 0.5 * 1e7 * 0.1 ** 2),
    ("hertz", 0.9, (0.5, 0.5), 8 / 15 * 1e7 * np.sqrt(0.25) * 0.1 ** 2.5),
    ("hertz", 1.0, (0.7, 0.4), 8 / 15 * 1e7 * np.sqrt(0.28 / 1.1) * 0.1 ** 2.5),
    ("hooke", 1.0, (0.5, 0.5), 0.0),                       # just touching: no contact
])
def test_contact_energy_of_two_spheres(tmp_path, law, r, radii, energy):
    cols = ("id", "type", "x", "y", "z", "radius")
    text = atom_dump_text([(0, [[1, 1, 0, 0, 0, radii[0]], [2, 1, r, 0, 0, radii[1]]])],
                          columns=cols)
    u = mda.universe(write(tmp_path, text), bond_cutoff=0.0)
    res = mda.ContactEnergies(u.atoms, 1e7, law).run().results
    assert res.total[0] == pytest.approx(energy, rel=1e-12, abs=0)
    assert res.count[0] == (energy > 0)
    np.testing.assert_allclose(res.per_atom[0], [energy / 2] * 2, rtol=1e-12)


def test_contacts_across_a_periodic_boundary(tmp_path):
    text = atom_dump_text([(0, [[1, 1, -1.95, 0, 0], [2, 1, 1.95, 0, 0]])],
                          columns=("id", "type", "x", "y", "z"), boundary="pp pp pp",
                          bounds=("-2 2", "-2 2", "-2 2"))
    u = mda.universe(write(tmp_path, text), diameter=1.0, bond_cutoff=0.0)
    res = mda.ContactEnergies(u.atoms, 2.0).run().results
    assert res.total[0] == pytest.approx(0.5 * 2.0 * 0.9 ** 2, rel=1e-12)


def test_special_factors_by_bond_shell(tmp_path):
    # a chain 1-2-3-4-5 of radius-1 spheres 0.5 apart: every pair touches
    chain = np.column_stack([0.5 * np.arange(5), np.zeros(5), np.zeros(5)])
    u = lattice_dump(tmp_path, [chain])
    assert len(u.bonds) == 4
    pairs = np.array([[0, 1], [0, 2], [0, 3], [0, 4], [1, 3]])
    f = special_factors(u, np.arange(5), pairs, (0.2, 0.3, 0.4))
    np.testing.assert_array_equal(f, [0.2, 0.3, 0.4, 1.0, 0.3])


def test_ridges_class_equals_the_sets_of_its_frame(tmp_path):
    path, ridge = ridge_dump(tmp_path)
    u = mda.universe(str(path))
    res = mda.Ridges(u.atoms, fraction=0.1).run().results
    assert res.size[1] == 40
    bent = res.sets["p"][1]          # ridge_dump writes ids 1..n, ridge in id order
    assert bent.sum() == 40 and ridge[bent].all()
    assert ridge[res.sets["E_b"][1]].all() and ridge[res.sets["E_s"][1]].all()
    assert res.overlap[1]["p&E_b"]["of_first"] > 5 * res.overlap[1]["p&E_b"]["chance"]
    computed = mda.Ridges(u.atoms, p=None, fraction=0.1).run(0, 1).results
    lb = mda.LocalBending(u.atoms).run(0, 1).results
    np.testing.assert_array_equal(computed.p, lb.p)


@pytest.mark.parametrize("module, extra, expect", [
    ("membrane.mda", [], "3 atoms, 2 bonds (lattice), 2 frames, steps 100 .. 200"),
    ("membrane.io.dumpreader", [], "2 frames of 3 atoms, steps 100 .. 200"),
    ("membrane.measures.bending", [], "step 200: mean 1, min 1, fraction_below 0"),
    ("membrane.measures.contact_energies", ["--Ys", "1e7", "--diameter", "1.2"], "step 200: total "),
    ("membrane.measures.heightfield", ["--grid", "4", "4"], "step 100: wavelength"),
])
def test_command_lines(tmp_path, module, extra, expect):
    import os
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    proc = subprocess.run([sys.executable, "-m", module, write(tmp_path, ATOMS), *extra],
                          capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert expect in proc.stdout


def test_pyproject_entry_points_exist():
    """Every module of the package with a main() has a console script (io.universe's is
    membrane-mda, through the face membrane.mda), and every script's target exists."""
    import ast
    import importlib
    import pathlib
    import tomllib
    path = pathlib.Path(__file__).resolve().parents[2] / "tools" / "pyproject.toml"
    scripts = tomllib.loads(path.read_text())["project"]["scripts"]
    package = path.parent / "membrane"
    with_main = set()
    for p in package.rglob("*.py"):
        tree = ast.parse(p.read_text())
        if any(isinstance(n, ast.FunctionDef) and n.name == "main" for n in tree.body):
            with_main.add(".".join(("membrane",) + p.relative_to(package).with_suffix("").parts))
    targets = {t.split(":")[0] for t in scripts.values()}
    assert targets == with_main - {"membrane.io.universe"} | {"membrane.mda"}
    for target in scripts.values():
        module, func = target.split(":")
        assert callable(getattr(importlib.import_module(module), func)), target
