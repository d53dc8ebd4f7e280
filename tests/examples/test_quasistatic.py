# SPDX-License-Identifier: GPL-2.0-only
"""The quasi-static crumple (potentials/quasistatic.protocol, `-var protocol quasistatic` of
examples/fig6/in.fig6): the quick sheet (W = 10) crumpled in stages of 10% of X to phi = 0.3,
relaxed to rest by fix membrane/fire after each. Every stage converges, the table qs.txt has a
row per stage ending at X1, and the force at rest does not depend on the criterion: tightened
tenfold (qs_ftol 1 -> 0.1 force units, far below the wall force) F at each stage moves by less
than 3% where F > 1e3 and 0.5% where F > 1e4 (measured: 2.4% at phi = 0.074, F = 1.9e3, then
0.01-0.2%; the stages start from slightly different states, the residual of the looser run)."""

import re

import numpy as np
import pytest
from conftest import SOURCE, run_lmp

DECK = SOURCE / "examples" / "fig6" / "in.fig6"
COLUMNS = ("stage step X phi F Eb Es Eext Ed Wext Em fmax tmax relax_steps converged "
           "Erelax").split()


def crumple(lmp, cwd, ftol, *extra):
    run_lmp([lmp, "-in", str(DECK), "-var", "membrane_dir", str(SOURCE / "potentials"),
             "-var", "protocol", "quasistatic", "-var", "phi_end", "0.3", "-var", "qs_step",
             "0.1", "-var", "qs_speed", "1.0", "-var", "qs_ftol", str(ftol), "-log",
             "log.lammps", *extra], cwd=cwd, timeout=600)
    lines = (cwd / "qs.txt").read_text().splitlines()
    assert lines[0].split()[1:] == COLUMNS
    table = np.loadtxt(lines[1:], ndmin=2)
    return {name: table[:, k] for k, name in enumerate(COLUMNS)}


@pytest.fixture(scope="module")
def runs(lmp, tmp_path_factory):
    return {ftol: crumple(lmp, tmp_path_factory.mktemp(f"qs{ftol}"), ftol) for ftol in (1.0, 0.1)}


def test_every_stage_converges_and_the_last_ends_at_X1(runs):
    for ftol, qs in runs.items():
        assert np.all(qs["converged"] == 1), ftol
        assert np.all(qs["fmax"] <= ftol), ftol
        assert qs["phi"][-1] == pytest.approx(0.3, rel=1e-6)
        assert np.all(np.diff(qs["X"]) < 0)
        # stages of 10% of X: X_k = X_{k-1} * 0.9 but the last
        assert np.allclose(qs["X"][1:-1] / qs["X"][:-2], 0.9)
        assert qs["F"][-1] > 0.0


def test_force_at_rest_does_not_depend_on_the_criterion(runs):
    loose, tight = runs[1.0], runs[0.1]
    assert len(loose["F"]) == len(tight["F"])
    for F1, F2, phi in zip(loose["F"], tight["F"], loose["phi"]):
        if F2 > 1e4:
            assert abs(F1 - F2) <= 5e-3 * F2, (phi, F1, F2)
        elif F2 > 1e3:
            assert abs(F1 - F2) <= 3e-2 * F2, (phi, F1, F2)


def test_relaxation_energy_closes_the_balance(runs):
    # at rest E_m is the kinetic energy left, below the criterion's scale; what FIRE took out
    # (E_relax) is what the balance misses, and it is positive
    qs = runs[0.1]
    moving = qs["Wext"] > 0
    assert np.all(qs["Erelax"][moving] > 0)
    assert np.all(qs["Em"] < 1e-3 * qs["Wext"][-1])


def test_the_fused_integrator_runs_the_same_protocol(lmp, runs, tmp_path):
    """-var membrane_integrator fused (potentials/integrator.membrane): the protocol swaps fix
    membrane/nve's damping off for the relaxation and back, and every stage converges at the
    same sides X as the stock run's."""
    qs = crumple(lmp, tmp_path, 1.0, "-var", "membrane_integrator", "fused")
    log = (tmp_path / "log.lammps").read_text()
    assert "fix          damp all membrane/nve damp 0.0 0.0 rotate cayley" in log
    assert not re.search(r"^fix\s+\S+\s+\S+\s+membrane/damping", log, re.M)
    assert np.all(qs["converged"] == 1) and np.all(qs["fmax"] <= 1.0)
    np.testing.assert_allclose(qs["X"], runs[1.0]["X"], rtol=1e-12)
