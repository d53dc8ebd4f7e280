#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Drive the quickstart's quick variant from Python: LAMMPS's Python module, the plugin loaded
with ``plugin load``, the run in chunks, and after each chunk fix membrane/box's 13 outputs
and the energy balance's residual read into numpy (doc/python.rst).

    eval "$(./membrane env)"                       # PYTHONPATH, LD_LIBRARY_PATH, MEMBRANE_PLUGIN
    /usr/bin/python3 examples/python/quickstart.py --out /tmp/qs [--chunks 10]

Writes OUT/log.lammps (the deck's thermo rows) and OUT/box.txt: per chunk the step, the 13
values of f_box (X, F, the six wall forces, E_ext, W_ext, phi, contacts, pressure) and
v_balance (potentials/thermo.membrane). The deck runs its set-up with ``-var nrun 0``; the
cube's schedule X(t) is then taken from the step (the deck's ``elapsed`` starts again at 0 with
every ``run`` command), so the chunks follow the one-run schedule.
"""

import argparse
import os
import pathlib
import sys

import numpy as np
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, lammps

HERE = pathlib.Path(__file__).resolve().parent
DECK = HERE.parent / "quickstart" / "in.quickstart"
BOX_OUTPUTS = ["X", "F", "F_xlo", "F_xhi", "F_ylo", "F_yhi", "F_zlo", "F_zhi", "E_ext", "W_ext",
               "phi", "contacts", "pressure"]


def box_outputs(lmp):
    """fix membrane/box's global vector as a numpy array (f_box[1] ... f_box[13])."""
    return np.array([lmp.extract_fix("box", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, i)
                     for i in range(len(BOX_OUTPUTS))])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for log.lammps and box.txt")
    parser.add_argument("--chunks", type=int, default=10, help="run commands (divide nsteps)")
    parser.add_argument("--nsteps", type=int, default=600000, help="the quick schedule's steps")
    parser.add_argument("--plugin", default=os.environ.get("MEMBRANE_PLUGIN"),
                        help="membraneplugin.so (default $MEMBRANE_PLUGIN)")
    parser.add_argument("--potentials", default=os.environ.get(
        "MEMBRANE_POTENTIALS", str(HERE.parents[1] / "potentials")))
    args = parser.parse_args(argv)
    if args.nsteps % 2000 or 200 % args.chunks:
        parser.error("nsteps must be a multiple of 2000 and chunks divide 200 (the deck's "
                     "thermo interval is nsteps/200)")
    if not args.plugin or not os.path.isfile(args.plugin):
        parser.error("no plugin: eval \"$(./membrane env)\" or --plugin build/membraneplugin.so")
    os.makedirs(args.out, exist_ok=True)
    os.chdir(args.out)

    lmp = lammps(cmdargs=["-log", "log.lammps", "-screen", "none", "-nocite",
                          "-var", "quick", "1", "-var", "nsteps", str(args.nsteps),
                          "-var", "nrun", "0", "-var", "membrane_dir", args.potentials])
    lmp.command(f"plugin load {args.plugin}")
    lmp.file(str(DECK))
    # X(t) from the step, not from elapsed (which restarts at 0 with each run command)
    lmp.command("variable Xt equal v_X1+(v_X0-v_X1)*(1.0-step/v_nsteps)^2")
    rows = []
    for _ in range(args.chunks):
        lmp.command(f"run {args.nsteps // args.chunks}")
        rows.append(np.concatenate([[lmp.get_thermo("step")], box_outputs(lmp),
                                    [lmp.extract_variable("balance")]]))
    x = lmp.numpy.extract_atom("x")    # a numpy view of the positions (local atoms)
    extent = np.ptp(x, axis=0)         # used before close(): the view is LAMMPS's memory
    natoms = lmp.get_natoms()
    lmp.close()

    table = np.array(rows)
    np.savetxt("box.txt", table, header=" ".join(["step"] + BOX_OUTPUTS + ["balance"]))
    last = dict(zip(["step"] + BOX_OUTPUTS + ["balance"], table[-1]))
    print(f"{natoms} atoms, extent {extent.round(2)}; at step {last['step']:.0f}: "
          f"X {last['X']:.4f} phi {last['phi']:.4f} F {last['F']:.5g} W_ext {last['W_ext']:.5g} "
          f"|balance|/W_ext {abs(last['balance']) / last['W_ext']:.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
