# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.measures.wrinkles: sinusoid spectrum, the sqrt law A/lambda = (1/pi) sqrt(Delta/W)."""

import json

import numpy as np
import pytest

from membrane.measures import wrinkles

from membrane.stats import fits
from synthetic import W_PAPER, wrinkle_log


@pytest.mark.parametrize("A, lam, L, n", [(0.5, 4.0, 40.0, 256), (2.0, 10.0, 40.0, 128),
                                          (0.01, 1.25, 20.0, 512)])
def test_sinusoid_gives_its_amplitude_and_wavelength(A, lam, L, n):
    x = np.arange(n) * L / n
    got_lam, got_A = wrinkles.spectrum(A * np.sin(2 * np.pi * x / lam + 0.3) + 1.7, L)
    assert got_lam == pytest.approx(lam)
    assert got_A == pytest.approx(A, rel=1e-9)


def test_height_profile_bins_atoms():
    x = np.repeat(np.arange(8.0), 3) + 0.5
    z = np.sin(x)
    prof = wrinkles.height_profile(x, z, 8, 0, 8)
    np.testing.assert_allclose(prof, np.sin(np.arange(8.0) + 0.5))


@pytest.mark.parametrize("W, stop", [(W_PAPER, 6.0), (40.0, 3.0)])
def test_sqrt_law_slope_and_end(tmp_path, W, stop):
    path = tmp_path / "log.lammps"
    path.write_text(wrinkle_log(W=W, stop=stop))
    d, r, width = wrinkles.load(str(path))
    assert width == pytest.approx(W)
    inside = fits.fit_sqrt(d[(d > 0) & (d <= stop)], r[(d > 0) & (d <= stop)])
    assert inside.ci[0] <= 1 / (np.pi * np.sqrt(W)) <= inside.ci[1]
    res = wrinkles.analyse(d, r, width, tol=0.05)
    assert res["slope_over_prediction"] == pytest.approx(1.0, abs=0.015)
    assert res["fit"].r2 > 0.98
    assert stop <= res["delta_stop"] <= stop * 1.15
    everything = fits.fit_sqrt(d, r)  # past the end of the law the slope is off
    assert not everything.ci[0] <= 1 / (np.pi * np.sqrt(W)) <= everything.ci[1]


def test_command_writes_outputs(tmp_path):
    path = tmp_path / "log.lammps"
    path.write_text(wrinkle_log())
    assert wrinkles.main([str(path), "--out", str(tmp_path / "o")]) == 0
    data = json.loads((tmp_path / "o" / "fig2.json").read_text())
    assert data["numbers"]["Δ where the √ law stops"]["paper"] == 6.0
    assert (tmp_path / "o" / "fig2.svg").stat().st_size > 0
    assert (tmp_path / "o" / "fig2.png").stat().st_size > 0


def test_command_with_missing_column(tmp_path, capsys):
    path = tmp_path / "log.lammps"
    path.write_text(wrinkle_log())
    assert wrinkles.main([str(path), "--ratio", "c_w[3]", "--out", str(tmp_path)]) == 2
    assert "no thermo column 'c_w[3]'" in capsys.readouterr().err
