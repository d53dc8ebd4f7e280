# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.workflow.calibration: the stage row of a run of examples/fig1/in.fig1."""

import numpy as np
import pytest

from membrane.workflow.calibration import (first_wrinkle_stress, main, markdown, parse_params, row,
                                  sheet_scales)

HEADER = ("Step Time f_box[1] v_epsnow f_box[11] v_Fs c_bend[1] c_bend[2] c_bend[3] "
          "c_wrinkle[1] c_wrinkle[3] E_bond E_vdwl Bonds c_strain[1] c_strain[3] c_strain[4] "
          "CPULeft")
PARAMS = ("FIG1 PARAMS W 40 nsteps 7000 dt 0.1 gamma_t 50 gamma_r 5 Yb 5.0e3 w 1.0 h 1.0 "
          "theory euler potential paper noise 0.05 seed 7")


def make_log(minp, ratio, strain, stages=(), loops=((1.5, 2),)):
    """A log of 8 outputs at t = 0, 100, ..., 700 (T = 7000 * 0.1) with the given min p,
    A/lambda and max strain per output; X linear from 42 to 28."""
    t = np.arange(8) * 100.0
    X = 42.0 - 2.0 * t / 100.0
    lines = ["LAMMPS (4 Feb 2025)", PARAMS, HEADER]
    for k in range(8):
        frac = 0.01 * k if minp[k] < 0.6 else 0.0
        lines.append(f"{int(t[k] * 10)} {t[k]} {X[k]} 0 0.1 0 1 {minp[k]} {frac} 20 {ratio[k]} "
                     f"0 0 5349 {strain[k]} 0 0 0")
    lines.append(f"Loop time of {loops[0][0]} on {loops[0][1]} procs for 7000 steps "
                 "with 1840 atoms")
    lines.extend(stages)
    return "\n".join(lines) + "\n"


MINP = [0.99, 0.98, 0.95, 0.91, 0.7, 0.55, 0.4, 0.3]
RATIO = [0.0, 0.01, 0.06, 0.07, 0.08, 0.08, 0.08, 0.08]
STRAIN = [0.0, 0.01, 0.05, 0.1, 0.2, 0.3, 0.7, 0.5]


@pytest.fixture
def run(tmp_path):
    (tmp_path / "log.lammps").write_text(make_log(MINP, RATIO, STRAIN))
    return tmp_path


def test_params():
    p = parse_params(PARAMS)
    assert p["W"] == 40.0 and p["gamma_t"] == 50.0 and p["theory"] == "euler"
    with pytest.raises(ValueError, match="FIG1 PARAMS"):
        parse_params("no such line")


@pytest.mark.parametrize("key, expected", [
    ("T", 700.0),
    ("rate_damping", 50.0),                # gamma_t * 700 / T
    ("cost_core_s", 3.0),                  # 1.5 s on 2 ranks
    ("wrinkle_t", 200.0),                  # first A/lambda > 0.05
    ("wrinkle_X", 38.0),
    ("wrinkle_X_W", 0.95),
    ("wrinkle_lambda", 20.0),
    ("ridge_t", 500.0),                    # first min p < 0.6
    ("ridge_X_W", 32.0 / 40.0),
    ("lambda_t200", 20.0),
    ("ratio_t200", 0.06),
    ("frac_p06_t400", 0.0),
    ("frac_p06_t500", 0.05),
    ("minp_t400", 0.7),
    ("longest_beam", 1.7),
    ("last_X_W", 28.0 / 40.0),
])
def test_row(run, key, expected):
    assert row(str(run))[key] == pytest.approx(expected)


def test_halt_line_wins(tmp_path):
    """A stage the deck found with fix halt (finer than the thermo rows) is taken from its line."""
    stage = ("FIG1 STAGE ridge step 4321 X 33.3600 A/lambda 0.08 minp 0.5990 frac 0.0010 "
             "F/(YsW) 1e-6 eps 1.0 reached 1")
    (tmp_path / "log.lammps").write_text(make_log(MINP, RATIO, STRAIN, stages=[stage]))
    r = row(str(tmp_path))
    assert r["ridge_t"] == pytest.approx(432.1)
    assert r["ridge_X"] == pytest.approx(33.36)


def test_halt_line_out_of_order(tmp_path):
    """A halt line later than the thermo rows' crossing (the deck looked for the ridge only after
    its wrinkle stage) does not move the ridge."""
    stage = ("FIG1 STAGE ridge step 7000 X 28.0 A/lambda 0.08 minp 0.3 frac 0.01 "
             "F/(YsW) 1e-6 eps 1.0 reached 1")
    (tmp_path / "log.lammps").write_text(make_log(MINP, RATIO, STRAIN, stages=[stage]))
    assert row(str(tmp_path))["ridge_t"] == pytest.approx(500.0)


def test_wrinkles_whatever_p(tmp_path):
    """The wrinkle stage is A/lambda > 0.05 alone, even where the sheet is already sharply bent."""
    minp = [0.99, 0.8, 0.5, 0.4, 0.4, 0.4, 0.4, 0.4]
    (tmp_path / "log.lammps").write_text(make_log(minp, RATIO, STRAIN))
    r = row(str(tmp_path))
    assert r["wrinkle_t"] == pytest.approx(200.0) and r["ridge_t"] == pytest.approx(200.0)


def test_not_reached(tmp_path):
    (tmp_path / "log.lammps").write_text(make_log([0.99] * 8, [0.0] * 8, [0.0] * 8))
    r = row(str(tmp_path))
    assert r["ridge_t"] is None and r["wrinkle_X_W"] is None
    assert "—" in markdown([r])


def test_cli(run, tmp_path, capsys):
    assert main([str(run), "--out", str(tmp_path / "out")]) == 0
    assert "| 40 |" in capsys.readouterr().out
    assert (tmp_path / "out" / "calibration.json").is_file()
    assert (tmp_path / "out" / "calibration_variants.png").is_file()
    assert main([str(tmp_path / "missing")]) == 2


@pytest.mark.parametrize("changes, expected", [
    ({}, ""),
    ({"theory": "timoshenko"}, "theory timoshenko"),
    ({"h": 0.5, "noise": 0.2}, "h 0.5, noise 0.2"),
    ({"contact": "hertz"}, "contact hertz"),
    ({"potential": "paper-tethered"}, "tether"),
    ({"contact": None}, ""),              # an old log: the law not known, not a change
])
def test_variant_names_what_a_row_changes(changes, expected):
    from membrane.workflow.calibration import variant
    base = {"theory": "euler", "h": 1.0, "contact": "hooke", "noise": 0.05,
            "potential": "calibrated"}
    assert variant({**base, **changes}) == expected


@pytest.mark.parametrize("damping, closed_form", [
    # inertial limit: int s dsigma = sigma^2 / (4 sqrt(D rho)) = target
    (1e-9, lambda D, rho, g, tgt: np.sqrt(4.0 * np.sqrt(D * rho) * tgt)),
    # overdamped limit: int sigma^2 / (4 D g) dsigma = sigma^3 / (12 D g) = target
    (1e4, lambda D, rho, g, tgt: (12.0 * D * g * tgt) ** (1.0 / 3.0)),
])
def test_first_wrinkle_stress_limits(damping, closed_form):
    D, rho, target = 655.6, 2.0 / np.sqrt(3.0), 50.0
    assert first_wrinkle_stress(D, rho, damping, target) == pytest.approx(
        closed_form(D, rho, damping, target), rel=1e-4)


def test_sheet_scales_paper_section():
    """w = h = 1, Y_b = 5e3, nu = 1/3: EI = 5e3/12, GJ = G (1/3 - 0.21 (11/12)), G = 1875."""
    s = sheet_scales(40.0)
    EI, GJ = 5e3 / 12.0, 1875.0 * (1.0 / 3.0 - 0.21 * 11.0 / 12.0)
    assert s["D"] == pytest.approx(2.0 * np.sqrt(3.0) * (0.375 * EI + 0.125 * GJ))
    assert s["Y2D"] == pytest.approx(1e4 / np.sqrt(3.0))
    assert s["fvk"] == pytest.approx(s["Y2D"] * 1600.0 / s["D"])
    # the paper's schedule: X from 42 to 28 over 700 on W = 40
    assert s["strain_rate"] == pytest.approx((42.0 - 28.0) / 700.0 / 40.0)
    # the lowest mode (lambda = W) is underdamped at gamma_t = 0.5 and overdamped at 50
    assert s["underdamped_W"] and not sheet_scales(40.0, gamma_t=50.0)["underdamped_W"]


def test_shape(tmp_path):
    """dump.shape of a square 16 x 16 grid: flat, then h = 0.5 cos(2 pi x / 8) with one row
    pushed against the wall at +X/2 (X = 20 at t = 700 in make_log's schedule: 42 - 2 t/100)."""
    from synthetic import atom_dump_text
    from membrane.workflow.calibration import shape
    n = 16
    gx, gy = np.meshgrid(np.arange(n, dtype=float) - 7.5, np.arange(n, dtype=float) - 7.5)
    x, y = gx.ravel(), gy.ravel()
    ids = np.arange(1, n * n + 1)
    flat = np.column_stack([ids, x, y, 0 * x, np.ones_like(x)])
    z = 0.5 * np.cos(2 * np.pi * (x + 7.5) / 8.0)
    bent = np.column_stack([ids, np.where(x > 7, 13.8, x), y, z, np.ones_like(x)])
    (tmp_path / "dump.shape").write_text(atom_dump_text(
        [(0, flat), (7000, bent)], columns=("id", "x", "y", "z", "c_bend")))
    (tmp_path / "log.lammps").write_text(make_log(MINP, RATIO, STRAIN).replace(
        "PARAMS W 40", "PARAMS W 16"))
    sh = shape(str(tmp_path), grid=(16, 16))
    assert sh["t"] == pytest.approx([0.0, 700.0])
    assert sh["X"] == pytest.approx([42.0, 28.0])
    assert sh["wavelength"][1] == pytest.approx(8.0)
    assert sh["amplitude"][1] == pytest.approx(0.5, rel=1e-6)
    assert sh["touching"] == [0, n]    # the row at x = 13.8 > 28/2 - 0.5


def test_continuation_joined(tmp_path):
    """log.resume*.lammps (in.fig1 -var resume) continues log.lammps: its rows from the restart
    step on replace the first log's, its loop time adds to the cost."""
    first = make_log(MINP[:5] + [0.99] * 3, RATIO, STRAIN)
    (tmp_path / "log.lammps").write_text(first)
    lines = [PARAMS, HEADER]
    for k, (t, p) in enumerate(((400.0, 0.7), (500.0, 0.5), (600.0, 0.45))):
        # thermo's time restarts at 0 after read_restart: the row's time is step * dt
        lines.append(f"{int(t * 10)} {t - 400.0} {42 - 2 * t / 100} 0 0.1 0 1 {p} 0.02 20 0.08 "
                     "0 0 5349 0.3 0 0 0")
    lines.append("Loop time of 2.0 on 2 procs for 2000 steps with 1840 atoms")
    (tmp_path / "log.resume.lammps").write_text("\n".join(lines) + "\n")
    r = row(str(tmp_path))
    assert r["ridge_t"] == pytest.approx(500.0)
    assert r["frac_p06_t500"] == pytest.approx(0.02)
    assert r["cost_core_s"] == pytest.approx(3.0 + 4.0)
    assert r["last_t"] == pytest.approx(600.0)


@pytest.mark.parametrize("echo, expected", [
    ("", None),                                     # an old log: no pair_coeff echoed
    ("  pair_coeff   * * hooke 10000000", "hooke"),
    ("  pair_coeff   * * hertz 100000000", "hertz"),  # paper.membrane's if ... then echo
])
def test_contact_law_from_the_log(tmp_path, echo, expected):
    (tmp_path / "log.lammps").write_text(echo + "\n" + make_log(MINP, RATIO, STRAIN))
    assert row(str(tmp_path))["contact"] == expected
