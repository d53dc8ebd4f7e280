# SPDX-License-Identifier: GPL-2.0-only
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
   0.57-0.72 against 0.87-0.92);
3. the sharp folds (p < 0.6) of the paper's beams (h = d) are the sheet's free edge folding
   against the walls: at gamma_t = 50, on the whole schedule (to X = 0.70 W), no interior site
   (six bonded partners) gets below 0.6 on any of three seeds, while with beams half as thick
   (h = 0.5 d) interior sites do on every seed (measured: 7-15 at most, from X = 0.89-0.93 W;
   doc/CALIBRATION.md, "Edge folds and interior folds").
"""

import pytest

from conftest import SOURCE, run_lmp
from membrane.io.thermo import read_series

W = 16.0
SEEDS = (4928459, 11, 22)


def crumple(lmp, tmp_path_factory, gamma_t, nsteps, seed, stop=0.6, h=1.0):
    """The fig1 quick sheet on a schedule of nsteps, stopped at `stop` of it, with dump.shape
    (every nsteps/20 steps): its thermo series, and its folder."""
    out = tmp_path_factory.mktemp(f"g{gamma_t}-n{nsteps}-s{seed}-h{h}")
    run_lmp([lmp, "-in", str(SOURCE / "examples" / "fig1" / "in.fig1"),
             "-var", "membrane_dir", str(SOURCE / "potentials"), "-log", "log.lammps",
             "-screen", "none", "-var", "nsteps", str(nsteps),
             "-var", "nstop", str(int(stop * nsteps)), "-var", "seed", str(seed),
             "-var", "membrane_gamma_t", str(gamma_t), "-var", "membrane_h", str(h),
             "-var", "ndump", str(nsteps // 20),
             "-var", "membrane_gamma_r", str(gamma_t / 10.0)], cwd=out)
    series = read_series(str(out / "log.lammps"))
    series["folder"] = str(out)
    return series


def at(series, nsteps, fraction, column):
    """The value of a thermo column at a fraction of the schedule (its output there)."""
    rows = [k for k, step in enumerate(series["Step"]) if step == round(fraction * nsteps)]
    assert rows, f"no thermo output at step {fraction * nsteps}"
    return float(series[column][rows[0]])


@pytest.fixture(scope="module")
def runs(lmp, tmp_path_factory):
    # (gamma_t, nsteps, seed, h), run to 60% of the schedule, or all of it (stop 1)
    plan = [((g, n, s, 1.0), stop) for g, n, seeds, stop in
            ((50.0, 100000, SEEDS, 1.0), (0.5, 100000, SEEDS, 0.6), (100.0, 200000, SEEDS[:2], 0.6))
            for s in seeds]
    plan += [((50.0, 100000, s, 0.5), 1.0) for s in SEEDS]
    return {key: crumple(lmp, tmp_path_factory, *key[:3], stop=stop, h=key[3])
            for key, stop in plan}


@pytest.mark.parametrize("seed", SEEDS[:2])
def test_overdamped_runs_depend_on_damping_over_time_only(runs, seed):
    a, b = runs[(50.0, 100000, seed, 1.0)], runs[(100.0, 200000, seed, 1.0)]
    assert at(a, 100000, 0.4, "c_wrinkle[1]") == pytest.approx(at(b, 200000, 0.4, "c_wrinkle[1]"))
    assert at(a, 100000, 0.4, "c_wrinkle[3]") == pytest.approx(at(b, 200000, 0.4, "c_wrinkle[3]"),
                                                               rel=0.1)


def test_strong_damping_keeps_short_wrinkles_and_folds_sharper(runs):
    strong = [runs[(50.0, 100000, s, 1.0)] for s in SEEDS]
    weak = [runs[(0.5, 100000, s, 1.0)] for s in SEEDS]
    for r in strong:
        assert at(r, 100000, 0.4, "c_wrinkle[1]") <= 0.55 * W
        assert at(r, 100000, 0.6, "c_wrinkle[3]") < 0.1
    for r in weak:
        assert at(r, 100000, 0.4, "c_wrinkle[1]") >= 0.95 * W     # the lowest mode
        assert at(r, 100000, 0.6, "c_wrinkle[3]") > 0.15
    # over the same 60% of the schedule (the strong runs go on to its end)
    steps = [k for k, step in enumerate(strong[0]["Step"]) if step <= 60000]
    lowest = [min(r["c_bend[2]"][k] for k in steps) for r in strong]
    assert max(lowest) < min(min(r["c_bend[2]"]) for r in weak)


def test_sharp_folds_inside_the_sheet_need_thinner_beams(runs):
    from membrane.workflow.calibration import shape
    for s in SEEDS:
        thick = shape(runs[(50.0, 100000, s, 1.0)]["folder"])
        thin = shape(runs[(50.0, 100000, s, 0.5)]["folder"])
        assert thick["X"][-1] == pytest.approx(0.70 * W, abs=0.05)    # the whole schedule
        assert max(thick["low_p_edge"]) > 0, s          # the edge does fold sharply
        assert max(thick["low_p_interior"]) == 0, s     # the interior does not
        assert max(thin["low_p_interior"]) >= 3, s
