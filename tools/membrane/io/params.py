# SPDX-License-Identifier: GPL-2.0-only
"""The parameters of a run: the one reader of the decks' parameter record and of the
parameter files (potentials/*.membrane).

Every deck (examples/*/in.*) includes ``potentials/params.record`` once its schedule is set. It
prints one line ``MEMBRANE PARAMS 1 key=value ...`` (1: the version of the record) to the log
and to ``params.txt`` in the run's folder (fig4: ``params.W<W>.txt``, one per width). Why not
JSON: LAMMPS's print substitutes no variable inside quotes, so the string values of a JSON line
would be printed as ``${name}``; key=value needs no quotes (a token without ``=`` continues the
value before it: ``beam_extra=tether 1.73``, the last key).

==============  ====================================================================
key             value (LAMMPS units lj: lengths in d, times in tau)
==============  ====================================================================
deck, mode      the deck's name (``fig1`` ... ``quickstart``) and variant (quick, full)
W, noise, seed  the sheet: side W, out-of-plane noise, random seed
nsteps, dt      the schedule's length in steps and the time step (T = nsteps dt)
potential       the parameter set included (``paper``, ``calibrated``, ...)
Ys ... sort     every ``membrane_*`` variable of the set without ``membrane_``
                (``membrane_beam_theory``: ``theory``): Ys, Yb, nu, w, h, Yw, gamma_t,
                gamma_r, contact, Es, theory, beam_every, comm_cutoff, sort, skin, integrator,
                rotate, beam_extra
natoms          count(all)
schedule        ``linear`` (X0 -> Xend in step), ``quadratic`` (Xend + (X0 - Xend)
                (1 - s)^2, s = step/nsteps; potentials/schedule.protocol) or ``walls``
                (examples/fig2: X0, Xend the gap of the two walls)
X0, Xend        the side of the cube at step 0 and at nsteps
==============  ====================================================================

Numbers come back as float, strings as str, whatever the source. Logs written before the
record existed are read from what they printed (:func:`parse_legacy`): examples/fig1's
``FIG1 PARAMS key value ...`` line, the ``figN: mode M, W = W, nsteps = N, phi_end = P`` line of
fig4-6 and the contact law of the ``pair_coeff * * hooke|hertz`` line the log echoes.

:func:`set_values` reads a parameter file the way LAMMPS does (the first definition of an
index variable wins, ``include ${membrane_dir}/X.membrane`` followed), for numbers derived from
a set (Y_s, the ghost cutoff) that are never typed again.

Command line::

    python3 -m membrane.io.params RUN_FOLDER|LOG|params.txt [KEY]   # the record, or one value
    python3 -m membrane.io.params potentials/paper.membrane [KEY]     # a set's index values
"""

from __future__ import annotations

import argparse
import gzip
import json
import math
import os
import re
import sys
from typing import Dict, List, Optional, Tuple, Union

from .output import run_cli

RECORD_PREFIX = "MEMBRANE PARAMS "
RECORD_VERSION = "1"
RECORD_FILE = "params.txt"
# the parameter sets: $MEMBRANE_POTENTIALS (as examples/run_figure.sh), else the repository's
POTENTIALS = os.environ.get("MEMBRANE_POTENTIALS", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "potentials"))
ROW_HEIGHT = math.sqrt(3.0) / 2.0      # row spacing of the triangular lattice / spacing a

Value = Union[float, str]

_FIG1 = re.compile(r"^FIG1 PARAMS (.*)$", re.M)
_MODE = re.compile(r"^fig(\d): mode (\S+), W = ([^,\s]+)(?:, nsteps = ([^,\s]+))?"
                   r"(?:, phi_end = ([^,\s]+))?", re.M)
_PAIR_LAW = re.compile(r"^\s*pair_coeff\s+\S+\s+\S+\s+(hooke|hertz)\b", re.M)
_INDEX = re.compile(r"^\s*variable\s+(\S+)\s+index\s+(\S+)", re.M)
_INCLUDE = re.compile(r"^\s*include\s+\$\{membrane_dir\}/(\S+)", re.M)


def as_value(v) -> Value:
    """A record's value as float (numbers, numeric strings) or str."""
    if isinstance(v, bool):
        return float(v)
    if isinstance(v, (int, float)):
        return float(v)
    try:
        return float(v)
    except (TypeError, ValueError):
        return str(v)


def read_text(path: str) -> str:
    """The text of a log or JSON file, plain or gzip-compressed (``.gz``)."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", encoding="utf-8", errors="replace") as handle:
        return handle.read()


def parse_record(text: str) -> Optional[Dict[str, Value]]:
    """The first parameter record in ``text`` (a log or params.txt), or None if it has none."""
    for line in text.splitlines():
        if not line.startswith(RECORD_PREFIX):
            continue
        words = line[len(RECORD_PREFIX):].split()
        if not words or words[0] != RECORD_VERSION:
            raise ValueError(f"a parameter record of version {words[:1]}, not "
                             f"{RECORD_VERSION}: {line[:200]}")
        raw: Dict[str, str] = {}
        key = None
        for word in words[1:]:
            name, eq, value = word.partition("=")
            if eq and name:
                key = name
                raw[key] = value
            elif key is not None:                     # beam_extra=tether 1.73
                raw[key] = f"{raw[key]} {word}".strip()
            else:
                raise ValueError(f"a parameter record that starts with {word!r}: {line[:200]}")
        return {k: as_value(v) for k, v in raw.items()}
    return None


def parse_legacy(text: str) -> Dict[str, Value]:
    """The parameters a log printed before the record existed (see the module docstring); empty
    if it printed none. The contact law of the echoed pair_coeff lines, joined by ``/`` if
    several, overrides the ``contact`` of ``FIG1 PARAMS``."""
    out: Dict[str, Value] = {}
    match = _FIG1.search(text)
    if match:
        words = match.group(1).split()
        out.update({k: as_value(v) for k, v in zip(words[::2], words[1::2])})
    match = _MODE.search(text)
    if match:
        fig, mode, W, nsteps, phi_end = match.groups()
        out.update({"deck": f"fig{fig}", "mode": mode, "W": as_value(W)})
        out.update({k: as_value(v) for k, v in (("nsteps", nsteps), ("phi_end", phi_end)) if v})
    if out:
        laws = set(_PAIR_LAW.findall(text))
        if laws:
            out["contact"] = "/".join(sorted(laws))
    return out


def parse_params(text: str, source: str = "the text") -> Dict[str, Value]:
    """The record of ``text``, else its legacy parameters; ValueError if it has neither."""
    record = parse_record(text)
    if record is not None:
        return record
    legacy = parse_legacy(text)
    if not legacy:
        raise ValueError(f"{source}: no parameter record (a line {RECORD_PREFIX}...: "
                         "potentials/params.record) and no FIG1 PARAMS or 'figN: mode' line")
    return legacy


def read_params(path: str) -> Dict[str, Value]:
    """The parameters of a run: ``path`` is a run folder (its params.txt, else its
    log.lammps or log.lammps.gz), a params.txt or a log (plain or .gz)."""
    path = os.fspath(path)
    if os.path.isdir(path):
        for name in (RECORD_FILE, "log.lammps", "log.lammps.gz"):
            if os.path.isfile(os.path.join(path, name)):
                return read_params(os.path.join(path, name))
        raise FileNotFoundError(f"{path}: no {RECORD_FILE}, log.lammps or log.lammps.gz")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"parameter record or log not found: {path}")
    return parse_params(read_text(path), path)


def index_values(path: str) -> Tuple[Dict[str, str], List[str]]:
    """The ``variable NAME index VALUE`` lines of one parameter file (NAME -> VALUE as written,
    the first of a name) and the files it includes from ``${membrane_dir}``, in order."""
    text = read_text(path)
    values: Dict[str, str] = {}
    for m in _INDEX.finditer(text):
        values.setdefault(m.group(1), m.group(2))
    return values, _INCLUDE.findall(text)


def set_values(potentials: str, name: str = "paper") -> Dict[str, str]:
    """The index values of the parameter set ``potentials/<name>.membrane`` as a deck sees them:
    the file's own first, then those of the files it includes (LAMMPS keeps the first
    definition of an index variable; calibrated.membrane includes paper.membrane)."""
    values, includes = index_values(os.path.join(potentials, f"{name}.membrane"))
    for inc in includes:
        base = inc[:-len(".membrane")] if inc.endswith(".membrane") else None
        if base is None or base == name:
            continue
        for key, value in set_values(potentials, base).items():
            values.setdefault(key, value)
    return values


def set_number(potentials: str, name: str, key: str) -> float:
    """One numeric value of a parameter set, e.g. ``set_number(dir, "paper", "membrane_Ys")``."""
    values = set_values(potentials, name)
    if key not in values:
        raise KeyError(f"{potentials}/{name}.membrane sets no {key}")
    return float(values[key])


def sheet_grid(W: float, a: float = 1.0) -> Tuple[int, int]:
    """(sites per row, rows) of ``membrane/sheet ... shape square W spacing a``:
    n_x = floor(W/a), n_y = floor((W - a)/(a sqrt(3)/2)) + 1 (src/MEMBRANE/membrane_lattice_kernel.h,
    rows at height j a sqrt(3)/2); the decks' wrinkle grid is one site per cell."""
    return int(math.floor(W / a)), int(math.floor((W - a) / (a * ROW_HEIGHT))) + 1


def text(value: Value) -> str:
    """A value as a command line takes it: a whole number without ``.0``, another number as
    the shortest text that reads back to the same double, a string as it is."""
    if isinstance(value, float):
        return str(int(value)) if value.is_integer() and abs(value) < 1e15 else repr(value)
    return str(value)


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source", help="run folder, params.txt, log, or potentials/NAME.membrane")
    parser.add_argument("key", nargs="?", default=None, help="print this value only")
    args = parser.parse_args(argv)

    def body():
        if args.source.endswith(".membrane"):
            folder, name = os.path.split(os.path.abspath(args.source))
            values: Dict[str, Value] = dict(set_values(folder, name[:-len(".membrane")]))
        else:
            values = read_params(args.source)
        if args.key is None:
            print(json.dumps(values, indent=1))
        elif args.key in values:
            print(text(values[args.key]))
        else:
            raise KeyError(f"{args.source}: no {args.key}")

    return run_cli(body)

if __name__ == "__main__":
    sys.exit(main())
