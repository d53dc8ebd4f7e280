# SPDX-License-Identifier: GPL-2.0-only
"""Fig. 2 quick deck: A/lambda of the wrinkles grows like sqrt(Delta), slope ~ 1/(pi sqrt(W)).

Runs examples/fig2/in.fig2 (quick variant: W = 12 sheet between two walls normal to x, edge
strips clamped in z, walls closing at 2 x 0.1 d/tau to Delta ~ 4) and analyses its log with
membrane.figures.make and examples/fig2/analysis.json (membrane.measures.wrinkles, fit window
Delta >= 0.5, above the clamped-Euler threshold of the sheet). Checks the issue's acceptance:
R^2 of A/lambda = s sqrt(Delta) > 0.95 over the range where the law holds, s within 30% of the
inextensibility prediction 1/(pi sqrt(W)), and that the figure files are written.

The figure's path (examples/fig2/analysis.quick.json: dump.atoms and data.sheet through
membrane.mda.Wrinkles, grid 24 4 as compute wr) against the compute's thermo columns of the
same run: on every frame c_wr[1..5] are Wrinkles' lambda, A, A/lambda and extents as thermo
prints them (8 significant digits), and the figure JSON equals that of the log path to that
round-off.
"""

import json
import shutil

import numpy as np
import pytest

from conftest import SOURCE, run_lmp
from membrane import mda

from membrane.figures import make as figures
from membrane.io import thermo
from membrane.measures import wrinkles
FIG = SOURCE / "examples" / "fig2"


@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    root = tmp_path_factory.mktemp("fig2root")
    out = root / "fig2" / "results"
    out.mkdir(parents=True)
    for cfg in FIG.glob("analysis*.json"):
        shutil.copy(cfg, root / "fig2")
    run_lmp([lmp, "-in", str(FIG / "in.fig2"), "-var", "membrane_dir",
             str(SOURCE / "potentials"), "-log", "log.lammps"], cwd=out, timeout=600)
    status = figures.make_all(str(root), only=["fig2"], variant="quick")
    assert status == {"fig2": "made"}, status
    data = json.loads((out / "fig2.json").read_text())
    return out, data


def test_figure_written(run):
    out, data = run
    for ext in ("png", "svg", "json"):
        assert (out / f"fig2.{ext}").stat().st_size > 0


def test_compression_range(run):
    out, _ = run
    table = thermo.read_series(str(out / "log.lammps"))
    ext = np.asarray(thermo.column(table, "c_wr[4]"), float)
    delta = ext[0] - ext
    assert delta.max() > 3.5          # the deck compresses to Delta ~ 4 (Delta/W ~ 0.35)
    # no atom left the walls' gap: the sheet stays between them
    gap = np.asarray(thermo.column(table, "v_gap"), float)
    assert np.all(ext <= gap - 1.0 + 0.05)


def test_sqrt_law(run):
    _, data = run
    n = data["numbers"]
    assert n["R² of the √ fit"]["value"] > 0.95
    ratio = n["s·π√W (1 = inextensible sinusoid)"]["value"]
    assert abs(ratio - 1.0) < 0.30, f"slope / prediction = {ratio:.3f}"
    # the sqrt law holds over a real range, not just a few points past the threshold
    assert n["Δ where the √ law stops"]["value"] > 2.0


def eight_digits(mine, printed):
    """|mine - printed| within half a unit of the 8th significant digit of printed (thermo's
    %.8g), with 1e-6 of that unit to spare for the compute's own round-off; 0 only for 0."""
    mine, printed = np.asarray(mine, float), np.asarray(printed, float)
    zero = printed == 0
    unit = 10.0 ** (np.floor(np.log10(np.abs(np.where(zero, 1.0, printed)))) - 7)
    return np.where(zero, mine == 0, np.abs(mine - printed) <= 0.5 * unit * (1 + 1e-6))


def test_wrinkles_equal_compute_columns(run):
    out, data = run
    assert data["inputs"]["measure"] == "membrane.mda.Wrinkles"
    u = mda.universe(str(out / "dump.atoms"), str(out / "data.sheet"))
    res = mda.Wrinkles(u.atoms, (24, 4), "x").run().results
    table = thermo.read_series(str(out / "log.lammps"))
    assert np.array_equal(res.steps, np.asarray(thermo.column(table, "Step")))
    assert len(res.steps) > 300
    mine = {"c_wr[1]": res.wavelength, "c_wr[2]": res.amplitude, "c_wr[3]": res.ratio,
            "c_wr[4]": res.extent[:, 0], "c_wr[5]": res.extent[:, 1]}
    for name, values in mine.items():
        ok = eight_digits(values, thermo.column(table, name))
        assert ok.all(), f"{name}: {np.sum(~ok)} frames differ, first step {res.steps[~ok][0]}"
    assert np.max(res.ratio) > 0.05  # a real wrinkle, not a flat sheet


def test_figure_from_dump_equals_log(run, tmp_path):
    out, data = run
    assert wrinkles.main([str(out / "log.lammps"), "--delta-min", "0.5", "--out",
                          str(tmp_path), "--name", "fig2"]) == 0
    log = json.loads((tmp_path / "fig2.json").read_text())
    # Delta = W - extent from extents of ~10 d at 8 digits: up to 2 x 5e-7 d apart
    fit, other = data["fits"]["sqrt"], log["fits"]["sqrt"]
    assert fit["n"] == other["n"]
    np.testing.assert_allclose(fit["x_range"], other["x_range"], rtol=0, atol=1e-6)
    assert data["inputs"]["W"] == pytest.approx(log["inputs"]["W"], rel=0, abs=5e-7)
    # sqrt(Delta) on Delta >= 0.5 then carries <= 1e-6 relative, A/lambda 5e-8: the slope,
    # R^2 and the end of the law agree to 1e-6
    for key, n in data["numbers"].items():
        assert n["value"] == pytest.approx(log["numbers"][key]["value"], rel=1e-6), key
