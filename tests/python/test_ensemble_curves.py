# SPDX-License-Identifier: GPL-2.0-only
"""The curves of an ensemble (membrane.stats.curves) and their picture (issue 29): every seed's
F/(Y_s W) against φ as a thin line and the band of the seeds (median, 16–84 %) per W in the
first row of the ensemble's figure; the committed quick fig4 ensemble has them (its curves.json,
the PNG's curve row) and regenerates its numbers unchanged from the committed members."""

import json
import pathlib

import numpy as np
import pytest

from membrane.stats import curves, ensemble
from synthetic import capture_figures

SOURCE = pathlib.Path(__file__).resolve().parents[2]
ENSEMBLE = SOURCE / "examples" / "fig4" / "results" / "ensemble"


def test_collect_puts_every_member_on_the_common_grid():
    x1 = np.linspace(0.013, 0.80, 50)
    x2 = np.linspace(0.021, 0.79, 70)
    members = {"a": {"W=8": (x1, 2.0 * x1), "W=12": (x1, x1 ** 2)},
               "b": {"W=8": (x2[::-1], 3.0 * x2[::-1])}}      # order of rows does not matter
    got = curves.collect(members, step=0.01, digits=4)
    assert list(got) == ["W=8"]                                 # W=12: b has none
    grid = np.asarray(got["W=8"]["x"])
    # from the larger first x (0.021 -> 0.03) to the smaller last (0.79), steps of 0.01
    assert grid[0] == pytest.approx(0.03) and grid[-1] == pytest.approx(0.79)
    assert np.allclose(np.diff(grid), 0.01)
    assert np.allclose(got["W=8"]["y"]["a"], 2.0 * grid, rtol=1e-3)
    assert np.allclose(got["W=8"]["y"]["b"], 3.0 * grid, rtol=1e-3)


def test_band_is_the_median_and_the_16_84_percentiles():
    ys = {f"s{k}": [float(k), 10.0 * k] for k in range(1, 9)}      # 1..8 at both points
    b = curves.band({"x": [0.5, 0.6], "y": ys})
    # numpy's linear percentile of 1..8: position 0.16 * 7 = 1.12 -> 2.12; 0.84 * 7 = 5.88 -> 6.88
    assert b["median"] == pytest.approx([4.5, 45.0])
    assert b["lo"] == pytest.approx([2.12, 21.2])
    assert b["hi"] == pytest.approx([6.88, 68.8])


def _member(values):
    return {"figure": "fig4",
            "numbers": {k: {"value": v, "ci": None, "paper": None, "unit": "", "note": ""}
                        for k, v in values.items()}}


def _synthetic(tmp_path, n=5):
    paths, runs = [], {}
    phi = np.linspace(0.02, 0.8, 300)
    rng = np.random.default_rng(3)
    for k in range(n):
        d = tmp_path / "seeds" / f"seed-{k}" / "fig4"
        d.mkdir(parents=True)
        (d / "fig4.json").write_text(json.dumps(_member({"a": float(k)})))
        paths.append(str(d / "fig4.json"))
        runs[f"seed-{k}"] = {"W=8": (phi, 1e-4 * np.exp(10 * phi) * (1 + 0.2 * rng.random())),
                             "W=12": (phi, 2e-4 * np.exp(9 * phi) * (1 + 0.2 * rng.random()))}
    data = {"figure": "fig4", "x": "φ", "y": "F/(Y_s W)", "step": 0.01, "digits": 4,
            "band": curves.BAND_TEXT, "members": list(runs),
            "curves": curves.collect(runs, 0.01, 4)}
    path = tmp_path / "curves.json"
    path.write_text(curves.dumps(data))
    return paths, path, data


def test_dumps_reads_back(tmp_path):
    _, path, data = _synthetic(tmp_path)
    assert json.loads(path.read_text()) == json.loads(json.dumps(data))


def test_picture_draws_each_seeds_curve_and_the_band(tmp_path, monkeypatch):
    kept = capture_figures(monkeypatch, ensemble)
    paths, path, data = _synthetic(tmp_path)
    out = tmp_path / "out"
    assert ensemble.main(["fig4", *paths, "--out", str(out), "--curves", str(path)]) == 0
    fig = kept[0]
    panels = [ax for ax in fig.axes if ax.get_yscale() == "log"]
    assert [ax.get_title().split(":")[0] for ax in panels] == ["W=8", "W=12"]
    for ax, label in zip(panels, ["W=8", "W=12"]):
        entry = data["curves"][label]
        b = curves.band(entry)
        lines = ax.get_lines()
        thin = [ln for ln in lines if ln.get_linewidth() < 1.0]
        assert len(thin) == len(entry["y"]) == 5                  # every seed's curve
        for ln, name in zip(thin, entry["y"]):
            assert np.allclose(ln.get_ydata(), entry["y"][name])
        median = [ln for ln in lines if ln.get_linewidth() >= 2.0]
        assert len(median) == 1 and np.allclose(median[0].get_ydata(), b["median"])
        # the band: one filled polygon spanning the 16th to the 84th percentile
        assert len(ax.collections) == 1
        verts = ax.collections[0].get_paths()[0].vertices
        assert verts[:, 1].min() == pytest.approx(b["lo"].min())
        assert verts[:, 1].max() == pytest.approx(b["hi"].max())
        legend = {t.get_text() for t in ax.get_legend().get_texts()}
        assert {"each seed (5 runs)", "16–84 % of the seeds", "median of the seeds"} <= legend
    written = json.loads((out / "fig4.json").read_text())
    assert written["curves"] == {"file": "../curves.json", "band": curves.BAND_TEXT}
    # without the curves: no curve panel, the numbers' panels only
    kept.clear()
    assert ensemble.main(["fig4", *paths, "--out", str(tmp_path / "plain")]) == 0
    assert not [ax for ax in kept[0].axes if ax.get_yscale() == "log"]
    assert "curves" not in json.loads((tmp_path / "plain" / "fig4.json").read_text())


def test_curves_of_other_members_are_refused(tmp_path):
    paths, path, _ = _synthetic(tmp_path)
    assert ensemble.main(["fig4", *paths[:-1], "--out", str(tmp_path / "o"),
                          "--curves", str(path)]) == 2


# ---- the committed quick fig4 ensemble


def _committed():
    data = json.loads((ENSEMBLE / "fig4.json").read_text())
    members = [str(ENSEMBLE / "seeds" / m / "fig4" / "fig4.json")
               for m in data["ensemble"]["members"]]
    return data, members


def test_committed_fig4_ensemble_has_every_seeds_curves():
    data, _ = _committed()
    path = ENSEMBLE / data["curves"]["file"]
    assert path.stat().st_size < 50_000
    cur = json.loads(path.read_text())
    assert cur["members"] == data["ensemble"]["members"] and len(cur["members"]) == 8
    assert list(cur["curves"]) == ["W=8", "W=12"]
    for entry in cur["curves"].values():
        x = np.asarray(entry["x"])
        assert x[0] < 0.1 and x[-1] == pytest.approx(0.80) and len(x) > 100
        assert list(entry["y"]) == cur["members"]
        y = np.array(list(entry["y"].values()))
        assert y.shape == (8, x.size) and np.all(np.isfinite(y))
        assert np.all(y[:, -1] > 0)                          # the crumpled end: every seed pushes
        assert len({tuple(r) for r in y}) == 8               # eight trajectories, not one


def test_committed_fig4_ensemble_regenerates_its_numbers(tmp_path):
    data, members = _committed()
    out = tmp_path / "ens"
    assert ensemble.main(["fig4", *members, "--out", str(out),
                          "--curves", str(ENSEMBLE / data["curves"]["file"])]) == 0
    again = json.loads((out / "fig4.json").read_text())
    assert again["numbers"] == data["numbers"] and again["missing"] == data["missing"]
    assert again["ensemble"] == data["ensemble"]


def _near(img, rgb, tol=14):
    return np.all(np.abs(img[..., :3].astype(int) - np.asarray(rgb)) <= tol, axis=-1)


def test_committed_fig4_ensemble_png_shows_the_curves_and_the_bands():
    """Pixels of the committed PNG's top quarter (the curve panels, above the numbers' panels;
    a 128-colour palette PNG, cmd.txt): the medians (C0 blue for W = 8, C1 orange for W = 12),
    their bands (the same colours at alpha 0.3 over white) and the seeds' thin lines (grey 0.45
    at alpha 0.8 over white, 143). Counted on the PNG of before, without the curve row:
    666 / 0 blue and orange, 0 / 0 band, 355 / 352 grey (text and dots); on this one
    2358 / 2162, 1463 / 1155 and 1229 / 869."""
    from PIL import Image
    img = np.asarray(Image.open(ENSEMBLE / "fig4.png").convert("RGB"))
    top = img[: int(0.25 * img.shape[0])]
    half = top.shape[1] // 2
    tint = lambda c: 255 - 0.3 * (255 - np.asarray(c, float))       # noqa: E731
    blue, orange, grey = (31, 119, 180), (255, 127, 14), (143, 143, 143)
    for part, col in ((top[:, :half], blue), (top[:, half:], orange)):
        assert _near(part, col, 30).sum() > 1500, "no median line"
        assert _near(part, tint(col), 10).sum() > 800, "no 16-84 % band"
        assert _near(part, grey, 12).sum() > 700, "no seed curves"
