# SPDX-License-Identifier: GPL-2.0-only
"""Long runs in a run folder: checkpoints, continuing, and the stitched outputs a figure reads.

A run folder holds one deck's run (``examples/run_figure.sh figN full --resume``): the first
log ``log.lammps``, one ``log.resume<K>.lammps`` per continuation (K = 1, 2, ...), the
checkpoints ``restart.a`` / ``restart.b`` that the deck's ``-var checkpoint N`` writes
(LAMMPS ``restart N restart.a restart.b``: the two files take turns, so one is whole while
the other is being written), ``restart.end`` at the end, the dumps the deck appends to after a
``read_restart``, and ``finished`` once the deck has ended (written by run_figure.sh).

Continuing (:func:`prepare`): the newest whole checkpoint is the one with the larger step in
its header (:func:`restart_step` reads the step from the binary header, as LAMMPS's
``read_restart`` does); a checkpoint shorter than the other is taken as cut off while being
written, and the other one is used. Every dump in the folder is cut before that step
(:func:`truncate_dump`): the frames written after the checkpoint by the run that stopped are
written again by the continuation (the first one at the checkpoint's step itself).

Stitching (:func:`stitch_logs`): each log is cut before the first thermo row of the next log
(the continuation's rows from its restart step on replace the earlier log's), so the stitched
log reads as one run's log in its steps; the rows are found by :func:`membrane.io.thermo.row_steps`,
the rule every reader of the logs uses. Its thermo ``Time`` is not one run's: LAMMPS starts it
at 0 again after ``read_restart`` (the fig6 full run's log: 269.5 at step 2695000, 0 at the
continuation's 2730000), so a reader takes t = Step × dt (membrane.measures.energy refuses the
Time column of such a log; fig5 takes dt from the run's parameter record). :func:`stitch` writes a folder with the
stitched ``log.lammps`` and links to every other output, for :mod:`membrane.figures.make`.

Command line::

    python3 -m membrane.workflow.runs prepare FOLDER      # cut the dumps, print resume=a|b step=S log=...
    python3 -m membrane.workflow.runs stitch FOLDER OUT   # OUT/log.lammps stitched, links to the rest
    python3 -m membrane.workflow.runs step restart.a      # the step of a restart file
    python3 -m membrane.workflow.runs checkpoint W RANKS  # steps between checkpoints (~10 min)
    python3 -m membrane.workflow.runs figure fig5 FOLDER examples/fig5 OUT [--variant full]
                                                 # fig5 from FOLDER/stitched into OUT
    python3 -m membrane.workflow.runs figure fig4 FOLDER examples/fig4 OUT --also FOLDER2
                                                 # fig4 of two widths run apart
    python3 -m membrane.workflow.runs curves fig4 examples/fig4 OUT seed-11=FOLDER ...
                                                 # an ensemble's curves: OUT/curves.json
"""

from __future__ import annotations

import argparse
import contextlib
import glob
import json
import os
import re
import shutil
import struct
import sys
import tempfile
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..io.dumps import DumpCutShort, read_header, skip_rows
from ..io.params import read_params, sheet_grid, text as value_text
from ..io.thermo import concat_runs, read_thermo, row_steps

COST_CORE_S = 4.8e-7     # core-s per atom-step late in a W = 40 crumple (examples/README.md)
CHECKPOINT_WALL_S = 600.0                # run_figure.sh's default: a checkpoint every 10 min
CHECKPOINTS = ("a", "b")                 # restart.a / restart.b of the decks' -var checkpoint
FINISHED = "finished"                    # run_figure.sh writes it when the deck has ended

# LAMMPS restart header (src/lmprestart.h, WriteRestart::header, 4 Feb 2025): the magic string
# with its NUL, int ENDIAN = 0x0001, int FORMAT_REVISION, then (int flag, value) records in
# this order: VERSION string, SMALLINT int, IMAGEINT int, TAGINT int, BIGINT int, UNITS string,
# NTIMESTEP bigint (strings are int length n, then n chars with the NUL).
_MAGIC = b"LammpS RestartT\0"
_ENDIAN = 0x0001


class RestartFormatError(ValueError):
    """A file that is not a LAMMPS restart file of the layout above."""


def restart_step(path: str) -> int:
    """The time step stored in the header of the LAMMPS restart file ``path``."""
    with open(path, "rb") as handle:
        head = handle.read(4096)
    if not head.startswith(_MAGIC):
        raise RestartFormatError(f"{path}: not a LAMMPS restart file (no magic string)")
    pos = len(_MAGIC)
    endian, _revision = struct.unpack_from("<ii", head, pos)
    if endian != _ENDIAN:
        raise RestartFormatError(f"{path}: written on a machine of the other byte order")
    pos += 8

    def record(kind: str):
        nonlocal pos
        pos += 4                                   # the flag
        if kind == "string":
            (n,) = struct.unpack_from("<i", head, pos)
            pos += 4 + n
            return None
        fmt = "<q" if kind == "bigint" else "<i"
        (value,) = struct.unpack_from(fmt, head, pos)
        pos += struct.calcsize(fmt)
        return value

    try:
        for kind in ("string", "int", "int", "int", "int", "string"):
            record(kind)
        return int(record("bigint"))
    except struct.error:
        raise RestartFormatError(f"{path}: restart header cut short") from None


def checkpoint_interval(W: float, ranks: int, wall_s: float = CHECKPOINT_WALL_S) -> int:
    """Steps between checkpoints for about ``wall_s`` of wall time on ``ranks`` ranks:
    wall_s ranks / (COST_CORE_S N), N the sites of a W x W sheet (:func:`sheet_grid`), in
    whole 1e4 steps, at least 1e4."""
    nx, ny = sheet_grid(W)
    steps = wall_s * ranks / (COST_CORE_S * nx * ny)
    return int(steps // 10000) * 10000 if steps > 10000 else 10000


def newest_checkpoint(folder: str) -> Optional[Tuple[str, int]]:
    """(``a`` or ``b``, step) of the checkpoint to continue from, or None if there is none."""
    found = []
    for name in CHECKPOINTS:
        path = os.path.join(folder, f"restart.{name}")
        if os.path.isfile(path):
            try:
                found.append((restart_step(path), os.path.getsize(path), name))
            except RestartFormatError:
                continue
    if not found:
        return None
    found.sort(reverse=True)                       # larger step first
    if len(found) == 2 and found[0][1] < found[1][1]:
        found = found[1:]                          # the newer one was cut off while written
    step, _size, name = found[0]
    return name, step


def truncate_dump(path: str, step: int) -> int:
    """Cut the LAMMPS text dump ``path`` (custom or local) before the first frame whose
    ``ITEM: TIMESTEP`` is ``step`` or later, and before a last frame cut short (the run that
    stopped was writing it: its step is past the checkpoint's); returns the number of frames
    kept. The frames are read by :func:`membrane.io.dumps.read_header`."""
    kept = 0
    cut = None
    with open(path, "rb") as handle:
        while True:
            offset = handle.tell()
            where = f"{path}: frame {kept}"
            try:
                head = read_header(handle, where)
                if head is None:
                    break
                if head.step >= step:
                    cut = offset
                    break
                skip_rows(handle, head, where)
            except DumpCutShort:
                cut = offset
                break
            kept += 1
    if cut is not None:
        with open(path, "r+b") as handle:
            handle.truncate(cut)
    return kept


def logs(folder: str) -> List[str]:
    """The logs of a run folder in order: log.lammps, then log.resume<K>.lammps by K (a log
    named log.resume.lammps, without K, comes first of them: older runs wrote that name)."""
    first = os.path.join(folder, "log.lammps")
    if not os.path.isfile(first):
        raise FileNotFoundError(f"LAMMPS log not found: {first}")

    def order(path: str) -> Tuple[int, float]:
        m = re.match(r"log\.resume(\d*)\.lammps$", os.path.basename(path))
        return (int(m.group(1)) if m and m.group(1) else 0, os.path.getmtime(path))

    rest = sorted(glob.glob(os.path.join(folder, "log.resume*.lammps")), key=order)
    return [first] + rest


def next_log(folder: str) -> str:
    """The name of the next continuation's log: log.resume<K>.lammps, K one more than the last."""
    ks = [0]
    for path in glob.glob(os.path.join(folder, "log.resume*.lammps")):
        m = re.match(r"log\.resume(\d*)\.lammps$", os.path.basename(path))
        if m:
            ks.append(int(m.group(1)) if m.group(1) else 1)
    return f"log.resume{max(ks) + 1}.lammps"


def folder_series(folder: str, info: Optional[List[dict]] = None) -> Dict[str, np.ndarray]:
    """The thermo rows of all logs of a run folder joined into one series (a continuation's
    rows from its restart step on replace the earlier log's); ``info`` as for
    :func:`membrane.io.thermo.parse_thermo`, one dict per run of every log."""
    parts = [concat_runs(read_thermo(log, allow_incomplete=True, info=info), source=log)
             for log in logs(folder)]
    for k in range(len(parts) - 1):    # cut each log where the next one resumed
        if parts[k + 1]["Step"].size:
            keep = parts[k]["Step"] < parts[k + 1]["Step"][0]
            parts[k] = {c: v[keep] for c, v in parts[k].items()}
    return concat_runs(parts, source=folder)


def _cut_before_step(text: str, step: int, source: Optional[str] = None) -> str:
    """``text`` up to the first thermo row whose step is ``step`` or later."""
    lines = text.splitlines(keepends=True)
    cut = next((line - 1 for line, s in row_steps(text, source) if s >= step), len(lines))
    return "".join(lines[:cut])


def stitch_logs(paths: Sequence[str]) -> str:
    """One log text from a run's logs: each cut before the next one's first thermo row, with a
    comment line where it was cut (which ends the thermo table there, see membrane.io.thermo)."""
    texts = []
    for path in paths:
        with open(path, encoding="utf-8", errors="replace") as handle:
            texts.append(handle.read())
    out = []
    for k, text in enumerate(texts):
        rows = row_steps(texts[k + 1], paths[k + 1]) if k + 1 < len(texts) else []
        if not rows:
            out.append(text)
            continue
        step = rows[0][1]
        out.append(_cut_before_step(text, step, paths[k]))
        out.append(f"# membrane.workflow.runs: {os.path.basename(paths[k])} cut before step {step}, "
                   f"where {os.path.basename(paths[k + 1])} goes on from a checkpoint (its thermo "
                   "Time starts again at 0: t = Step x dt)\n")
    return "".join(out)


def stitch(folder: str, out: str) -> str:
    """Write ``out/log.lammps`` stitched from the folder's logs and link every other file of
    the folder (dumps, data files, snapshots) into ``out``; returns the stitched log's path."""
    os.makedirs(out, exist_ok=True)
    paths = logs(folder)
    skip = {os.path.basename(p) for p in paths}
    for name in sorted(os.listdir(folder)):
        src = os.path.join(folder, name)
        if name in skip or name.startswith("restart.") or not os.path.isfile(src):
            continue
        dst = os.path.join(out, name)
        if os.path.lexists(dst):
            os.remove(dst)
        os.symlink(os.path.abspath(src), dst)
    log = os.path.join(out, "log.lammps")
    if os.path.lexists(log):
        os.remove(log)
    with open(log, "w", encoding="utf-8") as handle:
        handle.write(stitch_logs(paths))
    return log


def dumps(folder: str) -> List[str]:
    """The text dumps of a run folder (``dump.*``, not compressed)."""
    return sorted(p for p in glob.glob(os.path.join(folder, "dump.*"))
                  if os.path.isfile(p) and not p.endswith((".gz", ".bz2", ".xz", ".zst")))


_STAGE = re.compile(r"^FIG\d STAGE \w+ step (\d+) .* reached (\d)", re.M)


def stages_done(texts: Sequence[str], step: int) -> int:
    """How many of a deck's stages (``FIGn STAGE <name> step N ... reached 1`` lines, in order)
    were reached at a step N <= ``step``, counted from the first until one that was not."""
    done = 0
    for text in texts:
        for m in _STAGE.finditer(text):
            if m.group(2) != "1" or int(m.group(1)) > step:
                return done
            done += 1
    return done


def prepare(folder: str) -> Dict[str, object]:
    """Make a stopped run folder ready to go on: choose the checkpoint, cut the dumps before
    its step; returns resume (a|b), step, log (the continuation's log name), stage_from (the
    first stage the continuation looks for: examples/fig1/in.fig1 -var stage_from), and the
    frames each dump kept."""
    found = newest_checkpoint(folder)
    if found is None:
        raise FileNotFoundError(f"no checkpoint restart.a or restart.b in {folder}: start the "
                                "run again without --resume (it writes them with --checkpoint)")
    name, step = found
    kept = {os.path.basename(p): truncate_dump(p, step) for p in dumps(folder)}
    texts = []
    for log in logs(folder):
        with open(log, encoding="utf-8", errors="replace") as handle:
            texts.append(handle.read())
    return {"resume": name, "step": step, "log": next_log(folder),
            "stage_from": stages_done(texts, step) + 1, "frames": kept}


def run_width(log: str) -> Optional[str]:
    """The sheet width W of a run's log as fig4's log names take it (``log.W<W>.lammps``), from
    its parameter record (:func:`membrane.io.params.read_params`; older logs: their
    ``FIGn PARAMS`` or ``figN: mode M, W = ...`` line), None if it printed none."""
    try:
        W = read_params(log).get("W")
    except ValueError:
        return None
    return value_text(W) if W is not None else None


def _stitched(folder: str) -> str:
    """The folder's ``stitched/`` outputs (:func:`stitch`, made if missing), with the stitched log
    also offered as ``log.W<W>.lammps`` (fig4's name for one width); returns its path."""
    stitched = os.path.abspath(os.path.join(folder, "stitched"))
    if not os.path.isfile(os.path.join(stitched, "log.lammps")):
        stitch(folder, stitched)
    W = run_width(os.path.join(stitched, "log.lammps"))
    alias = os.path.join(stitched, f"log.W{W}.lammps")
    if W and not os.path.lexists(alias):
        os.symlink("log.lammps", alias)
    return stitched


def _results(stitched: str, others: Sequence[str], results: str) -> None:
    """Fill ``results`` with links to the run's stitched outputs and to the ``log.W<W>.lammps``
    of every other run's stitched folder in ``others`` (one width each, none the run's own)."""
    os.makedirs(results)
    for name in os.listdir(stitched):
        os.symlink(os.path.join(stitched, name), os.path.join(results, name))
    for other in others:
        log = os.path.join(other, "log.lammps")
        W = run_width(log)
        if W is None:
            raise ValueError(f"{other}: its log has no parameter record with the sheet width "
                             "(potentials/params.record), so it cannot add a width's log")
        alias = os.path.join(results, f"log.W{W}.lammps")
        if os.path.lexists(alias):
            raise ValueError(f"{other}: a log of W = {W} is there already (from "
                             f"{os.path.realpath(alias)}): give one run folder per width")
        os.symlink(log, alias)


@contextlib.contextmanager
def _figure_root(fig: str, stitched: str, others: Sequence[str], deck_folder: str):
    """(tmp, root): a temporary folder and in it the figure folder ``root`` that
    :mod:`membrane.figures.make` reads: ``deck_folder``'s analysis files and ``results/``, the
    links of :func:`_results` to the stitched outputs ``stitched`` and the other widths'
    ``others``."""
    from ..figures import make as figures          # figures imports the measures

    if fig not in figures.REGISTRY:
        raise ValueError(f"unknown figure {fig!r}")
    with tempfile.TemporaryDirectory(prefix=f"membrane-{fig}-") as tmp:
        fig_root = os.path.join(tmp, "root", fig)
        os.makedirs(fig_root)
        for name in os.listdir(deck_folder):
            if name.startswith("analysis") and name.endswith(".json"):
                shutil.copy(os.path.join(deck_folder, name), fig_root)
        _results(stitched, others, os.path.join(fig_root, "results"))
        yield tmp, fig_root


def curves(fig: str, members: Sequence[Tuple[str, str]], deck_folder: str, out: str,
           variant: Optional[str] = None) -> Optional[str]:
    """The curves of an ensemble's runs (``members``: (name, run folder) pairs, in the
    ensemble's order) as the figure's command reads them from each run folder's stitched
    outputs (its plan, :mod:`membrane.figures.make`, and the module's ``curves``, e.g.
    :func:`membrane.measures.stiffness.curves`), on one grid (:func:`membrane.stats.curves.collect`,
    the module's ``CURVES`` settings), written to ``out/curves.json``; None (nothing written)
    for a figure whose module has no curves."""
    from ..figures import make as figures          # figures imports the measures
    from ..stats import curves as ensemble_curves

    got, settings = {}, None
    for name, folder in members:
        with _figure_root(fig, _stitched(folder), [], deck_folder) as (tmp, fig_root):
            module, argv, why = figures.plan(fig, fig_root, os.path.join(tmp, "out"),
                                             figures.config(fig_root, variant))
            if module is None:
                raise RuntimeError(f"{fig} from {folder}: skipped: {why}")
            if not hasattr(module, "curves"):
                return None
            settings = module.CURVES
            got[name] = module.curves(argv)
    data = {"figure": fig, "x": settings["x"], "y": settings["y"], "step": settings["step"],
            "digits": settings["digits"], "band": ensemble_curves.BAND_TEXT,
            "members": [name for name, _ in members],
            "curves": ensemble_curves.collect(got, settings["step"], settings["digits"])}
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "curves.json")
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(ensemble_curves.dumps(data))
    return path


def figure(fig: str, folder: str, deck_folder: str, out: str,
           variant: Optional[str] = None, also: Sequence[str] = ()) -> str:
    """Make figure ``fig`` from the stitched outputs of the run folder (``folder/stitched``,
    :func:`stitch`) with the inputs that ``deck_folder``'s analysis files name (their paths
    ``results/...`` point into the stitched folder); the figure's files go to ``out``.
    The stitched log is also offered as ``log.W<W>.lammps`` (fig4's name for one width), and so
    is the stitched log of each run folder in ``also`` (fig4's other widths, run apart)."""
    from ..figures import make as figures          # figures imports the measures

    stitched = _stitched(folder)
    others = [_stitched(f) for f in also]
    with _figure_root(fig, stitched, others, deck_folder) as (tmp, fig_root):
        try:
            figures.REGISTRY[fig].make(fig_root, os.path.join(tmp, "out", fig), variant=variant)
        except figures.FigureSkipped as why:
            raise RuntimeError(f"{fig} from {folder}: skipped: {why}") from None
        except RuntimeError as err:
            raise RuntimeError(f"{fig} from {folder}: {err}") from None
        os.makedirs(out, exist_ok=True)
        made = os.path.join(tmp, "out", fig)
        for name in os.listdir(made):
            shutil.copy(os.path.join(made, name), os.path.join(out, name))
        _name_inputs(os.path.join(out, f"{fig}.json"), made,
                     {d: os.path.basename(os.path.abspath(f))
                      for f, st in zip((folder, *also), (stitched, *others)) for d in (f, st)})
    return out


def _name_inputs(path: str, made: str, runs: Dict[str, str]) -> None:
    """Rewrite the paths of a figure JSON made in the temporary folder ``made`` (relative to it,
    into the temporary root's ``results`` links) as ``<run>/<file>``: ``runs`` maps each run folder and its stitched folder to the run folder's
    name under the runs folder (which is on another machine for a reader); the links are
    followed to find it."""
    if not os.path.isfile(path):
        return
    with open(path, encoding="utf-8") as handle:
        data = json.load(handle)
    stitched = {os.path.realpath(k): v for k, v in runs.items()}

    def rename(value):
        if isinstance(value, dict):
            return {k: rename(v) for k, v in value.items()}
        if isinstance(value, list):
            return [rename(v) for v in value]
        if isinstance(value, str) and ("root" + os.sep) in value:
            real = os.path.realpath(os.path.join(made, value))
            run = stitched.get(os.path.dirname(real), "run")
            return f"{run}/{os.path.basename(value)}"
        return value

    data = rename(data)
    with open(path, "w", encoding="utf-8") as handle:
        json.dump(data, handle, indent=2)
        handle.write("\n")


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="task", required=True)
    p = sub.add_parser("prepare", help="cut the dumps at the newest checkpoint; print its facts")
    p.add_argument("folder")
    s = sub.add_parser("stitch", help="OUT/log.lammps stitched from the logs, links to the rest")
    s.add_argument("folder")
    s.add_argument("out")
    c = sub.add_parser("checkpoint", help="steps between checkpoints: about 10 minutes")
    c.add_argument("W", type=float)
    c.add_argument("ranks", type=int)
    t = sub.add_parser("step", help="the step of a LAMMPS restart file")
    t.add_argument("restart")
    f = sub.add_parser("figure", help="a figure from a run folder's stitched outputs")
    f.add_argument("fig")
    f.add_argument("folder")
    f.add_argument("deck_folder", help="examples/figN (its analysis*.json name the inputs)")
    f.add_argument("out")
    f.add_argument("--variant", default=None)
    f.add_argument("--also", action="append", default=[], metavar="FOLDER",
                   help="another run folder whose stitched log is a further width (fig4)")
    v = sub.add_parser("curves", help="an ensemble's curves: OUT/curves.json from its runs")
    v.add_argument("fig")
    v.add_argument("deck_folder", help="examples/figN (its analysis*.json name the inputs)")
    v.add_argument("out", help="the ensemble's folder")
    v.add_argument("members", nargs="+", metavar="NAME=FOLDER",
                   help="each run of the ensemble: its name (seed-S) and its run folder")
    v.add_argument("--variant", default=None)
    args = parser.parse_args(argv)
    try:
        if args.task == "prepare":
            facts = prepare(args.folder)
            print(f"resume={facts['resume']} step={facts['step']} log={facts['log']} "
                  f"stage_from={facts['stage_from']}")
            for dump, n in facts["frames"].items():
                print(f"# {dump}: {n} frames before step {facts['step']} kept", file=sys.stderr)
        elif args.task == "stitch":
            print(stitch(args.folder, args.out))
        elif args.task == "checkpoint":
            print(checkpoint_interval(args.W, args.ranks))
        elif args.task == "curves":
            pairs = [m.split("=", 1) for m in args.members]
            if any(len(p) != 2 for p in pairs):
                raise ValueError("members are NAME=FOLDER")
            path = curves(args.fig, [tuple(p) for p in pairs], args.deck_folder, args.out,
                          args.variant)
            print(path or f"{args.fig}: no curves for an ensemble")
        elif args.task == "figure":
            print(figure(args.fig, args.folder, args.deck_folder, args.out, args.variant,
                         args.also))
        else:
            print(restart_step(args.restart))
    except (OSError, ValueError, RuntimeError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
