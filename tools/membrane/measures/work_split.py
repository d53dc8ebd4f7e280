# SPDX-License-Identifier: GPL-2.0-only
"""Where the walls' work goes, window by window in the solid fraction phi (issue 28, item 3).

The energy balance of a crumple (:mod:`membrane.measures.energy`; potentials/thermo.membrane)

    W_ext(t) = E_b + E_s + E_ext + E_d + E_m + E_p

holds at every row, every term zero at the start. For a window [a, b] of phi its increments

    dW_ext = W_ext(b) - W_ext(a),   dE_k = E_k(b) - E_k(a),   k in b, s, ext, d, m, p,

give the split of the work done on the sheet while phi went from a to b: the fractions
f_k = dE_k / dW_ext (dimensionless; f_m and f_b may be negative: kinetic or beam energy given
back), and the residual r = dW_ext - sum_k dE_k (energy units of the log), r / dW_ext. The
viscous share f_d is the drag: the work the walls did against the fluid (fix membrane/damping,
E_d), not stored in the sheet. The headline number, "the dissipated fraction of the external
work over phi 0.02-0.3", is f_d of the one window [0.02, 0.3] (HEADLINE), i.e.
dE_d / dW_ext over it, not a mean of the windows' f_d.

Rows and phi: phi = N (pi/6) d^3 / X^3 (f_box[11]) is non-decreasing in time while the cube
shrinks. A quantity Q at an edge e is Q at the first time phi reaches e, linear between the two
rows around it: with i the first row of phi_i >= e and w = (e - phi_{i-1}) / (phi_i - phi_{i-1}),
Q(e) = Q_{i-1} + w (Q_i - Q_{i-1}) (for a phi that is linear in time over a thermo interval this
is Q at that time, linearly interpolated). The rows used are those up to the first row of the
largest phi (a compression followed by a release keeps the compression); a phi that falls
inside them is an error. An edge below the run's first phi is moved up to it (the run starts
there, every term at its initial value; the window's ``phi_used`` says so), a window whose upper
edge lies above the run's last phi (by more than 1e-9), or at or below its first, is left out
(``left_out``, with the reason). Windows (EDGES) are a parameter; the default has the edges
0.02, 0.05, 0.1, 0.2, 0.3, ..., 0.8. :func:`panel` draws them as fig. 5's panel (E), stacked.

A term whose columns the log does not print is absent: its increments are 0 and it is named in
``absent`` (the committed runs of the elastic sets print no v_Ep: E_p = 0 for elastic beams; a
plastic run without v_Ep shows its E_p in the residual).

Columns (:data:`COLUMNS`; for each term the first alternative whose columns are all in the log,
summed): thermo.membrane's named variables (v_Eb, v_Es, v_Eext, v_Ed, v_Em, v_Ep, v_Wext, v_phi),
else LAMMPS's keywords (ebond, evdwl, f_damp, ke + c_rke) and fix membrane/box's vector
(E_ext f_box[9], W_ext f_box[10], phi f_box[11]).

Command line (prints the table; ``--json`` writes it)::

    python3 -m membrane.measures.work_split log.lammps [--edges 0.02 0.05 ...] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Dict, List, Optional, Sequence

import numpy as np

from ..io import thermo

KEYS = ("E_b", "E_s", "E_ext", "E_d", "E_m", "E_p")
EDGES = (0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)
HEADLINE = (0.02, 0.3)
# per quantity, the alternative column sets (the first fully present one is used)
COLUMNS: Dict[str, Sequence[Sequence[str]]] = {
    "W_ext": (("v_Wext",), ("f_box[10]",)),
    "phi": (("v_phi",), ("f_box[11]",)),
    "E_b": (("v_Eb",), ("ebond",)),
    "E_s": (("v_Es",), ("evdwl",)),
    "E_ext": (("v_Eext",), ("f_box[9]",)),
    "E_d": (("v_Ed",), ("f_damp",)),
    "E_m": (("v_Em",), ("ke", "c_rke"), ("c_membrane_ke", "c_membrane_rke")),
    "E_p": (("v_Ep",), ("c_membrane_plastic[1]",)),
}
PHI_TOL = 1e-9


def headline_label(window: Sequence[float] = HEADLINE) -> str:
    """The name of the headline number in the figures' ``numbers``."""
    return f"dissipated fraction ΔE_d/ΔW_ext over φ {window[0]:g}–{window[1]:g}"


def pick(table: thermo.Table, key: str, source: str = "<log>") -> Optional[np.ndarray]:
    """The series of ``key`` (:data:`COLUMNS`) from a thermo table, or None if no alternative's
    columns are all in it."""
    for cols in COLUMNS[key]:
        if all(c in table for c in cols):
            return np.sum([np.asarray(table[c], float) for c in cols], axis=0)
    return None


def _compression_rows(phi: np.ndarray) -> int:
    """The number of rows up to the first row of the largest phi; ValueError if phi falls."""
    if phi.size == 0:
        raise ValueError("work split: no rows")
    n = int(np.argmax(phi)) + 1
    drop = np.flatnonzero(np.diff(phi[:n]) < 0)
    if drop.size:
        i = int(drop[0])
        raise ValueError(f"work split: phi falls from {phi[i]:.9g} (row {i}) to "
                         f"{phi[i + 1]:.9g} (row {i + 1}) before its largest value: the windows "
                         f"need a phi that does not decrease in time")
    return n


def at_edge(phi: np.ndarray, q: np.ndarray, edge: float) -> float:
    """Q at the first time phi reaches ``edge`` (module docstring); phi non-decreasing,
    phi[0] <= edge <= phi[-1]."""
    i = int(np.searchsorted(phi, edge, side="left"))
    if i == 0:
        return float(q[0])
    i = min(i, phi.size - 1)
    w = (edge - phi[i - 1]) / (phi[i] - phi[i - 1])
    return float(q[i - 1] + w * (q[i] - q[i - 1]))


def _window(phi, W, terms, lo, hi) -> dict:
    used = [max(lo, float(phi[0])), hi]
    dW = at_edge(phi, W, used[1]) - at_edge(phi, W, used[0])
    dE = {k: at_edge(phi, v, used[1]) - at_edge(phi, v, used[0]) for k, v in terms.items()}
    r = dW - sum(dE.values())
    ok = dW > 0
    return {"phi": [lo, hi], "phi_used": used, "dW_ext": dW, "dE": dE,
            "fraction": {k: (v / dW if ok else None) for k, v in dE.items()},
            "residual": r, "residual_fraction": r / dW if ok else None}


def split(phi, W_ext, terms: Dict[str, np.ndarray], edges: Sequence[float] = EDGES,
          headline: Sequence[float] = HEADLINE) -> dict:
    """The split of dW_ext over the windows between consecutive ``edges`` and over the
    ``headline`` window (module docstring). ``terms``: series of the keys of :data:`KEYS`
    present (others are absent: 0). Returns ``edges``, ``windows`` (each: ``phi``, ``phi_used``,
    ``dW_ext``, ``dE``, ``fraction``, ``residual``, ``residual_fraction``; a fraction is None
    where dW_ext <= 0), ``left_out`` (windows above the run's last phi), ``headline`` (its
    window) and ``dissipated_fraction`` (f_d of it, None if the run does not reach its upper
    edge), ``absent``, ``phi_range`` and ``rows``."""
    phi = np.asarray(phi, float)
    n = _compression_rows(phi)
    phi, W = phi[:n], np.asarray(W_ext, float)[:n]
    series = {k: np.asarray(terms[k], float)[:n] if k in terms else np.zeros(n) for k in KEYS}
    edges = [float(e) for e in edges]
    if any(b <= a for a, b in zip(edges, edges[1:])):
        raise ValueError(f"work split: the edges must increase: {edges}")
    top = float(phi[-1]) + PHI_TOL
    windows, left_out = [], []
    for lo, hi in zip(edges, edges[1:]):
        if hi > top:
            left_out.append({"phi": [lo, hi], "why": "above the run's last phi"})
        elif hi <= float(phi[0]):
            left_out.append({"phi": [lo, hi], "why": "below the run's first phi"})
        else:
            windows.append(_window(phi, W, series, lo, min(hi, float(phi[-1]))))
            windows[-1]["phi"] = [lo, hi]
    head = _window(phi, W, series, headline[0], min(headline[1], float(phi[-1]))) \
        if float(phi[0]) < headline[1] <= top else None
    if head:
        head["phi"] = [float(headline[0]), float(headline[1])]
    return {"edges": edges, "windows": windows, "left_out": left_out,
            "headline": head,
            "dissipated_fraction": head["fraction"]["E_d"] if head else None,
            "absent": [k for k in KEYS if k not in terms],
            "phi_range": [float(phi[0]), float(phi[-1])], "rows": n}


def from_table(table: thermo.Table, edges: Sequence[float] = EDGES,
               headline: Sequence[float] = HEADLINE, source: str = "<log>") -> dict:
    """:func:`split` of a thermo series with the columns of :data:`COLUMNS`; KeyError if the
    log has no W_ext, phi or E_d (the split would say nothing)."""
    need = {k: pick(table, k, source) for k in COLUMNS}
    for k in ("W_ext", "phi", "E_d"):
        if need[k] is None:
            alts = " or ".join("+".join(c) for c in COLUMNS[k])
            raise KeyError(f"{source}: work split: no column for {k} ({alts}; columns: "
                           f"{' '.join(table)})")
    terms = {k: need[k] for k in KEYS if need[k] is not None}
    return split(need["phi"], need["W_ext"], terms, edges, headline)


# the note of the headline number: the same for every run, so that the report's one note column
# fits each of its columns (the run's own window, dW_ext and shares: the JSON's work_split)
HEADLINE_NOTE = ("the drag's share of the walls' work: ΔE_d/ΔW_ext between the times φ first "
                 "reaches the edges (rows interpolated; an edge below the run's first φ moved up "
                 "to it); the split per φ window in the JSON's work_split (fig. 5: panel E); "
                 "E_p = 0 where the log has no v_Ep")


DRAWN = 1e-4     # shares smaller than this (of dW_ext) are not drawn: below a pixel of panel E
COLOURS = {"E_d": "#1f77b4", "E_b": "#2ca02c", "E_s": "#d62728", "E_ext": "#ff7f0e",
           "E_m": "#9467bd", "E_p": "#8c564b", "residual": "#7f7f7f"}
LABELS = {"E_d": r"$\Delta E_d$ (drag)", "E_b": r"$\Delta E_b$ (beams)",
          "E_s": r"$\Delta E_s$ (contacts)", "E_ext": r"$\Delta E_{ext}$ (walls)",
          "E_m": r"$\Delta E_m$ (kinetic)", "E_p": r"$\Delta E_p$ (plastic)",
          "residual": "residual"}


def panel(ax, res: Optional[dict], why: str = "", energy_unit: str = "") -> None:
    """Stacked bars of the fractions dE_k/dW_ext per phi window (positive shares up from 0,
    negative ones down), the headline window last and apart; above each bar dW_ext. One bar
    segment per share of at least DRAWN (1e-4, below a pixel) in size: a Rectangle whose gid
    (the SVG group's id) is ``split-<key>-<lo>-<hi>``."""
    ax.set_title(r"(E) where the walls' work goes: $\Delta E_k/\Delta W_{ext}$ per φ window")
    if res is None or not res["windows"]:
        ax.text(0.5, 0.5, why or "no φ window in the run", ha="center", va="center",
                transform=ax.transAxes)
        ax.set_axis_off()
        return
    bars = list(res["windows"]) + ([res["headline"]] if res["headline"] else [])
    xs = list(range(len(res["windows"]))) + ([len(res["windows"]) + 0.6] if res["headline"]
                                             else [])
    shown = set()
    for x, w in zip(xs, bars):
        if w["residual_fraction"] is None:
            ax.text(x, 0.02, "no work", ha="center", va="bottom", fontsize=7, rotation=90)
            continue
        shares = {**w["fraction"], "residual": w["residual_fraction"]}
        up = down = 0.0
        for key in ("E_d", "E_b", "E_s", "E_ext", "E_m", "E_p", "residual"):
            v = shares[key]
            if key in res["absent"] or abs(v) < DRAWN:
                continue
            base = up if v > 0 else down
            label = LABELS[key] if key not in shown else None
            gid = f"split-{key}-{w['phi'][0]:g}-{w['phi'][1]:g}"
            ax.bar(x, v, bottom=base, width=0.8, color=COLOURS[key], label=label,
                   edgecolor="white", lw=0.3, gid=gid)
            shown.add(key)
            if v > 0:
                up += v
            else:
                down += v
        ax.text(x, max(up, 1.0) + 0.02, f"{w['dW_ext']:.2g}", ha="center", va="bottom",
                fontsize=7)
    names = [f"{w['phi'][0]:g}–{w['phi'][1]:g}" for w in res["windows"]]
    if res["headline"]:
        names.append(f"{res['headline']['phi'][0]:g}–{res['headline']['phi'][1]:g}\n"
                     f"$f_d$ = {res['dissipated_fraction']:.2f}"
                     if res["dissipated_fraction"] is not None else "headline")
        ax.axvline(len(res["windows"]) - 0.2, color="0.5", lw=0.8, ls=":")
    ax.set_xticks(xs)
    ax.set_xticklabels(names, fontsize=8)
    ax.set_xlabel("φ window (the last: the headline window); above each bar "
                  + (f"ΔW_ext [{energy_unit}]" if energy_unit else "ΔW_ext"))
    ax.set_ylabel(r"$\Delta E_k/\Delta W_{ext}$ (dimensionless)")
    ax.axhline(0, color="k", lw=0.6)
    ax.axhline(1, color="0.6", lw=0.6, ls="--")
    ax.set_ylim(min(-0.05, ax.get_ylim()[0]), 1.25)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)


def table_text(res: dict) -> str:
    """The split as a text table: one line per window, fractions in %."""
    head = "phi window      dW_ext       " + " ".join(f"{k:>7}" for k in KEYS) + "   resid"
    lines = [head]
    rows = res["windows"] + ([dict(res["headline"], label="headline")] if res["headline"] else [])
    for w in rows:
        f = w["fraction"]
        cells = " ".join(f"{100 * f[k]:6.1f}%" if f[k] is not None else "      —" for k in KEYS)
        rf = w["residual_fraction"]
        tag = " (headline)" if w.get("label") else ""
        lines.append(f"{w['phi'][0]:5.3g}-{w['phi'][1]:<5.3g} {w['dW_ext']:12.5g} {cells} "
                     + (f"{100 * rf:6.2f}%" if rf is not None else "      —") + tag)
    for w in res["left_out"]:
        lines.append(f"left out: {w['phi'][0]:g}-{w['phi'][1]:g} ({w['why']}; the run's phi "
                     f"{res['phi_range'][0]:.4g}-{res['phi_range'][1]:.4g})")
    if res["absent"]:
        lines.append(f"absent from the log (taken as 0): {' '.join(res['absent'])}")
    return "\n".join(lines)


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", help="LAMMPS log (runs joined; .gz read)")
    parser.add_argument("--edges", nargs="+", type=float, default=list(EDGES))
    parser.add_argument("--headline", nargs=2, type=float, default=list(HEADLINE))
    parser.add_argument("--json", default=None, help="write the split here")
    parser.add_argument("--allow-incomplete", action="store_true")
    args = parser.parse_args(argv)
    try:
        table = thermo.read_series(args.log, allow_incomplete=args.allow_incomplete)
        res = from_table(table, args.edges, args.headline, source=args.log)
    except (OSError, ValueError, KeyError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(table_text(res))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump(res, handle, indent=2)
            handle.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
