# SPDX-License-Identifier: GPL-2.0-only
"""Synthetic LAMMPS outputs with known answers, for the tests of tools/membrane."""

from __future__ import annotations

import numpy as np

W_PAPER = 23.4


def log_text(columns, rows, runs=1, atoms=100, steps_per_run=None, truncate=False, norm="no"):
    """A LAMMPS-like log: ``rows`` split into ``runs`` tables, each closed by ``Loop time``;
    the last row of one run is repeated as the first row of the next (as LAMMPS does).
    ``norm``: the value of the echoed ``thermo_modify norm`` line (None: no such line, so the
    log's thermo output is normalised, the default of ``units lj``)."""
    rows = np.asarray(rows, float)
    parts = np.array_split(np.arange(len(rows)), runs)
    out = ["LAMMPS (4 Feb 2025)", "units lj", "atom_style bpm/sphere"]
    if norm is not None:
        out.append(f"thermo_modify norm {norm} flush yes")
    for k, idx in enumerate(parts):
        if k > 0:
            idx = np.concatenate([[parts[k - 1][-1]], idx])
        out.append(f"run {steps_per_run or 1000}")
        out.append("Per MPI rank memory allocation (min/avg/max) = 4 | 4 | 4 Mbytes")
        out.append("   " + "   ".join(columns))
        for i in idx:
            out.append("   " + "   ".join(f"{v:.12g}" for v in rows[i]))
        if truncate and k == len(parts) - 1:
            return "\n".join(out) + "\n"
        out.append(f"Loop time of 1.5 on 2 procs for {steps_per_run or 1000} steps with "
                   f"{atoms} atoms")
        out.append("")
    out.append("Total wall time: 0:00:03")
    return "\n".join(out) + "\n"


def energy_log(residual=0.0, n=60, runs=3):
    """Columns of fix box, damping etc. with W_ext = sum of terms + residual*W_ext."""
    t = np.linspace(0, 1, n)
    Eb = 2 * t ** 2
    Es = 5 * t ** 4
    Eext = t ** 3
    Ed = 3 * t
    ke = 0.1 * np.sin(np.pi * t) ** 2
    rke = 0.05 * t
    W = (Eb + Es + Eext + Ed + ke + rke) / (1 - residual)
    steps = np.arange(n) * 100
    cols = ["Step", "ebond", "evdwl", "f_box[9]", "f_damp", "ke", "c_rke", "f_box[10]"]
    rows = np.column_stack([steps, Eb, Es, Eext, Ed, ke, rke, W])
    return log_text(cols, rows, runs=runs, atoms=1800)


def stiffness_rows(W=40.0, Ys=1e7, Xc=20.0, p=-1.85, eps_sat=0.03, C=1e-4, n=200, noise=0.02,
                   seed=1, phi_hat=0.76):
    """(X, F, phi): F/(Ys W) = C eps^p for eps > eps_sat and slower (eps^-0.3) below."""
    rng = np.random.default_rng(seed)
    eps = np.logspace(np.log10(1.8), np.log10(0.004), n)
    y = np.where(eps > eps_sat, C * eps ** p, C * eps_sat ** p * (eps / eps_sat) ** -0.3)
    y = y * np.exp(rng.normal(0, noise, n))
    X = Xc * (1 + eps)
    phi = phi_hat / (1 + eps) ** 3
    F = y * Ys * W
    return X, F, phi


def stiffness_log(**kw):
    X, F, phi = stiffness_rows(**kw)
    n = len(X)
    steps = np.arange(n) * 1000
    cols = ["Step", "f_box[1]", "f_box[2]", "f_box[11]"]
    return log_text(cols, np.column_stack([steps, X, F, phi]), runs=2, atoms=1800)


def wrinkle_log(W=W_PAPER, stop=6.0, n=80, noise=0.01, seed=2):
    """A/lambda = (1/pi) sqrt(Delta/W) up to Delta = stop, then constant."""
    rng = np.random.default_rng(seed)
    delta = np.linspace(0, 10, n)
    ratio = np.where(delta <= stop, np.sqrt(delta / W), np.sqrt(stop / W)) / np.pi
    ratio = ratio * (1 + rng.normal(0, noise, n))
    lam = np.full(n, 4.0)
    A = ratio * lam
    ext = W - delta
    steps = np.arange(n) * 500
    cols = ["Step", "c_wr[1]", "c_wr[2]", "c_wr[3]", "c_wr[4]", "c_wr[5]"]
    return log_text(cols, np.column_stack([steps, lam, A, ratio, ext, np.full(n, W)]), runs=2,
                    atoms=600)


def local_dump_text(blocks, column="c_pl"):
    """``dump local`` text: ``blocks`` = [(step, energies), ...]."""
    out = []
    for step, e in blocks:
        out += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ENTRIES", str(len(e)),
                "ITEM: BOX BOUNDS ff ff ff", "-10 10", "-10 10", "-10 10",
                f"ITEM: ENTRIES {column}"]
        out += [f"{v:.10g}" for v in e]
    return "\n".join(out) + "\n"


def contact_files(tmp_path, phis=(0.04, 0.37, 0.57, 0.76), n=4000, seed=3):
    """A local dump with exponential energies (some zero entries) and a log with phi."""
    rng = np.random.default_rng(seed)
    blocks = []
    for k, phi in enumerate(phis):
        e = rng.exponential(1e-3 * (1 + 10 * phi), n)
        e[: n // 10] = 0.0  # pairs in the neighbour list that do not touch
        blocks.append(((k + 1) * 1000, e))
    dump = tmp_path / "dump.contacts"
    dump.write_text(local_dump_text(blocks))
    steps = np.arange(0, len(phis) + 1) * 1000
    phi_col = np.concatenate([[0.01], phis])
    log = tmp_path / "log.lammps"
    log.write_text(log_text(["Step", "f_box[11]"], np.column_stack([steps, phi_col])))
    return dump, log


def atom_dump_text(frames, columns=("id", "type", "x", "y", "z", "c_bend", "c_eb", "c_es"),
                   boundary="ff ff ff", bounds=("-30 30",) * 3):
    """``dump custom`` text: ``frames`` = [(step, 2d array of rows), ...]; ``boundary`` the
    flags of the BOX BOUNDS line (with "xy xz yz" first for a triclinic box), ``bounds`` its
    three lines."""
    out = []
    for step, rows in frames:
        out += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
                f"ITEM: BOX BOUNDS {boundary}", *bounds,
                "ITEM: ATOMS " + " ".join(columns)]
        out += [" ".join(f"{v:.8g}" for v in r) for r in rows]
    return "\n".join(out) + "\n"


def ridge_dump(tmp_path, n=20, seed=4):
    """Two snapshots of an n x n sheet: flat, then one with a diagonal ridge where p is low
    and E_b, E_s are high (in a scrambled atom order)."""
    rng = np.random.default_rng(seed)
    ids = np.arange(1, n * n + 1)
    gx, gy = np.meshgrid(np.arange(n, dtype=float), np.arange(n, dtype=float))
    x, y = gx.ravel(), gy.ravel()
    flat = np.column_stack([ids, np.ones_like(x), x, y, 0 * x, np.ones_like(x), 0 * x, 0 * x])
    ridge = np.abs(x - y) <= 1
    p = np.where(ridge, 0.3 + 0.2 * rng.random(x.size), 0.95 + 0.05 * rng.random(x.size))
    eb = np.where(ridge, 1.0 + rng.random(x.size), 0.1 * rng.random(x.size))
    es = np.where(ridge, 1.0 + rng.random(x.size), 0.05 * rng.random(x.size))
    z = np.where(ridge, 1.0, 0.0)
    bent = np.column_stack([ids, np.ones_like(x), x * 0.9, y * 0.9, z, p, eb, es])
    order = rng.permutation(x.size)
    path = tmp_path / "dump.ridges"
    path.write_text(atom_dump_text([(0, flat), (4000, bent[order])]))
    return path, ridge


DATA_FILE = """LAMMPS data file via write_data, version 4 Feb 2025, timestep = 0, units = lj

4 atoms
1 atom types
3 bonds
1 bond types

-5 5 xlo xhi
-5 5 ylo yhi
-5 5 zlo zhi

PairIJ Coeffs # membrane/contact

1 1 10000000 1

Bond Coeffs # membrane/beam

1 5000 0.3333

Atoms # bpm/sphere

1 1 1 1 1.909859317 0 0 0 0 0 0
3 1 1 1 1.909859317 2 0 0 0 0 0
2 1 1 1 1.909859317 1 0 0 0 0 0
4 2 1 0.5 1.909859317 0.5 0.866 0 0 0 0

Velocities

1 0 0 0 0 0 0
2 0 0 0 0 0 0
3 0 0 0 0 0 0
4 0 0 0 0 0 0

Bonds

1 1 1 2
2 1 2 3
3 1 2 4
"""


def capture_figures(monkeypatch, module):
    """The figures that ``module``'s save_figure writes, drawn and kept (a list that fills as
    they are saved), for the picture tests that read the drawn objects."""
    kept = []
    original = module.save_figure

    def save(fig, out, name):
        fig.canvas.draw()
        kept.append(fig)
        return original(fig, out, name)

    monkeypatch.setattr(module, "save_figure", save)
    return kept
