# SPDX-License-Identifier: GPL-2.0-only
"""examples/run_figure.sh as a long run: checkpoints, a run killed and resumed, stitched figures.

The quick fig6 deck (W = 10, 3e5 steps, the paper's damping) runs twice through run_figure.sh
with checkpoints every 30000 steps: straight, and killed once its second checkpoint exists, then
``--resume``d. What a continuation can promise (doc/restart_and_data.rst): up to the checkpoint
the two runs are the same process history, so every thermo row and dump frame before the
checkpoint's step S is identical; at S the state (positions, the tallies, the energies) is the
file's; after S the continuation differs at round-off level (read_restart sorts the atoms again
and shrink-wraps the box anew, and the damping's first step after a run boundary differs), which
the crumple amplifies. So the test asserts: the same steps in the stitched log and dumps as in
the straight run, nothing twice, identical rows and frames before S, the state at S to
round-off, and a figure made from the stitched outputs.
"""

import json
import os
import signal
import subprocess
import time

import numpy as np
import pytest
from conftest import SOURCE

from membrane.io.dumps import read_header
from membrane.io.thermo import parse_thermo, read_series
from membrane.workflow.runs import restart_step, stitch_logs

RUNNER = SOURCE / "examples" / "run_figure.sh"
CHECKPOINT = 30000
NSTEPS = 300000


def runner(lmp, runs, out, *args, check=True):
    env = dict(os.environ, LMP=lmp, MEMBRANE_RUNS=str(runs), PYTHON="/usr/bin/python3")
    cmd = ["sh", str(RUNNER), "fig6", "quick", "--checkpoint", str(CHECKPOINT),
           "--out", str(out), *args]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} exited {proc.returncode}\n{proc.stderr[-4000:]}")
    return proc


def killed_after_second_checkpoint(lmp, runs, out):
    env = dict(os.environ, LMP=lmp, MEMBRANE_RUNS=str(runs), PYTHON="/usr/bin/python3")
    cmd = ["sh", str(RUNNER), "fig6", "quick", "--checkpoint", str(CHECKPOINT),
           "--out", str(out)]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    second = runs / "fig6-quick" / "restart.b"
    deadline = time.time() + 300
    while not second.exists() and proc.poll() is None and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(0.3)                      # let it run on past the checkpoint
    if proc.poll() is not None:
        pytest.fail("the run ended before it could be killed: make CHECKPOINT smaller")
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


@pytest.fixture(scope="module")
def runs(lmp, tmp_path_factory):
    base = tmp_path_factory.mktemp("runfigure")
    runner(lmp, base / "straight", base / "figs-straight")
    killed_after_second_checkpoint(lmp, base / "resumed", base / "figs-resumed")
    folder = base / "resumed" / "fig6-quick"
    killed_steps = frames(folder / "dump.atoms")[0]
    resumed = runner(lmp, base / "resumed", base / "figs-resumed", "--resume")
    return {"base": base, "straight": base / "straight" / "fig6-quick", "resumed": folder,
            "killed_steps": killed_steps, "stderr": resumed.stderr}


def frames(path):
    """(steps, row lines of each frame) of a text dump, atom or local; the headers are read by
    membrane.io.dumps.read_header (LAMMPS flushes a dump after each frame, so a killed run's
    dump ends at a frame's end)."""
    steps, bodies = [], []
    with open(path, "rb") as handle:
        while (head := read_header(handle, str(path))) is not None:
            steps.append(head.step)
            bodies.append([handle.readline() for _ in range(head.count)])
    return steps, bodies


def resume_step(folder):
    text = (folder / "cmd.txt").read_text()
    marks = [line for line in text.splitlines() if "resuming from restart." in line]
    assert len(marks) == 1, text
    return int(marks[0].split(" at step ")[1].split()[0])


def test_the_run_was_killed_after_its_checkpoint_and_resumed_from_it(runs):
    S = resume_step(runs["resumed"])
    assert S % CHECKPOINT == 0 and S >= 2 * CHECKPOINT, S
    assert max(runs["killed_steps"]) >= S      # the killed run had written frames past S
    assert "from restart." in runs["stderr"] and f"at step {S}" in runs["stderr"]
    assert (runs["resumed"] / "log.resume1.lammps").is_file()
    assert (runs["resumed"] / "finished").is_file()
    # LAMMPS wrote restart.end at the end of the deck: its header says so
    assert restart_step(str(runs["resumed"] / "restart.end")) == NSTEPS


def test_stitched_log_has_the_straight_runs_rows(runs):
    S = resume_step(runs["resumed"])
    mine = read_series(str(runs["resumed"] / "stitched" / "log.lammps"))
    ref = read_series(str(runs["straight"] / "stitched" / "log.lammps"))
    assert list(mine["Step"]) == list(ref["Step"])           # every row once, none missing
    before = ref["Step"] < S
    for c in ref:
        if c in ("CPULeft", "f_favg"):                      # wall time; an average restarts
            continue
        np.testing.assert_array_equal(mine[c][before], ref[c][before], err_msg=c)
    at = int(np.flatnonzero(ref["Step"] == S)[0])
    for c in ("f_box[1]", "f_box[11]", "v_Eb", "v_Es", "f_box[9]", "f_damp", "v_Em",
              "f_box[10]"):
        assert mine[c][at] == pytest.approx(ref[c][at], rel=1e-12, abs=1e-12), c


def test_the_logs_each_stop_where_the_next_goes_on(runs):
    S = resume_step(runs["resumed"])
    text = stitch_logs([str(runs["resumed"] / "log.lammps"),
                        str(runs["resumed"] / "log.resume1.lammps")])
    assert f"cut before step {S}," in text
    tables = parse_thermo(text)
    assert max(tables[0]["Step"]) < S <= min(tables[-1]["Step"])


@pytest.mark.parametrize("dump", ["dump.atoms", "dump.contacts"])
def test_dumps_have_each_frame_once_and_the_same_frames_before_the_checkpoint(runs, dump):
    S = resume_step(runs["resumed"])
    steps, bodies = frames(runs["resumed"] / dump)
    ref_steps, ref_bodies = frames(runs["straight"] / dump)
    assert steps == ref_steps
    for step, body, ref in zip(steps, bodies, ref_bodies):
        if step < S:
            assert body == ref, step
    if dump == "dump.atoms":                 # the frame at S holds the restart file's positions
        k = steps.index(S)
        assert bodies[k] == ref_bodies[k]


def test_a_figure_is_made_from_the_stitched_outputs(runs):
    mine = json.loads((runs["base"] / "figs-resumed" / "fig6" / "fig6.json").read_text())
    ref = json.loads((runs["base"] / "figs-straight" / "fig6" / "fig6.json").read_text())
    assert sorted(mine) == sorted(ref)
    assert (runs["base"] / "figs-resumed" / "fig6" / "log.lammps.gz").is_file()
    assert "resuming from" in (runs["base"] / "figs-resumed" / "fig6" / "cmd.txt").read_text()


def test_resume_of_a_finished_run_only_makes_the_figures(lmp, runs):
    before = (runs["resumed"] / "cmd.txt").read_text()
    proc = runner(lmp, runs["base"] / "resumed", runs["base"] / "figs-again", "--resume")
    assert "has finished" in proc.stderr
    assert (runs["resumed"] / "cmd.txt").read_text() == before
    assert (runs["base"] / "figs-again" / "fig6" / "fig6.json").is_file()


def test_a_second_start_without_resume_is_refused(lmp, runs):
    (runs["resumed"] / "finished").rename(runs["resumed"] / "finished.kept")
    try:
        proc = runner(lmp, runs["base"] / "resumed", runs["base"] / "figs-no", check=False)
    finally:
        (runs["resumed"] / "finished.kept").rename(runs["resumed"] / "finished")
    assert proc.returncode == 1
    assert "has a run already: add --resume" in proc.stderr


def test_seeds_make_an_ensemble_of_the_members_figures(lmp, tmp_path):
    seeds = ["4928459", "11", "22"]
    env = dict(os.environ, LMP=lmp, MEMBRANE_RUNS=str(tmp_path / "runs"),
               PYTHON="/usr/bin/python3")
    cmd = ["sh", str(RUNNER), "fig5", "--seeds", " ".join(seeds), "--out", str(tmp_path / "out")]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-4000:]
    ens = json.loads((tmp_path / "out" / "fig5" / "fig5.json").read_text())
    members = [json.loads((tmp_path / "out" / "fig5" / "seeds" / f"seed-{s}" / "fig5" /
                           "fig5.json").read_text()) for s in seeds]
    assert ens["ensemble"] == {"n": 3, "members": [f"seed-{s}" for s in seeds]}
    # fig5's module draws no curves: no curves file, none named
    assert not (tmp_path / "out" / "fig5" / "curves.json").exists() and "curves" not in ens
    for name, n in ens["numbers"].items():
        values = [m["numbers"][name]["value"] for m in members]
        assert n["values"] == values
        assert n["value"] == pytest.approx(np.mean(values), rel=1e-12)
        assert n["ci"][0] <= n["value"] <= n["ci"][1]
    # the seeds are different runs: their sheets' energies differ
    assert len(set(ens["numbers"]["final W_ext"]["values"])) == 3
    for s in seeds:
        assert (tmp_path / "runs" / f"fig5-quick-seed-{s}" / "finished").is_file()
