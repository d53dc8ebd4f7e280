# SPDX-License-Identifier: GPL-2.0-only
"""A run split by write_restart / read_restart continues the unsplit run.

The deck tests/reliability/decks/in.quickstart_restart is the quick quickstart crumple (W = 10, the paper's
parameters, same set-up as examples/quickstart/in.quickstart -var quick 1) with the cube's
X(t) written as a function of ``step`` (the quickstart's ``elapsed`` restarts at 0 with each
run) and a faster ramp (nsteps = 1e5 instead of 3e5) so that the sheet is already in contact
with the walls and folding when the run is split at step N = 25000. Thermo is printed with
%.15g every 250 steps; the columns hold atoms, bonds, mass, X, F, phi, wall contacts, E_b
(needs the per-bond references), E_s, E_ext, W_ext (fix membrane/box tally), E_d (fix
membrane/damping tally), E_m, the balance residual, p (compute membrane/bending reference
pairs) and the wrinkle measures (compute membrane/wrinkle reference positions).

What is checked, and why (measured here, 4Feb2025, gcc -O2):

- Without damping (gamma_t = gamma_r = 0), a checkpoint written at step N by the ``restart``
  command during the straight 2N run, continued by read_restart + run N, equals the straight
  run in every printed digit (%.15g) of every column of every row from N to 2N, on 1 rank and
  on 2 ranks.
- A step at which the restart command writes a file is a reneighboring step (LAMMPS forces
  it so that the file holds every atom on its processor, and sorts the atoms when a sort is
  due): the neighbor list and atom order, hence the summation orders of forces and sums, differ
  at round-off level from a step without a file. The runs compared digit for digit therefore
  write their files at the same steps (deck variable checkpoints, on by default): a straight
  run and its continuation both write at 2N, a split run writes at N and 2N like the straight
  run. (Found when a round-off-level change of the beam stiffness made the former versions of
  these comparisons fail: the straight run's file write at N, and at 2N, was the difference.)
- N, then write_restart after the run, then read_restart + N (no files during the runs)
  equals N + N in one process (mode split, no files during the runs) in every printed digit.
- Across rank counts (a 2-rank checkpoint continued on 1 rank and a 1-rank one on 2) the
  continuation agrees with the straight run of the rank count that continues it to round-off
  (other summation orders), amplified by the contacts the same way: CROSS_RTOL over 250 steps.
- With the quickstart's damping, the first damping force after any run boundary comes from the
  full-step velocity (doc/fix_membrane_damping.rst), so "N + N" is not "2N" to the last digit.
  The restart itself adds nothing: read_restart + N equals N + N in one process (mode split)
  in every printed digit except the last digits of the E_d tally (summed in another order);
  against the straight run the difference is the run boundary's, a perturbation of order
  gamma dt^2 |f| / 2m^2 in one force that the contacts amplify: 2e-3 in F after 250 steps,
  O(1) after 500 (DAMPED_RTOL / DAMPED_STEPS). Without damping the run boundary adds nothing
  (N + N in one process equals 2N to all digits, measured).
- The first row after read_restart (step N) equals the straight run's row at step N in every
  digit: E_b (references), W_ext, E_ext, X, E_d and the compute outputs survive the restart.
- write_data + read_data (doc/restart_and_data.rst): atoms, bonds, mass, positions and
  velocities are kept; the beams take the state of the file as their new reference (E_b = 0),
  quaternions are reset, the fix tallies (W_ext, E_d) and the wrinkle reference restart at 0.
"""

import subprocess
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from conftest import SOURCE, mpirun
from membrane.io.thermo import concat_runs, read_thermo

DECK = SOURCE / "tests" / "reliability" / "decks" / "in.quickstart_restart"
N = 25000
COMMON = ["-var", "N", str(N), "-var", "nsteps", "100000", "-var", "thermo", "250",
          "-var", "membrane_dir", str(SOURCE / "potentials")]
UNDAMPED = ["-var", "membrane_gamma_t", "0", "-var", "membrane_gamma_r", "0"]

# measured tolerances (see the module docstring); relative to the largest |value| of each
# column over the window of WINDOW steps after the restart
# (v_balance, a residual of large terms, has the largest relative differences)
WINDOW = 250
CROSS_STEPS = WINDOW
CROSS_RTOL = 1e-10       # measured over 250 steps: 3e-12 (2 -> 1 rank), 4e-12 (1 -> 2 ranks)
DAMPED_STEPS = WINDOW
DAMPED_RTOL = 5e-2       # measured over 250 steps: F 1.7e-3, E_ext 2.1e-3, balance 2.0e-2
TALLY_RTOL = 1e-13       # E_d tally, measured over N steps: 1.5e-14
BALANCE_RTOL = 1e-11     # its effect on the balance residual: 2.8e-12


def lmp_cmd(lmp, nprocs, mode, log, *extra):
    pre = mpirun(nprocs) if nprocs > 1 else []
    return [*pre, lmp, "-in", str(DECK), "-var", "mode", mode, *COMMON, *extra,
            "-log", log, "-screen", "none"]


def run_all(cmds, cwd):
    """Run the commands (lists) two at a time; fail with the output of any that fails."""
    def one(cmd):
        return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)
    with ThreadPoolExecutor(max_workers=2) as pool:
        procs = list(pool.map(one, cmds))
    for cmd, proc in zip(cmds, procs):
        if proc.returncode != 0:
            log = cwd / cmd[cmd.index("-log") + 1]
            tail = log.read_text()[-3000:] if log.exists() else ""
            pytest.fail(f"{' '.join(cmd)} exited {proc.returncode}\n{proc.stdout[-2000:]}"
                        f"\n{proc.stderr[-2000:]}\n{tail}")


def rows(log):
    """The header and the thermo rows of a log as {step: row of floats}, read by
    membrane.io.thermo (a run's first row, which repeats the previous run's last, is dropped)."""
    series = concat_runs(read_thermo(str(log)), source=str(log))
    header = list(series)
    table = np.column_stack([series[h] for h in header])
    return header, {int(row[0]): tuple(row) for row in table}


def differ(header, x, y, skip=()):
    """The columns in which rows x and y differ in any bit: the same as in any printed digit,
    the rows being read from logs written with %.15g (DBL_DIG = 15: distinct strings of 15
    digits are distinct doubles), -0 against 0 included."""
    return [h for h, u, v in zip(header, x, y)
            if h not in skip and np.float64(u).tobytes() != np.float64(v).tobytes()]


@pytest.fixture(scope="module")
def runs(lmp, tmp_path_factory):
    d = tmp_path_factory.mktemp("restart")
    # the straight runs write their checkpoints at step N with the restart command
    run_all([lmp_cmd(lmp, 1, "straight", "s1", *UNDAMPED, "-var", "restart_file", "r1"),
             lmp_cmd(lmp, 1, "first", "f1", *UNDAMPED, "-var", "restart_file", "rf",
                     "-var", "data_file", "data.f1")], d)
    run_all([lmp_cmd(lmp, 2, "straight", "s2", *UNDAMPED, "-var", "restart_file", "r2")], d)
    run_all([lmp_cmd(lmp, 1, "second", "c11", *UNDAMPED, "-var", "restart_file", f"r1.{N}"),
             lmp_cmd(lmp, 1, "second", "c21", *UNDAMPED, "-var", "restart_file", f"r2.{N}")], d)
    run_all([lmp_cmd(lmp, 2, "second", "c22", *UNDAMPED, "-var", "restart_file", f"r2.{N}")], d)
    run_all([lmp_cmd(lmp, 2, "second", "c12", *UNDAMPED, "-var", "restart_file", f"r1.{N}")], d)
    run_all([lmp_cmd(lmp, 1, "split", "s0split", *UNDAMPED, "-var", "checkpoints", "0",
                     "-var", "restart_file", "rs0")], d)
    run_all([lmp_cmd(lmp, 1, "second", "cf1", *UNDAMPED, "-var", "checkpoints", "0",
                     "-var", "restart_file", "rf"),
             lmp_cmd(lmp, 1, "data", "dd1", *UNDAMPED, "-var", "data_file", "data.f1")], d)
    # with the quickstart's damping
    run_all([lmp_cmd(lmp, 1, "straight", "ds1", "-var", "restart_file", "rd"),
             lmp_cmd(lmp, 1, "split", "dsplit", "-var", "restart_file", "rdsplit")], d)
    run_all([lmp_cmd(lmp, 1, "second", "dc1", "-var", "restart_file", f"rd.{N}")], d)
    return d


def second_half(d, a, b):
    """The rows of logs a and b for steps N..2N: (header, rows of a, rows of b), same steps."""
    ha, ra = rows(d / a)
    hb, rb = rows(d / b)
    assert ha == hb
    steps = sorted(s for s in rb if N <= s <= 2 * N)
    assert steps[0] == N and steps[-1] == 2 * N, f"{b}: steps {steps[:2]}..{steps[-2:]}"
    assert all(s in ra for s in steps)
    return ha, [ra[s] for s in steps], [rb[s] for s in steps]


def assert_identical(d, a, b):
    header, ra, rb = second_half(d, a, b)
    for x, y in zip(ra, rb):
        diff = differ(header, x, y)
        assert not diff, f"{a} vs {b} differ at step {x[0]:.0f} in {diff}"


def max_rel_diff(d, a, b, nsteps):
    """Largest |a - b| / max|a| per column over steps N..N+nsteps."""
    header, ra, rb = second_half(d, a, b)
    A = np.array([r for r in ra if r[0] <= N + nsteps])
    B = np.array([r for r in rb if r[0] <= N + nsteps])
    scale = np.maximum(np.abs(A).max(axis=0), 1e-300)
    rel = np.abs(A - B).max(axis=0) / scale
    return dict(zip(header, rel))


@pytest.mark.parametrize("straight,cont", [("s1", "c11"), ("s2", "c22")],
                         ids=["1rank", "2ranks"])
def test_restart_continues_the_straight_run_exactly(runs, straight, cont):
    assert_identical(runs, straight, cont)


def test_state_at_the_restart_step(runs):
    """The first row after read_restart is the straight run's row at step N."""
    header, ra, rb = second_half(runs, "s1", "c11")
    assert not differ(header, ra[0], rb[0])
    row = dict(zip(header, rb[0]))
    # the state is not trivial: the sheet is bent, in contact with the walls, and every tally
    # that would restart at zero if it were lost is far from zero
    assert row["v_Eb"] > 1.0 and row["f_box[10]"] > 1.0 and row["f_box[12]"] > 0
    assert row["c_wrinkle[3]"] > 0.01 and row["f_box[1]"] < N


@pytest.mark.parametrize("straight,cont", [("s2", "c21"), ("s1", "c12")],
                         ids=["2rank_checkpoint_on_1", "1rank_checkpoint_on_2"])
def test_restart_across_rank_counts_to_round_off(runs, straight, cont):
    rel = max_rel_diff(runs, straight, cont, CROSS_STEPS)
    print(cont, {k: f"{v:.1e}" for k, v in rel.items()})
    bad = {k: v for k, v in rel.items() if v > CROSS_RTOL}
    assert not bad, f"{cont} vs {straight} over {CROSS_STEPS} steps: {bad}"


def test_write_restart_after_a_run(runs):
    """N, write_restart, read_restart, N equals N + N in one process, digit for digit (neither
    writes a file during its runs)."""
    assert_identical(runs, "s0split", "cf1")


def test_damped_restart_equals_the_split_run(runs):
    """Same dynamics digit for digit; the E_d tally is summed in another order (the restart
    adds the stored tally to the new run's sum), which shows in its last digits only."""
    header, ra, rb = second_half(runs, "dsplit", "dc1")
    tally = {"f_damp[1]", "f_damp[2]", "v_balance"}
    for x, y in zip(ra, rb):
        diff = differ(header, x, y, skip=tally)
        assert not diff, f"dsplit vs dc1 differ at step {x[0]:.0f} in {diff}"
    rel = max_rel_diff(runs, "dsplit", "dc1", N)
    print("damped split vs restart", {k: f"{v:.1e}" for k, v in rel.items() if v})
    assert max(rel["f_damp[1]"], rel["f_damp[2]"]) <= TALLY_RTOL
    assert rel["v_balance"] <= BALANCE_RTOL


def test_damped_restart_against_the_straight_run(runs):
    rel = max_rel_diff(runs, "ds1", "dc1", DAMPED_STEPS)
    print("damped", {k: f"{v:.1e}" for k, v in rel.items()})
    bad = {k: v for k, v in rel.items() if v > DAMPED_RTOL}
    assert not bad, f"damped restart vs straight over {DAMPED_STEPS} steps: {bad}"


def test_data_file_continuation(runs):
    """What read_data keeps and what it resets (doc/restart_and_data.rst)."""
    header, rs, _ = second_half(runs, "s1", "s1")
    hd, rd = rows(runs / "dd1")
    assert hd == header
    at_n = dict(zip(header, rs[0]))
    first = dict(zip(header, rd[N]))
    for kept in ["Atoms", "Bonds", "v_mass", "f_box[1]", "f_box[11]"]:
        assert first[kept] == at_n[kept], kept
    # positions kept (contacts and wall energy are functions of the positions only)
    assert first["v_Es"] == pytest.approx(at_n["v_Es"], rel=1e-10)
    assert first["f_box[9]"] == pytest.approx(at_n["f_box[9]"], rel=1e-10)
    # velocities and angular velocities kept
    assert first["v_Em"] == pytest.approx(at_n["v_Em"], rel=1e-10)
    # reset: the beams' reference is the state of the file, the tallies start again
    assert at_n["v_Eb"] > 1.0 and abs(first["v_Eb"]) < 1e-20 * at_n["v_Eb"]
    assert first["f_box[10]"] == 0.0 and first["f_damp[1]"] == 0.0
    assert first["c_wrinkle[3]"] == 0.0
