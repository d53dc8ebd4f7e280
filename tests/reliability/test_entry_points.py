# SPDX-License-Identifier: GPL-2.0-only
"""build/lmp runs a MEMBRANE deck from -in, from stdin and under mpirun -np 2."""

import shutil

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
