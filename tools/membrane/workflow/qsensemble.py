# SPDX-License-Identifier: GPL-2.0-only
"""Dynamic crumples against quasi-static ones over an ensemble of seeds (issue 28, item 5).

The runs are folders made by ``doc/calibration/tethered24/run.sh``: ``qs-s<seed>`` (``-var
protocol quasistatic``: the stages at rest in ``qs.txt``) and ``r<rate>-T<T>-s<seed>`` (the
dynamic fig6 deck at that rate gamma_t * 700 / T), on the same sheets (same seeds). At
``SAMPLES`` points phi_k evenly spaced in log phi over ``WINDOW`` = 0.05-0.6:

- F_qs,s(phi_k): seed s's stages, interpolated linearly in (log phi, log F)
  (:func:`membrane.workflow.ratescan.read_quasistatic`);
- F_dyn,s(phi_k): the median of the deck's f_favg over the rows within phi_k (1 +- 0.05)
  (:func:`membrane.workflow.ratescan.window_median`);
- d_s = ln F_dyn,s - ln F_qs,s for each seed that has both (the same sheet), and the ratio
  R(phi_k) = exp(mean_s d_s), the ratio of the two ensembles' geometric means, with the 95 %
  Student-t CI of mean_s d_s mapped through exp (a paired comparison: ``n`` seeds).

A run that stopped on an error (e.g. a tether at its length) counts up to the phi it reached.
A rate meets the issue's criterion when |R - 1| <= ``TOLERANCE`` (F within 20 % of F_qs) at
every point of the window; the JSON gives per rate R, its CI, the largest |R - 1|, the points
outside, the geometric mean of R over phi 0.05-0.3 and 0.3-0.6, and per run the largest number
of beams longer than sqrt(3) d (``c_strain[4]``, the tether's check; 0 in every row means
self-avoiding) and the dissipated fraction over phi 0.02-0.3. Forces are F/(Y_s W) (Y_s of
paper.membrane, force/length; W in d), phi unitless.

Command line::

    python3 -m membrane.workflow.qsensemble (or membrane qs-ensemble) [--runs ~/.cache/membrane/tethered24]
        [--out doc/calibration/tethered24] [--potentials potentials] [--logs]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
from typing import Dict, List, Optional, Sequence

import numpy as np

from ..io import thermo
from ..io.output import finish_axes, plt, run_cli, save_figure, to_jsonable
from ..io.params import set_number
from ..stats.ensemble import mean_ci
from . import ratescan, runs

WINDOW = (0.05, 0.6)      # the window of the criterion (issue 28, item 5)
TOLERANCE = 0.2           # F within 20 % of F_qs
SAMPLES = 24              # points evenly spaced in log phi over the window
SMOOTH = 0.05             # dynamic F: median over phi within (1 +- SMOOTH) of the point
PARTS = ((0.05, 0.3), (0.3, 0.6))
QS_NAME = re.compile(r"^qs-s(\d+)$")
DYN_NAME = re.compile(r"^r([0-9.]+)-T([0-9.]+)-s(\d+)$")
LONG_BEAMS = "c_strain[4]"


def grid(window: Sequence[float] = WINDOW, samples: int = SAMPLES) -> np.ndarray:
    """The phi points: ``samples`` evenly spaced in log phi over ``window``."""
    return np.exp(np.linspace(math.log(window[0]), math.log(window[1]), samples))


def qs_on_grid(qs: Dict[str, np.ndarray], at: np.ndarray) -> np.ndarray:
    """F_qs at the points (log-log interpolation between the stages; NaN outside them)."""
    out = np.exp(np.interp(np.log(at), np.log(qs["phi"]), np.log(qs["F_over_YsW"])))
    out[(at < qs["phi"].min()) | (at > qs["phi"].max())] = np.nan
    return out


def dyn_on_grid(phi: np.ndarray, y: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The dynamic F at the points: the median over phi within (1 +- SMOOTH) of each (NaN
    where the run does not cover that whole interval, e.g. it stopped inside it: a median over
    part of it is biased by the slope of F, or where the median is not a force > 0)."""
    lo, hi = (phi.min(), phi.max()) if phi.size else (np.inf, -np.inf)
    vals = [ratescan.window_median(phi, y, a, SMOOTH)
            if lo <= (1 - SMOOTH) * a and (1 + SMOOTH) * a <= hi else None for a in at]
    return np.array([v if v is not None and v > 0 else np.nan for v in vals])


def largest_long_beams(folder: str) -> Optional[float]:
    """The largest c_strain[4] (beams longer than sqrt(3) d) over the folder's stitched log."""
    table = runs.folder_series(folder)
    if LONG_BEAMS not in table:
        return None
    vals = np.asarray(thermo.column(table, LONG_BEAMS, folder), float)
    return float(vals.max()) if vals.size else None


def log_errors(folder: str) -> List[str]:
    """The ERROR lines of the folder's logs."""
    out = []
    for log in runs.logs(folder):
        with open(log, encoding="utf-8", errors="replace") as handle:
            out += [line.strip() for line in handle if line.startswith("ERROR")]
    return out


def read_runs(root: str, potentials: str) -> Dict[str, Dict[str, object]]:
    """Every run folder under ``root``: {"qs": {seed: {...}}, "dyn": {rate label: {seed: ...}}}."""
    Ys = set_number(potentials, "paper", "membrane_Ys")
    out: Dict[str, Dict[str, object]] = {"qs": {}, "dyn": {}}
    for name in sorted(os.listdir(root)):
        folder = os.path.join(root, name)
        if not os.path.isdir(folder):
            continue
        cmd = ratescan.read_cmd(folder)
        if not cmd["stopped"]:
            continue                                   # still running
        m = QS_NAME.match(name)
        if m and os.path.isfile(os.path.join(folder, "qs.txt")):
            # every row of qs.txt is a stage at rest: a run that stopped on an error in a later
            # stage's move keeps the stages before it (its error is in the JSON)
            W = float(ratescan.command_vars(cmd["cmd"].split()).get("W", 40))
            qs = ratescan.read_quasistatic(os.path.join(folder, "qs.txt"), Ys, W)
            out["qs"][m.group(1)] = {"name": name, "phi": qs["phi"], "F_over_YsW": qs["F_over_YsW"],
                                     "max_beams_longer_than_sqrt3": largest_long_beams(folder),
                                     "wall_s": cmd["wall_s"], "cmd": cmd["cmd"],
                                     "errors": log_errors(folder)}
            continue
        m = DYN_NAME.match(name)
        if m:
            # a run that stopped on an error counts where it got to (its errors and last phi
            # are in the JSON; the points it did not reach are NaN)
            run = ratescan.analyse(folder, potentials)
            key = f"rate {run['rate']:g}, T {run['T']:g}"
            out["dyn"].setdefault(key, {})[m.group(3)] = {"name": name, **run}
    return out


def paired_ratio(dyn: np.ndarray, qs: np.ndarray) -> Dict[str, object]:
    """R = exp(mean_s d_s), d_s = ln F_dyn,s - ln F_qs,s over the seeds with both values
    (rows: seeds, columns: points); its 95 % CI (Student t of the mean d; None for one seed)."""
    d = np.log(dyn) - np.log(qs)
    R, lo, hi, n = [], [], [], []
    for col in d.T:
        col = col[np.isfinite(col)]
        n.append(int(col.size))
        if col.size == 0:
            R.append(None), lo.append(None), hi.append(None)
            continue
        m = mean_ci(col)
        R.append(math.exp(m["value"]))
        lo.append(math.exp(m["ci"][0]) if m["ci"] else None)
        hi.append(math.exp(m["ci"][1]) if m["ci"] else None)
    return {"R": R, "ci_low": lo, "ci_high": hi, "n": n}


def compare(data: Dict[str, Dict[str, object]], at: np.ndarray) -> Dict[str, object]:
    """Per rate: the paired ratio on the grid, the criterion and the windows' geometric means."""
    seeds_qs = sorted(data["qs"])
    qs_rows = {s: qs_on_grid(data["qs"][s], at) for s in seeds_qs}
    out = {}
    for key, members in sorted(data["dyn"].items()):
        seeds = [s for s in sorted(members) if s in qs_rows]
        if not seeds:
            continue
        dyn = np.array([dyn_on_grid(np.asarray(members[s]["phi"]),
                                    np.asarray(members[s]["F_over_YsW"]), at) for s in seeds])
        qs = np.array([qs_rows[s] for s in seeds])
        r = paired_ratio(dyn, qs)
        vals = np.array([v if v is not None else np.nan for v in r["R"]])
        dev = np.abs(vals - 1.0)
        outside = [float(a) for a, v in zip(at, dev) if not np.isfinite(v) or v > TOLERANCE]
        parts = {}
        for lo, hi in PARTS:
            sel = (at >= lo) & (at <= hi) & np.isfinite(vals)
            parts[f"{lo}-{hi}"] = float(np.exp(np.mean(np.log(vals[sel])))) if sel.any() else None
        out[key] = {"seeds": seeds, "phi": at.tolist(), **r,
                    "max_deviation": float(np.nanmax(dev)) if np.isfinite(dev).any() else None,
                    "within_tolerance": bool(np.isfinite(dev).all() and dev.max() <= TOLERANCE),
                    "phi_outside": outside, "geomean_R": parts,
                    "F_dyn_over_YsW": dyn.tolist(), "F_qs_over_YsW": qs.tolist(),
                    "dissipated_fraction_0.02_0.3": {
                        s: members[s]["dissipated_fraction_0.02_0.3"] for s in seeds},
                    "max_beams_longer_than_sqrt3": {
                        s: members[s]["max_beams_longer_than_sqrt3"] for s in seeds},
                    "finished": {s: members[s]["finished"] for s in seeds},
                    "last_phi": {s: members[s]["last_phi"] for s in seeds},
                    "errors": {s: members[s]["errors"] for s in seeds if members[s]["errors"]},
                    "wall_s": {s: members[s]["wall_s"] for s in seeds}}
    return out


def plot(data: Dict[str, Dict[str, object]], result: Dict[str, object], out: str) -> List[str]:
    """Left: F/(Y_s W) against phi, every seed thin and each ensemble's geometric mean thick
    (quasi-static black, one colour per rate). Right: R = F_dyn/F_qs (paired, geometric means
    over the seeds) with its 95 % CI, and the +-20 % band of the criterion."""
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11.0, 4.6))
    at = grid()
    for s, qs in sorted(data["qs"].items()):
        ax.loglog(qs["phi"], qs["F_over_YsW"], color="k", lw=0.6, alpha=0.5)
    if data["qs"]:
        rows = np.array([qs_on_grid(q, at) for q in data["qs"].values()])
        ax.loglog(at, np.exp(np.nanmean(np.log(rows), axis=0)), "k-", lw=2.2,
                  label=f"quasi-static (FIRE at rest), {len(rows)} seeds")
    colours = plt.get_cmap("viridis")
    keys = sorted(result)
    for k, key in enumerate(keys):
        c = colours(0.15 + 0.7 * k / max(1, len(keys) - 1))
        for s, run in sorted(data["dyn"][key].items()):
            phi, y = np.asarray(run["phi"]), np.asarray(run["F_over_YsW"])
            keep = y > 0
            ax.loglog(phi[keep], y[keep], color=c, lw=0.5, alpha=0.45)
        dyn = np.array(result[key]["F_dyn_over_YsW"], float)
        ax.loglog(at, np.exp(np.nanmean(np.log(dyn), axis=0)), "-", color=c, lw=2.0,
                  label=f"dynamic, {key}, {len(dyn)} seeds")
        R = np.array([v if v is not None else np.nan for v in result[key]["R"]])
        lo = np.array([v if v is not None else np.nan for v in result[key]["ci_low"]])
        hi = np.array([v if v is not None else np.nan for v in result[key]["ci_high"]])
        bx.semilogx(at, R, "o-", color=c, ms=3, label=key)
        bx.fill_between(at, lo, hi, color=c, alpha=0.2, lw=0)
    ax.set_xlim(0.02, 0.85)
    ax.set_xlabel(r"packing fraction $\phi$")
    ax.set_ylabel(r"$F/(Y_s W)$")
    ax.set_title("wall force: seeds (thin), geometric mean (thick)")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(True, which="both", alpha=0.3)
    bx.axhspan(1 - TOLERANCE, 1 + TOLERANCE, color="0.85", zorder=0,
               label=f"±{TOLERANCE:.0%} of F_qs")
    bx.axhline(1.0, color="k", lw=0.8)
    bx.set_yscale("log")
    finish_axes(bx, r"packing fraction $\phi$", r"$F_{dyn}/F_{qs}$ (paired geometric mean, 95 % CI)",
                f"criterion over φ {WINDOW[0]}–{WINDOW[1]}")
    fig.tight_layout()
    return save_figure(fig, out, "tethered24")


def table_md(result: Dict[str, object]) -> str:
    """The rates as a Markdown table."""
    def g(v, fmt="{:.2f}"):
        return "—" if v is None else fmt.format(v)
    rows = ["| rate | seeds | R at φ 0.05 | 0.1 | 0.3 | 0.6 | geom. mean R φ 0.05–0.3 | 0.3–0.6 "
            "| largest \\|R − 1\\| | within 20 % | points outside | dissipated 0.02–0.3 "
            "| most beams > √3 d | stopped on an error (seed: φ) |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for key, r in sorted(result.items()):
        at = np.asarray(r["phi"])

        def R_at(p):
            k = int(np.argmin(np.abs(np.log(at) - math.log(p))))
            lo, hi = r["ci_low"][k], r["ci_high"][k]
            return g(r["R"][k]) + (f" [{lo:.2f}, {hi:.2f}]" if lo is not None else "")
        diss = [v for v in r["dissipated_fraction_0.02_0.3"].values() if v is not None]
        beams = [v for v in r["max_beams_longer_than_sqrt3"].values() if v is not None]
        rows.append("| " + " | ".join([
            key, str(len(r["seeds"])), *(R_at(p) for p in (0.05, 0.1, 0.3, 0.6)),
            g(r["geomean_R"]["0.05-0.3"]), g(r["geomean_R"]["0.3-0.6"]),
            g(r["max_deviation"]), "yes" if r["within_tolerance"] else "no",
            f"{len(r['phi_outside'])} of {len(at)}",
            f"{np.mean(diss):.2f} ({min(diss):.2f}–{max(diss):.2f})" if diss else "—",
            g(max(beams), "{:.0f}") if beams else "—",
            ", ".join(f"{s}: {r['last_phi'][s]:.3f}" for s in r["errors"]) or "none"]) + " |")
    return "\n".join(rows) + "\n"


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m membrane.workflow.qsensemble",
                                     description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", default=os.path.expanduser("~/.cache/membrane/tethered24"),
                        help="folder of the run folders (doc/calibration/tethered24/run.sh)")
    parser.add_argument("--out", default="doc/calibration/tethered24",
                        help="where tethered24.json/.png/.svg and table.md go")
    parser.add_argument("--potentials", default="potentials", help="the parameter files")
    parser.add_argument("--logs", action="store_true",
                        help="also keep each run's stitched log in OUT/logs (gzip)")
    args = parser.parse_args(argv)

    def body() -> int:
        data = read_runs(args.runs, args.potentials)
        result = compare(data, grid())
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "tethered24.json"), "w", encoding="utf-8") as handle:
            json.dump(to_jsonable({"window": list(WINDOW), "tolerance": TOLERANCE,
                                   "quasistatic": data["qs"], "rates": result}), handle, indent=1)
        with open(os.path.join(args.out, "table.md"), "w", encoding="utf-8") as handle:
            handle.write(table_md(result))
        plot(data, result, args.out)
        if args.logs:
            for group in (data["qs"], *data["dyn"].values()):
                for run in group.values():
                    ratescan.save_log(os.path.join(args.runs, run["name"]), args.out, run["name"])
        print(table_md(result), end="")
        return 0

    return run_cli(body)


if __name__ == "__main__":
    raise SystemExit(main())
