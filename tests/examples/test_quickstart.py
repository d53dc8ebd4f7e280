# SPDX-License-Identifier: GPL-2.0-only
"""The quick quickstart crumple shows the paper's sequence and closes its energy balance.

Runs examples/quickstart/in.quickstart with -var quick 1 (a W = 10 sheet, 6e5 steps of the
deck's 5e-5, the beams every 2 steps) and checks, from its thermo table: wrinkles before
ridges, ridges later, the force on the box rising by more than 100x, phi from the fix equal to
sum (pi/6) d^3 / X^3, the balance W_ext = E_b + E_s + E_ext + E_d + E_m + E_p within 1 % of
W_ext at every row on two seeds (the criterion of issue 31, item 11), no atom or bond lost;
then that the plot script writes its figures and says the residual.
"""

import json
import math
import os
import subprocess

import numpy as np
import pytest

from conftest import (SOURCE, assert_balance_at_every_row, assert_energy_balance,
                      assert_force_rises, assert_frames_the_sheet, run_lmp)
from membrane.io.params import sheet_grid
from membrane.io.thermo import read_thermo

QUICKSTART = SOURCE / "examples" / "quickstart"
W, SPACING = 10, 1.0
NX, NY = sheet_grid(W, SPACING)    # membrane/sheet: sites per row, rows
NATOMS = NX * NY
NBONDS = 3 * NX * NY - 2 * NX - 2 * NY + 1


SKIN = 0.3    # neighbor 0.3 bin in potentials/paper.membrane


def comm_cutoff(log):
    """The ghost cutoff of the last comm_modify line of a LAMMPS log (variables substituted,
    as LAMMPS echoes them: the parameter file sets it through membrane_comm_cutoff)."""
    cutoff = None
    for line in log.read_text().splitlines():
        tok = line.split("#")[0].split()
        if tok[:1] == ["comm_modify"] and "cutoff" in tok and "$" not in line:
            cutoff = float(tok[tok.index("cutoff") + 1])
    assert cutoff is not None, f"no comm_modify cutoff in {log}"
    return cutoff


def quick_run(lmp, out, *extra):
    run_lmp([lmp, "-in", str(QUICKSTART / "in.quickstart"), "-var", "quick", "1",
             "-var", "membrane_dir", str(SOURCE / "potentials"), "-log", "log.lammps", *extra],
            cwd=out, timeout=900)
    return out, read_thermo(str(out / "log.lammps"))[-1]


# The deck runs at half the paper set's time step (5e-5, with twice the steps: the same
# compression rate), the beams every 2 steps (at 1e-4, as before): its fast squeeze has violent
# events (kinetic energy up to 6e4 near phi = 0.6) whose integration error at dt = 1e-4 decided
# the energy balance, by seed: at 1e-4 this seed's |W_ext - sum E|/W_ext reached 1.08 % (step
# 237000 of 3e5, phi 0.53; 1.37 % with the fused integrator), with the deck's steps 0.18 %
# (examples/quickstart/results/balance.md).
SEEDS = [4928459, 1111]    # the deck's and one more


@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    return quick_run(lmp, tmp_path_factory.mktemp("quickstart"))


@pytest.fixture(scope="module")
def other_seed(lmp, tmp_path_factory):
    """The quick variant on the second seed, through examples/quickstart/balance.sh (1 rank):
    the run folder, its thermo table and the script's table."""
    out = tmp_path_factory.mktemp("quickstart_seed")
    env = {**os.environ, "SEEDS": str(SEEDS[1]), "MEMBRANE_NP": "1", "MEMBRANE_LMP": lmp}
    proc = subprocess.run([str(QUICKSTART / "balance.sh"), str(out), "-var", "quick", "1"],
                          env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-3000:]
    run_dir = out / f"s{SEEDS[1]}"
    return run_dir, read_thermo(str(run_dir / "log.lammps"))[-1], (out / "balance.txt")


# An elasto-plastic sheet: the paper's beams with sigma_y = 50 = 0.01 E (the yield stress over
# Young's modulus of the same group's plastic sheets, 10 MPa/1 GPa), perfectly plastic.
PLASTIC = ["-var", "membrane_beam_extra", "plastic 50"]


@pytest.fixture(scope="module")
def plastic(lmp, tmp_path_factory):
    # with the beams every step, as the test was made (dt 5e-5): E_p 5.5 % of W_ext at the end;
    # with the deck's every 2 this seed's E_p ended at 3.5 % (one run each, the crumple being
    # chaotic; whether the impulses change how much the beams yield is not measured)
    return quick_run(lmp, tmp_path_factory.mktemp("quickstart_plastic"), *PLASTIC,
                     "-var", "membrane_beam_every", "1")


@pytest.fixture(scope="module")
def tethered(lmp, tmp_path_factory):
    # potentials/paper-tethered.membrane needs dt = 5e-5 (the deck's): measured over 6 seeds at
    # dt = 1e-4: 4 stopped with a bond at its tether length at phi = 0.60-0.67, 1 with a
    # contact overlap beyond a radius; at 5e-5 all 6 reached phi = 0.70
    return quick_run(lmp, tmp_path_factory.mktemp("quickstart_tethered"),
                     "-var", "membrane_potential", "paper-tethered")


def test_no_atom_or_bond_lost(run):
    _, t = run
    np.testing.assert_array_equal(t["Bonds"], NBONDS)


def test_wrinkles_before_ridges(run):
    _, t = run
    pmin, a_over_lambda, step = t["c_bend[2]"], t["c_wrinkle[3]"], t["Step"]
    wrinkled = (a_over_lambda > 0.05) & (pmin > 0.9)
    assert wrinkled.any(), "no wrinkle (A/lambda > 0.05) while the sheet is still smooth"
    ridged = pmin < 0.6
    assert ridged.any(), "no ridge (min p < 0.6)"
    assert step[wrinkled][0] < step[ridged][0]


def test_ridges_on_a_small_fraction(run):
    _, t = run
    first_ridge = np.nonzero(t["c_bend[2]"] < 0.6)[0][0]
    # when the first ridges appear they hold a small fraction of the sheet
    assert 0.0 < t["c_bend[3]"][first_ridge] < 0.2
    assert t["c_bend[2]"][-1] < 0.6


def test_force_diverges(run):
    _, t = run
    assert_force_rises(t["f_favg"], 20, what="quickstart")


def test_packing_fraction_from_the_fix(run):
    _, t = run
    x_end, phi_end = t["f_box[1]"][-1], t["f_box[11]"][-1]
    assert phi_end == pytest.approx(NATOMS * math.pi / 6 / x_end**3, rel=1e-6)
    assert phi_end == pytest.approx(0.70, rel=1e-3)    # the deck's phi_end


def test_longest_beam_within_the_ghost_cutoff(run):
    """c_maxstretch (max L - L0 of compute bond/local b1) starts at 0 on the unstressed sheet,
    and every beam stays shorter than the ghost cutoff of potentials/paper.membrane minus the
    neighbor skin, which the 2-rank runs need (measured: the quick run reaches 1.14, the full
    quickstart 1.6-2.0; the full run stopped with the former cutoff 2.0)."""
    out, t = run
    cutoff = comm_cutoff(out / "log.lammps")
    assert cutoff == 3.5    # potentials/paper.membrane
    stretch = t["c_maxstretch"]
    assert stretch[0] == 0.0
    assert stretch.max() > 0.0
    assert SPACING + stretch.max() + SKIN < cutoff


def test_the_deck_runs_at_half_the_parameter_sets_step(run):
    """dt 5e-5 for the contacts, the beams every 2 steps (so at 1e-4), 6e5 steps: the quick
    schedule's t = 30; the record says so (potentials/params.record)."""
    out, t = run
    text = (out / "log.lammps").read_text()
    assert "timestep        5.0e-5" in text
    assert "bond_style      membrane/beam theory euler every 2" in text
    assert t["Step"][-1] == 600000
    assert " dt=5.0e-5 " in text and " beam_every=2 " in text


@pytest.mark.parametrize("which", ["run", "other_seed"])
def test_energy_balance_closes_to_one_percent_at_every_row(which, request):
    """|W_ext - sum E| <= 1 % of W_ext at every thermo row (W_ext floored at 1: the rows before
    the first contact have W_ext = 0 and a round-off residual), on the deck's seed and one more;
    the progress line's v_balance_rel is that ratio (measured: 0.18 % for the deck's seed, 0.10 %
    for seed 1111; at the former dt = 1e-4 the deck's seed reached 1.08 %, which fails it)."""
    t = request.getfixturevalue(which)[1]
    before = t["f_box[10]"] == 0.0
    assert before.any()    # the run starts with the walls off the sheet
    assert np.abs(t["v_balance"][before]).max() < 1e-15
    assert_balance_at_every_row(t, tol=0.01)


def test_strain_report_agrees_with_the_longest_beam(run):
    """compute membrane/strain's max strain is the longest stretch over a rest length: the
    rest lengths are 1 to 1.005 (noise 0.05 in z: L0 <= sqrt(1 + 0.1^2)), so max strain lies
    between max stretch / 1.005 and max stretch; the untethered paper set stretches beams
    past sqrt(3) - 1 (measured: 1.38 in this run), and the beam says so once."""
    out, t = run
    strain, stretch = t["c_strain[1]"], t["c_maxstretch"] / SPACING
    assert np.all(strain <= stretch + 1e-12)
    assert np.all(strain >= stretch / np.sqrt(1.0 + 0.1**2) - 1e-12)
    assert t["c_strain[1]"].max() > math.sqrt(3) - 1
    assert t["c_strain[4]"].max() >= 1
    text = (out / "log.lammps").read_text()
    assert text.count("stretched by more than sqrt(3) - 1") == 1


def test_tethers_keep_the_sheet_self_avoiding(tethered):
    """potentials/paper-tethered.membrane: no beam ever gets longer than sqrt(3) d, no warning,
    the ghost cutoff shrinks to 2.5 and still holds every beam, and the run still crumples
    (force rises) with its energy balance closed."""
    out, t = tethered
    assert t["c_strain[1]"].max() < math.sqrt(3) - 1
    assert t["c_strain[1]"].max() > 0.2    # the tethers did work
    np.testing.assert_array_equal(t["c_strain[4]"], 0)
    assert "stretched by more than" not in (out / "log.lammps").read_text()
    cutoff = comm_cutoff(out / "log.lammps")
    assert cutoff == 2.5
    assert SPACING + t["c_maxstretch"].max() + SKIN < cutoff
    np.testing.assert_array_equal(t["Bonds"], NBONDS)
    assert_force_rises(t["f_favg"], 20, what="tethered quickstart")
    assert_energy_balance(t)


def test_plastic_sheet_closes_its_balance_with_the_work_of_yielding(plastic, run):
    """The quick crumple of an elasto-plastic sheet: beams yield (c_plastic[2]), E_p is a
    sizeable part of W_ext, and W_ext = E_b + E_s + E_ext + E_d + E_m + E_p closes to 1 % at
    every row; without E_p it would not. The elastic run prints E_p = 0."""
    _, t = plastic
    np.testing.assert_array_equal(run[1]["v_Ep"], 0.0)
    wext = t["f_box[10]"]
    assert t["v_Ep"][-1] > 0.05 * wext[-1]
    assert np.all(np.diff(t["v_Ep"]) >= 0)    # dissipation only grows
    assert_energy_balance(t, tol=0.01)
    assert np.abs(t["v_balance"] + t["v_Ep"]).max() > 0.01 * wext[-1]


def test_the_balance_script_tabulates_the_seeds(other_seed):
    """examples/quickstart/balance.sh's row for its seed: the largest |W_ext - sum E|/W_ext is
    the progress line's largest |v_balance_rel|, at its step, and the run's Loop time."""
    run_dir, t, table = other_seed
    rows = [line for line in table.read_text().splitlines() if line.startswith(f"| {SEEDS[1]} |")]
    assert len(rows) == 1, table.read_text()
    cells = [c.strip() for c in rows[0].strip("|").split("|")]
    worst = np.abs(t["v_balance_rel"])
    summary = json.loads((run_dir / "energy.json").read_text())["summary"]
    assert summary["max_abs_relative_residual"] == pytest.approx(worst.max(), abs=1e-6)
    assert cells[1] == f"{100 * summary['max_abs_relative_residual']:.3g} %"
    assert float(cells[2]) == t["Step"][np.argmax(worst)]
    assert cells[4] == ("yes" if worst.max() <= 0.01 else "no")
    assert "(1 ranks, 600000 steps)" in cells[5]


def test_outputs_and_plots(run):
    out, t = run
    for name in ["top.png", "side.png"]:
        assert (out / name).stat().st_size > 1000, name
        assert_frames_the_sheet(out / name)    # the whole crumpled sheet, large (issue 17)
    assert list(out.glob("dump.quickstart.*")), "no dump written"
    env = dict(os.environ)
    proc = subprocess.run([str(QUICKSTART / "plot.sh"), str(out)], check=True, env=env,
                          capture_output=True, text=True, timeout=300)
    for name in ["stiffness.png", "stiffness.svg", "stiffness.json", "energy.png", "energy.json"]:
        assert (out / name).exists(), name
    # the plot says the residual: the same ratio as the progress line's v_balance_rel
    # (energy.py sums the printed energies, 8 digits each: 2e-8 off in the ratio, measured)
    data = json.loads((out / "energy.json").read_text())
    worst = data["summary"]["max_abs_relative_residual"]
    assert worst == pytest.approx(np.abs(t["v_balance_rel"]).max(), abs=1e-6)
    assert data["summary"]["step_of_max"] == t["Step"][np.argmax(np.abs(t["v_balance_rel"]))]
    assert data["summary"]["rows_below_floor"] == np.count_nonzero(t["f_box[10]"] <= 1.0)
    assert f"max |W_ext - sum E|/W_ext = {100 * worst:.3g} %" in proc.stdout


def test_mdanalysis_script_from_a_copy(run, tmp_path):
    """examples/quickstart/analysis.py, copied out of the repository (tools/ through
    MEMBRANE_TOOLS), reads the dumps: its last p and E_s are the thermo's c_bend[1..2] and
    v_Es of that step, to the 6 digits of the deck's dump (%g)."""
    import re
    import shutil
    out, t = run
    script = tmp_path / "analysis.py"
    shutil.copy(QUICKSTART / "analysis.py", script)
    env = {**os.environ, "MEMBRANE_TOOLS": str(SOURCE / "tools")}
    proc = subprocess.run(["/usr/bin/python3", str(script), str(out)], env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert (out / "analysis.png").stat().st_size > 1000
    m = re.search(r"^step (\d+): mean p (\S+), min p (\S+), (\d+) contacts, E_s (\S+)$",
                  proc.stdout, re.M)
    assert m and int(m.group(1)) == t["Step"][-1], proc.stdout
    assert float(m.group(2)) == pytest.approx(t["c_bend[1]"][-1], abs=1e-4)
    assert float(m.group(3)) == pytest.approx(t["c_bend[2]"][-1], abs=1e-4)
    assert int(m.group(4)) > 100
    assert float(m.group(5)) == pytest.approx(t["v_Es"][-1], rel=1e-4)
