"""Shared helpers for tests that run decks through build/lmp."""

import os
import pathlib
import subprocess
import sys

import pytest

SOURCE = pathlib.Path(os.environ.get("MEMBRANE_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
sys.path.insert(0, str(SOURCE / "tools"))

MPI_FLAGS = ["--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader"]


@pytest.fixture(scope="session")
def lmp():
    """Path of build/lmp (the pinned LAMMPS with the plugin on LAMMPS_PLUGIN_PATH)."""
    path = os.environ.get("MEMBRANE_LMP", str(SOURCE / "build" / "lmp"))
    if not os.access(path, os.X_OK):
        pytest.fail(f"{path} is not executable: run ./membrane setup")
    return path


def run_lmp(cmd, cwd, stdin=None, timeout=600):
    """Run a LAMMPS command line in cwd; fail the test with its output if it fails."""
    proc = subprocess.run(cmd, cwd=cwd, input=stdin, capture_output=True, text=True,
                          timeout=timeout)
    if proc.returncode != 0:
        pytest.fail(f"{' '.join(map(str, cmd))} exited {proc.returncode}\n"
                    f"stdout:\n{proc.stdout[-4000:]}\nstderr:\n{proc.stderr[-4000:]}")
    return proc


def mpirun(nprocs):
    """The mpirun prefix for nprocs ranks (root and oversubscription allowed)."""
    return [os.environ.get("MEMBRANE_MPIEXEC", "mpirun"), "-np", str(nprocs), *MPI_FLAGS]
