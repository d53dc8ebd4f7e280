# SPDX-License-Identifier: GPL-2.0-only
"""The quick quickstart crumple agrees on 1, 2 and 4 ranks until chaos separates the runs.

Runs tests/reliability/decks/in.quickstart_restart (the quickstart set-up of examples/quickstart/in.quickstart
-var quick 1: W = 10, the paper's parameters, same sheet, cube and damping) in one straight run
of 14000 steps with the cube's ramp shortened to nsteps = 5e4, so that the sheet meets the walls
at step ~10000 and is pushed and folded for the last ~4000 steps. Thermo every 100 steps, %.15g.

- 1 rank; 2 ranks with ``processors * * 1`` (the cut x = 0 goes through the sheet);
  4 ranks with ``processors 2 2 1`` (cuts x = 0 and y = 0 through the sheet);
  2 ranks with the default grid.
- Every thermo column agrees with the 1-rank run to RTOL (relative to the largest |value| of
  the column up to that row) over the first 1000 steps and up to AGREE_AFTER_TOUCH steps after
  the first wall contact. Measured: until the first wall contact (step 10100) the runs differ
  by round-off only (<= 2e-14); from then on the differences of the summation orders grow ~30x
  per 100 steps (contacts are chaotic): 2e-9 at 10400, 1e-8 at 10500, 1e-3 at 10900, O(1) by
  11500 (SEPARATE_BY). How far above round-off a given step lands depends on the trajectory:
  with a round-off-level change of the beam stiffness the same run measured 4e-13 at 10200,
  3e-11 at 10300 and 1e-8 at 10400, so the window ends 200 steps after the contact, where both
  trajectories are >= 300x below RTOL.
- The 4-rank run dumps positions and bonds every 500 steps: bonds cross the sub-domain cuts
  (endpoints in different quadrants) in every frame, and atoms change quadrant (migrate between
  ranks) during the run, so exchange and ghost communication of bonds and quaternions are used.
"""

import subprocess

import numpy as np
import pytest

from conftest import SOURCE, mpirun
from membrane.io.thermo import parse_thermo

DECK = SOURCE / "tests" / "reliability" / "decks" / "in.quickstart_restart"
NSTEPS = 14000
COMMON = ["-var", "mode", "straight", "-var", "N", str(NSTEPS // 2), "-var", "nsteps", "50000",
          "-var", "thermo", "100", "-var", "membrane_dir", str(SOURCE / "potentials"),
          "-screen", "none"]
RTOL = 1e-8
AGREE_AFTER_TOUCH = 200   # steps after the first wall contact (10100) compared to RTOL
ROUNDOFF = 1e-12          # before the first wall contact (measured: <= 2e-14)
ROUNDOFF_VALUE = 1e-20    # below this a column's value is round-off (see rel_diff)
SEPARATE_BY = 14000       # measured: by here some column differs by more than 1e-3
RUNS = {  # name: (ranks, px, py, pz)
    "np1": (1, "*", "*", "*"),
    "np2_xcut": (2, "*", "*", "1"),
    "np4_2x2": (4, "2", "2", "1"),
    "np2_default": (2, "*", "*", "*"),
}


@pytest.fixture(scope="module")
def runs(lmp, tmp_path_factory):
    d = tmp_path_factory.mktemp("mpi")
    tables = {}
    for name, (n, px, py, pz) in RUNS.items():
        extra = ["-var", "ndump", "500"] if name == "np4_2x2" else []
        cmd = [*(mpirun(n) if n > 1 else []), lmp, "-in", str(DECK), *COMMON,
               "-var", "px", px, "-var", "py", py, "-var", "pz", pz, "-var", "restart_file",
               f"restart.{name}", "-log", f"log.{name}", *extra]
        proc = subprocess.run(cmd, cwd=d, capture_output=True, text=True, timeout=300)
        log = (d / f"log.{name}").read_text()
        assert proc.returncode == 0, f"{name}: exit {proc.returncode}\n{log[-3000:]}"
        tables[name] = table(log)
    return d, tables


def table(log):
    """(header, rows) of the first thermo table of a log."""
    first = parse_thermo(log)[0]
    return list(first), np.column_stack(list(first.values()))


def rel_diff(a, b):
    """Per row, the largest relative difference over the columns; the scale of a column at a
    row is the largest |value| of the column up to that row (so that the tiny energies of the
    flat sheet before contact are compared with themselves, not with the crumpled sheet's),
    with a floor of ROUNDOFF_VALUE: before contact the sheet moves rigidly and its beam energy
    is round-off itself (1e-27: the beam kernel's FMA build contracts a.b + c.d, so e.u of a
    flat sheet is not exactly 0), whose relative differences between rank counts say nothing."""
    scale = np.maximum(np.maximum.accumulate(np.abs(a), axis=0), ROUNDOFF_VALUE)
    return (np.abs(a - b) / scale).max(axis=1)


@pytest.mark.parametrize("name", [n for n in RUNS if n != "np1"])
def test_agrees_with_one_rank(runs, name):
    _, tables = runs
    h1, t1 = tables["np1"]
    h, t = tables[name]
    assert h == h1 and t.shape == t1.shape
    steps = t1[:, 0]
    rel = rel_diff(t1, t)
    print(name, " ".join(f"{int(s)}:{r:.0e}" for s, r in zip(steps, rel) if s % 500 == 0 or 9800 <= s <= 11000))
    first = steps <= 1000
    assert rel[first].max() <= RTOL
    contacts = t1[:, h1.index("f_box[12]")]
    touch = steps[contacts > 0][0]
    assert rel[steps < touch].max() <= ROUNDOFF
    upto = steps <= touch + AGREE_AFTER_TOUCH
    bad = steps[upto][rel[upto] > RTOL]
    assert not len(bad), f"{name} differs by more than {RTOL} at steps {bad[:5]}"
    # the window holds rows with the sheet pressed on the walls (a real check of the contacts)
    assert (contacts[upto] > 0).sum() >= 2


def test_chaos_separates_the_runs(runs):
    """Documents the measurement: the runs do separate later (round-off, not a bug)."""
    _, tables = runs
    _, t1 = tables["np1"]
    _, t4 = tables["np4_2x2"]
    rel = rel_diff(t1, t4)
    assert rel[t1[:, 0] <= SEPARATE_BY].max() > 1e-3


def test_bonds_cross_and_atoms_migrate(runs):
    d, _ = runs
    frames = read_atoms(d / "dump.atoms")
    bonds = read_bonds(d / "dump.bonds")
    assert len(frames) == NSTEPS // 500 + 1 and len(bonds) == len(frames)
    prev = None
    migrated = 0
    for (step, quad), (bstep, pairs) in zip(frames, bonds):
        assert step == bstep
        crossing = sum(quad[i] != quad[j] for i, j in pairs)
        assert crossing > 10, f"step {step}: only {crossing} bonds cross the sub-domain cuts"
        if prev is not None:
            migrated += sum(quad[i] != prev[i] for i in quad)
        prev = quad
    assert migrated > 10, f"only {migrated} quadrant changes over the run"


def read_atoms(path):
    """[(step, {id: quadrant})] from a dump custom id x y z (2 x 2 x 1 cuts at x = y = 0)."""
    out, lines, i = [], path.read_text().splitlines(), 0
    while i < len(lines):
        step = int(lines[i + 1]); n = int(lines[i + 3])
        quad = {}
        for l in lines[i + 9:i + 9 + n]:
            a, x, y, _ = l.split()
            quad[int(a)] = (float(x) >= 0.0, float(y) >= 0.0)
        out.append((step, quad))
        i += 9 + n
    return out


def read_bonds(path):
    out, lines, i = [], path.read_text().splitlines(), 0
    while i < len(lines):
        step = int(lines[i + 1]); n = int(lines[i + 3])
        pairs = [tuple(map(int, l.split()[:2])) for l in lines[i + 9:i + 9 + n]]
        out.append((step, pairs))
        i += 9 + n
    return out
