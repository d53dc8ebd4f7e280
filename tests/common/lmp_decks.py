# SPDX-License-Identifier: GPL-2.0-only
"""Helpers for the pytest tests that run decks through build/lmp (tests/examples and
tests/reliability; their conftest.py makes them importable as `from conftest import ...`)."""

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


def run_example(lmp, fig, cwd, timeout=900, extra=()):
    """Run the quick variant of examples/<fig>/in.<fig> in cwd (log.lammps) with the
    repository's potentials and the ``extra`` arguments; returns the finished process (fails
    the test if LAMMPS fails)."""
    deck = SOURCE / "examples" / fig / f"in.{fig}"
    return run_lmp([lmp, "-in", str(deck), "-var", "membrane_dir", str(SOURCE / "potentials"),
                    "-log", "log.lammps", *extra], cwd=cwd, timeout=timeout)


def example_thermo(lmp, tmp_path_factory, fig):
    """Run the quick deck of examples/<fig> in a fresh directory: (directory, its last thermo
    table)."""
    from membrane.io.thermo import read_thermo
    out = tmp_path_factory.mktemp(fig)
    run_example(lmp, fig, out)
    return out, read_thermo(str(out / "log.lammps"))[-1]


def figure_root(tmp_path_factory, fig):
    """A root laid out like examples/ for membrane.figures.make: <root>/<fig>/results (returned as
    the second value) and the figure's analysis*.json next to it."""
    import shutil
    root = tmp_path_factory.mktemp(f"{fig}root")
    out = root / fig / "results"
    out.mkdir(parents=True)
    for cfg in (SOURCE / "examples" / fig).glob("analysis*.json"):
        shutil.copy(cfg, root / fig)
    return root, out


def assert_force_rises(force, min_touching, factor=100.0, what=""):
    """The wall force of a crumple rises: the median of its last 5% of rows is more than
    factor times the median of the first 10% of the rows with the sheet on the walls."""
    import numpy as np
    touching = np.nonzero(force > 0)[0]
    assert len(touching) > min_touching, f"{what}: only {len(touching)} rows with contact"
    early = np.median(force[touching[: len(touching) // 10]])
    late = np.median(force[-len(force) // 20:])
    assert late > factor * early, f"{what}: F rose only {late / early:.3g}x"


def mpirun(nprocs):
    """The mpirun prefix for nprocs ranks (root and oversubscription allowed)."""
    return [os.environ.get("MEMBRANE_MPIEXEC", "mpirun"), "-np", str(nprocs), *MPI_FLAGS]


def assert_energy_balance(t, tol=0.02):
    """W_ext = E_b + E_s + E_ext + E_d + E_m (+ E_p where the deck prints v_Ep) in a thermo
    table of the quickstart/figure decks: the printed residual v_balance is that difference,
    and it stays below tol * final W_ext."""
    import numpy as np
    wext = t["f_box[10]"]
    terms = t["v_Eb"] + t["v_Es"] + t["f_box[9]"] + t["f_damp"] + t["v_Em"]
    if "v_Ep" in t:
        terms = terms + t["v_Ep"]
    np.testing.assert_allclose(wext - terms, t["v_balance"], rtol=1e-6, atol=1e-6 * wext.max())
    assert wext[-1] > 0
    assert np.abs(t["v_balance"]).max() < tol * wext[-1]


def assert_balance_at_every_row(t, tol=0.01, floor=1.0):
    """The energy balance closes at every thermo row: |W_ext - sum E| <= tol max(W_ext, floor),
    the criterion of the quickstart (issue 31, item 11), and the deck's printed relative
    residual v_balance_rel (potentials/thermo.membrane: v_balance / W_ext with W_ext floored at
    1 energy unit) is that ratio. The floor only covers the rows before the walls first touch
    the sheet, where W_ext = 0 and v_balance is round-off (|v_balance| < 1e-21 in the quick
    quickstart; its first row with a contact has W_ext ~ 4e2). Returns the largest |ratio|."""
    import numpy as np
    assert_energy_balance(t, tol=tol)    # v_balance is W_ext minus the printed energies
    wext, bal = t["f_box[10]"], t["v_balance"]
    scale = np.maximum(wext, floor)
    np.testing.assert_allclose(t["v_balance_rel"], bal / scale, rtol=1e-6, atol=1e-300)
    assert np.count_nonzero(wext > floor) > len(wext) // 2, "the walls did work on few rows"
    rel = np.abs(bal) / scale
    worst = int(np.argmax(rel))
    assert rel[worst] <= tol, (f"|W_ext - sum E|/W_ext = {rel[worst]:.3%} > {tol:.0%} at step "
                               f"{t['Step'][worst]:.0f} (W_ext {wext[worst]:.4g})")
    return float(rel[worst])


def assert_frames_the_sheet(png, min_span=0.6, margin=0.02):
    """A picture of write_dump image (white background) shows the whole sheet, large: the
    non-background pixels span at least min_span of the picture along its longer side, and
    none lies within margin of an edge (nothing of the sheet is cut off)."""
    import matplotlib.image as mpimg
    import numpy as np
    rgb = mpimg.imread(str(png))[..., :3]
    sheet = (rgb < 0.9).any(axis=2)
    ys, xs = np.nonzero(sheet)
    assert xs.size, f"{png}: no sheet in the picture"
    h, w = sheet.shape
    span = max((xs.max() - xs.min() + 1) / w, (ys.max() - ys.min() + 1) / h)
    assert span >= min_span, f"{png}: the sheet spans only {span:.2f} of the picture"
    inside = (xs.min() >= margin * w and xs.max() < (1 - margin) * w and
              ys.min() >= margin * h and ys.max() < (1 - margin) * h)
    assert inside, (f"{png}: the sheet is cut off at the edge (pixels x {xs.min()}-{xs.max()}, "
                    f"y {ys.min()}-{ys.max()} of {w} x {h})")
