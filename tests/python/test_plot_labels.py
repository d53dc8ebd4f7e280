# SPDX-License-Identifier: GPL-2.0-only
"""Figure details of issue 17: fig3's axis labels inside the picture, fig2 saying which width W
its prediction uses, and results files with paths relative to their folder."""

import json

import numpy as np

from membrane.io import output as common

from membrane.measures import ridges, wrinkles
from synthetic import ridge_dump, wrinkle_log


def capture_figures(monkeypatch, module):
    """Keep every matplotlib figure that `module` saves (and still save it)."""
    kept = []
    original = module.save_figure

    def save(fig, out, name):
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        inside = fig.transFigure.inverted()
        boxes = {f"axes {n} {which}": label.get_window_extent(renderer).transformed(inside)
                 for n, ax in enumerate(fig.axes)
                 for which, label in (("x", ax.xaxis.label), ("y", ax.yaxis.label))
                 if label.get_text()}
        legend = [t.get_text() for ax in fig.axes if ax.get_legend()
                  for t in ax.get_legend().get_texts()]
        kept.append((fig, boxes, legend))
        return original(fig, out, name)

    monkeypatch.setattr(module, "save_figure", save)
    return kept


def test_fig3_axis_labels_are_inside_the_picture(tmp_path, monkeypatch):
    kept = capture_figures(monkeypatch, ridges)
    dump, _ = ridge_dump(tmp_path)
    assert ridges.main([str(dump), "--step", "4000", "--out", str(tmp_path / "out")]) == 0
    (_, boxes, _), = kept
    assert "axes 0 x" in boxes and "axes 0 y" in boxes
    for name, box in boxes.items():
        assert box.x0 >= 0.0 and box.y0 >= 0.0 and box.x1 <= 1.0 and box.y1 <= 1.0, \
            f"fig3 {name} label outside the figure: {box}"


def test_fig2_says_which_width_the_prediction_uses(tmp_path, monkeypatch):
    kept = capture_figures(monkeypatch, wrinkles)
    log = tmp_path / "log.lammps"
    log.write_text(wrinkle_log(W=11.5))
    assert wrinkles.main([str(log), "--out", str(tmp_path / "out")]) == 0
    (_, _, legend), = kept
    predictions = [t for t in legend if "W = 11.5" in t]
    assert predictions, legend
    assert all("extent along the compression" in t for t in predictions), predictions


def test_results_files_store_paths_relative_to_their_folder(tmp_path):
    out = tmp_path / "fig9" / "results"
    data = {"inputs": {"log": str(out / "log.lammps"), "logs": [str(tmp_path / "other.log")],
                       "W": 12.0, "name": "fig9"},
            "outputs": [str(out / "fig9.png")], "numbers": {"x": np.float64(1.5)}}
    path = common.write_json(data, str(out), "fig9")
    stored = json.loads(open(path, encoding="utf-8").read())
    assert stored["inputs"]["log"] == "log.lammps"
    assert stored["inputs"]["logs"] == ["../../other.log"]
    assert stored["outputs"] == ["fig9.png"]
    assert stored["inputs"]["W"] == 12.0 and stored["inputs"]["name"] == "fig9"
    assert stored["numbers"]["x"] == 1.5


def test_results_files_store_paths_given_relative_to_the_working_directory(tmp_path, monkeypatch):
    """membrane.figures.make passes paths relative to where it runs (examples/fig3/results/...)."""
    out = tmp_path / "examples" / "fig3" / "results"
    out.mkdir(parents=True)
    (out / "dump.ridges").write_text("")
    monkeypatch.chdir(tmp_path)
    path = common.write_json({"inputs": {"dump": "examples/fig3/results/dump.ridges"},
                              "figure": "examples"}, "examples/fig3/results", "fig3")
    stored = json.loads(open(path, encoding="utf-8").read())
    assert stored["inputs"]["dump"] == "dump.ridges"
    assert stored["figure"] == "examples"    # a word, not a file: left alone
