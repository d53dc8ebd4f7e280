# SPDX-License-Identifier: GPL-2.0-only
"""Fig. 3 quick deck: the lowest-p sites are the highest-beam-energy sites.

Runs examples/fig3/in.fig3 (quick variant: the W = 16 crumple of examples/fig1 stopped at the
first ridge, min p < 0.6) and analyses dump.ridges with membrane.figures.make and
examples/fig3/analysis.quick.json (membrane.measures.ridges, top-sets of 5% of the sites). Checks that
the run stopped at a ridge, that the overlap of the lowest-p set with the top-E_b set is well
above what unrelated sets of that size would give (f for a set fraction f), and that the figure
files are written.

The contact-energy map (E_s) is not asserted: at the first ridge of this small sheet it does
not mark the ridge consistently. Measured over 8 seeds (4928459, 11, ..., 77) with the
exact-angle beam: the lowest-p set overlaps the top-E_b set by 0.50..0.79 (chance 0.049; with
the old sine beam 0.57..0.93) but the top-E_s set by 0.00..0.29 (old 0.00..0.07); an earlier
version of this test asserted > 3x chance from the one seed it was tuned on, and failed once
round-off changed the trajectory. See examples/fig3/remarks.md.
"""

import json
import re

import pytest

from conftest import figure_root, run_example
from membrane.figures import make as figures



@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    root, out = figure_root(tmp_path_factory, "fig3")
    proc = run_example(lmp, "fig3", out, timeout=600)
    stage = re.search(r"^FIG3 STAGE step (\d+) .* minp (\S+) frac (\S+) reached (\S+)",
                      proc.stdout, re.M)
    status = figures.make_all(str(root), only=["fig3"], variant="quick")
    assert status == {"fig3": "made"}, status
    data = json.loads((out / "fig3.json").read_text())
    return out, stage, data


def test_stopped_at_a_ridge(run):
    _, stage, data = run
    assert stage is not None
    assert float(stage.group(4)) == 1 and float(stage.group(2)) < 0.6
    assert data["inputs"]["step"] == int(stage.group(1)) > 0


def test_figure_written(run):
    out, _, _ = run
    for ext in ("png", "svg", "json"):
        assert (out / f"fig3.{ext}").stat().st_size > 0


def test_lowest_p_is_highest_beam_energy(run):
    _, _, data = run
    ov = data["overlap"]
    f = ov["p&E_b"]["chance"]
    assert 0.03 < f < 0.07               # the 5% top-sets of analysis.quick.json
    assert ov["p&E_b"]["of_first"] > 5 * f, ov    # measured 0.50..0.79 over 8 seeds
