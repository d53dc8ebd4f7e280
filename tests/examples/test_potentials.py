# SPDX-License-Identifier: GPL-2.0-only
"""The parameter sets in potentials/ load and give the stiffnesses they state."""


import pytest

from conftest import SOURCE, run_lmp
from membrane.io.thermo import parse_thermo

POTENTIALS = SOURCE / "potentials"

# Two bonded spheres (bond stretched by s) and two unbonded touching spheres (overlap delta).
DECK = """
units lj
atom_style bpm/sphere
boundary f f f
region box block -5 5 -5 5 -5 5
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 2
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
create_atoms 1 single 0 3 0
create_atoms 1 single {touch} 3 0
set type 1 diameter 1.0
set type 1 mass 1.0
create_bonds single/bond 1 1 2
variable membrane_dir index {potentials}
include {potentials}/{name}
group end id 2
run 0
displace_atoms end move {s} 0 0
thermo_style custom step ebond evdwl dt
thermo_modify norm no format float %.15g
run 0
print "DAMPING ${{membrane_gamma_t}} ${{membrane_gamma_r}}"
"""


@pytest.mark.parametrize(
    "name, h, lmax, dt, gamma",
    [("paper.membrane", 1.0, None, 1e-4, (0.5, 0.05)),
     ("thin.membrane", 0.4, None, 1e-4, (0.5, 0.05)),
     ("paper-tethered.membrane", 1.0, 3.0 ** 0.5, 5e-5, (0.5, 0.05)),
     # doc/CALIBRATION.md; rotations relax as fast as translations: I/gamma_r = m/gamma_t
     # and beams half as thick (h = 0.5): interior folds (doc/CALIBRATION.md)
     ("calibrated.membrane", 0.5, None, 1e-4, (500.0, 50.0)),
     # the forces issue's candidate: calibrated's beams, paper-tethered's tether and time step,
     # two decades less damping (doc/calibration/tethered24)
     ("calibrated-tethered.membrane", 0.5, 3.0 ** 0.5, 5e-5, (5.0, 0.5))],
)
@pytest.mark.parametrize("s", [1e-3, 0.5])
def test_parameter_set(lmp, tmp_path, name, h, lmax, dt, gamma, s):
    delta = 2e-3
    deck = DECK.format(potentials=POTENTIALS, name=name, s=s, touch=1.0 - delta)
    out = run_lmp([lmp, "-log", "none"], tmp_path, stdin=deck).stdout
    table = parse_thermo(out)[-1]
    young, width, ys = 5.0e3, 1.0, 1.0e7
    # beam: U = 1/2 E A / L0 s^2 with A = w h (potentials: E = 5e3, w = 1), or with a tether
    # U = 1/2 E A / L0 s^2/(1 - s^2/R^2), R = Lmax - L0 (doc/bond_membrane_beam.rst)
    k = young * width * h
    if lmax is None:
        expected = 0.5 * k * s * s
    else:
        r = lmax - 1.0
        expected = 0.5 * k * s * s / (1.0 - s * s / (r * r))
    assert table["E_bond"][-1] == pytest.approx(expected, rel=1e-8)
    # contact: E = 1/2 Y_s delta^2 (Hooke, Y_s = 1e7)
    assert table["E_vdwl"][-1] == pytest.approx(0.5 * ys * delta * delta, rel=1e-8)
    assert table["Dt"][-1] == pytest.approx(dt)
    damping = [line.split()[1:] for line in out.splitlines() if line.startswith("DAMPING ")]
    assert [float(v) for v in damping[-1]] == pytest.approx(gamma)


@pytest.mark.parametrize("law", ["hooke", "hertz"])
def test_contact_law(lmp, tmp_path, law):
    """-var membrane_contact hertz switches paper.membrane's contacts to Hertz with
    E* = 10 Y_s: the tangent stiffness E* sqrt(delta) (R* = d/4) equals Y_s at delta = 0.01 d."""
    delta = 2e-3
    deck = DECK.format(potentials=POTENTIALS, name="paper.membrane", s=1e-3, touch=1.0 - delta)
    out = run_lmp([lmp, "-log", "none", "-var", "membrane_contact", law], tmp_path,
                  stdin=deck).stdout
    energy = parse_thermo(out)[-1]["E_vdwl"][-1]
    ys = 1.0e7
    if law == "hooke":
        assert energy == pytest.approx(0.5 * ys * delta**2, rel=1e-8)
    else:
        estar, rstar = 10.0 * ys, 0.25
        assert energy == pytest.approx(8.0 / 15.0 * estar * rstar**0.5 * delta**2.5, rel=1e-8)
        # the stiffness matches Hooke's at 1% overlap
        assert estar * rstar**0.5 * 2.0 * 0.01**0.5 == pytest.approx(ys)
