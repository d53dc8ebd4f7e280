# SPDX-License-Identifier: GPL-2.0-only
"""The rate scan of issue 28 (item 4, dynamic half): F(phi) of the fig6 deck at several rates.

Each run is one folder (``doc/calibration/ratescan/run.sh NAME ...``) holding ``args.txt`` (the
run's ``-var`` arguments), ``cmd.txt`` (every exact lmp command line with its wall time) and the
logs (``log.lammps``, ``log.resume<K>.lammps``), which are joined with
:func:`membrane.workflow.runs.folder_series` (a continuation's rows replace the earlier log's from its
restart step on) and read with :mod:`membrane.io.thermo`.

Per run: gamma_t, gamma_r, h (the ``-var`` arguments, else the values of the set the deck
included: ``calibrated.membrane``, then ``paper.membrane``, read from the files), nsteps, the
rate gamma_t * 700 / T (T = nsteps * dt), phi (f_box[11]), F/(Y_s W) with F = f_favg (the deck's
``fix ave/time`` of the wall force f_box[2] over each thermo interval, the column fig. 4 reads)
and F_inst (f_box[2] at the row), Y_s = membrane_Ys of ``paper.membrane``, and the dissipated
fraction (E_d(phi_b) - E_d(phi_a)) / (W_ext(phi_b) - W_ext(phi_a)) over phi 0.02-0.3
(E_d = f_damp, W_ext = f_box[10], both linearly interpolated in phi), wall_s (the sum of the
runs' wall times in cmd.txt), the LAMMPS loop time and cpu_s (loop time times LAMMPS's "% CPU
use", for the runs that closed).

Outputs in --out: ratescan.json, ratescan.png/.svg, table.md (the README's table), and with
--logs logs/NAME.log.lammps.gz and logs/NAME.cmd.txt.

Command line::

    python3 -m membrane.workflow.ratescan [--runs ~/.cache/membrane/ratescan] [--out doc/calibration/ratescan]
        [--potentials potentials] [--logs] [--running] [NAME ...]
"""

from __future__ import annotations

import argparse
import gzip
import json
import os
import pathlib
import re
import shlex
from typing import Dict, List, Optional, Sequence

import numpy as np

from ..io import thermo
from ..io.params import set_number, set_values
from ..paper import T as T_PAPER
from . import runs
from ..io.output import finish_axes, plt, run_cli, save_figure, to_jsonable

PHI_POINTS = (0.05, 0.1, 0.3, 0.6)
DISSIPATION_WINDOW = (0.02, 0.3)
F_COLUMN, F_INST_COLUMN, PHI_COLUMN = "f_favg", "f_box[2]", "f_box[11]"
ED_COLUMN, WEXT_COLUMN, LONG_BEAMS_COLUMN = "f_damp", "f_box[10]", "c_strain[4]"
EM_COLUMN = "v_Em"                      # kinetic energy, translations and rotations
BALANCE_COLUMN = "v_balance"            # W_ext - (E_b + E_s + E_ext + E_d + E_m)


def command_vars(args: Sequence[str]) -> Dict[str, str]:
    """``-var NAME VALUE`` pairs of a command line."""
    out = {}
    for k, word in enumerate(args):
        if word in ("-var", "-v") and k + 2 < len(args):
            out[args[k + 1]] = args[k + 2]
    return out


def read_cmd(folder: str) -> Dict[str, object]:
    """The first lmp command line of a run folder's cmd.txt, its continuations, the sum of the
    wall times and whether the last command ended with exit code 0."""
    with open(os.path.join(folder, "cmd.txt"), encoding="utf-8") as handle:
        lines = handle.read().splitlines()
    cmds = [line[len("cmd: "):] for line in lines if line.startswith("cmd: ")]
    ends = [line for line in lines if line.startswith("end: ")]
    wall = [int(m.group(1)) for m in (re.search(r"wall_s (\d+)", e) for e in ends) if m]
    rc = [int(m.group(1)) for m in (re.search(r" rc (\d+)", e) for e in ends) if m]
    return {"cmd": cmds[0] if cmds else None, "continuations": cmds[1:],
            "wall_s": sum(wall) if wall else None,
            "ended": len(ends) == len(cmds) and bool(rc) and rc[-1] == 0,
            "stopped": len(ends) == len(cmds)}


def interp(phi: np.ndarray, y: np.ndarray, at: float) -> Optional[float]:
    """y at phi = ``at`` (linear; None outside the rows' phi range)."""
    if phi.size == 0 or at < phi.min() or at > phi.max():
        return None
    order = np.argsort(phi, kind="stable")
    return float(np.interp(at, phi[order], y[order]))


def window_median(phi: np.ndarray, y: np.ndarray, at: float, half: float = 0.1) -> Optional[float]:
    """Median of y over the rows with phi within (1 +- half) * ``at`` (None if there is none)."""
    keep = (phi >= (1 - half) * at) & (phi <= (1 + half) * at)
    return float(np.median(y[keep])) if np.any(keep) else None


def geomean(phi: np.ndarray, y: np.ndarray, lo: float, hi: float) -> Optional[float]:
    """Geometric mean of the positive y over the rows with lo <= phi <= hi (the rows are evenly
    spaced in t, not in phi; None if the run did not cover the window)."""
    keep = (phi >= lo) & (phi <= hi) & (y > 0)
    if phi.size == 0 or phi.max() < hi or not np.any(keep):
        return None
    return float(np.exp(np.mean(np.log(y[keep]))))


def dissipated_fraction(phi: np.ndarray, Ed: np.ndarray, Wext: np.ndarray,
                        window: Sequence[float] = DISSIPATION_WINDOW) -> Optional[float]:
    """Delta E_d / Delta W_ext between phi = window[0] and window[1] (None if not reached)."""
    lo, hi = window
    vals = [interp(phi, v, at) for v in (Ed, Wext) for at in (lo, hi)]
    if any(v is None for v in vals):
        return None
    ed_lo, ed_hi, w_lo, w_hi = vals
    return (ed_hi - ed_lo) / (w_hi - w_lo) if w_hi != w_lo else None


# the quasi-static curve (issue 28, item 2) beside the dynamic runs of the same h: a table of
# stages at rest (examples/fig6 -var protocol quasistatic), file name -> h
QS_FILES = {"quasistatic-W24-h0.5.txt": 0.5}
QS_WINDOW = (0.05, 0.6)       # the window of issue 28's criterion
QS_TOLERANCE = 0.2            # F within 20 % of F_qs
QS_SAMPLES = 24               # phi points, evenly spaced in log phi over the window
QS_SMOOTH = 0.05              # dynamic F: median over phi within (1 +- QS_SMOOTH) of the point


def read_quasistatic(path: str, Ys: float, W: float) -> Dict[str, np.ndarray]:
    """The stages of a quasi-static table (header ``# stage step X phi F ...``): phi and
    F/(Y_s W) of the stages with F > 0, sorted by phi."""
    with open(path, encoding="utf-8") as handle:
        names = handle.readline().lstrip("#").split()
        rows = np.loadtxt(handle, ndmin=2)
    phi, F = rows[:, names.index("phi")], rows[:, names.index("F")] / (Ys * W)
    keep = F > 0
    order = np.argsort(phi[keep])
    return {"phi": phi[keep][order], "F_over_YsW": F[keep][order]}


def against_quasistatic(run: Dict[str, object], qs: Dict[str, np.ndarray],
                        window: Sequence[float] = QS_WINDOW) -> Optional[Dict[str, object]]:
    """F_dyn/F_qs over the window: at QS_SAMPLES points evenly spaced in log phi, the dynamic F
    (median over phi within +-QS_SMOOTH) over F_qs (interpolated linearly in log F, log phi
    between the stages); the ratios, their range and the largest |ratio - 1|. None if the run
    does not cover the window."""
    phi, y = np.asarray(run["phi"]), np.asarray(run["F_over_YsW"])
    lo, hi = window
    if phi.size == 0 or phi.max() < hi or qs["phi"].max() < hi or qs["phi"].min() > lo:
        return None
    at = np.exp(np.linspace(np.log(lo), np.log(hi), QS_SAMPLES))
    f_qs = np.exp(np.interp(np.log(at), np.log(qs["phi"]), np.log(qs["F_over_YsW"])))
    dyn = [window_median(phi, y, a, QS_SMOOTH) for a in at]
    if any(v is None or v <= 0 for v in dyn):
        return None
    ratio = np.asarray(dyn) / f_qs
    # the geometric mean of the ratio over each part of the window (a snap-through event of
    # one trajectory or the other moves single points by factors of 2-6)
    parts = {f"{a}-{b}": float(np.exp(np.mean(np.log(ratio[(at >= a) & (at <= b)]))))
             for a, b in ((lo, 0.3), (0.3, hi))}
    return {"phi": at.tolist(), "ratio": ratio.tolist(), "ratio_min": float(ratio.min()),
            "ratio_max": float(ratio.max()), "max_deviation": float(np.abs(ratio - 1).max()),
            "within_tolerance": bool(np.abs(ratio - 1).max() <= QS_TOLERANCE),
            "geomean_ratio": parts}


def quasistatic_summary(results: Dict[str, Dict[str, object]], out: str) -> Dict[str, object]:
    """Each quasi-static curve in `out` against the runs of its h (the same sheet: Y_s and W of
    those runs): the runs' ratios (added to their entries as "vs_quasistatic") and the largest
    rate whose F is within QS_TOLERANCE of F_qs over QS_WINDOW (None if no rate is)."""
    summary = {}
    for name, h in QS_FILES.items():
        path = os.path.join(out, name)
        same = [r for r in results.values() if r["h"] == h]
        if not os.path.isfile(path) or not same:
            continue
        qs = read_quasistatic(path, same[0]["Y_s"], same[0]["W"])
        within = []
        for run in results.values():
            if run["h"] != h:
                continue
            run["vs_quasistatic"] = against_quasistatic(run, qs)
            if run["vs_quasistatic"] and run["vs_quasistatic"]["within_tolerance"]:
                within.append(run["rate"])
        summary[name] = {"h": h, "phi": qs["phi"].tolist(), "F_over_YsW": qs["F_over_YsW"].tolist(),
                         "window": list(QS_WINDOW), "tolerance": QS_TOLERANCE,
                         "largest_rate_within": max(within) if within else None}
    return summary


def analyse(folder: str, potentials: str) -> Dict[str, object]:
    """One run folder's entry of ratescan.json."""
    cmd = read_cmd(folder)
    words = shlex.split(cmd["cmd"]) if cmd["cmd"] else []
    given = command_vars(words)
    mode = given.get("mode", "quick")
    values = set_values(potentials, given.get("membrane_potential",
                                              "calibrated" if mode == "full" else "paper"))
    Ys = set_number(potentials, "paper", "membrane_Ys")

    def var(name: str) -> float:
        return float(given.get(name, values.get(name)))

    gamma_t, gamma_r, h, dt = (var(n) for n in ("membrane_gamma_t", "membrane_gamma_r",
                                                  "membrane_h", "membrane_dt"))
    W = float(given.get("W", 40 if mode == "full" else 10))
    nsteps = int(float(given.get("nsteps", 7000000 if mode == "full" else 300000)))
    info: List[dict] = []
    table = runs.folder_series(folder, info=info)
    phi = np.asarray(thermo.column(table, PHI_COLUMN, folder), float)
    F = np.asarray(thermo.column(table, F_COLUMN, folder), float)
    Finst = np.asarray(thermo.column(table, F_INST_COLUMN, folder), float)
    Ed = np.asarray(thermo.column(table, ED_COLUMN, folder), float)
    Wext = np.asarray(thermo.column(table, WEXT_COLUMN, folder), float)
    Em = np.asarray(thermo.column(table, EM_COLUMN, folder), float)
    balance = np.asarray(thermo.column(table, BALANCE_COLUMN, folder), float)
    long_beams = np.asarray(thermo.column(table, LONG_BEAMS_COLUMN, folder), float)
    steps = np.asarray(thermo.column(table, "Step", folder), float)
    y, yinst = F / (Ys * W), Finst / (Ys * W)
    errors, cpu = [], []
    for log in runs.logs(folder):
        with open(log, encoding="utf-8", errors="replace") as handle:
            text = handle.read()
        errors += [line.strip() for line in text.splitlines() if line.startswith("ERROR")]
        # core seconds of each closed run: loop time times LAMMPS's "% CPU use"
        cpu += [float(m.group(1)) * float(m.group(2)) / 100 for m in re.finditer(
            r"Loop time of (\S+) on 1 procs[^\n]*\n\s*\n[^\n]*\n(\S+)% CPU use", text)]
    last = int(steps.max()) if steps.size else 0
    return {
        "gamma_t": gamma_t, "gamma_r": gamma_r, "h": h, "W": W, "nsteps": nsteps, "dt": dt,
        "T": nsteps * dt, "rate": gamma_t * T_PAPER / (nsteps * dt),
        "cmd": cmd["cmd"], "continuations": cmd["continuations"],
        "finished": bool(cmd["ended"] and last >= nsteps), "last_step": last,
        "last_phi": float(phi[-1]) if phi.size else None, "errors": errors,
        "Y_s": Ys, "F_column": F_COLUMN, "phi": phi, "F_over_YsW": y,
        "F_inst_over_YsW": yinst,
        "F_over_YsW_at": {str(p): interp(phi, y, p) for p in PHI_POINTS},
        "F_over_YsW_median_phi_pm10pct": {str(p): window_median(phi, y, p) for p in PHI_POINTS},
        "E_m_over_W_ext_at": {str(p): (lambda e, w: e / w if e is not None and w else None)(
            interp(phi, Em, p), interp(phi, Wext, p)) for p in PHI_POINTS},
        "balance_over_W_ext_at": {str(p): (lambda e, w: e / w if e is not None and w else None)(
            interp(phi, balance, p), interp(phi, Wext, p)) for p in PHI_POINTS + (0.7,)},
        "F_over_YsW_geomean_0.05_0.3": geomean(phi, y, 0.05, 0.3),
        "F_over_YsW_geomean_0.3_0.6": geomean(phi, y, 0.3, 0.6),
        "dissipated_fraction_0.02_0.3": dissipated_fraction(phi, Ed, Wext),
        "max_beams_longer_than_sqrt3": float(long_beams.max()) if long_beams.size else None,
        "phi_first_beam_longer_than_sqrt3": (float(phi[np.argmax(long_beams > 0)])
                                              if np.any(long_beams > 0) else None),
        "wall_s": cmd["wall_s"],
        "loop_s": sum(i.get("loop_time", 0.0) for i in info) or None,
        "cpu_s": sum(cpu) or None,
    }


def _label(name: str, run: Dict[str, object]) -> str:
    return (f"{run['rate']:g}, h {run['h']:g}, T {run['T']:g}"
            + ("" if run["finished"] else f" (ended at phi {run['last_phi']:.2f})"))


def plot(results: Dict[str, Dict[str, object]], out: str,
         quasistatic: Optional[Dict[str, object]] = None) -> List[str]:
    """Left, middle: log F/(Y_s W) against phi, one curve per run, one panel per h (colour:
    rate; dots on the line: a T other than the scan's 175), with the quasi-static curve of that
    h where there is one (black, a dot per stage). Right: the geometric mean of F/(Y_s W) over
    phi 0.05-0.3 and 0.3-0.6 against the rate, with a line of slope 1 (a force in proportion
    to the rate) for comparison."""
    hs = sorted({r["h"] for r in results.values()}) or [0.5]
    fig, axes = plt.subplots(1, len(hs) + 1, figsize=(5.0 * (len(hs) + 1), 4.8))
    rates = sorted({r["rate"] for r in results.values()})
    cmap = plt.get_cmap("plasma")
    colour = {rate: cmap(0.85 * k / max(1, len(rates) - 1)) for k, rate in enumerate(rates)}
    for ax, h in zip(axes, hs):
        for name, run in sorted(results.items(), key=lambda kv: (-kv[1]["rate"], -kv[1]["T"])):
            if run["h"] != h:
                continue
            phi, y = np.asarray(run["phi"]), np.asarray(run["F_over_YsW"])
            keep = y > 0
            other_T = abs(run["T"] - 175.0) > 1e-9
            ax.semilogy(phi[keep], y[keep], color=colour[run["rate"]], lw=1.0 if other_T else 1.6,
                        ls=":" if other_T else "-", label=_label(name, run))
        for qs in (quasistatic or {}).values():
            if qs["h"] == h:
                ax.semilogy(qs["phi"], qs["F_over_YsW"], "k.-", lw=1.2, ms=4,
                            label="quasi-static (FIRE at each stage)")
        ax.set_xlabel(r"$\phi$")
        ax.set_ylabel(r"$F/(Y_s W)$, $F$ = f_favg (wall force, thermo-interval mean)")
        ax.set_title(f"W = 24, h = {h:g} d")
        ax.legend(fontsize=7, loc="lower right", title=r"$\gamma_t\cdot700/T$, h, T",
                  title_fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
    ax = axes[-1]
    for h, marker in zip(hs, "os^"):
        for key, fill in (("F_over_YsW_geomean_0.05_0.3", True), ("F_over_YsW_geomean_0.3_0.6", False)):
            pts = sorted((r["rate"], r[key], r["T"]) for r in results.values()
                         if r["h"] == h and r[key] is not None)
            for T_is_175 in (True, False):
                sel = [(a, b) for a, b, T in pts if (abs(T - 175.0) < 1e-9) == T_is_175]
                if not sel:
                    continue
                x, v = zip(*sel)
                window = "0.05–0.3" if fill else "0.3–0.6"
                ax.loglog(x, v, marker=marker if T_is_175 else "x", ls="-" if T_is_175 else "none",
                          color="C0" if fill else "C1", mfc=None if fill else "none",
                          alpha=1.0 if h == hs[0] else 0.6,
                          label=f"h {h:g}, φ {window}" + ("" if T_is_175 else ", T ≠ 175"))
    if rates:
        x = np.array([min(rates), max(rates)])
        ref = [r["F_over_YsW_geomean_0.05_0.3"] for r in results.values()
               if r["rate"] == max(rates) and r["F_over_YsW_geomean_0.05_0.3"]]
        if ref:
            ax.loglog(x, min(ref) * x / max(rates), "k--", lw=0.8, label="∝ rate")
    finish_axes(ax, r"rate $\gamma_t\cdot 700/T$",
                r"geometric mean of $F/(Y_s W)$ over the window", "force against rate")
    fig.tight_layout()
    return save_figure(fig, out, "ratescan")


def save_log(folder: str, out: str, name: str, limit: int = 200_000) -> Optional[str]:
    """Write the folder's stitched log (:func:`membrane.workflow.runs.stitch_logs`) as
    ``out/logs/<name>.log.lammps.gz`` and its cmd.txt as ``<name>.cmd.txt`` (paths of this
    repository made relative to it); a compressed log
    larger than ``limit`` bytes is not kept (None)."""
    os.makedirs(os.path.join(out, "logs"), exist_ok=True)
    path = os.path.join(out, "logs", f"{name}.log.lammps.gz")
    data = gzip.compress(runs.stitch_logs(runs.logs(folder)).encode(), mtime=0)
    if len(data) > limit:
        return None
    with open(path, "wb") as handle:
        handle.write(data)
    # the command lines with paths relative to the repository (run.sh writes absolute ones)
    root = str(pathlib.Path(__file__).resolve().parents[3]) + os.sep
    with open(os.path.join(folder, "cmd.txt"), encoding="utf-8") as src, \
            open(os.path.join(out, "logs", f"{name}.cmd.txt"), "w", encoding="utf-8") as dst:
        dst.write(src.read().replace(root, ""))
    return path


def table_md(results: Dict[str, Dict[str, object]]) -> str:
    """The runs as a Markdown table (the README's), sorted by h, T and rate."""
    def g(v, fmt="{:.2g}"):
        return "—" if v is None else fmt.format(v)
    head = ("| run | γ_t | γ_r | h | T | γ_t·700/T | ended | wall s | core s | F/(Y_s W) at φ 0.05 | 0.1 "
            "| 0.3 | 0.6 | geom. mean φ 0.05–0.3 | 0.3–0.6 | dissipated 0.02–0.3 | E_m/W_ext at 0.05 | at 0.1 | balance/W_ext at 0.3 "
            "| at 0.6 | first beam > √3 d at φ |")
    rows = [head, "|" + "---|" * (head.count("|") - 1)]
    order = sorted(results.items(), key=lambda kv: (kv[1]["h"], -kv[1]["T"], -kv[1]["rate"]))
    for name, r in order:
        at, em, bal = r["F_over_YsW_at"], r["E_m_over_W_ext_at"], r["balance_over_W_ext_at"]
        ended = "finished" if r["finished"] else (
            f"error at φ {r['last_phi']:.2f}" if r["errors"] else f"to φ {r['last_phi']:.2f}")
        rows.append("| " + " | ".join([
            name, f"{r['gamma_t']:g}", f"{r['gamma_r']:g}", f"{r['h']:g}", f"{r['T']:g}",
            f"{r['rate']:g}", ended, g(r["wall_s"], "{}"), g(r["cpu_s"], "{:.0f}"),
            *(g(at[str(p)]) for p in PHI_POINTS), g(r["F_over_YsW_geomean_0.05_0.3"]),
            g(r["F_over_YsW_geomean_0.3_0.6"]),
            g(r["dissipated_fraction_0.02_0.3"]), g(em["0.05"]), g(em["0.1"]), g(bal["0.3"]),
            g(bal["0.6"]), g(r["phi_first_beam_longer_than_sqrt3"], "{:.2f}")]) + " |")
    return "\n".join(rows) + "\n"


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m membrane.workflow.ratescan", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("names", nargs="*",
                        help="run folders under --runs (default: all that ended)")
    parser.add_argument("--runs", default=os.path.expanduser("~/.cache/membrane/ratescan"))
    parser.add_argument("--out", default="doc/calibration/ratescan")
    parser.add_argument("--potentials", default="potentials")
    parser.add_argument("--logs", action="store_true",
                        help="also write OUT/logs/NAME.log.lammps.gz (stitched, if < 200 kB) "
                             "and NAME.cmd.txt")
    parser.add_argument("--running", action="store_true",
                        help="also the runs still going (default: the runs that ended)")
    args = parser.parse_args(argv)

    def body():
        names = args.names or sorted(
            n for n in os.listdir(args.runs)
            if os.path.isfile(os.path.join(args.runs, n, "args.txt")))
        results = {}
        for name in names:
            folder = os.path.join(args.runs, name)
            if not args.names and not args.running and not read_cmd(folder)["stopped"]:
                print(f"{name}: still running, left out (--running takes it in)")
                continue
            results[name] = analyse(folder, args.potentials)
            if args.logs and save_log(folder, args.out, name) is None:
                print(f"{name}: compressed log over 200 kB, not kept")
        os.makedirs(args.out, exist_ok=True)
        quasistatic = quasistatic_summary(results, args.out)
        path = os.path.join(args.out, "ratescan.json")
        with open(path, "w", encoding="utf-8") as handle:
            json.dump(to_jsonable({**results, "quasistatic": quasistatic}) if quasistatic
                      else to_jsonable(results), handle, indent=1)
            handle.write("\n")
        plot(results, args.out, quasistatic)
        for name, qs in quasistatic.items():
            print(f"{name}: largest rate with F within {qs['tolerance']:.0%} of F_qs over phi "
                  f"{qs['window'][0]}-{qs['window'][1]}: {qs['largest_rate_within']}")
            for run_name, run in sorted(results.items()):
                v = run.get("vs_quasistatic")
                if v:
                    means = ", ".join(f"{k} {g:.2f}" for k, g in v["geomean_ratio"].items())
                    print(f"  {run_name}: F/F_qs {v['ratio_min']:.2f}-{v['ratio_max']:.2f}; "
                          f"geometric mean over phi {means}")
        with open(os.path.join(args.out, "table.md"), "w", encoding="utf-8") as handle:
            handle.write(table_md(results))
        for name, run in results.items():
            at = " ".join(f"{v:.3g}" if v is not None else "-"
                          for v in run["F_over_YsW_at"].values())
            frac = run["dissipated_fraction_0.02_0.3"]
            print(f"{name}: rate {run['rate']:g} h {run['h']:g} T {run['T']:g} "
                  f"step {run['last_step']}/{run['nsteps']} F/(YsW) at {PHI_POINTS}: {at}; "
                  f"dissipated {frac if frac is None else round(frac, 3)}; wall {run['wall_s']}")
        print(path)

    return run_cli(body)


if __name__ == "__main__":
    raise SystemExit(main())
