# SPDX-License-Identifier: GPL-2.0-only
"""Fixtures for the doc page tests: build/lmp, the registered styles, the set-up decks."""

import math
import os
import pathlib
import subprocess
import sys

import pytest

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = pathlib.Path(os.environ.get("MEMBRANE_SOURCE_DIR", HERE.parents[1]))
DOC = SOURCE / "doc"
sys.path.insert(0, str(HERE))

import docpages  # noqa: E402


def lmp_path():
    """build/lmp (the pinned LAMMPS with the plugin on LAMMPS_PLUGIN_PATH), or MEMBRANE_LMP."""
    return os.environ.get("MEMBRANE_LMP", str(SOURCE / "build" / "lmp"))


def run_deck(text, cwd, timeout=120):
    """Run an input deck through build/lmp in cwd; (returncode, stdout + stderr)."""
    deck = pathlib.Path(cwd) / "in.doctest"
    deck.write_text(text)
    proc = subprocess.run([lmp_path(), "-in", deck.name, "-log", "none", "-echo", "screen",
                           "-nocite"], cwd=cwd, capture_output=True, text=True, timeout=timeout)
    return proc.returncode, proc.stdout + proc.stderr


# -- the generic set-up decks (doc/README.md) -------------------------------------------------

PRE_BOX = """\
units          lj
atom_style     bpm/sphere
boundary       f f f
"""

REGION = """\
comm_modify    vel yes cutoff 2.5
region         box block -40 40 -40 40 -40 40
"""

BOX = """\
create_box     2 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 24
"""


def sheet_atoms(nx=4, ny=4, a=1.0):
    """A small bonded triangular sheet at the origin: nx*ny bpm/sphere atoms of diameter a,
    type 1 except the last row (type 2), bonds of type 1 between nearest neighbours."""
    dy = a * math.sqrt(3.0) / 2.0
    lines = []
    for j in range(ny):
        for i in range(nx):
            x = (i + 0.5 * (j % 2) - 0.5 * (nx - 1)) * a
            y = (j - 0.5 * (ny - 1)) * dy
            lines.append(f"create_atoms   {2 if j == ny - 1 else 1} single {x:.6f} {y:.6f} 0.0")
    lines += [
        f"pair_style     zero {1.5 * a}",
        "pair_coeff     * *",
        f"create_bonds   many all all 1 {0.9 * a} {1.1 * a}",
        "special_bonds  lj 1.0 1.0 1.0    # bonded neighbours keep their contact (doc/design.rst)",
        "pair_style     membrane/contact",
        "pair_coeff     * * hooke 1.0e7",
        "bond_style     membrane/beam",
        "bond_coeff     1 5.0e3 0.333333 1.0 1.0",
        "fix            nve all nve/bpm/sphere",
        "timestep       1.0e-5    # below the contact stability limit of the stiff spheres",
    ]
    return "\n".join(lines) + "\n"


def deck_for(example):
    """The whole input deck that runs one Examples block (a docpages.Example)."""
    pre, rest = docpages.split_pre_box(example.lines)
    parts = []
    if example.deck != "none":
        parts.append(PRE_BOX)
    parts.append("\n".join(pre))
    if example.deck != "none":
        parts.append(REGION)
    if example.deck in ("sheet", "box"):
        parts.append(BOX)
    if example.deck == "sheet":
        parts.append(sheet_atoms())
    parts.append("# -- doc-test: before --\n" + "\n".join(example.before))
    parts.append("# -- the page's example --\n" + "\n".join(rest))
    if example.run:
        parts.append("run 0 post no")
    return "\n".join(p for p in parts if p.strip()) + "\n"


@pytest.fixture(scope="session")
def lmp():
    path = lmp_path()
    if not os.access(path, os.X_OK):
        pytest.fail(f"{path} is not executable: run ./membrane setup")
    return path


@pytest.fixture(scope="session")
def registered_styles(lmp, tmp_path_factory):
    """[(kind, name)] of every style the plugin registers, from `plugin list`."""
    proc = subprocess.run([lmp, "-log", "none", "-nocite"], input="plugin list\n",
                          capture_output=True, text=True, timeout=120,
                          cwd=tmp_path_factory.mktemp("plugin_list"))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    styles = [(k, n) for k, n in docpages.parse_plugin_list(proc.stdout)
              if n.startswith("membrane/")]
    assert styles, f"`plugin list` shows no membrane/ style:\n{proc.stdout}"
    return styles
