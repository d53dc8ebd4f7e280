# SPDX-License-Identifier: GPL-2.0-only
"""Stiffness of the crumpled membrane (Fig. 4 of the paper).

(A) F/(Y_s W) against (X - X_c)/X_c on log-log axes, with the fitted law

    F/(Y_s W) = C ((X - X_c)/X_c)^p,   paper/experiment: p = -1.85 (K ~ (V_c - V)^-2.85),

X_c fitted per log (membrane width W); saturation (data leaving the law toward small
(X - X_c)/X_c) starts, in the paper, at (X - X_c)/X_c ~ 0.03.
(B) F/(Y_s W) against the solid volume fraction phi = sum (pi/6) d^3 / X^3, with the membrane
regime C_m (phi_hat_c - phi)^p_m (paper: p_m = -1.85, phi_hat_c ~ 0.76) and the granular
regime C_g (phi - phi_c)^beta (paper: beta = 1.62, phi_c ~ 0.67), each fitted with its
exponent free and with the exponent held at the paper's value.

F is the total wall force (force units; ``units lj``: Y_s d^2 ... as the deck sets), X the
cube side (length, d), Y_s the contact stiffness (force/length for Hooke), so F/(Y_s W) is
dimensionless. Thermo columns (defaults): X ``f_box[1]``, F ``f_box[2]``, phi ``f_box[11]``.
F is extensive: use ``thermo_modify norm no`` in the deck (or pass ``--norm-atoms``).

Per log, where it prints the energies (potentials/thermo.membrane): the split of the walls' work
over phi windows and the dissipated fraction dE_d/dW_ext over phi 0.02-0.3
(:mod:`membrane.measures.work_split`): how much of the work behind F went into the fluid's drag.

Fit windows (arguments, in phi): (A) phi in [0.04, 0.70] (the paper's range (X-X_c)/X_c from
~1.6 to ~0.03); (B) membrane phi in [0.30, 0.72], granular phi >= 0.72 (the crossover). The
crossover is where the law of (A) saturates: when (A) finds a saturation onset below phi = 0.72,
the membrane window ends and the granular window starts there instead (saturated points are
not in the membrane regime; unless the windows are given explicitly, ``split=False``).
phi at X_c, phi(X_c) = phi X^3 / X_c^3, is reported as the critical fraction of (A), next to the
paper's phi_hat_c. A fitted critical fraction outside (0, 1) is no physical fraction: it is left
out of the numbers (with a note), not reported next to the paper's value.

Command line::

    python3 -m membrane.measures.stiffness --log log.W40 40 --log log.W80 80 --Ys 1e7 --out DIR
"""

from __future__ import annotations

import argparse
import sys
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from .. import paper
from ..stats import fits, identify, slopes
from . import work_split

from ..io import thermo
from ..io.output import number, plt, run_cli, save_figure, write_json

PAPER = paper.FIG4
SLOPE_M = 3        # local slopes: least squares over 2 m + 1 consecutive rows
SLOPE_FRAC = 0.5   # the onset: the local slope has lost this fraction of its steepest value
# windows of the exponent profiles (edges in phi): lower edges, upper edges
PROFILE = {"A": ((0.04, 0.1, 0.2, 0.3, 0.4), (0.60, 0.62, 0.64, 0.66, 0.68, 0.70)),
           "membrane": ((0.2, 0.3, 0.4), (0.60, 0.62, 0.64, 0.66, 0.68, 0.70)),
           "granular": ((0.62, 0.64, 0.66, 0.68, 0.70, 0.72), (0.76, 0.78, 0.80))}
# exponents held fixed in the joint (phi_c, exponent) regions
JOINT = {"membrane": tuple(np.round(np.arange(-6.0, -0.95, 0.1), 2)),
         "granular": tuple(np.round(np.arange(0.5, 3.05, 0.1), 2))}


def load(path: str, W: float, Ys: float, cols: Sequence[str] = ("f_box[1]", "f_box[2]",
                                                                 "f_box[11]"),
         norm_atoms: Optional[float] = None, allow_incomplete: bool = False) -> Dict:
    """X, F, phi and y = F/(Y_s W) of one log (runs joined); ``split``: its work split
    (:func:`membrane.measures.work_split.from_table`), or None and ``split_note`` why not."""
    table = thermo.read_series(path, allow_incomplete=allow_incomplete)
    X, F, phi = (np.asarray(thermo.column(table, c, path), float) for c in cols)
    if norm_atoms:
        F = F * norm_atoms
    try:
        split, why = work_split.from_table(table, source=path), None
    except (KeyError, ValueError) as err:
        split, why = None, f"no work split: {str(err).strip(chr(39))}"
    return {"path": path, "W": W, "X": X, "F": F, "phi": phi, "y": F / (Ys * W),
            "split": split, "split_note": why}


def _window(phi, y, lo, hi):
    return (phi >= lo) & (phi <= hi) & (y > 0) & np.isfinite(y)


def _edge_name(fit: "fits.PowerLawFit", what: str) -> Dict[str, str]:
    """The fit's bounds, named for the report: ``{parameter: bound}``."""
    return {k: f"{what}: {v}" for k, v in fit.at_bound.items()}


def local_slope_onset(X, y, X_c: float, ci_x_c=None, m: int = SLOPE_M,
                      frac: float = SLOPE_FRAC, eps_max: Optional[float] = None) -> Optional[Dict]:
    """Saturation onset from the local slope s = d ln F/d ln eps, eps = (X - X_c)/X_c.

    s from :func:`membrane.stats.slopes.local_slope` (smoothing: ``2 m + 1`` consecutive
    rows); the onset is where s, from its steepest value s_min toward smaller eps, rises above
    ``frac`` * s_min (:func:`membrane.stats.slopes.band_exit`). Uncertainty: the range of the
    onset over m - 1, m, m + 1 and X_c at the ends of its 95% CI (``ci_x_c``). None if no exit
    is seen. ``eps_max``: only rows of eps <= eps_max (the fit window's upper end)."""
    def one(xc, mm):
        ok = (X > xc) & (y > 0) & np.isfinite(y)
        if eps_max is not None:
            ok &= X <= xc * (1.0 + eps_max)
        u = np.log((X[ok] - xc) / xc)
        s, se = slopes.local_slope(u, np.log(y[ok]), mm)
        ex = slopes.band_exit(u, s, frac)
        return ex, u, s, se

    ex, u, s, se = one(X_c, m)
    if ex is None:
        return None
    trials = [one(xc, mm)[0] for xc in [X_c] + list(ci_x_c or []) for mm in (m - 1, m, m + 1)
              if mm >= 1]
    eps_t = [float(np.exp(t["u"])) for t in trials if t is not None]
    order = np.argsort(u)
    return {"eps": float(np.exp(ex["u"])), "range": [min(eps_t), max(eps_t)],
            "eps_steepest": float(np.exp(ex["u_steepest"])), "s_min": ex["s_min"],
            "level": ex["level"], "m": m, "frac": frac,
            "smoothing": f"local linear least squares over {2 * m + 1} consecutive rows in "
                         f"(ln eps, ln F); onset where the slope rises above {frac:g} of its "
                         f"steepest value; range over m = {m - 1}..{m + 1} and X_c's 95% CI",
            "curve": {"eps": np.exp(u[order]).tolist(), "s": s[order].tolist(),
                      "se": se[order].tolist()}}


def _profile(x, y, side, los, his, select=None, headline=None) -> Dict:
    """The window profile over ``los`` x ``his`` and, when it is not among them, the headline
    fit's own window (so that the headline exponent lies in the range the profile reports)."""
    prof = identify.window_profile(x, y, side, los, his, select=select)
    if headline is not None and [float(headline[0]), float(headline[1])] not in \
            [[w["lo"], w["hi"]] for w in prof]:
        prof += identify.window_profile(x, y, side, [headline[0]], [headline[1]], select=select)
    return {"edges": {"lo": list(los), "hi": list(his)}, "windows": prof,
            "headline": list(headline) if headline is not None else None,
            "verdict": identify.stability(prof)}


def analyse(run: Dict, fit_phi: Tuple[float, float] = (0.04, 0.70),
            membrane_phi: Tuple[float, float] = (0.30, PAPER["crossover"]),
            granular_phi: Tuple[float, float] = (PAPER["crossover"], 1.0), sat_tol: float = 0.3,
            bootstrap: int = 0, split: bool = True) -> Dict:
    """Fits of one log: (A) X_c and p; the saturation onset; (B) the two regimes in phi;
    for each the bounds hit, the profile over fit windows and (B) the joint region.

    The onset is the local slope's (:func:`local_slope_onset`); (A) is fitted again on the
    window that ends there (``A_slope``). With ``split``, an onset below the membrane window's
    upper end moves the boundary between the membrane and granular windows down to its phi.
    The old rule (where the data leave the fitted line by ``sat_tol``) is kept as
    ``eps_departure``."""
    X, y, phi = run["X"], run["y"], run["phi"]
    N = float(np.median(phi * X ** 3))  # N pi/6 d^3 = phi X^3 is constant
    res: Dict = {"W": run["W"], "log": run["path"], "notes": []}
    sel = _window(phi, y, *fit_phi)
    try:
        fA = fits.fit_power_law(X[sel], y[sel], side="above", bootstrap=bootstrap)
        Xc = fA.x_c
        res["A"] = fA
        res["X_c"] = Xc
        res["A_bounds"] = _edge_name(fA, f"the smallest X of the fit window "
                                         f"(its upper edge phi = {fit_phi[1]:g})")
        res["eps_fit"] = [float((X[sel].min() - Xc) / Xc), float((X[sel].max() - Xc) / Xc)]
        eps = (X - Xc) / Xc
        law = fits.PowerLawFit(x_c=0.0, C=fA.C * Xc ** fA.exponent, exponent=fA.exponent,
                               side="above", ci={}, n=fA.n, rms_log=fA.rms_log,
                               method=fA.method)
        res["A_eps"] = law
        res["eps_departure"] = fits.saturation_onset(eps, y, law, tol=sat_tol,
                                                     fit_min=res["eps_fit"][0])
        res["phi_Xc"] = N / Xc ** 3
        # the steep stretch is looked for in the membrane regime (phi >= membrane_phi[0]): below
        # it the steepest local slope is the first contact's, where F rises from ~0 (the quick
        # W = 8, 12 runs: eps 1.2-1.5, phi 0.05-0.07, measured)
        eps_membrane = float((N / membrane_phi[0]) ** (1.0 / 3.0) / Xc - 1.0)
        onset = local_slope_onset(X, y, Xc, fA.ci.get("x_c"),
                                  eps_max=min(res["eps_fit"][1], eps_membrane))
        res["onset"] = onset
        res["eps_sat"] = onset["eps"] if onset else None
        if onset:
            phi_sat = N / (Xc * (1.0 + onset["eps"])) ** 3
            res["phi_sat"] = phi_sat
            onset["phi"] = phi_sat
            onset["phi_range"] = sorted(N / (Xc * (1.0 + e)) ** 3 for e in onset["range"])
            sel2 = _window(phi, y, fit_phi[0], phi_sat)
            try:
                f2 = fits.fit_power_law(X[sel2], y[sel2], side="above")
                res["A_slope"] = {"fit": f2, "window": [fit_phi[0], phi_sat],
                                  "phi_Xc": N / f2.x_c ** 3,
                                  "bounds": _edge_name(f2, f"the smallest X of the window "
                                                           f"ending at the onset phi = "
                                                           f"{phi_sat:.4f}")}
            except ValueError as err:
                res["notes"].append(f"W={run['W']:g}: (A) on the onset's window skipped: {err}")
            if split and membrane_phi[0] < phi_sat < membrane_phi[1]:
                membrane_phi = (membrane_phi[0], phi_sat)
                granular_phi = (phi_sat, granular_phi[1])
                res["notes"].append(f"W={run['W']:g}: saturation onset (local slope) at phi = "
                                    f"{phi_sat:.3f}: membrane regime fitted on phi "
                                    f"{membrane_phi[0]:g}..{phi_sat:.3f}, granular on phi >= "
                                    f"{phi_sat:.3f}")
        res["profile_A"] = _profile(X, y, "above", PROFILE["A"][0], PROFILE["A"][1], phi,
                                    headline=fit_phi)
    except ValueError as err:
        res["notes"].append(f"fit A skipped: {err}")
    res["windows"] = {"membrane": list(membrane_phi), "granular": list(granular_phi)}
    for key, side, win, paper_p in (("membrane", "below", membrane_phi, PAPER["exponent"]),
                                    ("granular", "above", granular_phi, PAPER["beta"])):
        sel = _window(phi, y, *win)
        for variant, p in (("free", None), ("paper_exponent", paper_p)):
            try:
                f = fits.fit_power_law(phi[sel], y[sel], side=side, exponent=p,
                                       bootstrap=bootstrap)
                if not 0.0 < f.x_c < 1.0:
                    res["notes"].append(f"W={run['W']:g}: {key} regime ({variant}): fitted "
                                        f"critical fraction {f.x_c:.3g} (exponent "
                                        f"{f.exponent:.3g}) is outside (0, 1): no such regime "
                                        f"in phi {win[0]:.3g}..{win[1]:.3g}; not reported")
                    continue
                res[f"{key}_{variant}"] = f
            except ValueError as err:
                res["notes"].append(f"{key} regime ({variant}) skipped: {err}")
        res[f"profile_{key}"] = _profile(phi, y, side, *PROFILE[key], headline=win)
        if int(sel.sum()) >= 5:
            res[f"joint_{key}"] = identify.joint_region(phi[sel], y[sel], side, JOINT[key])
    g = res.get("granular_free")
    if g is not None:
        ok = (phi > g.x_c) & (y > 0) & (phi >= granular_phi[0])
        u = np.log(phi[ok] - g.x_c)
        s, se = slopes.local_slope(u, np.log(y[ok]), SLOPE_M)
        order = np.argsort(u)
        res["slope_granular"] = {"phi_c": g.x_c, "m": SLOPE_M,
                                 "curve": {"dphi": np.exp(u[order]).tolist(),
                                           "s": s[order].tolist(), "se": se[order].tolist()},
                                 "range": [float(np.nanmin(s)), float(np.nanmax(s))]}
    return res


def _undetermined(profile: Optional[Dict]) -> str:
    """A fit line's legend suffix when its exponent's window profile does not determine it:
    the range the exponent spans over the fit windows."""
    verdict = (profile or {}).get("verdict")
    if not verdict or verdict.get("determined", True):
        return ""
    span = verdict.get("range")
    return (f" (exp. not determined: {span[0]:.2f} to {span[1]:.2f} over "
            f"{verdict['windows_fitted']} windows)" if span else " (exp. not determined)")


def _exponent_number(f, verdict: Optional[Dict], paper) -> dict:
    """An exponent's entry: the fit, and whether the window profile determines it."""
    if verdict is None:
        return number(f.exponent, f.ci.get("exponent"), paper)
    return number(f.exponent, f.ci.get("exponent"), paper, determined=verdict["determined"],
                  spans=verdict.get("range"), windows=verdict.get("windows"),
                  note=f"profile over {verdict['windows_fitted']} fit windows "
                       f"({verdict['windows_free']} with no parameter at a bound)")


def _numbers(run: Dict, res: Dict, tag: str) -> Dict:
    """The ``numbers`` entries of one log."""
    out: Dict = {}
    if "A" in res:
        fA, bounds = res["A"], res["A_bounds"]
        out[f"{tag}: exponent p of (X-X_c)"] = _exponent_number(
            fA, res.get("profile_A", {}).get("verdict"), PAPER["exponent"])
        out[f"{tag}: X_c"] = number(fA.x_c, fA.ci.get("x_c"), unit="d", bounds=bounds)
        out[f"{tag}: φ at X_c (fit A)"] = number(
            res.get("phi_Xc"), paper=PAPER["phi_hat_c"], bounds=bounds,
            note="Σ(π/6)d³/X_c³; the paper's φ̂_c of the divergence")
        on = res.get("onset")
        out[f"{tag}: saturation onset (X-X_c)/X_c"] = number(
            on["eps"] if on else None, on["range"] if on else None, PAPER["eps_sat"],
            note=(f"local slope back to {SLOPE_FRAC:g} of its steepest "
                  f"({on['s_min']:.2f} at {on['eps_steepest']:.3g}); bracket: range over "
                  "the smoothing and X_c's CI, not a CI") if on else "no onset seen")
        if on:
            out[f"{tag}: φ at the saturation onset"] = number(
                on["phi"], on["phi_range"], PAPER["crossover"],
                note="bracket: range over the smoothing and X_c's CI")
        sw = res.get("A_slope")
        if sw:
            out[f"{tag}: φ at X_c (fit A ending at the onset)"] = number(
                sw["phi_Xc"], paper=PAPER["phi_hat_c"], bounds=sw["bounds"],
                note=f"(A) refitted on φ {sw['window'][0]:g}..{sw['window'][1]:.4f}")
    for key, pname in (("membrane", "phi_hat_c"), ("granular", "phi_c")):
        verdict = res.get(f"profile_{key}", {}).get("verdict")
        for variant in ("free", "paper_exponent"):
            f = res.get(f"{key}_{variant}")
            if f is None:
                continue
            label = "φ̂_c" if key == "membrane" else "φ_c"
            edge = "upper" if key == "membrane" else "lower"
            out[f"{tag}: {label} ({key}, exponent {variant.replace('_', ' ')})"] = number(
                f.x_c, f.ci.get("x_c"), PAPER[pname],
                bounds=_edge_name(f, f"the {edge} edge of the {key} window"))
            if variant == "free":
                out[f"{tag}: {key} exponent"] = _exponent_number(
                    f, verdict, PAPER["exponent"] if key == "membrane" else PAPER["beta"])
    return out


def _joint_notes(res: Dict, tag: str) -> List[str]:
    notes = []
    for key, label in (("membrane", "φ̂_c"), ("granular", "φ_c")):
        j = res.get(f"joint_{key}")
        if not j or j["exponent_range"] is None:
            continue
        lo, hi = j["exponent_range"]
        a, b = j["x_c_range"]
        notes.append(f"{tag}: {key} regime: the rms of ln F is within {j['delta_rms']:g} of the "
                     f"best ({j['best']['rms_log']:.4f}) for exponents {lo:.2f}..{hi:.2f} with "
                     f"{label} refitted to {a:.3f}..{b:.3f}"
                     + (" (the region reaches the end of the exponents tried)"
                        if j.get("grid_edge") else ""))
    return notes


def _per_log(res: Dict) -> Dict:
    keep = ("W", "log", "X_c", "eps_sat", "eps_departure", "eps_fit", "phi_Xc", "phi_sat",
            "windows", "onset", "slope_granular", "profile_A", "profile_membrane",
            "profile_granular", "joint_membrane", "joint_granular")
    out = {k: v for k, v in res.items() if k in keep}
    if "A_slope" in res:
        sw = res["A_slope"]
        out["A_slope"] = {"window": sw["window"], "phi_Xc": sw["phi_Xc"], "x_c": sw["fit"].x_c,
                          "exponent": sw["fit"].exponent, "at_bound": bool(sw["bounds"]),
                          "bounds": sw["bounds"]}
    out["at_bound"] = {name: v for name, v in (("A", res.get("A_bounds")),) if v}
    return out


def _band(ax, x, s, se, col):
    """The local slope's +-1 standard error, shaded (in the legend as one entry)."""
    s, se = np.asarray(s, float), np.asarray(se, float)
    ax.fill_between(x, s - se, s + se, color=col, alpha=0.2, lw=0, label="±1 s.e. of the slope")


def figure(runs: List[Dict], results: List[Dict], out: str, name: str = "fig4",
           inputs: Optional[dict] = None) -> dict:
    fig, ((a, b), (c, d)) = plt.subplots(2, 2, figsize=(17, 10))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    numbers: Dict = {}
    fits_out: Dict = {}
    notes: List[str] = []
    for k, (run, res) in enumerate(zip(runs, results)):
        col = colors[k % len(colors)]
        tag = f"W={run['W']:g}"
        numbers.update(_numbers(run, res, tag))
        if run.get("split"):
            numbers[f"{tag}: {work_split.headline_label()}"] = number(
                run["split"]["dissipated_fraction"], unit="",
                note=work_split.HEADLINE_NOTE)
        notes += res["notes"] + _joint_notes(res, tag)
        notes += [f"{tag}: {run['split_note']}"] if run.get("split_note") else []
        if "A" in res:
            eps = (run["X"] - res["X_c"]) / res["X_c"]
            ok = (eps > 0) & (run["y"] > 0)
            a.loglog(eps[ok], run["y"][ok], ".", ms=3, color=col, label=f"{tag} data")
            law = res["A_eps"]
            e = np.logspace(np.log10(max(res["eps_fit"][0], 1e-6)), np.log10(res["eps_fit"][1]))
            flag = " (X_c at bound)" if res["A_bounds"] else ""
            a.loglog(e, law.C * e ** law.exponent, "-", color=col, lw=1.5,
                     label=f"{tag} fit: p = {law.exponent:.2f}{flag}")
            fits_out[f"{tag} A"] = res["A"]
            on = res.get("onset")
            if on:
                for ax in (a, c):
                    ax.axvspan(*on["range"], color=col, alpha=0.15, lw=0)
                    ax.axvline(on["eps"], color=col, ls=":", lw=1.2,
                               label=f"{tag} onset {on['eps']:.3f} "
                                     f"[{on['range'][0]:.3f}, {on['range'][1]:.3f}]")
                cur = on["curve"]
                c.semilogx(cur["eps"], cur["s"], "-", color=col, lw=1.2,
                           label=f"{tag} local slope (m = {on['m']})")
                _band(c, cur["eps"], cur["s"], cur["se"], col)
                c.axhline(on["level"], color=col, ls="--", lw=0.8,
                          label=f"{tag} band edge {on['frac']:g}×{on['s_min']:.2f}")
            if res.get("A_slope"):
                fits_out[f"{tag} A onset window"] = res["A_slope"]["fit"]
        okb = run["y"] > 0
        b.semilogy(run["phi"][okb], run["y"][okb], ".", ms=3, color=col, label=f"{tag} data")
        for key, ls in (("membrane", "--"), ("granular", "-.")):
            for variant in ("free", "paper_exponent"):
                f = res.get(f"{key}_{variant}")
                if f is None:
                    continue
                fits_out[f"{tag} {key} {variant}"] = f
                if variant == "free":
                    label = "φ̂_c" if key == "membrane" else "φ_c"
                    xs = np.linspace(*f.x_range, 100)
                    b.semilogy(xs, f.predict(xs), ls, color=col, lw=1.5,
                               label=f"{tag} {key} fit: {label}={f.x_c:.3f}, "
                                     f"exp={f.exponent:.2f}"
                                     + _undetermined(res.get(f"profile_{key}")))
        sg = res.get("slope_granular")
        if sg:
            d.semilogx(sg["curve"]["dphi"], sg["curve"]["s"], "-", color=col, lw=1.2,
                       label=f"{tag}: φ_c = {sg['phi_c']:.3f} (granular fit), m = {sg['m']}")
            _band(d, sg["curve"]["dphi"], sg["curve"]["s"], sg["curve"]["se"], col)
    e = np.logspace(np.log10(0.03), np.log10(1.6))
    ys = [r["y"][r["y"] > 0] for r in runs]
    yref = np.nanmedian(np.concatenate(ys)) if ys and sum(len(v) for v in ys) else 1.0
    a.loglog(e, yref * (e / 0.2) ** PAPER["exponent"], "k-", lw=0.8, alpha=0.5,
             label=r"$\propto ((X-X_c)/X_c)^{-1.85}$ (experiment)")
    for ax in (a, c):
        ax.axvline(PAPER["eps_sat"], color="0.5", ls="--", lw=0.8,
                   label=f"paper saturation {PAPER['eps_sat']:g}")
    a.set_xlabel(r"$(X-X_c)/X_c$ (dimensionless)")
    a.set_ylabel(r"$F/(Y_s W)$ (dimensionless)")
    a.set_title("(A) stiffness against compression")
    for x, lab, ls in ((PAPER["phi_hat_c"], f"paper φ̂_c = {PAPER['phi_hat_c']:g}", ":"),
                       (PAPER["phi_c"], f"paper φ_c = {PAPER['phi_c']:g}", "-."),
                       (PAPER["crossover"], f"paper crossover {PAPER['crossover']:g}", "--")):
        b.axvline(x, color="0.6", ls=ls, lw=0.8, label=lab)
    b.set_xlabel(r"solid volume fraction $\phi$ (dimensionless)")
    b.set_ylabel(r"$F/(Y_s W)$ (dimensionless)")
    b.set_title("(B) stiffness against packing fraction")
    c.axhline(PAPER["exponent"], color="k", lw=0.8, alpha=0.5, label="paper −1.85")
    c.set_xlabel(r"$(X-X_c)/X_c$ (dimensionless)")
    c.set_ylabel(r"local slope $d\,\ln F/d\,\ln((X-X_c)/X_c)$")
    c.set_title(f"(C) local slope of (A), {2 * SLOPE_M + 1}-row smoothing")
    d.axhline(PAPER["beta"], color="k", lw=0.8, alpha=0.5, label="paper β = 1.62")
    d.set_xlabel(r"$\phi-\phi_c$ (dimensionless)")
    d.set_ylabel(r"local slope $d\,\ln F/d\,\ln(\phi-\phi_c)$")
    d.set_title(f"(D) local slope of the granular regime, {2 * SLOPE_M + 1}-row smoothing")
    for ax in (a, b, c, d):  # beside the panel: no label over the data
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    fig.tight_layout()
    paths = save_figure(fig, out, name)
    data = {"figure": name, "inputs": inputs or {}, "numbers": numbers, "fits": fits_out,
            "notes": notes, "files": paths,
            "per_log": [dict(_per_log(r), work_split=run.get("split"))
                        for run, r in zip(runs, results)]}
    write_json(data, out, name)
    return data


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log", nargs=2, action="append", metavar=("LOG", "W"), required=True,
                        help="a LAMMPS log and the membrane width W (repeat per size)")
    parser.add_argument("--Ys", type=float, default=1e7, help="contact stiffness Y_s")
    parser.add_argument("--X", default="f_box[1]")
    parser.add_argument("--F", default="f_box[2]")
    parser.add_argument("--phi", default="f_box[11]")
    parser.add_argument("--norm-atoms", type=float, default=None,
                        help="multiply F by this (logs written with thermo_modify norm yes)")
    parser.add_argument("--fit-phi", nargs=2, type=float, default=(0.04, 0.70))
    parser.add_argument("--membrane-phi", nargs=2, type=float, default=None,
                        help=f"default 0.30 {PAPER['crossover']:g}, ending at the saturation of (A) if earlier")
    parser.add_argument("--granular-phi", nargs=2, type=float, default=None,
                        help=f"default {PAPER['crossover']:g} 1.0, starting at the saturation of (A) if earlier")
    parser.add_argument("--sat-tol", type=float, default=0.3)
    parser.add_argument("--bootstrap", type=int, default=0)
    parser.add_argument("--out", default=".")
    parser.add_argument("--name", default="fig4")
    parser.add_argument("--allow-incomplete", action="store_true")
    return parser


def _runs(args: argparse.Namespace) -> List[Dict]:
    """The logs of the command line's ``--log`` arguments (:func:`load`)."""
    return [load(path, float(W), args.Ys, (args.X, args.F, args.phi), args.norm_atoms,
                 args.allow_incomplete) for path, W in args.log]


CURVES = {"x": "solid volume fraction φ", "y": "F/(Y_s W)", "step": 0.005, "digits": 3}


def curves(argv: List[str]) -> Dict[str, Tuple[np.ndarray, np.ndarray]]:
    """The curves of panel (B) for an ensemble's picture (:mod:`membrane.stats.curves`): per
    log of the command line ``argv`` (this module's arguments), ``W=<W>`` -> (phi, F/(Y_s W))
    at its thermo rows; the axes and the grid in ``CURVES``."""
    return {f"W={run['W']:g}": (run["phi"], run["y"]) for run in _runs(_parser().parse_args(argv))}


def main(argv: List[str] | None = None) -> int:
    args = _parser().parse_args(argv)

    def body():
        runs, results, inputs = [], [], {"logs": []}
        for run, (path, W) in zip(_runs(args), args.log):
            runs.append(run)
            split = args.membrane_phi is None and args.granular_phi is None
            results.append(analyse(run, tuple(args.fit_phi),
                                   tuple(args.membrane_phi or (0.30, PAPER["crossover"])),
                                   tuple(args.granular_phi or (PAPER["crossover"], 1.0)), args.sat_tol,
                                   args.bootstrap, split))
            inputs["logs"].append({**thermo.log_inputs(path), "W": float(W)})
        inputs["Y_s"] = args.Ys
        data = figure(runs, results, args.out, args.name, inputs)
        for k, v in data["numbers"].items():
            print(f"{k}: {v['value']}")

    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
