# SPDX-License-Identifier: GPL-2.0-only
"""Every deck writes its parameter record (potentials/params.record): params.txt and the same
line in its log, read by membrane.io.params. Each deck's quick variant runs a few hundred steps
(-var nrun / nstop / dmax: the schedule is the quick one's, the run just ends early), and the
record must give the deck, its W (also when -var overrides the deck's, the case the old awk of
examples/quickstart/plot.sh got wrong), the parameter set's values as membrane.io.params reads
them from potentials/, and the schedule's ends computed here from the record's own natoms:
X0 = W + margin, linear X3 = X3ratio W, quadratic X1 = (N pi/6 / phi_end)^(1/3).
Fails if a deck lost its include, if the record misses or misreports a key, or if
membrane.workflow.calibration's fig1 defaults (FIG1_X0_MARGIN, FIG1_X3_RATIO) drift from the
deck."""

import math
import re

import pytest

from conftest import SOURCE, run_lmp
from membrane.io import params
from membrane.workflow import calibration

POTENTIALS = SOURCE / "potentials"

# deck, -var arguments (a short run of the quick variant), W, schedule, margin, end
DECKS = [
    ("quickstart", ["-var", "quick", "1", "-var", "nrun", "200"], 10, "quadratic", 4.0, 0.70),
    ("quickstart", ["-var", "quick", "1", "-var", "nrun", "200", "-var", "W", "12"], 12,
     "quadratic", 4.0, 0.70),
    ("fig1", ["-var", "nstop", "200"], 16, "linear", calibration.FIG1_X0_MARGIN,
     calibration.FIG1_X3_RATIO),
    ("fig2", ["-var", "dmax", "0.004"], 12, "walls", None, None),
    ("fig3", ["-var", "nstop", "200"], 16, "linear", 2.0, 0.70),
    ("fig4", ["-var", "nrun", "200"], 8, "quadratic", 4.0, 0.80),
    ("fig5", ["-var", "nrun", "200"], 10, "quadratic", 4.0, 0.80),
    ("fig6", ["-var", "nrun", "200"], 10, "quadratic", 4.0, 0.80),
    # its elastic variant (the default is elasto-plastic: beam_extra "plastic 50.0 ...")
    ("unfold", ["-var", "quick", "1", "-var", "ncrumple", "2000", "-var", "nrelease", "10",
                "-var", "npull", "10", "-var", "nrest", "10", "-var", "membrane_beam_extra", ""],
     10, "quadratic", 4.0, 0.30),
]


@pytest.mark.parametrize("deck, args, W, schedule, margin, end", DECKS)
def test_every_deck_writes_its_record(lmp, tmp_path, deck, args, W, schedule, margin, end):
    run_lmp([lmp, "-in", str(SOURCE / "examples" / deck / f"in.{deck}"), "-var", "membrane_dir",
             str(POTENTIALS), "-log", "log.lammps", *args], cwd=tmp_path)
    name = "params.W8.txt" if deck == "fig4" else "params.txt"
    rec = params.read_params(str(tmp_path / name))
    from_log = params.read_params(str(tmp_path / ("log.W8.lammps" if deck == "fig4"
                                                  else "log.lammps")))
    assert rec == from_log
    assert rec["deck"] == deck and rec["mode"] == "quick" and rec["W"] == W
    assert rec["schedule"] == schedule
    paper = params.set_values(str(POTENTIALS), "paper")
    # a deck may set a parameter before the potentials include (the quickstart: dt 5e-5, the
    # beams every 2 steps): the record holds the deck's value
    text = (SOURCE / "examples" / deck / f"in.{deck}").read_text()
    own = dict(re.findall(r"^variable\s+(membrane_\w+)\s+index\s+(\S+)", text, re.M))
    expected = {**paper, **own}
    for key in ("Ys", "Yb", "nu", "w", "h", "gamma_t", "gamma_r", "dt", "contact", "beam_every"):
        assert rec[key] == params.as_value(expected[f"membrane_{key}"]), key
    if deck == "quickstart":
        assert (rec["dt"], rec["beam_every"]) == (5e-5, 2)
    assert rec["theory"] == paper["membrane_beam_theory"] and rec["beam_extra"] == ""
    nx, ny = params.sheet_grid(W)
    assert rec["natoms"] == nx * ny
    if schedule == "walls":           # the gap of the walls closes by dmax
        assert rec["X0"] - rec["Xend"] == pytest.approx(0.004, abs=1e-12)
        return
    assert rec["X0"] == W + margin
    if schedule == "linear":
        assert rec["Xend"] == pytest.approx(end * W, rel=1e-14)
    else:
        assert rec["Xend"] == pytest.approx((rec["natoms"] * math.pi / 6.0 / end) ** (1 / 3),
                                            rel=1e-14)


def test_fig4_writes_one_record_per_width(lmp, tmp_path):
    run_lmp([lmp, "-in", str(SOURCE / "examples" / "fig4" / "in.fig4"), "-var", "membrane_dir",
             str(POTENTIALS), "-var", "nrun", "200"], cwd=tmp_path)
    assert [params.read_params(str(tmp_path / f"params.W{W}.txt"))["W"] for W in (8, 12)] == \
        [8.0, 12.0]


def test_the_schedule_has_the_papers_numbers():
    """potentials/schedule.protocol's phi_c and (X - X_c)/X_c of the linear schedule's end are
    membrane.paper's (the LAMMPS and the Python home of the same two numbers)."""
    from membrane import paper
    values, _ = params.index_values(str(POTENTIALS / "schedule.protocol"))
    assert float(values["phic"]) == paper.FIG4["phi_hat_c"]
    assert float(values["epsX"]) == paper.EPS_X
