# SPDX-License-Identifier: GPL-2.0-only
"""Write doc/REPRODUCTION.md: for each figure of the paper the picture, our numbers next to
the paper's (with 95% CIs), the run size, and the remarks: ``<root>/figN/remarks.md`` (markdown,
written by hand next to the deck: how far the run agrees with the paper, what differs and why,
its cost) if the figure folder has one, else a placeholder. A hand-written ``<root>/preface.md``
(e.g. how a change of the model moved the numbers), if present, comes after the title.

Reads ``<results>/figN/figN.json`` and ``figN.png`` as written by the figure commands
(:mod:`membrane.figures.make`; default layout ``examples/figN/results/``). Missing figures are
listed as not yet produced; nothing else is required.

Command line::

    python3 -m membrane.workflow.report [--root examples] [--results DIR] [--output doc/REPRODUCTION.md]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from typing import List, Optional, Sequence, Tuple

from ..figures.make import REGISTRY

FIGS = {f.id: (f.title, f.claim) for f in REGISTRY.values()}   # id -> (title, the claim)


def _fmt(v) -> str:
    if v is None:
        return "—"
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, (int, float)):
        if isinstance(v, float) and not math.isfinite(v):
            return "—"
        if v == 0:
            return "0"
        a = abs(v)
        return f"{v:.4g}" if 1e-3 <= a < 1e5 else f"{v:.3e}"
    return str(v).replace("|", "\\|")


def _size(inputs: dict) -> str:
    parts = []
    logs = inputs.get("logs") or ([inputs] if "atoms" in inputs or "steps" in inputs else [])
    for log in logs:
        bits = []
        if log.get("W") is not None:
            bits.append(f"W = {_fmt(log['W'])}")
        if log.get("atoms"):
            bits.append(f"{log['atoms']} atoms")
        if log.get("steps"):
            bits.append(f"{log['steps']} steps")
        if log.get("procs"):
            bits.append(f"{log['procs']} procs")
        if log.get("runs"):
            bits.append(f"{log['runs']} runs")
        if bits:
            parts.append(", ".join(bits))
    for key in ("sites", "snapshots", "step", "Y_s"):
        if key in inputs and not isinstance(inputs[key], list):
            parts.append(f"{key} = {_fmt(inputs[key])}")
    if isinstance(inputs.get("snapshots"), list):
        parts.append(f"{len(inputs['snapshots'])} pictures")
    return "; ".join(parts) if parts else "not recorded"


def _remarks(path: Optional[str]) -> List[str]:
    """The hand-written remarks of a figure (``<root>/figN/remarks.md``), or the placeholder."""
    if path and os.path.isfile(path):
        with open(path, encoding="utf-8") as handle:
            text = handle.read().strip()
        if text:
            return ["**Remarks:**", "", text, ""]
    return ["**Remarks:** _to be written: how far this agrees with the paper, what differs "
            "(run size, parameters, fit windows), and why._", ""]


def _load(path: str, output_dir: str):
    """(data, None) of a figure JSON, or (None, the report line that says why not)."""
    if not os.path.isfile(path):
        return None, f"*Not yet produced* (no `{os.path.relpath(path, output_dir)}`)."
    try:
        with open(path, encoding="utf-8") as handle:
            return json.load(handle), None
    except (OSError, json.JSONDecodeError) as err:
        return None, f"*Unreadable results* (`{os.path.relpath(path, output_dir)}`: {err})."


def _ours(n: Optional[dict]) -> str:
    """Our cell: the value [CI]; a value at a bound, or an exponent that its window profile
    does not determine, is said to be not determined (the fitted value after it)."""
    if not n:
        return ""
    ci = n.get("ci")
    ours = _fmt(n.get("value"))
    if ci and len(ci) == 2 and ci[0] != ci[1]:
        ours += f" [{_fmt(ci[0])}, {_fmt(ci[1])}]"
    if n.get("at_bound"):
        return f"not determined (at bound: {_fmt(n.get('bound', ''))}); fit {ours}"
    if n.get("determined") is False:
        span = n.get("range") or [None, None]
        return (f"not determined by the data (spans {_fmt(span[0])} … {_fmt(span[1])} over the "
                f"fit windows); fit {ours}")
    if n.get("determined"):
        wins = n.get("windows") or []
        los = sorted({w[0] for w in wins})
        his = sorted({w[1] for w in wins})
        if los and his:
            ours += (f" (stable to ±0.1 over {len(wins)} windows, lower edges "
                     f"{_fmt(los[0])}–{_fmt(los[-1])}, upper {_fmt(his[0])}–{_fmt(his[-1])})")
    return ours


def _full_variants(folder: str) -> List[str]:
    """The full-size runs of a figure: ``full/`` first, then ``full-<name>/`` (a variant of the
    full run, e.g. ``full-hertz``: its column is headed ``full (hertz)``), each with figN.json."""
    if not os.path.isdir(folder):
        return []
    subs = [d for d in os.listdir(folder) if d == "full" or d.startswith("full-")]
    return sorted(subs, key=lambda d: (d != "full", d))


def _heading(sub: str) -> str:
    return "full" if sub == "full" else f"full ({sub[len('full-'):]})"


def _paper_and_note(name: str, first: dict, runs: Sequence[Tuple[str, dict]]) -> Tuple[str, str]:
    """The paper cell and the note of one row. A paper value that depends on the run (fig. 2's
    1/(π√W) and its Δ scaled to W: each run's own W) is given per run, ``value (column)``, when
    the runs' values differ, and so is the note; else the first run's (``first``). ``runs``: the
    (heading, numbers) of the full runs and of the quick one (the ensemble's members are quick
    runs: their paper values are the quick run's)."""
    have = [(h, c[name]) for h, c in runs if name in c]
    papers = [(h, _fmt(n.get("paper"))) for h, n in have]
    notes = [(h, n.get("note", "")) for h, n in have]
    paper = " · ".join(f"{p} ({h})" for h, p in papers) if len({p for _, p in papers}) > 1 \
        else _fmt(first.get("paper"))
    note = " · ".join(f"{h}: {t}" for h, t in notes if t) if len({t for _, t in notes}) > 1 \
        else first.get("note", "")
    return paper, " ".join(x for x in (first.get("unit", ""), note) if x)


def section(fig: str, folder: str, output_dir: str,
            remarks: Optional[str] = None) -> List[str]:
    """One figure: the paper's numbers beside the full-size runs' (``folder/full/figN.json`` and
    each variant ``folder/full-<name>/figN.json``), the quick variant's seed ensemble
    (``folder/ensemble/figN.json``, mean and 95% CI of the mean, :mod:`membrane.stats.ensemble`) and
    the quick variant's single run (``folder/figN.json``), each where there is one."""
    title, paper = FIGS[fig]
    lines = [f"## {fig[:3].capitalize()}. {fig[3:]}: {title}", "", f"Paper: {paper}.", ""]
    data, why = _load(os.path.join(folder, f"{fig}.json"), output_dir)
    if data is None:
        return lines + [why, ""]
    fulls = [(sub, _load(os.path.join(folder, sub, f"{fig}.json"), output_dir)[0])
             for sub in _full_variants(folder)]
    fulls = [(sub, d) for sub, d in fulls if d is not None]
    ens, _ = _load(os.path.join(folder, "ensemble", f"{fig}.json"), output_dir)
    for label, sub, d in [("", "", data)] + [(f" {_heading(s)}", s, d) for s, d in fulls] + \
            [(" quick ensemble", "ensemble", ens)]:
        png = os.path.join(folder, sub, f"{fig}.png")
        if d is not None and os.path.isfile(png):
            rel = os.path.relpath(png, output_dir).replace(os.sep, "/")
            lines += [f"![{fig}{label}]({rel})", ""]
    size = f"Run size: quick {_size(data.get('inputs', {}))}"
    if ens:
        size += f", ensemble of {ens.get('ensemble', {}).get('n', '?')} seeds"
    for sub, d in fulls:
        size += f"; {_heading(sub)} {_size(d.get('inputs', {}))}"
    lines += [size + ".", ""]
    heads = [_heading(sub) for sub, _ in fulls] or ["full"]
    full_columns = [d.get("numbers") or {} for _, d in fulls] or [{}]
    quick = data.get("numbers") or {}
    columns = full_columns + [(ens or {}).get("numbers") or {}, quick]
    names = []
    for numbers in [quick] + columns:
        names += [k for k in numbers if k not in names]
    if names:
        lines += ["| quantity | paper | " + " | ".join(heads) + " | quick ensemble (mean "
                  "[95% CI]) | quick, one run (fit's 95% CI) | unit / note |",
                  "|---|---|" + "---|" * len(heads) + "---|---|---|"]
        runs = [(_heading(sub), d.get("numbers") or {}) for sub, d in fulls] + [("quick", quick)]
        for name in names:
            n = next(c[name] for c in [quick] + columns if name in c)
            paper_cell, note = _paper_and_note(name, n, runs)
            cells = " | ".join(_ours(c.get(name)) for c in columns)
            lines.append(f"| {_fmt(name)} | {paper_cell} | {cells} | {_fmt(note)} |")
        lines.append("")
    for note in data.get("notes") or []:
        lines.append(f"- {note}")
    if data.get("notes"):
        lines.append("")
    lines += _remarks(remarks)
    return lines


def write_report(root: str = "examples", results: Optional[str] = None,
                 output: str = "doc/REPRODUCTION.md") -> str:
    """Write the report; ``results`` holds ``figN/figN.json`` (default ``root/figN/results``)."""
    out_dir = os.path.dirname(os.path.abspath(output))
    os.makedirs(out_dir, exist_ok=True)
    text = report_text(root, results, out_dir)
    with open(output, "w", encoding="utf-8") as handle:
        handle.write(text)
    return output


def report_text(root: str = "examples", results: Optional[str] = None,
                out_dir: str = "doc") -> str:
    """The report as :func:`write_report` writes it into the folder ``out_dir`` (the pictures'
    paths are relative to it): tests/python/test_regenerate.py compares it with the committed
    doc/REPRODUCTION.md."""
    out_dir = os.path.abspath(out_dir)
    lines = ["# Reproduction of the paper's figures", "",
             "J. A. Åström, J. Timonen, M. Karttunen, \"Crumpling of a stiff tethered membrane\". "
             "Generated by `python3 -m membrane.workflow.report` from the JSON and PNG files of the figure "
             "commands (`python3 -m membrane.figures.make`); the remarks are `examples/figN/remarks.md`.", ""]
    preface = os.path.join(root, "preface.md")
    if os.path.isfile(preface):
        with open(preface, encoding="utf-8") as handle:
            lines += [handle.read().strip(), ""]
    made = []
    for fig in FIGS:
        folder = os.path.join(results, fig) if results else os.path.join(root, fig, "results")
        sec = section(fig, os.path.abspath(folder), out_dir,
                      os.path.join(root, fig, "remarks.md"))
        if not any(l.startswith(("*Not yet", "*Unreadable")) for l in sec):
            made.append(fig)
        lines += sec
    lines.insert(4, f"Figures produced: {', '.join(made) if made else 'none yet'}.\n")
    return "\n".join(lines)


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default="examples")
    parser.add_argument("--results", default=None)
    parser.add_argument("--output", default="doc/REPRODUCTION.md")
    args = parser.parse_args(argv)
    try:
        path = write_report(args.root, args.results, args.output)
    except OSError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
