# SPDX-License-Identifier: GPL-2.0-only
"""membrane.workflow.ratescan: the per-run numbers of the issue-28 rate scan from a synthetic run folder."""

import json
import pathlib

import numpy as np
import pytest

from membrane.io.params import set_number
from membrane.workflow import ratescan
from synthetic import log_text

POTENTIALS = pathlib.Path(__file__).resolve().parents[2] / "potentials"
COLUMNS = ["Step", "Time", "f_box[1]", "f_box[11]", "f_box[2]", "f_favg", "f_damp",
           "f_box[10]", "c_strain[4]", "v_Em", "v_balance"]


def run_folder(tmp_path, name="r", nsteps=1000, resume=False):
    """A run folder with known columns: phi = 0.01 + 0.7 s, F = 1e3 (1 + phi), f_favg = 2 F,
    W_ext = 100 phi, E_d = 60 phi^2 (so Delta E_d / Delta W_ext over 0.02-0.3 is 0.6 * 0.32)."""
    folder = tmp_path / name
    folder.mkdir()
    steps = np.linspace(0, nsteps, 41)
    phi = 0.01 + 0.7 * steps / nsteps
    F = 1e3 * (1 + phi)
    rows = np.column_stack([steps, steps * 1e-4, 30 - steps / nsteps, phi, F, 2 * F,
                            60 * phi**2, 100 * phi, (phi > 0.5).astype(float), 10 * phi,
                            -phi])
    args = (f"-var W 24 -var nsteps {nsteps} -var membrane_gamma_t 12.5 "
            "-var membrane_gamma_r 1.25")
    cmd = f"/x/lmp -in /x/in.fig6 -var mode full {args} -var checkpoint 100 -log log.lammps"
    (folder / "args.txt").write_text(args + "\n")
    lines = [f"cmd: {cmd}", "start: 2026-01-01T00:00:00Z"]
    if resume:
        (folder / "log.lammps").write_text(log_text(COLUMNS, rows[:30], truncate=True))
        (folder / "log.resume1.lammps").write_text(log_text(COLUMNS, rows[20:]))
        lines += ["end: 2026-01-01T00:01:00Z rc 143 wall_s 60",
                  f"cmd: {cmd.replace('log.lammps', 'log.resume1.lammps')} -var resume a",
                  "start: 2026-01-01T00:02:00Z", "end: 2026-01-01T00:03:00Z rc 0 wall_s 40"]
    else:
        (folder / "log.lammps").write_text(log_text(COLUMNS, rows))
        lines += ["end: 2026-01-01T00:01:40Z rc 0 wall_s 100"]
    (folder / "cmd.txt").write_text("\n".join(lines) + "\n")
    return folder


@pytest.mark.parametrize("resume", [False, True])
def test_analyse_reads_the_run(tmp_path, resume):
    run = ratescan.analyse(str(run_folder(tmp_path, resume=resume)), str(POTENTIALS))
    Ys = set_number(str(POTENTIALS), "paper", "membrane_Ys")
    assert run["Y_s"] == Ys
    assert (run["gamma_t"], run["gamma_r"], run["nsteps"], run["W"]) == (12.5, 1.25, 1000, 24)
    assert run["h"] == 0.5                                   # calibrated.membrane's, not paper's
    assert run["rate"] == pytest.approx(12.5 * 700 / (1000 * 1e-4))
    assert run["finished"] and run["last_step"] == 1000
    assert run["wall_s"] == 100                          # 60 + 40 when resumed
    assert len(run["phi"]) == 41                             # the resumed rows replace, not add
    assert run["F_over_YsW_at"]["0.3"] == pytest.approx(2e3 * 1.3 / (Ys * 24))
    assert run["F_inst_over_YsW"][0] == pytest.approx(1e3 * 1.01 / (Ys * 24))
    assert run["dissipated_fraction_0.02_0.3"] == pytest.approx(0.6 * 0.32, rel=1e-2)
    assert run["max_beams_longer_than_sqrt3"] == 1.0
    assert run["E_m_over_W_ext_at"]["0.1"] == pytest.approx(0.1)
    assert run["F_over_YsW_median_phi_pm10pct"]["0.6"] == pytest.approx(2e3 * 1.6 / (Ys * 24),
                                                                          rel=0.02)
    assert run["balance_over_W_ext_at"]["0.3"] == pytest.approx(-0.01)
    assert run["errors"] == []
    keep = (np.asarray(run["phi"]) >= 0.05) & (np.asarray(run["phi"]) <= 0.3)
    assert run["F_over_YsW_geomean_0.05_0.3"] == pytest.approx(
        np.exp(np.mean(np.log(np.asarray(run["F_over_YsW"])[keep]))))


def test_main_writes_json_and_plot(tmp_path):
    runs = tmp_path / "runs"
    runs.mkdir()
    run_folder(runs, "a")
    run_folder(runs, "b", nsteps=2000)
    going = run_folder(runs, "c")
    (going / "cmd.txt").write_text("cmd: /x/lmp -in /x/in.fig6 -var mode full\nstart: now\n")
    out = tmp_path / "out"
    assert ratescan.main(["--runs", str(runs), "--out", str(out),
                          "--potentials", str(POTENTIALS), "--logs"]) == 0
    data = json.loads((out / "ratescan.json").read_text())
    assert set(data) == {"a", "b"}
    assert data["b"]["rate"] == pytest.approx(data["a"]["rate"] / 2)
    assert data["a"]["cmd"].startswith("/x/lmp -in /x/in.fig6")
    assert (out / "ratescan.png").is_file()
    assert (out / "logs" / "a.log.lammps.gz").is_file() and (out / "logs" / "b.cmd.txt").is_file()
    assert not (out / "logs" / "c.log.lammps.gz").exists()


def test_saved_command_lines_are_relative_to_the_repository(tmp_path):
    """run.sh writes absolute paths into cmd.txt; the committed copy (save_log) has them
    relative to the repository (tests/static/check_results.py rejects a machine's path)."""
    root = pathlib.Path(ratescan.__file__).resolve().parents[3]
    folder = run_folder(tmp_path, "r")
    text = (folder / "cmd.txt").read_text().replace("/x/", f"{root}/")
    (folder / "cmd.txt").write_text(text)
    ratescan.save_log(str(folder), str(tmp_path / "out"), "r")
    saved = (tmp_path / "out" / "logs" / "r.cmd.txt").read_text()
    assert str(root) not in saved and "cmd: lmp -in in.fig6" in saved


def _qs_table(path, phi, F):
    rows = "\n".join(f"{k + 1} {100 * k} 20 {p} {f} 0 0 0 0 0 0 0 0 0 1 0"
                     for k, (p, f) in enumerate(zip(phi, F)))
    path.write_text("# stage step X phi F Eb Es Eext Ed Wext Em fmax tmax relax_steps converged "
                    "Erelax\n" + rows + "\n")


@pytest.mark.parametrize("factor,within", [(1.1, True), (0.85, True), (1.3, False), (0.7, False)])
def test_dynamic_force_against_the_quasistatic_curve(tmp_path, factor, within):
    """A run whose F is `factor` times a power law F_qs = 1e-5 (phi/0.05)^3 at rest: the ratio is
    `factor` at every point (F_qs interpolated in log-log between its stages), the verdict is
    within 20 % or not, and the largest rate within is that run's rate or None."""
    Ys, W = 1.0e7, 24.0
    stages = np.geomspace(0.03, 0.8, 12)
    _qs_table(tmp_path / "quasistatic-W24-h0.5.txt", stages, 1e-5 * (stages / 0.05) ** 3 * Ys * W)
    phi = np.linspace(0.02, 0.8, 8001)    # dense: the median over +-5 % is the centre value
    run = {"h": 0.5, "rate": 5.0, "Y_s": Ys, "W": W, "phi": phi,
           "F_over_YsW": factor * 1e-5 * (phi / 0.05) ** 3}
    summary = ratescan.quasistatic_summary({"r": run}, str(tmp_path))
    v = run["vs_quasistatic"]
    np.testing.assert_allclose(v["ratio"], factor, rtol=0.02)
    assert v["within_tolerance"] is within
    assert summary["quasistatic-W24-h0.5.txt"]["largest_rate_within"] == (5.0 if within else None)
    for g in v["geomean_ratio"].values():
        assert g == pytest.approx(factor, rel=0.02)
    # a run that stops before the window's end is not judged
    short = dict(run, phi=phi[phi < 0.5], F_over_YsW=run["F_over_YsW"][phi < 0.5])
    assert ratescan.against_quasistatic(short, ratescan.read_quasistatic(
        str(tmp_path / "quasistatic-W24-h0.5.txt"), Ys, W)) is None
