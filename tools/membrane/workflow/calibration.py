# SPDX-License-Identifier: GPL-2.0-only
"""Calibration rows: when a crumple reaches the paper's stages (doc/CALIBRATION.md).

Each run is a folder with the ``log.lammps`` of ``examples/fig1/in.fig1`` (its parameter
record, its thermo table and its ``FIG1 STAGE`` lines), the logs ``log.resume*.lammps`` of its
continuations (``-var resume a|b``), if any, and, optionally, ``dump.shape`` (``-var ndump N``).
One row per run, lengths in d, times (step times dt) in the units of the deck (lj):

- parameters: W, gamma_t, gamma_r, Y_b, w, h, beam theory, parameter set, contact law, noise,
  seed, dt and the schedule length T = nsteps dt (X linear from X0 to X3 over T), from the
  record of potentials/params.record (:mod:`membrane.io.params`; logs from before the record:
  their ``FIG1 PARAMS`` line and the contact law of the pair_coeff line they echo);
- ``rate_damping`` = gamma_t * 700 / T: the damping that a run on the paper's schedule
  (T = 700) with the same X(t/T) would need to be this run in the overdamped limit, where only
  gamma_t / T matters (gamma xdot = F(x) is unchanged by t -> k t, gamma -> gamma / k);
- cost: core-seconds, the sum over runs of LAMMPS's loop time times its ranks;
- wrinkles: the first thermo output with A/lambda > 0.05 (compute membrane/wrinkle, 2D height
  field; the issue's criterion, without the deck's min p > 0.9 of its snapshot): t, X, X/W and
  lambda there;
- ridge: the first output with min p < 0.6 (p of Eq. 1, compute membrane/bending): t, X, X/W;
- at the fraction 200/700 of the schedule (the paper's t = 200 on its own schedule, the same
  X): lambda and A/lambda of the dominant mode; at 400/700 and 500/700 (t = 400 and 500): the
  fraction of sites with p < 0.6 and min p;
- the longest beam, max over the outputs of 1 + (L - L0)/L0 (compute membrane/strain [1]),
  in units of its rest length;
- the last output reached: t, X/W.

Stages come from the thermo rows (every nsteps/100 steps); the ridge from the deck's
``FIG1 STAGE ridge ... reached 1`` line (``fix halt``, checked every ncheck steps) where that is
earlier (the deck looks for the ridge only after its wrinkle stage, so its line can be late).

:func:`shape` reads ``dump.shape`` with MDAnalysis (:class:`membrane.measures.heightfield.Wrinkles`,
axis both): per frame the dominant wavelength and amplitude of the height field, and the number
of spheres touching a wall (centre within one radius, 0.5 d, of a wall at +-X/2).

Command line::

    python3 -m membrane.workflow.calibration RUN_DIR [RUN_DIR ...] [--out DIR] [--shape [RUN ...]]
    python3 -m membrane.workflow.calibration --table doc/calibration/calibration.json
    python3 -m membrane.workflow.calibration --scales calibrated   # a parameter file's scales line

prints the table (markdown) and writes ``DIR/calibration.json`` and ``DIR/calibration.png/.svg``
(stage X/W against rate_damping, the paper's X/W at t = 200 and t = 500 marked) and
``DIR/calibration_variants.png/.svg`` (the first ridge of every run, grouped by size, rate and
what the run changes); with ``--shape [RUN ...]`` also ``DIR/calibration_shape.png/.svg``
(dominant lambda and A against t 700/T, of the named runs or of all).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
from typing import Dict, List, Optional, Sequence

import numpy as np

from .. import paper
from ..io import params as io_params
from ..measures import beam
from ..io.output import plt, run_cli, save_figure, write_json
from .runs import folder_series, logs

PAPER_T = paper.T        # the paper's schedule: (X - X_c)/X_c = 1.6 at t = 700 (Fig. 1)
PAPER_STAGES = paper.STAGES    # Fig. 1: wrinkles at t = 200, ridges at 500
WRINKLE_RATIO = 0.05     # A/lambda of the deck's wrinkle criterion
RIDGE_P = paper.RIDGE_P  # the paper's Fig. 3A threshold
# examples/fig1/in.fig1's quick schedule, the default of sheet_scales: X0 = W + 2 (the cube
# that just holds the sheet), X3 = 0.70 W (X3ratio); tests/examples/test_fig1.py checks them
# against the deck's parameter record (a run's own X0 and Xend are in its record)
FIG1_X0_MARGIN = 2.0
FIG1_X3_RATIO = 0.70
SITE_RADIUS = 0.5        # sphere radius (d = 1): a centre this close to a wall touches it

_STAGE = re.compile(r"^FIG1 STAGE (\w+) step (\d+) X (\S+) .* reached (\d)", re.M)


def parse_params(text: str) -> Dict[str, object]:
    """The run's parameters printed in a log's ``text``: its record, or the ``FIG1 PARAMS`` line
    of older logs (:func:`membrane.io.params.parse_params`, numbers as float)."""
    params: Dict[str, object] = dict(io_params.parse_params(text, "the log"))
    params.setdefault("contact", None)     # a log from before the contact law was printed
    return params


def first_crossing(t: np.ndarray, mask: np.ndarray) -> Optional[int]:
    """Index of the first True of ``mask`` (None if none)."""
    hits = np.flatnonzero(mask)
    return int(hits[0]) if hits.size else None


def at_fraction(table: Dict[str, np.ndarray], T: float, fraction: float, name: str):
    """``table[name]`` at the output nearest t = fraction T, or None if the run ended before."""
    t = table["Time"]
    target = fraction * T
    if t.size == 0 or t[-1] < target - 1e-9 * T:
        return None
    return float(table[name][int(np.argmin(np.abs(t - target)))])


def row(folder: str) -> Dict[str, object]:
    """The calibration row of one run folder (see the module docstring)."""
    text = ""
    for log in logs(folder):
        with open(log, encoding="utf-8", errors="replace") as handle:
            text += handle.read()
    params = parse_params(text)
    runs: List[dict] = []
    table = folder_series(folder, runs)
    dt = float(params["dt"])
    table["Time"] = table["Step"] * dt    # thermo's time starts again at 0 after read_restart
    W = float(params["W"])
    T = float(params["nsteps"]) * float(params["dt"])
    t, X = table["Time"], table["f_box[1]"]
    out: Dict[str, object] = {"run": os.path.basename(os.path.normpath(folder)), **params,
                              "T": T, "rate_damping": float(params["gamma_t"]) * PAPER_T / T}
    out["cost_core_s"] = float(sum(i.get("loop_time", 0.0) * i.get("procs", 1) for i in runs))
    stages = {m.group(1): (int(m.group(2)), float(m.group(3)))
              for m in _STAGE.finditer(text) if m.group(4) == "1"}
    masks = {"wrinkle": table["c_wrinkle[3]"] > WRINKLE_RATIO,
             "ridge": table["c_bend[2]"] < RIDGE_P}
    for stage, mask in masks.items():
        k = first_crossing(t, mask)
        found = [(float(t[k]), float(X[k]))] if k is not None else []
        if stage == "ridge" and stage in stages:    # the deck's halt: finer, if it was in order
            found.append((stages[stage][0] * dt, stages[stage][1]))
        if found:
            out[f"{stage}_t"], out[f"{stage}_X"] = min(found)
        else:
            out[f"{stage}_t"] = out[f"{stage}_X"] = None
        out[f"{stage}_X_W"] = out[f"{stage}_X"] / W if out[f"{stage}_X"] is not None else None
        out[f"{stage}_t_paper"] = (out[f"{stage}_t"] * PAPER_T / T
                                   if out[f"{stage}_t"] is not None else None)
    k = first_crossing(t, masks["wrinkle"])
    out["wrinkle_lambda"] = float(table["c_wrinkle[1]"][k]) if k is not None else None
    for name, col in (("lambda", "c_wrinkle[1]"), ("ratio", "c_wrinkle[3]")):
        out[f"{name}_t200"] = at_fraction(table, T, 200.0 / PAPER_T, col)
    for tp in (400, 500):
        out[f"frac_p06_t{tp}"] = at_fraction(table, T, tp / PAPER_T, "c_bend[3]")
        out[f"minp_t{tp}"] = at_fraction(table, T, tp / PAPER_T, "c_bend[2]")
    out["longest_beam"] = float(1.0 + np.max(table["c_strain[1]"])) if t.size else None
    out["last_t"] = float(t[-1]) if t.size else None
    out["last_X_W"] = float(X[-1]) / W if t.size else None
    out["min_p"] = float(np.min(table["c_bend[2]"])) if t.size else None
    return out


def shape(folder: str, grid: Optional[Sequence[int]] = None) -> Dict[str, List[float]]:
    """Per frame of ``dump.shape``: t, X, dominant lambda and A of the height field
    (MDAnalysis, :class:`membrane.measures.heightfield.Wrinkles`, axis both) and the number of spheres
    touching a wall (|x_k| > X/2 - 0.5 on any axis; the cube is centred on 0)."""
    from ..measures.heightfield import Wrinkles
    from ..measures.bending import interior_sites
    from ..io.universe import universe

    with open(logs(folder)[0], encoding="utf-8", errors="replace") as handle:
        params = parse_params(handle.read())
    table = folder_series(folder)
    W, dt = float(params["W"]), float(params["dt"])
    table["Time"] = table["Step"] * dt
    if grid is None:    # one site per cell (doc/compute_membrane_wrinkle.rst, axis both)
        grid = io_params.sheet_grid(W)
    u = universe(os.path.join(folder, "dump.shape"), diameter=1.0)
    wr = Wrinkles(u.atoms, grid=grid, axis="both").run()
    steps = np.asarray(wr.results.steps, float)
    X = np.interp(steps * dt, table["Time"], table["f_box[1]"])
    interior = interior_sites(u)
    touching, low_interior, low_edge = [], [], []
    for ts, x in zip(u.trajectory, X):
        pos = u.atoms.positions
        touching.append(int(np.sum(np.any(np.abs(pos) > 0.5 * x - SITE_RADIUS, axis=1))))
        if "c_bend" in ts.data:
            low = np.asarray(ts.data["c_bend"]) < RIDGE_P
            low_interior.append(int(np.sum(low & interior)))
            low_edge.append(int(np.sum(low & ~interior)))
    return {"t": (steps * dt).tolist(), "X": X.tolist(),
            "wavelength": wr.results.wavelength.tolist(),
            "amplitude": wr.results.amplitude.tolist(), "touching": touching,
            "interior_sites": int(np.sum(interior)),
            "low_p_interior": low_interior, "low_p_edge": low_edge}


def interior_ridge(r: Dict[str, object], sh: Dict[str, List[float]]) -> None:
    """Add to row ``r`` the first dump frame with an interior site (six bonded partners) of
    p < 0.6, t and X/W there (``iridge_*``, paper-schedule time too), and the interior sites
    of p < 0.6 at the frames nearest 4/7 and 5/7 of the schedule (``iridge_n400/500``). An
    edge site's p is the mean over the one or two lattice lines it has (compute
    membrane/bending), so it passes 0.6 at a smaller bend than an interior site, and the
    first sites below 0.6 are mostly edge sites folding against the walls."""
    t, n = np.asarray(sh["t"]), np.asarray(sh.get("low_p_interior", []))
    if n.size != t.size or t.size == 0:
        return
    k = first_crossing(t, n > 0)
    r["iridge_t"] = float(t[k]) if k is not None else None
    r["iridge_t_paper"] = r["iridge_t"] * PAPER_T / r["T"] if k is not None else None
    r["iridge_X_W"] = float(sh["X"][k]) / r["W"] if k is not None else None
    for tp in (400, 500):
        count = at_fraction({"Time": t, "n": n}, r["T"], tp / PAPER_T, "n")
        r[f"iridge_n{tp}"] = int(count) if count is not None else None
    r["iridge_max"] = int(n.max())


def first_wrinkle_stress(D: float, rho: float, damping: float, target: float) -> float:
    """sigma* with int_0^sigma* s(sigma) dsigma = target, s of :func:`sheet_scales`
    (growth rate of the fastest mode; ``damping`` = gamma' per unit area)."""
    def integral(sig: float) -> float:
        x = np.linspace(0.0, sig, 2001)
        s = (np.sqrt(damping * damping + rho * x * x / D) - damping) / (2.0 * rho)
        return float(np.sum(0.5 * (s[1:] + s[:-1]) * np.diff(x)))
    lo, hi = 0.0, 1.0
    while integral(hi) < target:
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if integral(mid) < target else (lo, mid)
    return 0.5 * (lo + hi)


def sheet_scales(W: float, Yb: Optional[float] = None, nu: Optional[float] = None,
                 w: Optional[float] = None, h: Optional[float] = None,
                 gamma_t: Optional[float] = None, T: float = PAPER_T,
                 X0: Optional[float] = None, X3: Optional[float] = None,
                 efolds: float = 3.0, potential: str = "paper") -> Dict[str, float]:
    """Continuum scales of the beam lattice (spacing a = 1, sphere mass m = 1), estimates only.
    Yb, nu, w, h and gamma_t not given are the parameter set ``potential``'s
    (potentials/<potential>.membrane, :func:`membrane.io.params.set_values`); X0, X3 not given
    are examples/fig1's quick schedule (FIG1_X0_MARGIN, FIG1_X3_RATIO).

    - Plate bending rigidity of the triangular lattice of beams under a uniform curvature
      (each beam at angle t to the bending direction bends by cos^2 t and twists by
      sin t cos t; 2 sqrt(3) beams per unit area, averages over t = 0, 60, 120 deg 3/8 and 1/8):
      D = 2 sqrt(3) (3/8 EI_h + 1/8 GJ), EI_h = Yb w h^3/12, GJ from (B9) of the beam kernel.
    - In-plane stiffness of its central springs k = EA = Yb w h: Y2D = 2 k / sqrt(3),
      Poisson ratio 1/3; the plate's effective thickness h_eff = sqrt(12 (1 - 1/9) D / Y2D) and
      Foeppl-von Karman number Y2D W^2 / D.
    - Ridge width (Lobkovsky) w_r = h_eff^(1/3) X^(2/3) for a ridge as long as the cube X.
    - Bending mode of wavelength W: omega = k^2 sqrt(D / rho), rho = 2/sqrt(3) per unit area;
      underdamped when gamma_t < 2 omega; relaxation time 2/gamma_t (underdamped) or
      gamma_t / omega^2 (overdamped).
    - First wrinkle wavelength under a compressive stress growing as sigma = Y2D edot t,
      edot = (X0 - X3) / (T W): a mode k grows as exp(s t) with rho s^2 + gamma' s = sigma k^2
      - D k^4 (gamma' = gamma_t rho), fastest at k^2 = sigma / (2 D), where
      s(sigma) = (sqrt(gamma'^2 + rho sigma^2 / D) - gamma') / (2 rho) (inertial limit
      sigma / (2 sqrt(D rho)), overdamped sigma^2 / (4 D gamma')). The first wrinkles appear
      when that mode has grown by ``efolds`` e-foldings, int_0^t* s dt = N, i.e.
      int_0^sigma* s dsigma = N Y2D edot; lambda* = 2 pi sqrt(2 D / sigma*) at that sigma*.
    """
    given = {"membrane_Yb": Yb, "membrane_nu": nu, "membrane_w": w, "membrane_h": h,
             "membrane_gamma_t": gamma_t}
    if any(v is None for v in given.values()):    # the rest from the parameter set's file
        values = io_params.set_values(io_params.POTENTIALS, potential)
        given = {k: float(values[k]) if v is None else v for k, v in given.items()}
    Yb, nu, w, h, gamma_t = (given[k] for k in ("membrane_Yb", "membrane_nu", "membrane_w",
                                                "membrane_h", "membrane_gamma_t"))
    sec = beam.section(Yb, nu, w, h)              # (B9), Roark: the kernel's port
    EI, GJ = sec["EI_h"], sec["GJ"]
    D = 2.0 * np.sqrt(3.0) * (3.0 / 8.0 * EI + 1.0 / 8.0 * GJ)
    Y2D = 2.0 * sec["EA"] / np.sqrt(3.0)
    rho = 2.0 / np.sqrt(3.0)
    h_eff = np.sqrt(12.0 * (1.0 - 1.0 / 9.0) * D / Y2D)
    X0 = W + FIG1_X0_MARGIN if X0 is None else X0
    X3 = FIG1_X3_RATIO * W if X3 is None else X3
    edot = (X0 - X3) / T / W
    k = 2.0 * np.pi / W
    omega = k * k * np.sqrt(D / rho)
    sigma = first_wrinkle_stress(D, rho, gamma_t * rho, efolds * Y2D * edot)
    X_ridge = X0 - (X0 - X3) * PAPER_STAGES["ridge"] / PAPER_T
    return {"D": D, "Y2D": Y2D, "h_eff": h_eff, "fvk": Y2D * W * W / D,
            "ridge_width": h_eff ** (1.0 / 3.0) * X_ridge ** (2.0 / 3.0),
            "omega_W": omega, "underdamped_W": gamma_t < 2.0 * omega,
            "relax_W": 2.0 / gamma_t if gamma_t < 2.0 * omega else gamma_t / omega ** 2,
            "strain_rate": edot, "first_stress": sigma,
            "first_wavelength": 2.0 * np.pi * np.sqrt(2.0 * D / sigma)}


SCALES_W = 40.0   # the paper's width: the W of the scales line of every parameter file
SCALES_TAG = "# scales (membrane.workflow.calibration.set_scales, W = "
_SCALES_LINE = re.compile(r"^# scales \(membrane\.workflow\.calibration\.set_scales, "
                          r"W = ([0-9.]+)\): (.+)$", re.M)


def set_scales(potentials: str, name: str, W: float = SCALES_W) -> Dict[str, object]:
    """The scales that the header of ``potentials/<name>.membrane`` quotes (its ``# scales``
    line), from the file's own values (:func:`membrane.io.params.set_values`, the files it
    includes after its own): of :func:`sheet_scales` at width ``W`` the lowest bending mode's
    ``omega_W`` (1/τ), whether it is under- or overdamped (γ_t < 2 ω_W) and its relaxation time
    ``relax_W`` (τ; 2 m/γ_t underdamped, γ_t/ω_W² overdamped) and the plate's effective thickness
    ``h_eff`` (d); the damping times of one sphere, m/γ_t and I/γ_r (τ; m = 1, I = m d²/10 of a
    sphere of diameter d = 1)."""
    v = io_params.set_values(potentials, name)
    num = {k: float(v[f"membrane_{k}"]) for k in ("Yb", "nu", "w", "h", "gamma_t", "gamma_r")}
    s = sheet_scales(W, Yb=num["Yb"], nu=num["nu"], w=num["w"], h=num["h"],
                     gamma_t=num["gamma_t"])
    return {"omega_W": s["omega_W"],
            "mode": "underdamped" if s["underdamped_W"] else "overdamped",
            "relax_W": s["relax_W"], "m/gamma_t": 1.0 / num["gamma_t"],
            "I/gamma_r": 0.1 / num["gamma_r"], "h_eff": s["h_eff"]}


def _short(value: float, digits: int) -> str:
    """``value`` to ``digits`` significant digits, exponents without + and leading zeros."""
    return re.sub(r"e\+?(-?)0*(\d)", r"e\1\2", f"{value:.{digits}g}")


def scales_line(potentials: str, name: str, W: float = SCALES_W, digits: int = 3) -> str:
    """The ``# scales`` line of a parameter file's header (:func:`set_scales`, ``digits``
    significant digits)."""
    sc = set_scales(potentials, name, W)
    items = [f"omega_W = {_short(sc['omega_W'], digits)}", str(sc["mode"])] + \
        [f"{k} = {_short(sc[k], digits)}" for k in ("relax_W", "m/gamma_t", "I/gamma_r", "h_eff")]
    return f"{SCALES_TAG}{W:g}): " + ", ".join(items)


def _significant(text: str) -> int:
    """The significant digits of a quoted number (``0.219``: 3, ``1.04e4``: 3, ``2e-3``: 1)."""
    mantissa = re.split(r"[eE]", text.strip().lstrip("+-"))[0].replace(".", "").lstrip("0")
    return max(len(mantissa), 1)


def check_scales(potentials: str, name: str, text: Optional[str] = None) -> List[str]:
    """What is wrong with the ``# scales`` line of ``potentials/<name>.membrane`` (``text``: its
    header, by default the file's): none or more than one line, a missing or unknown name, a
    quoted number that is not :func:`set_scales`'s rounded to the digits it is quoted with, the
    wrong damping regime. Empty if the line is right."""
    if text is None:
        with open(os.path.join(potentials, f"{name}.membrane"), encoding="utf-8") as handle:
            text = handle.read()
    lines = _SCALES_LINE.findall(text)
    if len(lines) != 1:
        return [f"{name}.membrane: {len(lines)} lines '{SCALES_TAG}...' (one expected)"]
    W, body = float(lines[0][0]), lines[0][1]
    want = set_scales(potentials, name, W)
    problems, seen = [], set()
    for item in (i.strip() for i in body.split(",")):
        key, _, quoted = (p.strip() for p in item.partition("="))
        if not quoted:
            seen.add("mode")
            if key != want["mode"]:
                problems.append(f"{name}.membrane: '{key}', but the mode is {want['mode']}")
            continue
        seen.add(key)
        if key not in want or key == "mode":
            problems.append(f"{name}.membrane: unknown scale '{key}'")
            continue
        n = _significant(quoted)
        exact = float(want[key])
        if float(f"{exact:.{n - 1}e}") != float(quoted):
            problems.append(f"{name}.membrane: {key} = {quoted}, but set_scales gives "
                            f"{exact:.{n + 1}g} ({_short(exact, n)} to {n} digits)")
    problems += [f"{name}.membrane: no {k} in its scales line" for k in want if k not in seen]
    return problems


COLUMNS = [("run", "run", "{}"), ("W", "W", "{:g}"), ("gamma_t", "γ_t", "{:g}"),
           ("gamma_r", "γ_r", "{:g}"), ("h", "h", "{:g}"), ("theory", "beam", "{}"),
           ("potential", "set", "{}"), ("contact", "contact", "{}"), ("noise", "noise", "{:g}"),
           ("seed", "seed", "{:.0f}"),
           ("T", "T", "{:g}"), ("rate_damping", "γ_t·700/T", "{:g}"),
           ("cost_core_s", "core-s", "{:.0f}"),
           ("lambda_t200", "λ at 2/7 T", "{:.1f}"), ("ratio_t200", "A/λ", "{:.3f}"),
           ("wrinkle_t", "t wrinkles", "{:.1f}"), ("wrinkle_X_W", "X/W", "{:.3f}"),
           ("wrinkle_lambda", "λ", "{:.1f}"),
           ("ridge_t", "t ridge", "{:.1f}"), ("ridge_X_W", "X/W", "{:.3f}"),
           ("frac_p06_t400", "p<0.6 at 4/7 T", "{:.4f}"), ("frac_p06_t500", "at 5/7 T", "{:.4f}"),
           ("min_p", "lowest p", "{:.2f}"),
           ("iridge_t", "t interior p<0.6", "{:.1f}"), ("iridge_X_W", "X/W", "{:.3f}"),
           ("iridge_n400", "interior p<0.6 at 4/7 T", "{:d}"), ("iridge_n500", "at 5/7 T", "{:d}"),
           ("iridge_max", "most", "{:d}"),
           ("longest_beam", "longest beam", "{:.2f}"),
           ("last_X_W", "end X/W", "{:.3f}")]


def markdown(rows: Sequence[Dict[str, object]]) -> str:
    """The rows as a markdown table (— where a stage was not reached)."""
    lines = ["| " + " | ".join(h for _, h, _ in COLUMNS) + " |",
             "|" + "---|" * len(COLUMNS)]
    for r in rows:
        cells = [fmt.format(r[k]) if r.get(k) is not None else "—" for k, _, fmt in COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


PAPER_W = 40.0           # the paper's size of Fig. 1


def paper_side(t: float, W: float = PAPER_W) -> float:
    """The cube's side at time t of the paper's schedule for a W x W sheet of spacing 1:
    linear from X0 = W + 2 at t = 0 to X3 = (1 + eps_X) X_c at t = 700, X_c = (N (pi/6) /
    phi_hat_c)^(1/3), N the sheet's sites (examples/fig1/in.fig1's full variant)."""
    nx, ny = io_params.sheet_grid(W)
    Xc = (nx * ny * np.pi / 6.0 / paper.FIG4["phi_hat_c"]) ** (1.0 / 3.0)
    return paper.stage_side(W + FIG1_X0_MARGIN, (1.0 + paper.EPS_X) * Xc, t)


def figure(rows: Sequence[Dict[str, object]], out: str, name: str = "calibration") -> List[str]:
    """Stage X/W against rate_damping, one marker per run and stage; the paper's stage X/W on
    its W = 40 schedule (X linear from X0 = W + 2 = 42 to X3 = (1 + 1.6) X_c = 28.1 over 700,
    X_c of the W = 40 sheet at phi_hat_c, :func:`paper_side`) drawn as lines."""
    fig, ax = plt.subplots(figsize=(6, 4))
    for stage, tp in PAPER_STAGES.items():
        ax.axhline(paper_side(tp) / PAPER_W, ls=":", color="grey")
        ax.text(1.02, paper_side(tp) / PAPER_W, f"paper: {stage}s\nby t = {tp:g}",
                transform=ax.get_yaxis_transform(), fontsize=7, va="center")
    colours: Dict[tuple, str] = {}
    for stage, marker in (("wrinkle", "o"), ("ridge", "s")):
        for r in rows:
            key = (r["W"], r["T"])
            colour = colours.setdefault(key, f"C{len(colours)}")
            if r.get(f"{stage}_X_W") is not None:
                ax.scatter(r["rate_damping"], r[f"{stage}_X_W"], marker=marker, c=colour,
                           label=f"{stage}s, W = {r['W']:g}, T = {r['T']:g}")
            else:
                ax.scatter(r["rate_damping"], r["last_X_W"], marker=marker, facecolors="none",
                           edgecolors=colour)
    handles, labels = ax.get_legend_handles_labels()
    seen = dict(zip(labels, handles))
    ax.legend(seen.values(), seen.keys(), fontsize=7)
    ax.set_xscale("log")
    ax.set_xlabel(r"$\gamma_t \cdot 700/T$ (damping on the paper's schedule)")
    ax.set_ylabel("X/W at the stage (open: none by this X/W)")
    fig.tight_layout()
    return save_figure(fig, out, name)


BASELINE = {"theory": "euler", "h": 1.0, "contact": "hooke", "noise": 0.05}


def variant(r: Dict[str, object]) -> str:
    """What a row changes from the paper's beams and contacts ("" for none): beam theory,
    h, contact law, noise amplitude, tether (the parameter set paper-tethered)."""
    parts = [f"{k} {r.get(k)}" for k, v in BASELINE.items()
             if r.get(k) is not None and r.get(k) != v]
    if r.get("potential") == "paper-tethered":
        parts.append("tether")
    return ", ".join(parts)


def variants_figure(rows: Sequence[Dict[str, object]], out: str,
                    name: str = "calibration_variants") -> List[str]:
    """The first ridge (min p < 0.6) in paper-schedule time, t 700/T, of every row, grouped by
    (W, rate_damping) and by what it changes (:func:`variant`): one column per group, one dot
    per seed: the first site of any kind (thermo, squares) and the first interior site (dump
    frames, triangles; rows that have :func:`interior_ridge`'s fields); a run without one is
    drawn open at the end of its schedule (t 700/T = 700)."""
    groups: Dict[tuple, List[Dict[str, object]]] = {}
    for r in rows:
        groups.setdefault((r["W"], r["rate_damping"], variant(r) or "paper's beams"), []).append(r)
    keys = sorted(groups, key=lambda k: (k[0], k[1], k[2] != "paper's beams", k[2]))
    fig, ax = plt.subplots(figsize=(max(6.0, 0.45 * len(keys) + 2.0), 4.2))
    labelled = set()
    for x, key in enumerate(keys):
        for r in groups[key]:
            for k, (field, marker, colour, dx) in enumerate(
                    (("ridge_t_paper", "s", "C0", -0.12), ("iridge_t_paper", "^", "C2", 0.12))):
                if field not in r:    # no dump.shape: no interior count
                    continue
                label = None
                if r[field] is not None and k not in labelled:
                    label = ("any site (thermo)", "interior site (dump)")[k]
                    labelled.add(k)
                if r[field] is None:
                    ax.scatter(x + dx, PAPER_T, marker=marker, facecolors="none",
                               edgecolors=colour)
                else:
                    ax.scatter(x + dx, r[field], marker=marker, c=colour, label=label)
    for tp, label in ((400.0, "paper: p < 0.6 at t = 400 (Fig. 3)"),
                      (500.0, "paper: ridges at t = 500 (Fig. 1)")):
        ax.axhline(tp, ls=":", color="grey")
        ax.text(len(keys) - 0.5, tp, label, fontsize=7, ha="right", va="bottom")
    ax.set_xticks(range(len(keys)))
    ax.set_xticklabels([f"W {k[0]:g}, rate {k[1]:g}\n{k[2]}" for k in keys], rotation=70,
                       fontsize=6, ha="right")
    ax.set_ylabel("first p < 0.6 at t 700/T (open: none by 700)")
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.legend(handles, labels, fontsize=7, loc="lower right")
    ax.set_ylim(0, PAPER_T * 1.05)
    fig.tight_layout()
    return save_figure(fig, out, name)


def shape_figure(rows: Sequence[Dict[str, object]], shapes: Dict[str, Dict[str, List[float]]],
                 out: str, name: str = "calibration_shape") -> List[str]:
    """The dominant wavelength and amplitude of each run's height field (``shape``) against the
    paper-schedule time t 700/T, one line per run, labelled by its rate_damping."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6))
    for k, r in enumerate(rows):
        sh = shapes.get(r["run"])
        if not sh:
            continue
        tp = np.asarray(sh["t"]) * PAPER_T / r["T"]
        label = f"{r['run']} (γ_t·700/T = {r['rate_damping']:g})"
        ax1.plot(tp, sh["wavelength"], "o-", ms=3, color=f"C{k}", label=label)
        ax2.plot(tp, sh["amplitude"], "o-", ms=3, color=f"C{k}")
    ax1.set_xlabel("t 700/T (paper-schedule time)")
    ax1.set_ylabel("dominant λ [d]")
    ax2.set_xlabel("t 700/T (paper-schedule time)")
    ax2.set_ylabel("its amplitude A [d]")
    ax1.legend(fontsize=6)
    fig.tight_layout()
    return save_figure(fig, out, name)


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="*", help="run folders (log.lammps of examples/fig1)")
    parser.add_argument("--table", default=None, metavar="JSON",
                        help="print the table of a calibration.json's rows (doc/CALIBRATION.md's)")
    parser.add_argument("--out", default=None, help="folder for calibration.json/.png/.svg")
    parser.add_argument("--scales", default=None, metavar="NAME",
                        help="print the '# scales' header line of potentials/NAME.membrane")
    parser.add_argument("--shape", nargs="*", default=None, metavar="RUN",
                        help="also the dump.shape series (of the named runs only, if any)")

    def body():
        if args.table:
            with open(args.table, encoding="utf-8") as handle:
                print(markdown(json.load(handle)["rows"]))
            return
        if args.scales:
            print(scales_line(io_params.POTENTIALS, args.scales))
            return
        if not args.runs:
            raise ValueError("give run folders (or --table calibration.json)")
        rows = [row(folder) for folder in args.runs]
        data = {"rows": rows}
        if args.out and args.shape is not None:
            data["shape"] = {r["run"]: shape(f) for r, f in zip(rows, args.runs)
                             if os.path.isfile(os.path.join(f, "dump.shape"))}
            for r in rows:
                if r["run"] in data["shape"]:
                    interior_ridge(r, data["shape"][r["run"]])
        print(markdown(rows))
        if args.out:
            os.makedirs(args.out, exist_ok=True)
            write_json(data, args.out, "calibration")
            figure(rows, args.out)
            variants_figure(rows, args.out)
            if args.shape is not None:
                shape_figure([r for r in rows if r["run"] in data["shape"]
                              and (not args.shape or r["run"] in args.shape)], data["shape"],
                             args.out)

    args = parser.parse_args(argv)
    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
