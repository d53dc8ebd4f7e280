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

import numpy as np
import pytest

from conftest import assert_frames_the_sheet, figure_root, run_example
from membrane.figures import make as figures

STAGES = ["wrinkle", "ridge", "divergence"]
LINE = re.compile(r"^FIG1 STAGE (\w+) step (\d+) X (\S+) A/lambda (\S+) minp (\S+) frac (\S+) "
                  r"F/\(YsW\) (\S+) eps (\S+) reached (\S+)", re.M)


BULK = re.compile(r"^FIG1 STAGE (\w+) .* sites (\S+) bulk_minp (\S+) bulk_frac (\S+) "
                  r"bulk_sites (\S+) band (\S+)$", re.M)
NDUMP = 500      # dump.shape every 500 steps: the stages end at multiples of ncheck = 500


@pytest.fixture(scope="module")
def run(lmp, tmp_path_factory):
    root, out = figure_root(tmp_path_factory, "fig1")
    proc = run_example(lmp, "fig1", out, timeout=600, extra=("-var", "ndump", str(NDUMP)))
    stages = {m.group(1): {"step": int(m.group(2)), "X": float(m.group(3)),
                           "ratio": float(m.group(4)), "minp": float(m.group(5)),
                           "reached": float(m.group(9))}
              for m in LINE.finditer(proc.stdout)}
    for m in BULK.finditer(proc.stdout):
        stages[m.group(1)].update(zip(("sites", "bulk_minp", "bulk_frac", "bulk_sites", "band"),
                                      map(float, m.groups()[1:])))
    return root, out, stages


def _frame(path, step):
    """(positions, p) of the dump.shape frame at ``step``."""
    from membrane.io import dumps
    with dumps.open_dump(str(path)) as handle:
        while True:
            head = dumps.read_header(handle, str(path))
            assert head is not None, f"no frame at step {step}"
            if head.step != step:
                dumps.skip_rows(handle, head, str(path))
                continue
            rows = dumps.read_rows(handle, head, str(path))
            col = {name: k for k, name in enumerate(head.columns)}
            return rows[:, [col["x"], col["y"], col["z"]]], rows[:, col["c_bend"]]


def test_stages_counted_in_the_bulk(run):
    """compute membrane/bending sites bulk 2 (the deck's c_bendbulk) against the analysis's
    own wall band (membrane.measures.bending.wall_distance) on the dump at each stage: the
    bulk's lowest p is the lowest p of the sites at least 2 d from every wall of the cube of
    that step, which at the ridge stage is not the overall lowest (the quick ridge is a fold
    at a wall: 0 of its sites p < 0.6 are in the bulk)."""
    from membrane.measures.bending import wall_distance
    _, out, s = run
    for stage in STAGES:
        st = s[stage]
        assert st["band"] == 2.0 and 0 < st["bulk_sites"] < st["sites"], st
        xyz, p = _frame(out / "dump.shape", st["step"])
        dist = wall_distance(xyz, st["X"])
        clear = np.abs(dist - st["band"]) > 1e-3      # X is printed to 1e-4 d
        inside = (dist >= st["band"]) & clear
        assert p[inside].min() == pytest.approx(st["bulk_minp"], abs=6e-5), stage
        assert st["bulk_minp"] >= st["minp"]
        # the bulk's count of p < 0.6 from the fraction and the number of sites
        low = st["bulk_frac"] * st["bulk_sites"]
        assert low == pytest.approx(round(low), abs=1e-3)
        assert round(low) == int(np.sum((p < 0.6) & inside)), stage
    assert s["ridge"]["bulk_minp"] > 0.6 > s["ridge"]["minp"]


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
