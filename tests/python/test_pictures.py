# SPDX-License-Identifier: GPL-2.0-only
"""Pictures and site counts of issue 29: fig. 3's sites in the bulk and in the wall band, its
contour maps with colour bars and the wall band hatched (read from the SVG), fig. 4's
local-slope panels and legends that name every line and sit beside the data."""

import json
import re

import numpy as np
import pytest

from membrane.measures import bending, ridges, stiffness
from synthetic import capture_figures, ridge_dump, stiffness_log


@pytest.mark.parametrize("xyz, side, center, expected", [
    ([0, 0, 0], 10.0, (0, 0, 0), 5.0),            # the centre: half the side to each wall
    ([4, -1, 2], 10.0, (0, 0, 0), 1.0),           # nearest wall x = +5
    ([1, 1, -9.5], 20.0, (1, 1, 0), 0.5),         # nearest wall z = -10
    ([7, 0, 0], 10.0, (0, 0, 0), -2.0),           # outside the cube
])
def test_wall_distance(xyz, side, center, expected):
    assert bending.wall_distance(np.array(xyz, float), side, center)[0] == pytest.approx(expected)


def _fig3(tmp_path, extra):
    tmp_path.mkdir(parents=True, exist_ok=True)
    dump, ridge = ridge_dump(tmp_path)
    out = tmp_path / "out"
    assert ridges.main([str(dump), "--step", "4000", "--out", str(out)] + extra) == 0
    return dump, ridge, out


def test_fig3_counts_low_p_sites_in_the_bulk_and_the_wall_band(tmp_path):
    # the bent frame: x, y = 0.9 (0..19), the ridge x = y (z = 1); a cube of side 20 centred at
    # (8.55, 8.55, 0): its x and y walls at -1.45 and 18.55, z walls at -10 and 10
    dump, ridge, out = _fig3(tmp_path, ["--side", "20", "--center", "8.55", "8.55", "0"])
    g = np.arange(20, dtype=float)
    x, y = (0.9 * a.ravel() for a in np.meshgrid(g, g))
    inside = (x >= 0.55 - 1e-9) & (x <= 16.55 + 1e-9) & (y >= 0.55 - 1e-9) & (y <= 16.55 + 1e-9)
    data = json.loads((out / "fig3.json").read_text())
    num = data["numbers"]
    assert num["sites p<0.6 in the bulk (≥ 2 d from every wall)"]["value"] == \
        int(np.sum(ridge & inside)) > 0
    assert num["sites p<0.6 in the wall band (< 2 d from a wall)"]["value"] == \
        int(np.sum(ridge & ~inside)) > 0
    assert data["walls"]["bulk_sites"] == int(inside.sum())
    assert len(data["walls"]["low_p_wall_distance"]) == int(ridge.sum())
    # a wider band: fewer bulk sites
    _, _, out4 = _fig3(tmp_path / "b", ["--side", "20", "--center", "8.55", "8.55", "0",
                                        "--wall-band", "4"])
    num4 = json.loads((out4 / "fig3.json").read_text())["numbers"]
    assert num4["sites p<0.6 in the bulk (≥ 4 d from every wall)"]["value"] < \
        num["sites p<0.6 in the bulk (≥ 2 d from every wall)"]["value"]


def test_fig3_side_from_the_log_at_the_frames_step(tmp_path):
    from synthetic import log_text
    log = tmp_path / "log.lammps"
    log.write_text(log_text(["Step", "f_box[1]"], [[0, 40.0], [4000, 20.0], [8000, 10.0]]))
    _, _, out = _fig3(tmp_path, ["--log", str(log), "--center", "8.55", "8.55", "0"])
    assert json.loads((out / "fig3.json").read_text())["walls"]["side"] == 20.0


def _svg_axes(path):
    return len(re.findall(r'<g id="axes_\d+"', path.read_text()))


def test_fig3_svg_has_contour_maps_colour_bars_and_the_wall_band(tmp_path):
    _, _, out = _fig3(tmp_path, ["--side", "20", "--center", "8.55", "8.55", "0"])
    svg = out / "fig3.svg"
    assert _svg_axes(svg) == 6                       # three maps, three colour bars
    text = svg.read_text()
    assert "<pattern" in text                        # the hatched wall band
    # the filled maps (rasterized inside the SVG): one image per map, not five dots
    assert text.count("<image") == 3
    _, _, plain = _fig3(tmp_path / "plain", [])
    assert "<pattern" not in (plain / "fig3.svg").read_text()   # no walls given: no band


_capture = capture_figures


def test_fig4_has_local_slope_panels_and_legends_beside_the_data(tmp_path, monkeypatch):
    kept = _capture(monkeypatch, stiffness)
    log = tmp_path / "log.W40.lammps"
    log.write_text(stiffness_log(W=40.0, Xc=20.0, seed=40))
    assert stiffness.main(["--log", str(log), "40", "--out", str(tmp_path / "out")]) == 0
    fig = kept[0]
    renderer = fig.canvas.get_renderer()
    axes = [ax for ax in fig.axes if ax.get_legend() is not None]
    assert len(axes) == 4
    assert sum("local slope" in ax.get_ylabel() for ax in axes) == 2
    boxes = [ax.get_window_extent(renderer) for ax in axes]
    for ax in axes:
        legend = ax.get_legend()
        box = legend.get_window_extent(renderer)
        for other in boxes:   # no legend over any panel's data area
            assert not box.overlaps(other), f"legend of '{ax.get_title()}' over a panel"
        named = {t.get_text() for t in legend.get_texts()}
        drawn = {a.get_label() for a in ax.get_lines() + ax.collections
                 if not a.get_label().startswith("_")}
        assert drawn <= named, f"'{ax.get_title()}': not in the legend: {drawn - named}"
        assert not ax.texts, f"'{ax.get_title()}': text drawn on the panel"
    # the onset line of (A) and (C) is in their legends
    onset = [t.get_text() for ax in axes for t in ax.get_legend().get_texts()
             if "onset" in t.get_text()]
    assert len(onset) == 2


# ---- fig. 1: titles from the stage lines, one scale in d, the cube, a colour bar of p

FIG1_STAGES = [("wrinkle", 2000000, 38.0, 0.0175), ("ridge", 5000000, 32.0, 0.0295),
               ("divergence", 7000000, 28.0, 0.0431)]


def _fig1_log(zoom_c=1.5, sizes=(38.0, 26.0, 22.0)):
    """The deck's echoed lines for three stages; the sheet (a square of sizes[k] d, centres
    spanning size - 1 d) is drawn by _fig1_pictures at the scale the zoom implies."""
    lines = ["MEMBRANE PARAMS 1 deck=fig1 mode=full W=40 dt=1.0e-4",
             f"variable        zoom equal {zoom_c}*v_L/(v_L+1.0)"]
    zooms = []
    for (stage, step, X, phi), size in zip(FIG1_STAGES, sizes):
        L = size - 1.0
        zoom = zoom_c * L / (L + 1.0)
        zooms.append(zoom)
        lines += ["   Step          Time         f_box[1]       f_box[11]",
                  f"   {step}   {step * 1e-4:g}   {X}   {phi}",
                  "Loop time of 1.0 on 1 procs for 0 steps with 1840 atoms",
                  f"FIG1 STAGE {stage} step {step} X {X:.4f} A/lambda 0.03 minp 0.5 frac 0.001 "
                  "F/(YsW) 3e-05 eps 2.0 reached 1"]
        for k, view in ((FIG1_STAGES.index((stage, step, X, phi)) + 1, "top"),
                        (FIG1_STAGES.index((stage, step, X, phi)) + 4, "side")):
            lines.append(f"write_dump      all image snap{k}_{view}_{stage}.png v_pcolor type "
                         f"view 0 0 zoom {zoom!r}                 size 600 600 box no 0.0      "
                         "           modify backcolor white amap 0.4 1.0 ca 0.0 2 min red max "
                         "lightblue")
    return "\n".join(lines) + "\n", zooms


def _fig1_pictures(folder, sizes, zooms, side_height=6.0):
    import matplotlib.image as mpimg
    for k, ((stage, *_), size, zoom) in enumerate(zip(FIG1_STAGES, sizes, zooms), start=1):
        px = 2.0 * (size - 1.0) / (600 * zoom)             # d per pixel (LAMMPS image.cpp)
        for n, view, (w, h) in ((k, "top", (size, size)), (k + 3, "side", (size, side_height))):
            img = np.ones((600, 600, 3))
            hw, hh = int(round(w / px / 2)), int(round(h / px / 2))
            img[300 - hh:300 + hh, 300 - hw:300 + hw] = (0.6, 0.7, 0.9)
            mpimg.imsave(folder / f"snap{n}_{view}_{stage}.png", img)


def _fig1(tmp_path, monkeypatch, with_log=True):
    from membrane.figures import snapshots
    kept = _capture(monkeypatch, snapshots)
    sizes = (38.0, 26.0, 22.0)
    text, zooms = _fig1_log(sizes=sizes)
    (tmp_path / "log.lammps").write_text(text)
    _fig1_pictures(tmp_path, sizes, zooms)
    argv = [str(tmp_path), "--pattern", "snap*.png", "--out", str(tmp_path / "out")]
    assert snapshots.main(argv + (["--log", str(tmp_path / "log.lammps")] if with_log else
                                  [])) == 0
    return kept[0], json.loads((tmp_path / "out" / "fig1.json").read_text()), sizes


def test_fig1_titles_scale_cube_and_colour_bar(tmp_path, monkeypatch):
    fig, data, sizes = _fig1(tmp_path, monkeypatch)
    panels = [ax for ax in fig.axes if ax.images]
    assert len(panels) == 6
    titles = [ax.get_title() for ax in panels]
    for k, (stage, step, X, phi) in enumerate(FIG1_STAGES):
        for title in (titles[k], titles[k + 3]):       # top row, then the side views
            assert f"t = {step * 1e-4:.0f}," in title and f"X = {X:.1f} d" in title and \
                f"φ = {phi:.3f}" in title, title
    # one scale: every panel the same limits, in d
    limits = {(ax.get_xlim(), ax.get_ylim()) for ax in panels}
    assert len(limits) == 1
    # the picture placed in d: its sheet (size d wide) spans size d on the axes
    for p, size in zip(data["panels"][:3], sizes):
        assert p["extent"][0] == pytest.approx(size, abs=0.15)
    # the cube: four edges of side X per panel, solid where the sheet spans it
    for ax, (stage, step, X, phi) in zip(panels, FIG1_STAGES * 2):
        edges = [ln for ln in ax.get_lines() if ln.get_label() == "_cube"]
        assert len(edges) == 4
        xs = np.concatenate([ln.get_xdata() for ln in edges])
        assert xs.min() == pytest.approx(-X / 2) and xs.max() == pytest.approx(X / 2)
    # sheets 38, 26, 22 d in cubes 38, 32, 28; the side views 6 d high
    assert [p["spans_cube"] for p in data["panels"]] == \
        [[True, True]] + [[False, False]] * 2 + [[True, False]] + [[False, False]] * 2
    styles = [ln.get_linestyle() for ln in panels[3].get_lines() if ln.get_label() == "_cube"]
    assert styles == ["-", "-", "--", "--"]     # the walls it touches solid, the others dashed
    # the colour bar of p, over the deck's map 0.4 .. 1.0
    bars = [ax for ax in fig.axes if "local bending p" in ax.get_ylabel()]
    assert len(bars) == 1 and bars[0].get_ylim() == pytest.approx((0.4, 1.0))


def test_fig1_without_the_log_arranges_only(tmp_path, monkeypatch):
    fig, data, _ = _fig1(tmp_path, monkeypatch, with_log=False)
    assert [ax.get_title() for ax in fig.axes if ax.images][0] == "snap1_top_wrinkle.png"
    assert not [ax for ax in fig.axes if "local bending p" in ax.get_ylabel()]


def test_fig1_committed_full_run_scale_is_the_cube():
    """On the committed full run the scale read from the deck's zoom makes the top views'
    sheet as wide as the cube it touches (within 0.1 d at X = 38, 32, 28): the scale is right."""
    import pathlib
    from membrane.figures import snapshots
    full = pathlib.Path(__file__).resolve().parents[2] / "examples/fig1/results/full"
    info = snapshots.read_log(str(full / "log.lammps.gz"))
    import matplotlib.image as mpimg
    for name in ("snap1_top_wrinkle.png", "snap2_top_ridge.png", "snap3_top_divergence.png"):
        img = mpimg.imread(full / name)
        s = info[name]
        width = snapshots._extent(img)[0] * 2 * s["L_max"] / (img.shape[0] * s["zoom"])
        assert width == pytest.approx(s["X"], abs=0.1), name


# ---- fig. 2: the fit drawn over its fitted range only, and a lambda(Delta) panel

def test_fig2_fit_line_on_the_fitted_range_and_a_wavelength_panel(tmp_path, monkeypatch):
    from membrane.measures import wrinkles
    from synthetic import wrinkle_log
    kept = _capture(monkeypatch, wrinkles)
    log = tmp_path / "log.lammps"
    log.write_text(wrinkle_log(W=40.0, stop=3.0))           # lambda = 4 d, Delta 0 .. 10
    assert wrinkles.main([str(log), "--delta-min", "0.5", "--tol", "0.05",
                          "--out", str(tmp_path / "out")]) == 0
    fig = kept[0]
    data = json.loads((tmp_path / "out" / "fig2.json").read_text())
    lo, hi = data["fits"]["fit_range"]
    assert 0.5 < lo < 1.0 and 3.0 <= hi <= 3.5
    a, b, c = fig.axes
    fit_a = [ln for ln in a.get_lines() if ln.get_label().startswith("fit ")]
    fit_b = [ln for ln in b.get_lines() if ln.get_label().startswith("fit ")]
    assert len(fit_a) == len(fit_b) == 1
    xa = fit_a[0].get_xdata()
    assert xa.min() == pytest.approx(lo) and xa.max() == pytest.approx(hi)   # not 0 .. 10
    xb = fit_b[0].get_xdata()
    assert xb.min() == pytest.approx(np.sqrt(lo)) and xb.max() == pytest.approx(np.sqrt(hi))
    assert "wavelength" in c.get_ylabel()
    lam = [ln for ln in c.get_lines() if "lambda" in ln.get_label()]
    assert len(lam) == 1 and np.allclose(lam[0].get_ydata(), 4.0)


# ---- fig. 6: no line to the overflow bin, its count and the contacts in the legend

def _fig6_files(tmp_path, tail_counts=(0, 3, 7, 12), n=400):
    from synthetic import local_dump_text, log_text
    rng = np.random.default_rng(6)
    blocks, rows = [], []
    for k, (phi, extra) in enumerate(zip((0.04, 0.37, 0.57, 0.76), tail_counts)):
        e = rng.exponential(1.0, n - extra)
        e = np.concatenate([e, np.full(extra, 40.0 * e.mean())])    # far out: x > 8
        blocks.append((1000 * k, e))
        rows.append([1000 * k, phi])
    dump = tmp_path / "dump.contacts"
    dump.write_text(local_dump_text(blocks))
    log = tmp_path / "log.lammps"
    log.write_text(log_text(["Step", "f_box[11]"], rows))
    return dump, log


def test_fig6_no_line_to_the_overflow_bin_and_the_tail_counted(tmp_path, monkeypatch):
    from membrane.measures import contacts
    kept = _capture(monkeypatch, contacts)
    dump, log = _fig6_files(tmp_path)
    out = tmp_path / "out"
    assert contacts.main([str(dump), str(log), "--out", str(out)]) == 0
    data = json.loads((out / "fig6.json").read_text())
    assert [h["tail"]["count"] for h in data["histograms"]] == [0, 3, 7, 12]
    a = kept[0].axes[0]
    curves = [ln for ln in a.get_lines() if ln.get_label().startswith("φ")]
    assert len(curves) == 4
    for ln, h in zip(curves, data["histograms"]):
        assert ln.get_xdata().max() < 8.0                   # no point at the wide last bin
        label = ln.get_label()
        assert f"({h['contacts']} contacts" in label
        assert (f"{h['tail']['count']} above 8" in label) == (h["tail"]["count"] > 0)
    # drawn again from the JSON: the same curves, the tail recovered from the old last bin
    kept.clear()
    old = json.loads((out / "fig6.json").read_text())
    for h in old["histograms"]:
        del h["tail"]
    (tmp_path / "old.json").write_text(json.dumps(old))
    assert contacts.main([str(tmp_path / "old.json"), "--replot",
                          "--out", str(tmp_path / "again")]) == 0
    again = json.loads((tmp_path / "again" / "fig6.json").read_text())
    assert [h["tail"]["count"] for h in again["histograms"]] == [0, 3, 7, 12]
    assert again["numbers"] == data["numbers"]
    assert [ln.get_label() for ln in kept[0].axes[0].get_lines()] == \
        [ln.get_label() for ln in a.get_lines()]


# ---- fig. 5: the membrane stage visible (energies on a log axis)

def test_fig5_membrane_stage_visible_on_log_energy_axes(tmp_path, monkeypatch):
    from membrane.measures import energy
    from synthetic import log_text
    kept = _capture(monkeypatch, energy)
    n = 80
    t = np.linspace(0, 1, n)
    rise = np.where(t < 0.8, 1.0, 1.0 + 1e4 * (t - 0.8) ** 2)   # a membrane stage, then 1e2 x
    Eb, Es, Eext, Ed = 2 * t * rise, 1e-3 * t * rise ** 2, 1e-3 * t * rise ** 2, 3 * t * rise
    ke, rke = 0.01 * t, 0.01 * t
    W = Eb + Es + Eext + Ed + ke + rke
    cols = ["Step", "ebond", "evdwl", "f_box[9]", "f_damp", "ke", "c_rke", "f_box[10]"]
    log = tmp_path / "log.lammps"
    log.write_text(log_text(cols, np.column_stack([np.arange(n) * 100, Eb, Es, Eext, Ed, ke,
                                                   rke, W]), atoms=1800))
    assert energy.main([str(log), "--dt", "0.01", "--out", str(tmp_path / "out")]) == 0
    fig = kept[0]
    a, b, c, d, _ = fig.axes
    for ax in (a, b, c):
        assert ax.get_yscale() == "log"
    # W_ext in the middle of the membrane stage (t = 0.4, 1/300 of its end value) sits well
    # inside panel (A): above the bottom by more than a third of the axis height
    w = next(ln for ln in a.get_lines() if "W_{ext}" in ln.get_label())
    lo, hi = a.get_ylim()
    y = float(np.interp(0.4 * w.get_xdata().max(), w.get_xdata(), w.get_ydata()))
    assert (np.log10(y) - np.log10(lo)) / (np.log10(hi) - np.log10(lo)) > 1 / 3


# ---- fig. 5: panel (E), the split of the walls' work per phi window (issue 28, item 3)

def _split_log(tmp_path):
    """A crumple whose work goes 90 % into E_d below phi 0.3 and 30 % above (E_b the rest)."""
    from synthetic import log_text
    phi = np.round(np.arange(1, 81) * 0.01, 10)
    Ed = 0.9 * np.clip(phi, 0.01, 0.3) + 0.3 * (np.clip(phi, 0.3, 0.8) - 0.3)
    Eb = 0.1 * np.clip(phi, 0.01, 0.3) + 0.7 * (np.clip(phi, 0.3, 0.8) - 0.3)
    Ed, Eb = Ed - Ed[0], Eb - Eb[0]
    z = np.zeros_like(phi)
    cols = ["Step", "f_box[11]", "v_Eb", "v_Es", "f_box[9]", "f_damp", "v_Em", "f_box[10]"]
    log = tmp_path / "log.lammps"
    log.write_text(log_text(cols, np.column_stack([np.arange(phi.size) * 100, phi, Eb, z, z, Ed,
                                                   z, Ed + Eb]), atoms=1800))
    return log


def test_fig5_panel_e_stacks_the_split_per_window(tmp_path, monkeypatch):
    from membrane.measures import energy, work_split
    kept = _capture(monkeypatch, energy)
    log = _split_log(tmp_path)
    out = tmp_path / "out"
    assert energy.main([str(log), "--dt", "0.01", "--Eb", "v_Eb", "--Es", "v_Es", "--Em", "v_Em",
                        "--out", str(out)]) == 0
    e = kept[0].axes[4]
    assert e.get_title().startswith("(E)")
    bars = {p.get_gid(): p for p in e.patches if (p.get_gid() or "").startswith("split-")}
    windows = list(zip(work_split.EDGES, work_split.EDGES[1:]))
    # one E_d and one E_b segment per window and for the headline window, nothing else drawn
    assert len(bars) == 2 * (len(windows) + 1)
    for lo, hi in windows:
        want = 0.9 if hi <= 0.3 else 0.3
        d, b = bars[f"split-E_d-{lo:g}-{hi:g}"], bars[f"split-E_b-{lo:g}-{hi:g}"]
        assert d.get_height() == pytest.approx(want, abs=1e-9)
        assert b.get_y() == pytest.approx(want, abs=1e-9)           # stacked on E_d
        assert b.get_height() == pytest.approx(1 - want, abs=1e-9)
    assert bars["split-E_d-0.02-0.3"].get_height() == pytest.approx(0.9, abs=1e-9)
    assert "f_d$ = 0.90" in e.get_xticklabels()[-1].get_text()
    # the SVG holds the same segments as groups of their ids
    svg = (out / "fig5.svg").read_text()
    assert len(re.findall(r'<g id="split-E_d-', svg)) == len(windows) + 1
    data = json.loads((out / "fig5.json").read_text())
    head = data["numbers"][work_split.headline_label()]
    assert head["value"] == pytest.approx(0.9, abs=1e-9)
    assert len(data["work_split"]["windows"]) == len(windows)


def test_fig5_panel_e_colours_the_drag_in_the_png(tmp_path):
    """The PNG: the bottom third (panel E) holds the drag's colour, the rest of the figure does
    not (panels A-D draw no line in it ... but E_d's line in panel C has the same colour: the
    count is compared with and without the split)."""
    from PIL import Image
    from membrane.measures import energy, work_split
    log = _split_log(tmp_path)
    args = ["--dt", "0.01", "--Eb", "v_Eb", "--Es", "v_Es", "--Em", "v_Em"]
    assert energy.main([str(log), "--out", str(tmp_path / "a")] + args) == 0
    assert energy.main([str(log), "--out", str(tmp_path / "b"), "--phi", "no_such"] + args) == 0
    rgb = tuple(int(work_split.COLOURS["E_d"][k:k + 2], 16) for k in (1, 3, 5))

    def drag_pixels(path):
        im = np.asarray(Image.open(path).convert("RGB")).astype(int)
        low = im[int(0.66 * im.shape[0]):]
        return int(np.sum(np.all(np.abs(low - rgb) <= 8, axis=-1)))

    with_split = drag_pixels(tmp_path / "a" / "fig5.png")
    without = drag_pixels(tmp_path / "b" / "fig5.png")
    assert without == 0 and with_split > 20000          # bars of 0.9 and 0.3 of the panel
    b = json.loads((tmp_path / "b" / "fig5.json").read_text())
    assert b["work_split"] is None and any("no no_such column" in n for n in b["notes"])


def test_fig4_legend_says_which_exponents_the_data_do_not_determine(tmp_path, monkeypatch):
    """Panel B's fit lines: an exponent whose window profile does not determine it says so in
    its legend entry, with the range it spans; a determined one does not (fig4.json's
    ``determined`` of the same exponent decides)."""
    kept = _capture(monkeypatch, stiffness)
    log = tmp_path / "log.W40.lammps"
    log.write_text(stiffness_log(W=40.0, Xc=20.0, seed=40))
    out = tmp_path / "out"
    assert stiffness.main(["--log", str(log), "40", "--out", str(out)]) == 0
    numbers = json.loads((out / "fig4.json").read_text())["numbers"]
    b = next(ax for ax in kept[0].axes if ax.get_title().startswith("(B)"))
    labels = [ln.get_label() for ln in b.get_lines() if " fit: " in ln.get_label()]
    checked, undetermined = 0, 0
    for key in ("membrane", "granular"):
        entry = next((v for k, v in numbers.items() if k.endswith(f": {key} exponent")), None)
        label = next((t for t in labels if f" {key} fit: " in t), None)
        if entry is None or label is None or "determined" not in entry:
            continue
        checked += 1
        assert ("not determined" in label) is (not entry["determined"]), (label, entry)
        if not entry["determined"]:
            undetermined += 1
            lo, hi = entry["range"]
            assert f"{lo:.2f} to {hi:.2f}" in label
    # the synthetic log has a membrane regime whose free exponent (-3.1) the windows do not
    # pin down, and no granular one
    assert checked >= 1 and undetermined >= 1
    assert stiffness._undetermined({"verdict": {"determined": False, "range": [1.0, 2.5],
                                                "windows_fitted": 9}}) == \
        " (exp. not determined: 1.00 to 2.50 over 9 windows)"
    assert stiffness._undetermined({"verdict": {"determined": True}}) == ""
    assert stiffness._undetermined(None) == ""
