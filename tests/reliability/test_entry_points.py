# SPDX-License-Identifier: GPL-2.0-only
"""build/lmp runs a MEMBRANE deck from -in, from stdin and under mpirun -np 2."""

import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

from conftest import SOURCE, mpirun, run_lmp
from membrane.io.thermo import parse_thermo

DECK = SOURCE / "examples" / "quickstart" / "in.quickstart"
QUICK = ["-var", "quick", "1", "-var", "nrun", "3000",    # flat stage: no contact yet
         "-var", "membrane_dir", str(SOURCE / "potentials")]


@pytest.fixture()
def workdir(tmp_path):
    for item in DECK.parent.iterdir():
        if item.is_file():
            shutil.copy(item, tmp_path)
    return tmp_path


WALL_CLOCK = {"CPULeft", "CPU", "Elapsed_Time"}    # differ between runs by nature


def last_table(stdout):
    tables = parse_thermo(stdout)
    assert tables, "no thermo output"
    return tables[-1]


def test_help_lists_packages(lmp):
    out = run_lmp([lmp, "-h"], cwd=SOURCE).stdout
    installed = out.split("Installed packages:")[1].split("List of individual style options")[0]
    for package in ["PLUGIN", "BPM", "GRANULAR", "MOLECULE", "KSPACE", "EXTRA-FIX"]:
        assert package in installed.split(), package
    assert "MPI v" in out or "Open MPI" in out, "lmp -h does not report an MPI build"


def test_in_stdin_and_mpi_agree(lmp, workdir):
    by_in = last_table(run_lmp([lmp, "-in", DECK.name, *QUICK, "-log", "none"], workdir).stdout)
    by_stdin = last_table(run_lmp([lmp, *QUICK, "-log", "none"], workdir,
                                  stdin=DECK.read_text()).stdout)
    by_mpi = last_table(run_lmp([*mpirun(2), lmp, "-in", DECK.name, *QUICK, "-log", "none"],
                                workdir).stdout)
    assert list(by_in) == list(by_stdin) == list(by_mpi)
    assert len(by_in["Step"]) > 1
    for column in by_in:
        if column in WALL_CLOCK:
            continue
        np.testing.assert_array_equal(by_in[column], by_stdin[column], err_msg=column)
        np.testing.assert_allclose(by_mpi[column], by_in[column], rtol=1e-8, atol=1e-12,
                                   err_msg=column)


def test_plugin_styles_listed(lmp, workdir):
    out = run_lmp([lmp, "-log", "none"], workdir, stdin="plugin list\n").stdout
    assert "membrane/" in out


def test_lmp_finds_the_plugin_beside_itself(lmp, tmp_path):
    """build/lmp names no absolute path of its build folder: copied with the plugin to
    another folder it loads the copy's plugin, copied without it none, and a symbolic link to
    it from elsewhere loads the build folder's (issue 31)."""
    build = pathlib.Path(lmp).resolve().parent
    plugins = sorted(build.glob("*plugin.so"))
    assert plugins, f"no plugin in {build}"
    assert str(build) not in pathlib.Path(lmp).read_text(), "build/lmp names its build folder"
    env = {k: v for k, v in os.environ.items() if k != "LAMMPS_PLUGIN_PATH"}

    def styles(script):
        proc = subprocess.run([str(script), "-log", "none"], cwd=tmp_path, env=env,
                              input="plugin list\n", capture_output=True, text=True, timeout=60)
        assert proc.returncode == 0, f"{script} exited {proc.returncode}\n{proc.stderr[-2000:]}"
        return "membrane/beam" in proc.stdout

    moved = tmp_path / "moved"
    moved.mkdir()
    shutil.copy(lmp, moved / "lmp")
    assert not styles(moved / "lmp"), "a copy without the plugin still loads the build's"
    for plugin in plugins:
        shutil.copy(plugin, moved / plugin.name)
    assert styles(moved / "lmp"), "a copy with the plugin beside it does not load it"
    linked = tmp_path / "bin"
    linked.mkdir()
    (linked / "lmp").symlink_to(lmp)
    (linked / "lmp2").symlink_to(linked / "lmp")    # a link to a link
    assert styles(linked / "lmp") and styles(linked / "lmp2")
