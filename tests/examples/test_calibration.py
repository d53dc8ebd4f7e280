"""The calibration's conclusion on a small, cheap sheet (doc/CALIBRATION.md).

The calibration finds that what decides the crumple's stages is the damping against the
compression time, gamma_t * 700/T, not gamma_t or T alone, and that a sheet damped far past its
lowest mode's relaxation keeps the short wrinkles of dynamic buckling and folds sharply, while
the sheet of paper.membrane's gamma_t = 0.5 takes its lowest mode. Both on examples/fig1/in.fig1's
W = 16 sheet (quick variant: X from 18 to 0.70 W), on a schedule of T = 10 (1e5 steps), stopped
at 60% of it:

1. overdamped (gamma_t = 50, 100 against the lowest mode's 2 omega_W = 7.4), the run depends on
   gamma_t / T only: (50, T = 10) and (100, T = 20) give, at the same fraction of the schedule
   (40%), the same dominant wavelength and A/lambda within 10% (measured: 2% on two seeds; the
   underdamped pair (0.5, T = 10) and (1, T = 20) differed by 24%);
2. at gamma_t = 50 on three seeds the dominant wavelength at 40% of the schedule is at most W/2
   and A/lambda at 60% below 0.1, and the lowest p reached is below every one of
   gamma_t = 0.5's, whose sheets have taken their lowest mode (lambda = W, A/lambda > 0.15)
   (measured: lambda 7.3-8.3 against 16.5, A/lambda 0.04-0.08 against 0.20-0.24, lowest p
   0.57-0.72 against 0.87-0.92).
"""

import pytest

from conftest import SOURCE, run_lmp
from membrane.thermo import read_series

W = 16.0
SEEDS = (4928459, 11, 22)


def crumple(lmp, tmp_path_factory, gamma_t, nsteps, seed):
    """The fig1 quick sheet on a schedule of nsteps, stopped at 60% of it: its thermo series."""
    out = tmp_path_factory.mktemp(f"g{gamma_t}-n{nsteps}-s{seed}")
    run_lmp([lmp, "-in", str(SOURCE / "examples" / "fig1" / "in.fig1"),
             "-var", "membrane_dir", str(SOURCE / "potentials"), "-log", "log.lammps",
             "-screen", "none", "-var", "nsteps", str(nsteps),
             "-var", "nstop", str(int(0.6 * nsteps)), "-var", "seed", str(seed),
             "-var", "membrane_gamma_t", str(gamma_t),
             "-var", "membrane_gamma_r", str(gamma_t / 10.0)], cwd=out)
    return read_series(str(out / "log.lammps"))


def at(series, nsteps, fraction, column):
    """The value of a thermo column at a fraction of the schedule (its output there)."""
    rows = [k for k, step in enumerate(series["Step"]) if step == round(fraction * nsteps)]
    assert rows, f"no thermo output at step {fraction * nsteps}"
    return float(series[column][rows[0]])


@pytest.fixture(scope="module")
def runs(lmp, tmp_path_factory):
    return {(g, n, s): crumple(lmp, tmp_path_factory, g, n, s)
            for g, n, seeds in ((50.0, 100000, SEEDS), (0.5, 100000, SEEDS),
                                (100.0, 200000, SEEDS[:2]))
            for s in seeds}


@pytest.mark.parametrize("seed", SEEDS[:2])
def test_overdamped_runs_depend_on_damping_over_time_only(runs, seed):
    a, b = runs[(50.0, 100000, seed)], runs[(100.0, 200000, seed)]
    assert at(a, 100000, 0.4, "c_wrinkle[1]") == pytest.approx(at(b, 200000, 0.4, "c_wrinkle[1]"))
    assert at(a, 100000, 0.4, "c_wrinkle[3]") == pytest.approx(at(b, 200000, 0.4, "c_wrinkle[3]"),
                                                               rel=0.1)


def test_strong_damping_keeps_short_wrinkles_and_folds_sharper(runs):
    strong = [runs[(50.0, 100000, s)] for s in SEEDS]
    weak = [runs[(0.5, 100000, s)] for s in SEEDS]
    for r in strong:
        assert at(r, 100000, 0.4, "c_wrinkle[1]") <= 0.55 * W
        assert at(r, 100000, 0.6, "c_wrinkle[3]") < 0.1
    for r in weak:
        assert at(r, 100000, 0.4, "c_wrinkle[1]") >= 0.95 * W     # the lowest mode
        assert at(r, 100000, 0.6, "c_wrinkle[3]") > 0.15
    assert max(min(r["c_bend[2]"]) for r in strong) < min(min(r["c_bend[2]"]) for r in weak)
