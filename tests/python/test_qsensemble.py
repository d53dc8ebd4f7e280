# SPDX-License-Identifier: GPL-2.0-only
"""membrane.workflow.qsensemble: the dynamic F against the quasi-static F_qs over seeds, paired
by seed, from synthetic run folders whose ratios are known."""

import json
import math
import pathlib

import numpy as np
import pytest

from membrane.workflow import qsensemble
from synthetic import log_text

POTENTIALS = pathlib.Path(__file__).resolve().parents[2] / "potentials"
YS, W = 1.0e7, 24.0
DYN_COLUMNS = ["Step", "Time", "f_box[1]", "f_box[11]", "f_box[2]", "f_favg", "f_damp",
               "f_box[10]", "c_strain[4]", "v_Em", "v_balance"]
SEEDS = {"11": 0.8, "22": 1.0, "33": 1.25}       # seed -> the sheet's force scale c_s


def law(phi):
    """F/(Y_s W) of the synthetic sheet at rest, times c_s."""
    return 1e-5 * (np.asarray(phi) / 0.05) ** 3


def _cmd(folder, args, ended=True):
    cmd = f"/x/lmp -in /x/in.fig6 -var mode full {args} -log log.lammps"
    lines = [f"cmd: {cmd}", "start: 2026-01-01T00:00:00Z"]
    if ended:
        lines.append("end: 2026-01-01T00:10:00Z rc 0 wall_s 600")
    (folder / "cmd.txt").write_text("\n".join(lines) + "\n")


def qs_folder(root, seed, scale, long_beams=0.0):
    folder = root / f"qs-s{seed}"
    folder.mkdir()
    stages = np.geomspace(0.03, 0.8, 15)
    rows = "\n".join(f"{k + 1} {100 * k} 20 {p} {scale * law(p) * YS * W} 0 0 0 0 0 0 0 0 0 1 0"
                     for k, p in enumerate(stages))
    (folder / "qs.txt").write_text("# stage step X phi F Eb Es Eext Ed Wext Em fmax tmax "
                                   "relax_steps converged Erelax\n" + rows + "\n")
    steps = np.arange(5) * 100.0
    (folder / "log.lammps").write_text(log_text(["Step", "c_strain[4]"], np.column_stack(
        [steps, [0, 0, long_beams, 0, 0]])))
    _cmd(folder, f"-var W 24 -var protocol quasistatic -var seed {seed}")
    return folder


def dyn_folder(root, name, seed, factor, ended=True, long_beams=0.0):
    """A dynamic run of gamma_t 0.5 over 1.4e6 steps at dt 5e-5 (rate 5, T 70) whose f_favg is
    ``factor`` times its sheet's F_qs at every phi."""
    folder = root / name
    folder.mkdir()
    n = 8001
    steps = np.linspace(0, 1400000, n)
    phi = 0.02 + 0.78 * steps / steps[-1]
    F = factor * law(phi) * YS * W
    rows = np.column_stack([steps, steps * 5e-5, 30 - steps / steps[-1], phi, F, F,
                            0.3 * phi, phi, np.where(phi > 0.5, long_beams, 0.0), 0 * phi,
                            0 * phi])
    (folder / "log.lammps").write_text(log_text(DYN_COLUMNS, rows))
    _cmd(folder, f"-var W 24 -var membrane_potential calibrated-tethered -var nsteps 1400000 "
                 f"-var membrane_gamma_t 0.5 -var membrane_gamma_r 0.05 -var seed {seed}", ended)
    return folder


def test_paired_ratio_is_the_seeds_common_factor():
    """Per seed the dynamic F is 1.1 F_qs: R = 1.1 with a zero-width CI although the seeds'
    forces differ by 1.6x (a paired comparison); unequal per-seed ratios give their geometric
    mean and a CI that contains it."""
    qs = np.array([[c * 1.0, c * 2.0] for c in SEEDS.values()])
    r = qsensemble.paired_ratio(1.1 * qs, qs)
    np.testing.assert_allclose(r["R"], 1.1)
    np.testing.assert_allclose(r["ci_low"], 1.1)
    np.testing.assert_allclose(r["ci_high"], 1.1)
    assert r["n"] == [3, 3]
    f = np.array([[1.0], [1.2], [1.5]])
    r = qsensemble.paired_ratio(f * qs[:, :1], qs[:, :1])
    assert r["R"][0] == pytest.approx(math.exp(np.mean(np.log([1.0, 1.2, 1.5]))))
    assert r["ci_low"][0] < r["R"][0] < r["ci_high"][0]
    # a point without a value for a seed uses the others; none at all gives None
    dyn = np.array([[np.nan], [1.2], [1.2]]) * qs[:, :1]
    assert qsensemble.paired_ratio(dyn, qs[:, :1])["n"] == [2]
    assert qsensemble.paired_ratio(np.full((3, 1), np.nan), qs[:, :1])["R"] == [None]


@pytest.mark.parametrize("factor,within", [(1.15, True), (0.85, True), (1.3, False), (0.75, False)])
def test_main_judges_each_rate_over_the_window(tmp_path, factor, within):
    runs = tmp_path / "runs"
    runs.mkdir()
    for seed, c in SEEDS.items():
        qs_folder(runs, seed, c, long_beams=2.0 if seed == "33" else 0.0)
        dyn_folder(runs, f"r5-T70-s{seed}", seed, factor * c)
    dyn_folder(runs, "r50-T70-s11", "11", 5.0, ended=False)       # still running: left out
    out = tmp_path / "out"
    assert qsensemble.main(["--runs", str(runs), "--out", str(out),
                            "--potentials", str(POTENTIALS)]) == 0
    data = json.loads((out / "tethered24.json").read_text())
    assert list(data["rates"]) == ["rate 5, T 70"]
    r = data["rates"]["rate 5, T 70"]
    assert r["seeds"] == sorted(SEEDS)
    np.testing.assert_allclose(r["R"], factor, rtol=0.01)
    assert r["within_tolerance"] is within
    assert (len(r["phi_outside"]) == 0) is within
    assert len(r["phi"]) == qsensemble.SAMPLES and r["phi"][0] == pytest.approx(0.05)
    assert r["phi"][-1] == pytest.approx(0.6)
    for g in r["geomean_R"].values():
        assert g == pytest.approx(factor, rel=0.01)
    assert r["max_beams_longer_than_sqrt3"] == {s: 0.0 for s in SEEDS}
    assert data["quasistatic"]["33"]["max_beams_longer_than_sqrt3"] == 2.0
    assert data["quasistatic"]["11"]["max_beams_longer_than_sqrt3"] == 0.0
    assert data["quasistatic"]["11"]["errors"] == []
    assert r["dissipated_fraction_0.02_0.3"]["22"] == pytest.approx(0.3)
    table = (out / "table.md").read_text()
    assert ("| rate 5, T 70 | 3 |" in table) and (("| yes |" in table) is within)
    assert (out / "tethered24.png").is_file()


def test_a_run_that_stopped_counts_up_to_where_it_got(tmp_path):
    """A dynamic run that ended with exit code 1 at phi 0.7 (a tether at its length) still
    judges the window 0.05-0.6, and says where and why it stopped; one that stopped before
    the window's end leaves NaN at the points it did not reach and fails the criterion."""
    runs = tmp_path / "runs"
    runs.mkdir()
    for seed in ("11", "22"):
        qs_folder(runs, seed, 1.0)
    # the quasi-static run of seed 22 stopped in a later stage's move: its stages at rest count
    qs22 = runs / "qs-s22"
    (qs22 / "cmd.txt").write_text((qs22 / "cmd.txt").read_text().replace(" rc 0 ", " rc 1 "))
    (qs22 / "log.lammps").write_text((qs22 / "log.lammps").read_text() +
                                     "ERROR on proc 0: Pair membrane/contact: atoms 1 and 2 "
                                     "overlap\n")
    for seed, phi_end in (("11", 0.7), ("22", 0.4)):
        folder = dyn_folder(runs, f"r5-T70-s{seed}", seed, 1.05)
        text = (folder / "log.lammps").read_text().splitlines()
        keep = []
        for line in text:
            parts = line.split()
            if len(parts) == len(DYN_COLUMNS) and parts[0].isdigit() and float(parts[3]) > phi_end:
                break
            keep.append(line)
        keep.append("ERROR on proc 0: Bond style membrane/beam: the bond of atoms 1 and 2 "
                    "reached its tether length")
        (folder / "log.lammps").write_text("\n".join(keep) + "\n")
        (folder / "cmd.txt").write_text((folder / "cmd.txt").read_text().replace(" rc 0 ", " rc 1 "))
    got = qsensemble.read_runs(str(runs), str(POTENTIALS))
    assert len(got["qs"]["22"]["errors"]) == 1 and got["qs"]["11"]["errors"] == []
    data = qsensemble.compare(got, qsensemble.grid())
    r = data["rate 5, T 70"]
    assert r["seeds"] == ["11", "22"]
    assert set(r["errors"]) == {"11", "22"} and r["last_phi"]["11"] <= 0.7
    at = np.asarray(r["phi"])
    n = np.asarray(r["n"])
    assert (n[at < 0.38] == 2).all() and (n[at > 0.42] == 1).all()
    np.testing.assert_allclose(r["R"], 1.05, rtol=0.01)
    assert r["within_tolerance"]


def test_a_beam_past_sqrt3_in_a_dynamic_run_is_reported(tmp_path):
    runs = tmp_path / "runs"
    runs.mkdir()
    qs_folder(runs, "11", 1.0)
    dyn_folder(runs, "r5-T70-s11", "11", 1.0, long_beams=7.0)
    data = qsensemble.compare(qsensemble.read_runs(str(runs), str(POTENTIALS)), qsensemble.grid())
    assert data["rate 5, T 70"]["max_beams_longer_than_sqrt3"] == {"11": 7.0}
