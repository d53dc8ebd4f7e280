# SPDX-License-Identifier: GPL-2.0-only
"""Whether the data decide a fit: bounds (membrane.stats.fits), local slopes
(membrane.stats.slopes), window profiles and joint regions (membrane.stats.identify), and how
fig. 4 (membrane.measures.stiffness) and the report carry them."""

import json
import pathlib

import numpy as np
import pytest

from membrane.measures import stiffness
from membrane.stats import fits, identify, slopes
from membrane.workflow import report
from synthetic import log_text, stiffness_log

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def _power(p=-1.85, xc=10.0, n=80, noise=0.0, seed=0):
    rng = np.random.default_rng(seed)
    d = np.logspace(-2, 0.3, n) * xc
    return xc + d, 2.0 * d ** p * np.exp(rng.normal(0, noise, n))


@pytest.mark.parametrize("p, noise", [(-1.85, 0.03), (-1.0, 0.01), (1.62, 0.03)])
def test_a_power_law_puts_x_c_at_no_bound(p, noise):
    x, y = _power(p, noise=noise)
    f = fits.fit_power_law(x, y, side="above")
    assert f.at_bound == {}
    assert f.ci["x_c"][1] < x.min()


def test_x_c_of_a_curve_steeper_than_any_power_law_is_at_the_data_edge():
    # ln y = 1/(x - 1): the local slope against ln(x - x_c) grows without bound toward the
    # edge, so the best x_c is the data's first point: the data do not decide it
    x = np.linspace(1.05, 3.0, 80)
    f = fits.fit_power_law(x, np.exp(1.0 / (x - 1.0)), side="above")
    assert list(f.at_bound) == ["x_c"]
    assert f.at_bound["x_c"].startswith("data edge x = 1.05")


def test_x_c_of_a_curve_with_no_finite_critical_point_is_at_the_search_limit():
    # y = exp(5 x): (x_c - x)^p approximates it ever better as x_c -> infinity
    x = np.linspace(0.0, 1.0, 60)
    f = fits.fit_power_law(x, np.exp(5.0 * x), side="below")
    assert f.at_bound["x_c"].startswith("search limit")


@pytest.mark.parametrize("m", [1, 3, 6])
def test_local_slope_of_a_power_law_is_its_exponent(m):
    u = np.sort(np.random.default_rng(1).uniform(-4, 1, 70))   # irregular grid
    s, se = slopes.local_slope(u, 0.3 - 1.85 * u, m)
    np.testing.assert_allclose(s, -1.85, atol=1e-10)
    inner = se[m:-m] if m > 1 else se[1:-1]   # two points at an end (m = 1): no error
    np.testing.assert_allclose(inner, 0.0, atol=1e-8)


def test_local_slope_keeps_the_input_order():
    u = np.array([0.0, 2.0, 1.0, 3.0, 4.0])
    s, _ = slopes.local_slope(u, u ** 2, 1)
    # central differences of u^2: 2u at the inner points (u = 1, 2, 3)
    assert s[2] == pytest.approx(2.0) and s[1] == pytest.approx(4.0)
    assert s[3] == pytest.approx(6.0)


@pytest.mark.parametrize("kink", [np.log(0.03), np.log(0.1)])
def test_band_exit_finds_where_a_steep_law_flattens(kink):
    # slope -4 above the kink, -0.3 below (a saturating force): the exit of the band
    # s <= -2 lies within one grid step of the kink
    u = np.linspace(-7, 0, 141)
    lny = np.where(u > kink, -4 * (u - kink), -0.3 * (u - kink))
    s, _ = slopes.local_slope(u, lny, 2)
    ex = slopes.band_exit(u, s, 0.5)
    assert abs(ex["u"] - kink) <= 2 * (u[1] - u[0])
    assert ex["s_min"] == pytest.approx(-4.0)


@pytest.mark.parametrize("frac", [0.25, 0.5, 0.75])
def test_band_exit_is_where_the_slope_has_lost_frac_of_its_steepness(frac):
    # s = -4 for u > 0 and -(4 + u) on -4 < u < 0 (0 below): the level frac * (-4) is
    # crossed at u = -4 (1 - frac)
    u = np.linspace(-6, 2, 401)
    s = np.where(u > 0, -4.0, np.where(u > -4, -(4.0 + u), 0.0))
    ex = slopes.band_exit(u, s, frac)
    assert ex["u"] == pytest.approx(-4 * (1 - frac), abs=1e-9)
    assert ex["level"] == pytest.approx(-4 * frac)


def test_band_exit_is_none_without_an_exit():
    u = np.linspace(-5, 0, 50)
    s, _ = slopes.local_slope(u, -2 * u, 2)
    assert slopes.band_exit(u, s) is None          # steep to the smallest u
    assert slopes.band_exit(u, np.abs(s)) is None  # no negative slope


def test_profile_of_a_power_law_determines_its_exponent():
    x, y = _power(-1.85, noise=0.01)
    prof = identify.window_profile(x, y, "above", x[[0, 10, 20]], x[[50, 65, 79]])
    v = identify.stability(prof)
    assert v["determined"] and v["value"] == pytest.approx(-1.85, abs=0.1)
    assert len(v["windows"]) == 9


def test_profile_of_two_regimes_does_not_determine_the_exponent():
    # the exponent changes from -0.5 (large x) to -3 (near x_c): each window fits another
    d = np.logspace(-2, 0.5, 120)
    y = np.where(d < 0.3, d ** -3.0, 0.3 ** -3.0 * (d / 0.3) ** -0.5)
    x = 10.0 + d
    prof = identify.window_profile(x, y, "above", [10.01, 10.05, 10.2], [10.5, 11.0, 13.0])
    v = identify.stability(prof)
    assert not v["determined"]
    assert v["range"][1] - v["range"][0] > 0.5


def test_joint_region_holds_the_truth_and_widens_with_delta_rms():
    x, y = _power(1.62, xc=0.6, noise=0.02, seed=3)
    grid = np.round(np.arange(1.0, 2.3, 0.02), 2)
    tight = identify.joint_region(x, y, "above", grid, delta_rms=0.002)
    loose = identify.joint_region(x, y, "above", grid, delta_rms=0.05)
    assert tight["exponent_range"][0] <= 1.62 <= tight["exponent_range"][1]
    assert np.ptp(loose["exponent_range"]) > np.ptp(tight["exponent_range"])


def _diverging_log(tmp_path):
    p = tmp_path / "log.W40.lammps"
    p.write_text(stiffness_log(W=40.0, Xc=20.0, seed=40))
    return p


def _rising_log(tmp_path):
    """ln F = 1/(X/X_0 - 1) with X_0 the side at phi = 0.8: near the fit window's edge
    (phi = 0.70) F rises faster than any power law of X - X_c."""
    phi = np.linspace(0.02, 0.78, 200)
    X = (0.76 / phi) ** (1 / 3) * 20.0
    F = 1e-4 * np.exp(1.0 / (X / ((0.76 / 0.8) ** (1 / 3) * 20.0) - 1.0)) * 1e7 * 40
    rows = np.column_stack([np.arange(200) * 1000, X, F, phi])
    p = tmp_path / "log.W40.lammps"
    p.write_text(log_text(["Step", "f_box[1]", "f_box[2]", "f_box[11]"], rows, atoms=1800))
    return p


def test_fig4_onset_from_the_local_slope_and_nothing_at_a_bound(tmp_path):
    out = tmp_path / "out"
    assert stiffness.main(["--log", str(_diverging_log(tmp_path)), "40", "--out",
                           str(out)]) == 0
    data = json.loads((out / "fig4.json").read_text())
    num = data["numbers"]
    assert num["W=40: X_c"]["at_bound"] is False
    assert num["W=40: φ at X_c (fit A)"]["at_bound"] is False
    on = num["W=40: saturation onset (X-X_c)/X_c"]
    # synthetic: slope -1.85 above eps = 0.03, -0.3 below
    assert on["ci"][0] <= on["value"] <= on["ci"][1]
    assert 0.02 < on["value"] < 0.045
    log = data["per_log"][0]
    assert log["onset"]["smoothing"].startswith("local linear least squares over 7")
    assert len(log["onset"]["curve"]["s"]) == len(log["onset"]["curve"]["eps"]) > 50
    assert {"edges", "windows", "verdict"} <= set(log["profile_A"])
    assert log["joint_granular"]["delta_rms"] == identify.DELTA_RMS


@pytest.mark.parametrize("W", [8, 12])
def test_the_headline_window_is_one_of_the_profile_windows(W):
    """A regime's headline fit lies in the range its window profile reports, because the
    profile's windows include the headline window (on the committed quick W = 8 log the
    granular window starts at the onset's phi, off the profile's grid of lower edges, and its
    exponent 1.70 lay outside the profile's 0.85-1.19 before)."""
    log = SOURCE / "examples" / "fig4" / "results" / f"log.W{W}.lammps"
    run = stiffness.load(str(log), float(W), 1e7, cols=("f_box[1]", "f_favg", "f_box[11]"))
    res = stiffness.analyse(run)
    checked = 0
    for key in ("membrane", "granular"):
        f, prof = res.get(f"{key}_free"), res.get(f"profile_{key}")
        if f is None or prof is None:
            continue
        win = res["windows"][key]
        assert [win[0], win[1]] in [[w["lo"], w["hi"]] for w in prof["windows"]]
        lo, hi = prof["verdict"]["range"]
        assert lo - 1e-12 <= f.exponent <= hi + 1e-12, (key, f.exponent, lo, hi)
        checked += 1
    assert checked >= 1


def test_fig4_flags_x_c_at_its_bound_and_the_report_says_not_determined(tmp_path):
    out = tmp_path / "examples" / "fig4" / "results"
    assert stiffness.main(["--log", str(_rising_log(tmp_path)), "40", "--out",
                           str(out)]) == 0
    num = json.loads((out / "fig4.json").read_text())["numbers"]
    for name in ("W=40: X_c", "W=40: φ at X_c (fit A)"):
        assert num[name]["at_bound"] is True
        assert "upper edge phi = 0.7" in num[name]["bound"]
    doc = tmp_path / "doc" / "REPRODUCTION.md"
    assert report.main(["--root", str(tmp_path / "examples"), "--output", str(doc)]) == 0
    row = next(line for line in doc.read_text().splitlines()
               if line.startswith("| W=40: φ at X_c (fit A) |"))
    assert "not determined (at bound: x_c at the smallest X" in row


@pytest.mark.parametrize("entry, text", [
    ({"value": 1.2, "ci": [1.1, 1.3], "determined": False, "range": [0.6, 1.6]},
     "not determined by the data (spans 0.6 … 1.6 over the fit windows); fit 1.2 [1.1, 1.3]"),
    ({"value": 1.2, "ci": None, "determined": True, "range": [1.15, 1.25],
      "windows": [[0.6, 0.76], [0.62, 0.8]]},
     "1.2 (stable to ±0.1 over 2 windows, lower edges 0.6–0.62, upper 0.76–0.8)"),
    ({"value": 0.7, "ci": None, "at_bound": True, "bound": "x_c at the edge"},
     "not determined (at bound: x_c at the edge); fit 0.7"),
    ({"value": 0.7, "ci": None, "at_bound": False}, "0.7"),
])
def test_report_cell_of_a_number_the_data_do_not_decide(entry, text):
    assert report._ours(entry) == text
