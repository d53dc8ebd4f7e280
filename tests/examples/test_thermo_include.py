# SPDX-License-Identifier: GPL-2.0-only
"""potentials/thermo.membrane (issue 31, item 7): the named thermo quantities every deck of
examples/ includes instead of indexing fix membrane/box by hand, and the decks' atom dumps
with a radius column (OVITO reads it as the spheres' size).

- every deck includes it once and defines none of its names itself;
- its header lists exactly the variables it defines;
- on a short squeeze its quantities are what they are named, checked against independent
  formulas: phi = N pi d^3/6 / X^3, F = the sum of the six wall forces, the contact count =
  the (sphere, wall) pairs closer than a radius, E_m = ke + erotate/sphere, and W_ext = E_b + E_s +
  E_ext + E_d + E_m to the integration error (a wrong index in the balance breaks it);
- every atom dump of the decks (dump/write_dump custom) has a radius column.
"""

import math
import re

import numpy as np
import pytest

from conftest import SOURCE, run_lmp

INCLUDE = SOURCE / "potentials" / "thermo.membrane"
DECKS = sorted((SOURCE / "examples").glob("*/in.*"))
INCLUDE_LINE = re.compile(r"^include\s+\$\{membrane_dir\}/thermo\.membrane\s*$", re.M)


def defined(text, kind):
    """Names that `variable NAME ...` (kind variable) or `compute ID ...` defines in a deck."""
    return set(re.findall(rf"^\s*{kind}\s+(\S+)", text, re.M))


def test_there_are_decks():
    assert len(DECKS) >= 7, DECKS


@pytest.mark.parametrize("deck", DECKS, ids=lambda p: p.parent.name)
def test_every_deck_includes_it_once_and_redefines_nothing(deck):
    text = deck.read_text()
    assert len(INCLUDE_LINE.findall(text)) == 1, f"{deck.name}: include it once"
    inc = INCLUDE.read_text()
    clash = ((defined(text, "variable") & defined(inc, "variable"))
             | (defined(text, "compute") & defined(inc, "compute")))
    assert not clash, f"{deck.name} defines {sorted(clash)} of thermo.membrane by hand"


def test_its_header_lists_what_it_defines():
    inc = INCLUDE.read_text()
    listed = set(re.findall(r"^#\s+v_(\w+)\s", inc, re.M))
    assert listed == defined(inc, "variable"), (listed, defined(inc, "variable"))


@pytest.mark.parametrize("deck", DECKS, ids=lambda p: p.parent.name)
def test_atom_dumps_have_a_radius_column(deck):
    text = re.sub(r"&\s*\n\s*", " ", deck.read_text())
    dumps = re.findall(r"(?:^|\")\s*(dump\s+\S+\s+\S+\s+custom\s+\S+\s+\S+[^\"\n]*|"
                       r"write_dump\s+\S+\s+custom\s+\S+[^\"\n]*)", text, re.M)
    for line in dumps:
        words = line.split()
        assert "radius" in words, f"{deck.name}: atom dump without a radius column: {line!r}"


DECK = """\
units           lj
atom_style      bpm/sphere
boundary        s s s
region          box block -6 6 -6 6 -6 6
create_box      1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 24
membrane/sheet  1 1 shape square 6 spacing 1.0 diameter 1.0 mass 1.0 noise 0.05 seed 7 center 0 0 0
variable        membrane_dir string {potentials}
include         ${{membrane_dir}}/calibrated.membrane
include         ${{membrane_dir}}/thermo.membrane
fix             nve all nve/bpm/sphere
fix             box all membrane/box ${{membrane_Yw}} size 8.0 5.6 center 0 0 0
fix             damp all membrane/damping ${{membrane_gamma_t}} ${{membrane_gamma_r}}
compute         rot all erotate/sphere
variable        near atom (x>v_X/2-radius)+(x<-v_X/2+radius)+(y>v_X/2-radius)+(y<-v_X/2+radius)+(z>v_X/2-radius)+(z<-v_X/2+radius)
compute         nnear all reduce sum v_near
variable        Fwalls equal f_box[3]+f_box[4]+f_box[5]+f_box[6]+f_box[7]+f_box[8]
variable        natoms equal count(all)
thermo_style    custom step pe v_X v_phi v_natoms v_F v_Fwalls v_contacts c_nnear v_Em ke c_rot &
                v_Eb v_Es v_Eext v_Ed v_Wext v_balance v_balance_rel
thermo_modify   norm no format float %.17g
thermo          1000
run             20000
"""


def test_its_quantities_are_what_they_are_named(lmp, tmp_path):
    (tmp_path / "in.thermo").write_text(DECK.format(potentials=SOURCE / "potentials"))
    run_lmp([lmp, "-in", "in.thermo", "-log", "log.lammps", "-nocite"], tmp_path, timeout=300)
    import sys
    sys.path.insert(0, str(SOURCE / "tools"))
    from membrane.io.thermo import read_thermo
    t = read_thermo(str(tmp_path / "log.lammps"))[-1]
    X, n = t["v_X"], t["v_natoms"]
    assert X[-1] == pytest.approx(5.6, rel=1e-12)    # the end of the ramp
    np.testing.assert_allclose(t["v_phi"], n * math.pi / 6.0 / X ** 3, rtol=1e-12)
    np.testing.assert_allclose(t["v_F"], t["v_Fwalls"], rtol=1e-12)
    np.testing.assert_array_equal(t["v_contacts"], t["c_nnear"])
    np.testing.assert_allclose(t["v_Em"], t["KinEng"] + t["c_rot"], rtol=1e-12)
    touching = t["v_contacts"] > 0
    assert touching.sum() >= 3 and np.all(t["v_F"][touching] > 0), t["v_contacts"]
    # the balance at the end: every term there, the work done, the residual small
    last = {name: column[-1] for name, column in t.items()}
    assert last["v_Wext"] > 0 and last["v_Eext"] > 0 and last["v_Ed"] > 0, last
    parts = last["v_Eb"] + last["v_Es"] + last["v_Eext"] + last["v_Ed"] + last["v_Em"]
    assert last["v_balance"] == pytest.approx(last["v_Wext"] - parts, rel=1e-9, abs=1e-9)
    assert abs(last["v_balance"]) < 0.01 * last["v_Wext"], last
    # v_balance_rel: the residual over W_ext, W_ext floored at 1 (the rows before the walls
    # touch the sheet have W_ext = 0: there it is v_balance itself)
    np.testing.assert_allclose(t["v_balance_rel"],
                               t["v_balance"] / np.maximum(t["v_Wext"], 1.0), rtol=1e-12)
    assert (t["v_Wext"] == 0).any() and (t["v_Wext"] > 1).any()
