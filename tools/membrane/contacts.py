"""Distributions of sphere-contact energies (Fig. 6 of the paper).

For each snapshot the contact energies E_s = (1/2) Y_s delta^2 (energy units of the deck) of the
touching pairs (E_s > 0) are scaled by their mean, x = E_s/<E_s>, and histogrammed as a
normalised density P(x) (integral 1), compared with the equilibrium (Boltzmann-like) form
P(x) = exp(-x). The paper shows phi = 0.04, 0.37, 0.57, 0.76 and finds no change of shape at
the crossover phi ~ 0.72; (B) the mean contact energy <E_s> against phi with that region marked.
As a number for "same shape": the second moment <x^2> of the scaled energies (2 for exp(-x)).

Inputs: a ``dump local`` file of ``compute pair/local eng`` (one block per snapshot:
``ITEM: TIMESTEP`` / ``ITEM: NUMBER OF ENTRIES`` / ``ITEM: ENTRIES c_pl``; column default
``c_pl``), and the log whose thermo table has ``Step`` and phi (default ``f_box[11]``) at the
same steps (the nearest thermo step is used; the largest step mismatch is reported).

Command line::

    python3 -m membrane.contacts dump.contacts log.lammps --out DIR
        [--column c_pl] [--phi f_box[11]] [--targets 0.04 0.37 0.57 0.76]
"""

from __future__ import annotations

import argparse
import sys
from typing import Dict, List, NamedTuple, Sequence

import numpy as np

from . import thermo
from .common import number, plt, run_cli, save_figure, write_json
from .dumps import read_local_dump

PAPER = {"targets": [0.04, 0.37, 0.57, 0.76], "crossover": 0.72}


class Histogram(NamedTuple):
    x: np.ndarray        # bin centres of E/<E>
    density: np.ndarray  # normalised: sum(density * diff(edges)) = 1
    mean: float          # <E> over E > 0 [energy units]
    edges: np.ndarray


def scaled_histogram(energies, bins: int = 30, xmax: float = 8.0) -> Histogram:
    """Histogram of x = E/<E> over E > 0: ``bins`` equal bins on [0, xmax] and, if any x is
    larger, one wide last bin up to max x; the density integrates to 1."""
    e = np.asarray(energies, float)
    e = e[np.isfinite(e) & (e > 0)]
    if e.size == 0:
        raise ValueError("no contact with positive energy")
    mean = float(e.mean())
    x = e / mean
    top = max(xmax, float(x.max()))
    # uniform bins up to xmax, one wide last bin for the tail so nothing is dropped
    edges = np.linspace(0.0, xmax, bins + 1)
    if top > xmax:
        edges = np.append(edges, top * (1 + 1e-12))
    hist, edges = np.histogram(x, bins=edges, density=True)
    centres = 0.5 * (edges[1:] + edges[:-1])
    return Histogram(centres, hist, mean, edges)


def snapshots(dump: str, log: str, column: str = "c_pl", phi_col: str = "f_box[11]",
              allow_incomplete: bool = False) -> List[Dict]:
    """Per snapshot: step, phi (from the thermo row at the nearest step), energies."""
    frames = read_local_dump(dump)
    table = thermo.read_series(log, allow_incomplete=allow_incomplete)
    steps = np.asarray(thermo.column(table, "Step", log))
    phis = np.asarray(thermo.column(table, phi_col, log))
    out = []
    for f in frames:
        k = int(np.argmin(np.abs(steps - f.step)))
        e = f[column] if column in f.columns or len(f.columns) != 1 else \
            next(iter(f.columns.values()))
        out.append({"step": f.step, "phi": float(phis[k]), "mismatch": int(abs(steps[k] - f.step)),
                    "energies": np.asarray(e, float)})
    return out


def analyse(snaps: List[Dict], targets: Sequence[float] = PAPER["targets"], bins: int = 30):
    rows = []
    for s in snaps:
        e = s["energies"][s["energies"] > 0]
        row = {"step": s["step"], "phi": s["phi"], "contacts": int(e.size),
               "mean": float(e.mean()) if e.size else np.nan,
               "total": float(e.sum())}
        row["second_moment"] = float(np.mean((e / e.mean()) ** 2)) if e.size else np.nan
        rows.append(row)
    chosen = []
    usable = [k for k, r in enumerate(rows) if r["contacts"] >= 10]
    for t in targets:
        if not usable:
            break
        k = min(usable, key=lambda j: abs(rows[j]["phi"] - t))
        x, h, m, _ = scaled_histogram(snaps[k]["energies"], bins=bins)
        chosen.append({"target": t, "index": k, "phi": rows[k]["phi"], "step": rows[k]["step"],
                       "x": x, "density": h, "mean": m, "contacts": rows[k]["contacts"],
                       "second_moment": rows[k]["second_moment"]})
    return rows, chosen


def figure(rows, chosen, out, name="fig6", inputs=None, max_mismatch=0):
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for c in chosen:
        ok = c["density"] > 0
        a.semilogy(c["x"][ok], c["density"][ok], "o-", ms=3,
                   label=f"φ = {c['phi']:.2f} ({c['contacts']} contacts)")
    xs = np.linspace(0, 8, 100)
    a.semilogy(xs, np.exp(-xs), "k--", label=r"$\exp(-E_s/\langle E_s\rangle)$")
    a.set_xlabel(r"$E_s/\langle E_s\rangle$ (dimensionless)")
    a.set_ylabel("probability density (normalised)")
    a.set_title("(A) distributions of contact energies")
    a.legend(fontsize=7)
    phi = np.array([r["phi"] for r in rows])
    mean = np.array([r["mean"] for r in rows])
    ok = np.isfinite(mean) & (mean > 0)
    b.semilogy(phi[ok], mean[ok], ".-", ms=4)
    b.axvspan(PAPER["crossover"] - 0.01, PAPER["crossover"] + 0.01, color="orange", alpha=0.3,
              label="crossover φ ≈ 0.72")
    b.set_xlabel(r"solid volume fraction $\phi$ (dimensionless)")
    b.set_ylabel(r"mean contact energy $\langle E_s\rangle$ [energy units]")
    b.set_title(r"(B) $\langle E_s\rangle$ against $\phi$")
    b.legend(fontsize=7)
    fig.tight_layout()
    paths = save_figure(fig, out, name)
    numbers = {}
    for c in chosen:
        numbers[f"<x²> at φ = {c['phi']:.2f} (target {c['target']})"] = number(
            c["second_moment"], paper=2.0, note="2 for exp(-x)")
    data = {"figure": name, "inputs": {**(inputs or {}), "snapshots": len(rows),
                                      "max_step_mismatch": max_mismatch},
            "numbers": numbers, "fits": {},
            "histograms": [{k: c[k] for k in ("target", "phi", "step", "x", "density", "mean",
                                               "contacts")} for c in chosen],
            "series": rows, "files": paths, "notes": []}
    if max_mismatch:
        data["notes"].append(f"dump steps matched to thermo steps up to {max_mismatch} apart")
    write_json(data, out, name)
    return data


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump", help="dump local file of compute pair/local eng")
    parser.add_argument("log", help="LAMMPS log with Step and phi")
    parser.add_argument("--column", default="c_pl")
    parser.add_argument("--phi", default="f_box[11]")
    parser.add_argument("--targets", nargs="+", type=float, default=PAPER["targets"])
    parser.add_argument("--bins", type=int, default=30)
    parser.add_argument("--out", default=".")
    parser.add_argument("--name", default="fig6")
    parser.add_argument("--allow-incomplete", action="store_true")
    args = parser.parse_args(argv)

    def body():
        snaps = snapshots(args.dump, args.log, args.column, args.phi, args.allow_incomplete)
        rows, chosen = analyse(snaps, args.targets, args.bins)
        mm = max((s["mismatch"] for s in snaps), default=0)
        data = figure(rows, chosen, args.out, args.name,
                      {**thermo.log_inputs(args.log), "dump": args.dump}, mm)
        for k, v in data["numbers"].items():
            print(f"{k}: {v['value']}")

    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
