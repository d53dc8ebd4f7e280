# SPDX-License-Identifier: GPL-2.0-only
"""The Python route (issue 31, item 6): ``./membrane env`` makes the pinned build's LAMMPS
Python module importable with the plugin, and examples/python/quickstart.py drives the
quickstart's quick variant through it in chunks. Checked on its outputs: the chunks follow the
deck's one-run schedule X(t) = X1 + (X0 - X1)(1 - s)^2 to phi_end = 0.70, phi is the solid
fraction of the atoms in the cube, and the numpy values read from fix membrane/box after each
chunk are the numbers the deck's thermo rows print at those steps."""

import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

from membrane.io.thermo import read_thermo

SOURCE = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("MEMBRANE_BUILD_DIR", SOURCE / "build"))
CHUNKS, NSTEPS, W, PHI_END = 10, 600000, 10, 0.70    # the quick variant of in.quickstart


def membrane_env():
    proc = subprocess.run([str(SOURCE / "membrane"), "env"], capture_output=True, text=True,
                          env={**os.environ, "MEMBRANE_BUILD_DIR": str(BUILD)}, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


def test_env_prints_the_variables():
    out = membrane_env()
    names = [line.split("=", 1)[0].split()[1] for line in out.splitlines()]
    assert names == ["PYTHONPATH", "LD_LIBRARY_PATH", "MEMBRANE_PLUGIN", "MEMBRANE_POTENTIALS"]
    plugin = out.split("MEMBRANE_PLUGIN=", 1)[1].split("\n")[0].strip('"')
    assert os.path.isfile(plugin), plugin


@pytest.fixture(scope="module")
def python_run(tmp_path_factory):
    if not (BUILD / "membraneplugin.so").is_file():
        pytest.fail(f"no plugin in {BUILD}: run ./membrane setup")
    out = tmp_path_factory.mktemp("python_route")
    script = (f'eval "$({SOURCE / "membrane"} env)" && /usr/bin/python3 '
              f'{SOURCE / "examples" / "python" / "quickstart.py"} --out {out} '
              f"--chunks {CHUNKS} --nsteps {NSTEPS}")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    proc = subprocess.run(["bash", "-c", script], capture_output=True, text=True, timeout=900,
                          env={**env, "MEMBRANE_BUILD_DIR": str(BUILD)})
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-3000:]
    return out, proc.stdout


def test_the_chunks_follow_the_schedule(python_run):
    out, stdout = python_run
    box = np.loadtxt(out / "box.txt", ndmin=2)
    info = []
    read_thermo(str(out / "log.lammps"), info=info)
    natoms = info[-1]["atoms"]
    steps = box[:, 0]
    np.testing.assert_array_equal(steps, NSTEPS // CHUNKS * np.arange(1, CHUNKS + 1))
    X0, X1 = W + 4.0, (natoms * math.pi / 6.0 / PHI_END) ** (1.0 / 3.0)
    s = steps / NSTEPS
    np.testing.assert_allclose(box[:, 1], X1 + (X0 - X1) * (1.0 - s) ** 2, rtol=1e-12)
    np.testing.assert_allclose(box[:, 11], natoms * math.pi / 6.0 / box[:, 1] ** 3, rtol=1e-12)
    assert box[-1, 11] == pytest.approx(PHI_END, rel=1e-12)
    assert f"{natoms} atoms" in stdout


def test_the_numpy_values_are_the_thermo_rows(python_run):
    out, _ = python_run
    box = np.loadtxt(out / "box.txt", ndmin=2)
    tables = read_thermo(str(out / "log.lammps"))
    rows = {}
    for t in tables:
        for k, step in enumerate(t["Step"]):
            rows[int(step)] = {c: t[c][k] for c in t}
    # f_box[N] is column N of box.txt (column 0 the step); v_balance the last
    for line in box:
        row = rows[int(line[0])]
        for n in (1, 2, 9, 10, 11):
            assert line[n] == pytest.approx(row[f"f_box[{n}]"], rel=1e-7), (n, line[0])
        assert line[-1] == pytest.approx(row["v_balance"], rel=1e-7, abs=1e-7 * abs(line[10]))
