# SPDX-License-Identifier: GPL-2.0-only
"""potentials/integrator.membrane (issue 33, item 4: the decks on the fused integrator): the
time integration and the damping of every deck of examples/, one include after the deck's
fix box, with membrane_integrator stock (fix nve/bpm/sphere + fix membrane/damping) or fused
(fix membrane/nve with its damp keyword).

- every deck includes it once, after its fix box, and defines no integrator or damping fix by
  hand (a deck that did would be integrated twice in fused mode);
- the parameter record names the integrator;
- fused with rotate richardson is the stock run: the thermo of the quickstart's quick variant
  through its first contacts agrees in every printed digit (the fused fix adds the damping
  force in another order: round-off, which 162000 steps do not amplify to a printed digit);
- fused with its default cayley update closes the energy balance as the stock run does;
- an unknown value stops the deck with a message that names the choices.
"""

import re

import numpy as np
import pytest

from conftest import SOURCE, run_lmp

INCLUDE = SOURCE / "potentials" / "integrator.membrane"
DECKS = sorted((SOURCE / "examples").glob("*/in.*"))
INCLUDE_LINE = re.compile(r"^include\s+\$\{membrane_dir\}/integrator\.membrane\b", re.M)
QUICKSTART = SOURCE / "examples" / "quickstart" / "in.quickstart"
# the quick quickstart's walls first touch the sheet between steps 120000 and 123000 (dt 5e-5:
# W_ext is 0 on the thermo row of step 120000, > 0 on that of 123000, 4 seeds)
NRUN = 162000


@pytest.mark.parametrize("deck", DECKS, ids=lambda p: p.parent.name)
def test_every_deck_includes_it_once_after_its_box(deck):
    text = deck.read_text()
    found = list(INCLUDE_LINE.finditer(text))
    assert len(found) == 1, f"{deck.name}: include integrator.membrane once"
    by_hand = re.findall(r"^\s*fix\s+\S+\s+\S+\s+(nve/bpm/sphere|membrane/damping|membrane/nve)\b",
                         text, re.M)
    assert not by_hand, f"{deck.name} defines {by_hand} by hand"
    box = re.search(r"^fix\s+box\s+all\s+membrane/box\b", text, re.M)
    if box:   # the damping force is added after the walls' (the committed runs' order)
        assert box.start() < found[0].start(), f"{deck.name}: include it after fix box"


def test_the_record_names_the_integrator():
    record = (SOURCE / "potentials" / "params.record").read_text()
    assert "integrator=${membrane_integrator}" in record
    assert "rotate=${membrane_rotate}" in record


def thermo_of(lmp, cwd, *extra):
    from membrane.io.thermo import read_thermo
    cwd.mkdir()
    run_lmp([lmp, "-in", str(QUICKSTART), "-var", "quick", "1", "-var", "nrun", str(NRUN),
             "-var", "membrane_dir", str(SOURCE / "potentials"), "-log", "log.lammps",
             "-screen", "none", *extra], cwd=cwd)
    text = (cwd / "log.lammps").read_text()
    return text, read_thermo(str(cwd / "log.lammps"))[-1]


@pytest.fixture(scope="module")
def runs(lmp, tmp_path_factory):
    root = tmp_path_factory.mktemp("integrator")
    return {
        "stock": thermo_of(lmp, root / "stock"),
        "richardson": thermo_of(lmp, root / "richardson", "-var", "membrane_integrator", "fused",
                                "-var", "membrane_rotate", "richardson"),
        "cayley": thermo_of(lmp, root / "cayley", "-var", "membrane_integrator", "fused"),
    }


COLUMNS = ["f_box[2]", "v_Eb", "v_Es", "f_damp", "v_Em", "f_box[10]"]


def test_fused_richardson_is_the_stock_run(runs):
    log, stock = runs["stock"]
    assert re.search(r"^fix\s+nve all nve/bpm/sphere", log, re.M)
    log, fused = runs["richardson"]
    assert re.search(r"^fix\s+damp all membrane/nve damp 0\.5 0\.05 rotate richardson", log,
                     re.M), "the fused run is not integrated by fix membrane/nve"
    assert re.search(r"integrator=fused rotate=richardson", log)
    assert np.max(stock["f_box[2]"]) > 0, "the walls never touched: no contact was tested"
    for col in COLUMNS:
        np.testing.assert_allclose(fused[col], stock[col], rtol=1e-6, atol=1e-12, err_msg=col)


def test_fused_cayley_closes_the_balance(runs):
    for name in ("stock", "cayley"):
        t = runs[name][1]
        wext = t["f_box[10]"]
        late = wext > 0.05 * wext[-1]
        residual = np.abs(t["v_balance"][late]) / wext[late]
        assert residual.max() < 0.02, (name, residual.max())
    # a different orientation update: the same sheet, not the same digits
    assert not np.array_equal(runs["cayley"][1]["v_Eb"], runs["stock"][1]["v_Eb"])


def test_an_unknown_integrator_is_refused(lmp, tmp_path):
    import subprocess
    proc = subprocess.run([lmp, "-in", str(QUICKSTART), "-var", "quick", "1", "-var", "nrun", "10",
                           "-var", "membrane_dir", str(SOURCE / "potentials"),
                           "-var", "membrane_integrator", "verlet", "-log", "none"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=120)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out
    assert "membrane_integrator is verlet: use stock" in out and "fused" in out, out
