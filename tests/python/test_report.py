# SPDX-License-Identifier: GPL-2.0-only
"""Tests of membrane.workflow.report: doc/REPRODUCTION.md from figure outputs."""

import json

from membrane.measures import energy, wrinkles

from membrane.stats import ensemble

from membrane.workflow import report
from synthetic import energy_log, wrinkle_log


def test_report_references_figures_and_numbers(tmp_path):
    root = tmp_path / "examples"
    (root / "fig2").mkdir(parents=True)
    (root / "fig5").mkdir(parents=True)
    (root / "fig2" / "log.lammps").write_text(wrinkle_log())
    (root / "fig5" / "log.lammps").write_text(energy_log(residual=0.01))
    assert wrinkles.main([str(root / "fig2" / "log.lammps"), "--out",
                          str(root / "fig2" / "results")]) == 0
    assert energy.main([str(root / "fig5" / "log.lammps"), "--out",
                        str(root / "fig5" / "results")]) == 0
    # a full-size run of fig5 beside the quick one (results/full/, run_figure.sh full)
    (root / "fig5" / "full.lammps").write_text(energy_log(residual=0.02))
    assert energy.main([str(root / "fig5" / "full.lammps"), "--out",
                        str(root / "fig5" / "results" / "full")]) == 0
    # a variant of the full run (results/full-<name>/: its own column, after full's)
    (root / "fig5" / "hertz.lammps").write_text(energy_log(residual=0.05))
    assert energy.main([str(root / "fig5" / "hertz.lammps"), "--out",
                        str(root / "fig5" / "results" / "full-hertz")]) == 0
    # and an ensemble of the quick variant (run_figure.sh --seeds: results/ensemble/)
    members = []
    for seed, residual in (("1", 0.01), ("2", 0.03)):
        (root / "fig5" / f"seed{seed}.lammps").write_text(energy_log(residual=residual))
        member = root / "fig5" / "seeds" / f"seed-{seed}" / "fig5"
        assert energy.main([str(root / "fig5" / f"seed{seed}.lammps"), "--out",
                            str(member)]) == 0
        members.append(str(member / "fig5.json"))
    assert ensemble.main(["fig5", *members, "--out",
                          str(root / "fig5" / "results" / "ensemble")]) == 0
    (root / "fig6" / "results").mkdir(parents=True)
    (root / "fig6" / "results" / "fig6.json").write_text("{broken")
    out = tmp_path / "doc" / "REPRODUCTION.md"
    (root / "preface.md").write_text("## What changed\n\nThe beam.\n")
    assert report.main(["--root", str(root), "--output", str(out)]) == 0
    text = out.read_text()
    assert text.index("## What changed") < text.index("## Fig. 1")
    assert "![fig2](../examples/fig2/results/fig2.png)" in text
    assert "![fig5](../examples/fig5/results/fig5.png)" in text
    slope = json.loads((root / "fig2" / "results" / "fig2.json").read_text())[
        "numbers"]["slope s of A/λ = s√Δ"]
    # paper | full | quick ensemble | quick, one run
    assert f"|  |  | {slope['value']:.4g} [" in text    # fig2: only the quick run, no full
    # fig5: paper | full | full (hertz) | quick ensemble (mean of 0.01, 0.03) | quick, one run
    assert "| quantity | paper | full | full (hertz) | quick ensemble" in text
    assert "| max \\|residual\\|/W_ext | 0 | 0.02 | 0.05 | 0.02 [" in text
    assert "![fig5 full (hertz)](../examples/fig5/results/full-hertz/fig5.png)" in text
    assert "| 0.01 |" in text
    assert "![fig5 quick ensemble](../examples/fig5/results/ensemble/fig5.png)" in text
    assert "ensemble of 2 seeds" in text
    assert "![fig5 full](../examples/fig5/results/full/fig5.png)" in text
    assert "![fig2 full]" not in text
    assert "600 atoms" in text and "1800 atoms" in text
    assert "*Not yet produced*" in text  # fig1, fig3, fig4
    assert "*Unreadable results*" in text  # fig6
    assert text.count("**Remarks:**") == 2
    assert "Figures produced: fig2, fig5." in text


def test_a_paper_value_that_depends_on_the_run_is_given_per_run():
    """fig. 2's paper slope 1/(π√W) and its Δ scaled to W differ between the full and the quick
    run's W: the paper cell and the note give each run's (issue 29: the column was the quick
    run's alone); values the runs share stay one cell."""
    full = {"s": {"paper": 0.0506, "note": "1/(π√W)", "unit": "d^-1/2"},
            "Δ": {"paper": 6.0, "note": "scaled to this W: 10.13", "unit": "d"}}
    quick = {"s": {"paper": 0.0939, "note": "1/(π√W)", "unit": "d^-1/2"},
             "Δ": {"paper": 6.0, "note": "scaled to this W: 2.95", "unit": "d"}}
    runs = [("full", full), ("quick", quick)]
    assert report._paper_and_note("s", quick["s"], runs) == \
        ("0.0506 (full) · 0.0939 (quick)", "d^-1/2 1/(π√W)")
    assert report._paper_and_note("Δ", quick["Δ"], runs) == \
        ("6", "d full: scaled to this W: 10.13 · quick: scaled to this W: 2.95")
    assert report._paper_and_note("s", quick["s"], [("quick", quick)]) == ("0.0939",
                                                                          "d^-1/2 1/(π√W)")
