# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.stats.fits: power law with offset, sqrt law, its range, saturation."""

import json

import numpy as np
import pytest

from membrane.stats import fits


def _sample(p, xc, side, C=2.0, n=60, noise=0.03, seed=0):
    rng = np.random.default_rng(seed)
    d = np.logspace(-2, 0.3, n) * max(abs(xc), 1)
    x = xc + d if side == "above" else xc - d
    return x, C * d ** p * np.exp(rng.normal(0, noise, n))


@pytest.mark.parametrize(
    "p, xc, side",
    [(-1.85, 10.0, "above"), (-1.0, 0.5, "above"), (1.62, 0.67, "above"),
     (-1.85, 0.76, "below"), (-2.85, 3.0, "above")],
)
def test_power_law_recovered_within_ci(p, xc, side):
    x, y = _sample(p, xc, side)
    f = fits.fit_power_law(x, y, side=side)
    assert f.ci["exponent"][0] <= p <= f.ci["exponent"][1]
    assert f.ci["x_c"][0] <= xc <= f.ci["x_c"][1]
    assert f.ci["exponent"][1] - f.ci["exponent"][0] < 0.1  # informative, not huge
    assert json.loads(f.to_json())["side"] == side


def test_power_law_bootstrap_ci_covers_truth():
    x, y = _sample(-1.85, 10.0, "above", seed=5)
    f = fits.fit_power_law(x, y, bootstrap=60, seed=1)
    assert f.method.startswith("bootstrap")
    assert f.ci["exponent"][0] <= -1.85 <= f.ci["exponent"][1]


def test_power_law_wrong_model_is_outside_ci():
    x, y = _sample(-1.5, 10.0, "above")
    f = fits.fit_power_law(x, y)
    assert not f.ci["exponent"][0] <= -1.85 <= f.ci["exponent"][1]


def test_power_law_fixed_exponent_fits_x_c():
    x, y = _sample(-1.85, 0.76, "below", seed=2)
    f = fits.fit_power_law(x, y, side="below", exponent=-1.85)
    assert f.exponent == -1.85 and "exponent" in f.fixed
    assert f.ci["x_c"][0] <= 0.76 <= f.ci["x_c"][1]


def test_power_law_too_few_points():
    with pytest.raises(ValueError, match="at least"):
        fits.fit_power_law([1, 2, 3], [1, 2, 3])


@pytest.mark.parametrize("s", [0.05, 1.0, 30.0])
def test_sqrt_law_recovers_slope(s):
    rng = np.random.default_rng(1)
    x = np.linspace(0.1, 6, 40)
    y = s * np.sqrt(x) * (1 + rng.normal(0, 0.01, x.size))
    f = fits.fit_sqrt(x, y)
    assert f.ci[0] <= s <= f.ci[1]
    assert f.r2 > 0.99


def test_sqrt_r2_low_for_a_wrong_law():
    x = np.linspace(0.1, 6, 40)
    assert fits.fit_sqrt(x, 1 + 0.01 * np.cos(7 * x)).r2 < 0.5


@pytest.mark.parametrize("stop", [3.0, 6.0])
def test_sqrt_law_extent(stop):
    x = np.linspace(0.05, 10, 100)
    y = np.sqrt(np.minimum(x, stop))
    found, fit = fits.sqrt_law_extent(x, y, tol=0.05)
    assert stop <= found <= stop * 1.15  # tol 5% lets the fit run a little past
    assert abs(fit.slope - 1) < 0.02
    found, _ = fits.sqrt_law_extent(x, np.sqrt(x), tol=0.05)
    assert found == x[-1]  # the law never stops


def test_saturation_onset():
    eps = np.logspace(0.2, -3, 80)
    y = np.where(eps > 0.03, eps ** -1.85, 0.03 ** -1.85 * (eps / 0.03) ** -0.3)
    law = fits.PowerLawFit(0.0, 1.0, -1.85, "above", {}, 1, 0.0, "exact")
    onset = fits.saturation_onset(eps, y, law, tol=0.3, fit_min=0.05)
    assert 0.015 < onset < 0.045
    assert fits.saturation_onset(eps, eps ** -1.85, law, fit_min=0.05) is None
