"""Fig. 2 quick deck: A/lambda of the wrinkles grows like sqrt(Delta), slope ~ 1/(pi sqrt(W)).

Runs examples/fig2/in.fig2 (quick variant: W = 12 sheet between two walls normal to x, edge
strips clamped in z, walls closing at 2 x 0.1 d/tau to Delta ~ 4) and analyses its log with
membrane.figures and examples/fig2/analysis.json (membrane.wrinkles, fit window
Delta >= 0.5, above the clamped-Euler threshold of the sheet). Checks the issue's acceptance:
R^2 of A/lambda = s sqrt(Delta) > 0.95 over the range where the law holds, s within 30% of the
inextensibility prediction 1/(pi sqrt(W)), and that the figure files are written.
"""

import json
import shutil

import numpy as np
import pytest

from conftest import SOURCE, run_lmp
from membrane import figures, thermo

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
