# SPDX-License-Identifier: GPL-2.0-only
"""Fig. 1 quick deck: snapshots at the wrinkle, ridge and onset-of-divergence stages.

Runs examples/fig1/in.fig1 (quick variant: W = 16 sheet, cube X = 18 -> 0.70 W in 1.5e5 steps,
one segment per stage ended by fix halt) and checks: each stage was reached by its own
criterion (wrinkles: A/lambda > 0.05 with min p > 0.9; ridges: min p < 0.6; divergence:
X = 0.70 W), in that order; top and side views exist for all three stages; membrane.figures.make
(with examples/fig1/analysis.json) makes fig1.{png,svg,json} from them.
"""

import json
import re

import pytest

from conftest import assert_frames_the_sheet, figure_root, run_example
from membrane.figures import make as figures

STAGES = ["wrinkle", "ridge", "divergence"]
LINE = re.compile(r"^FIG1 STAGE (\w+) step (\d+) X (\S+) A/lambda (\S+) minp (\S+) frac (\S+) "
                  r"F/\(YsW\) (\S+) eps (\S+) reached (\S+)", re.M)


@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    root, out = figure_root(tmp_path_factory, "fig1")
    proc = run_example(lmp, "fig1", out, timeout=600)
    stages = {m.group(1): {"step": int(m.group(2)), "X": float(m.group(3)),
                           "ratio": float(m.group(4)), "minp": float(m.group(5)),
                           "reached": float(m.group(9))}
              for m in LINE.finditer(proc.stdout)}
    return root, out, stages


def test_three_stages_reached_in_order(run):
    _, _, s = run
    assert list(s) == STAGES, s
    assert all(s[k]["reached"] == 1 for k in STAGES), s
    assert s["wrinkle"]["ratio"] > 0.05 and s["wrinkle"]["minp"] > 0.9
    assert s["ridge"]["minp"] < 0.6
    assert s["wrinkle"]["step"] < s["ridge"]["step"] < s["divergence"]["step"]
    assert s["divergence"]["X"] == pytest.approx(0.70 * 16, rel=1e-4)


def test_snapshots_written(run):
    _, out, _ = run
    for k, stage in enumerate(STAGES, start=1):
        for view, n in (("top", k), ("side", k + 3)):
            png = out / f"snap{n}_{view}_{stage}.png"
            assert png.stat().st_size > 1000, png


def test_snapshots_frame_the_whole_sheet(run):
    """The zoom follows the shrink-wrapped box: at every stage the sheet is large and whole
    (issue 17: a zoom made for the fixed cube showed a few spheres)."""
    _, out, _ = run
    for png in sorted(out.glob("snap*.png")):
        assert_frames_the_sheet(png)


def test_contact_sheet(run):
    root, out, _ = run
    status = figures.make_all(str(root), only=["fig1"], variant="quick")
    assert status == {"fig1": "made"}, status
    for ext in ("png", "svg", "json"):
        assert (out / f"fig1.{ext}").stat().st_size > 0
    data = json.loads((out / "fig1.json").read_text())
    assert len(data["inputs"]["snapshots"]) == 6
