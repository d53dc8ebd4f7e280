# SPDX-License-Identifier: GPL-2.0-only
"""Energy balance of a crumpling run (Fig. 5 of the paper).

    W_ext(t) = E_b + E_s + E_ext + E_d + E_m (+ E_p)

with W_ext the cumulative work of the walls on the atoms, E_b the beam (bond) energy, E_s the
sphere-contact energy, E_ext the wall elastic energy, E_d the energy dissipated by the viscous
fluid, E_m the kinetic energy (translational + rotational) and E_p the work of yielding beams
(potentials/thermo.membrane's v_Ep; a term of the balance only if the log prints it: the
committed runs of the elastic sets do not, E_p = 0 for them). Energy units of the deck
(``units lj``: Y_s d^3 ... as set there); time in the deck's time units (Step * dt, or the
``Time`` column if the log has it). The residual is R = W_ext - sum, reported also relative to
W_ext, R/|W_ext|, only where |W_ext| is above a floor, to avoid dividing by ~0 at the start:
by default 1e-3 max|W_ext|; with ``floor`` (``--floor E``, in the deck's energy units) where
|W_ext| > E. The quickstart (plot.sh) uses ``--floor 1``, as its thermo column
``v_balance_rel`` (potentials/thermo.membrane): before the walls first touch the sheet W_ext is
exactly 0 and R is round-off (|R| < 1e-21), and the first thermo row after the first contact has
W_ext ~ 4e2, so every row with work counts (the default would leave out the membrane stage, the
rows with W_ext < 1e-3 of the end's).

Thermo columns (defaults; each term may be a sum of columns): E_b ``ebond``, E_s ``evdwl``,
E_ext ``f_box[9]``, E_d ``f_damp``, E_m ``ke`` + ``c_rke`` (``compute erotate/sphere``),
W_ext ``f_box[10]``, E_p ``v_Ep`` (if present). All must be extensive and on the same
normalisation (``thermo_modify norm no`` recommended; LAMMPS's lj default ``norm yes`` divides
them all by N, which leaves the balance intact).

Panel (E) and the JSON's ``work_split``: the split of W_ext's increments over phi windows
(``f_box[11]``; :mod:`membrane.measures.work_split`, the same series as the balance), and the
number "dissipated fraction dE_d/dW_ext over phi 0.02-0.3"; a log without the phi column has no
split (a note says so).

Command line::

    python3 -m membrane.measures.energy log.lammps --out DIR [--dt 1e-4] [--name fig5]
        [--Eb ebond] [--Es evdwl] [--Eext f_box[9]] [--Ed f_damp] [--Em ke c_rke]
        [--Wext f_box[10]] [--Ep v_Ep] [--phi f_box[11]] [--edges 0.02 0.05 ...] [--floor 1]

It prints ``NAME: max |W_ext - sum E|/W_ext = ... % at step S (final ... %)``; the figure's
panel D says the same in its title (with the +-1 % lines of the quickstart's criterion).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence

import numpy as np

from ..io import thermo
from ..io.output import number, plt, run_cli, save_figure, write_json
from . import work_split

DEFAULT_TERMS: Dict[str, List[str]] = {
    "E_b": ["ebond"],
    "E_s": ["evdwl"],
    "E_ext": ["f_box[9]"],
    "E_d": ["f_damp"],
    "E_m": ["ke", "c_rke"],
}
DEFAULT_WEXT = ["f_box[10]"]
OPTIONAL_TERMS: Dict[str, List[str]] = {"E_p": ["v_Ep"]}   # in the balance if the log has them
DEFAULT_PHI = "f_box[11]"


@dataclass
class Balance:
    """Time series of the balance: ``time``, ``W_ext``, ``terms`` (name -> series), ``total``,
    ``residual`` = W_ext - total, ``relative`` = residual / |W_ext| (NaN where |W_ext| is at or
    below ``floor``), ``step``: the log's Step column."""

    time: np.ndarray
    W_ext: np.ndarray
    terms: Dict[str, np.ndarray]
    total: np.ndarray
    residual: np.ndarray
    relative: np.ndarray
    time_is_step: bool = False
    step: Optional[np.ndarray] = None
    floor: float = 0.0

    def summary(self) -> dict:
        finite = np.isfinite(self.relative)
        rel = self.relative[finite]
        worst = int(np.flatnonzero(finite)[np.argmax(np.abs(rel))]) if rel.size else None
        steps = self.step if self.step is not None else self.time
        return {
            "max_abs_relative_residual": float(np.max(np.abs(rel))) if rel.size else None,
            "step_of_max": float(steps[worst]) if worst is not None else None,
            "relative_floor": float(self.floor),
            "rows_below_floor": int(np.count_nonzero(~finite)),
            "final_relative_residual": float(self.relative[-1])
            if self.relative.size and np.isfinite(self.relative[-1]) else None,
            "final_residual": float(self.residual[-1]) if self.residual.size else None,
            "final_W_ext": float(self.W_ext[-1]) if self.W_ext.size else None,
            "final_terms": {k: float(v[-1]) for k, v in self.terms.items() if v.size},
            "n": int(self.time.size),
        }


def _sum(table: thermo.Table, cols: Sequence[str], source: str) -> np.ndarray:
    return np.sum([thermo.column(table, c, source) for c in cols], axis=0)


def balance(table: thermo.Table, terms: Optional[Dict[str, List[str]]] = None,
            wext: Optional[Sequence[str]] = None, dt: Optional[float] = None,
            source: str = "<log>", optional: Optional[Dict[str, List[str]]] = None,
            floor: Optional[float] = None) -> Balance:
    """The energy balance from a thermo series (see the module docstring for the columns and
    the floor of |W_ext| below which no relative residual is given); ``optional`` (default
    :data:`OPTIONAL_TERMS`): terms taken only if all their columns are in the table."""
    terms = dict(terms or DEFAULT_TERMS)
    optional = OPTIONAL_TERMS if optional is None else optional
    terms.update({k: cols for k, cols in optional.items()
                  if k not in terms and all(c in table for c in cols)})
    wext = wext or DEFAULT_WEXT
    if "Time" in table and dt is None:
        time = np.asarray(table["Time"], float)
        if np.any(np.diff(time) < 0):
            # a continuation's rows (read_restart) start LAMMPS's time at 0 again: a stitched
            # log (membrane.workflow.runs) has no time axis of its own, only its steps
            raise ValueError(f"{source}: its Time column starts again at 0 (a run continued "
                             "from a restart file, its logs stitched): give the time step "
                             "(--dt), t = Step × dt")
    else:
        time = np.asarray(thermo.column(table, "Step", source), float) * (dt or 1.0)
    W = _sum(table, wext, source)
    series = {name: _sum(table, cols, source) for name, cols in terms.items()}
    total = np.sum(list(series.values()), axis=0)
    residual = W - total
    if floor is None:
        floor = 1e-3 * (np.max(np.abs(W)) if W.size else 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(np.abs(W) > floor, residual / np.abs(W), np.nan)
    step = np.asarray(thermo.column(table, "Step", source), float)
    return Balance(time=time, W_ext=W, terms=series, total=total, residual=residual,
                   relative=rel, time_is_step=not ("Time" in table and dt is None) and not dt,
                   step=step, floor=float(floor))


def verdict(bal: Balance) -> str:
    """One line on the relative residual: its largest |value|, the step there, the final one."""
    s = bal.summary()
    if s["max_abs_relative_residual"] is None:
        return f"no row with |W_ext| > {s['relative_floor']:.3g}"
    final = s["final_relative_residual"]
    return (f"max |W_ext - sum E|/W_ext = {100 * s['max_abs_relative_residual']:.3g} % at step "
            f"{s['step_of_max']:.0f}" + (f" (final {100 * final:.3g} %)" if final is not None
                                         else ""))


def split_of(table: thermo.Table, bal: Balance, phi: str = DEFAULT_PHI,
             edges: Sequence[float] = work_split.EDGES):
    """(the work split of the balance's series over phi windows, None) or (None, why not)."""
    if phi not in table:
        return None, f"no {phi} column in the log: no split of the work over φ windows"
    try:
        return work_split.split(table[phi], bal.W_ext, bal.terms, edges), None
    except ValueError as err:
        return None, str(err)


def figure(bal: Balance, out: str, name: str = "fig5", inputs: Optional[dict] = None,
           time_unit: str = "LJ time τ", energy_unit: str = "LJ energy ε",
           split: Optional[dict] = None, split_note: Optional[str] = None) -> dict:
    """Write Fig. 5 (A: W_ext and the sum, B: E_s and E_ext, C: E_d, E_b, E_m, D: residual,
    E: the split of W_ext's increments over phi windows, ``split`` of
    :func:`membrane.measures.work_split.split`)."""
    fig = plt.figure(figsize=(10, 11))
    grid = fig.add_gridspec(3, 2, height_ratios=(1, 1, 1.1))
    ax = np.array([[fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])],
                   [fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])]])
    work_split.panel(fig.add_subplot(grid[2, :]), split, split_note or "no split", energy_unit)
    xlabel = "step (no --dt given)" if bal.time_is_step else f"time t [{time_unit}]"
    t = bal.time
    a = ax[0, 0]
    a.plot(t, bal.W_ext, label=r"$W_{ext}$ (external work)", lw=2)
    a.plot(t, bal.total, "--", label=r"$E_b+E_s+E_{ext}+E_d+E_m$"
           + (r"$+E_p$" if "E_p" in bal.terms else ""))
    a.set_title("(A) external vs internal energy")
    b = ax[0, 1]
    for key, lab in (("E_s", r"$E_s$ (contacts)"), ("E_ext", r"$E_{ext}$ (walls)")):
        if key in bal.terms:
            b.plot(t, bal.terms[key], label=lab)
    b.set_title(r"(B) $E_s$ and $E_{ext}$")
    c = ax[1, 0]
    for key, lab in (("E_d", r"$E_d$ (dissipated)"), ("E_b", r"$E_b$ (beams)"),
                     ("E_m", r"$E_m$ (kinetic)")):
        if key in bal.terms:
            c.plot(t, bal.terms[key], label=lab)
    for key in bal.terms:
        if key not in ("E_s", "E_ext", "E_d", "E_b", "E_m"):
            c.plot(t, bal.terms[key], label=key)
    c.set_title(r"(C) $E_d$, $E_b$ and $E_m$")
    for p in (a, b, c):
        p.set_xlabel(xlabel)
        p.set_ylabel(f"energy [{energy_unit}] (log scale)")
        # log energies: the membrane stage (energies decades below the end's) stays visible;
        # the floor 1e-6 of the largest value keeps the start's round-off zeros off the axis
        top = max((np.nanmax(ln.get_ydata()) for ln in p.get_lines()
                   if np.isfinite(ln.get_ydata()).any()), default=1.0)
        if top > 0:
            p.set_yscale("log")
            p.set_ylim(top * 1e-6, top * 3)
        p.legend(fontsize=8)
    d = ax[1, 1]
    d.plot(t, bal.relative, color="k")
    d.axhline(0, color="0.6", lw=0.8)
    for sign in (1, -1):
        d.axhline(sign * 0.01, color="tab:red", ls=":", lw=0.8,
                  label=r"$\pm 1\,\%$" if sign > 0 else None)
    d.legend(fontsize=8)
    d.set_xlabel(xlabel)
    d.set_ylabel(r"$(W_{ext}-\Sigma E)/|W_{ext}|$ (dimensionless)")
    d.set_title("(D) relative residual, " + verdict(bal).replace(
        "max |W_ext - sum E|/W_ext = ", "max |.| ").replace(" (final", ",\nfinal").rstrip(")"),
        fontsize=9)
    fig.tight_layout()
    paths = save_figure(fig, out, name)
    s = bal.summary()
    head = work_split.headline_label()
    split_numbers = {head: number(split["dissipated_fraction"], unit="",
                                  note=work_split.HEADLINE_NOTE)} if split else {}
    data = {
        "figure": name,
        "inputs": inputs or {},
        "numbers": {
            "max |residual|/W_ext": number(s["max_abs_relative_residual"], paper=0.0,
                                           note="paper: 'no difference' between W_ext and "
                                                "the internal energy"),
            "final residual/W_ext": number(s["final_relative_residual"], paper=0.0),
            "final W_ext": number(s["final_W_ext"], unit=energy_unit),
            **{f"final {k}": number(v, unit=energy_unit) for k, v in s["final_terms"].items()},
            **split_numbers,
        },
        "fits": {},
        "summary": s,
        "work_split": split,
        "files": paths,
        "notes": ["the paper's diverging terms are E_s and E_ext"]
                 + ([split_note] if split_note else []),
    }
    write_json(data, out, name)
    return data


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", help="LAMMPS log file (all runs are joined)")
    parser.add_argument("--out", default=".", help="output folder")
    parser.add_argument("--name", default="fig5")
    parser.add_argument("--dt", type=float, default=None, help="timestep (time = Step*dt)")
    for key, cols in DEFAULT_TERMS.items():
        parser.add_argument(f"--{key.replace('_', '')}", nargs="+", default=cols,
                            metavar="COLUMN", help=f"thermo column(s) summed into {key}")
    parser.add_argument("--Wext", nargs="+", default=DEFAULT_WEXT, metavar="COLUMN")
    parser.add_argument("--Ep", nargs="+", default=OPTIONAL_TERMS["E_p"], metavar="COLUMN",
                        help="column(s) of E_p, in the balance if the log has them")
    parser.add_argument("--phi", default=DEFAULT_PHI, help="column of phi (the work split)")
    parser.add_argument("--edges", nargs="+", type=float, default=list(work_split.EDGES),
                        help="phi edges of the work split's windows")
    parser.add_argument("--floor", type=float, default=None, metavar="E",
                        help="relative residual only where |W_ext| > E (default 1e-3 max|W_ext|)")
    parser.add_argument("--allow-incomplete", action="store_true")
    args = parser.parse_args(argv)

    def body():
        table = thermo.read_series(args.log, allow_incomplete=args.allow_incomplete)
        terms = {k: getattr(args, k.replace("_", "")) for k in DEFAULT_TERMS}
        bal = balance(table, terms, args.Wext, args.dt, source=args.log,
                      optional={"E_p": args.Ep}, floor=args.floor)
        split, why = split_of(table, bal, args.phi, args.edges)
        figure(bal, args.out, args.name, inputs=thermo.log_inputs(args.log), split=split,
               split_note=why)
        print(f"{args.name}: {verdict(bal)}")

    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
