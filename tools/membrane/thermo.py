"""Read the thermo tables of a LAMMPS log file.

A LAMMPS log prints one table per ``run``: a header line of column names (``Step Temp ...``)
followed by one row of numbers per thermo output, closed by ``Loop time of ...``. This module
returns each table as a dict of numpy arrays keyed by column name (units are those of the
deck's ``units`` command; nothing is converted).

Command line::

    python3 -m membrane.thermo log.lammps              # list runs and columns
    python3 -m membrane.thermo log.lammps --run -1 --columns Step PotEng
"""

from __future__ import annotations

import argparse
import sys
from typing import Dict, List

import numpy as np

Table = Dict[str, np.ndarray]


def _is_number(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def parse_thermo(text: str) -> List[Table]:
    """Return the thermo tables of a LAMMPS log text, in order.

    A table starts at a line whose first word is ``Step`` (LAMMPS's one-line thermo style)
    and holds the following rows whose fields are all numbers and as many as the header's.
    """
    tables: List[Table] = []
    header: List[str] | None = None
    rows: List[List[float]] = []

    def close() -> None:
        nonlocal header, rows
        if header is not None:
            data = np.array(rows, dtype=float).reshape(len(rows), len(header))
            tables.append({name: data[:, k] for k, name in enumerate(header)})
        header, rows = None, []

    for line in text.splitlines():
        words = line.split()
        if words and words[0] == "Step" and not any(_is_number(w) for w in words):
            close()
            header = words
            continue
        if header is None:
            continue
        if len(words) == len(header) and all(_is_number(w) for w in words):
            rows.append([float(w) for w in words])
        else:
            close()
    close()
    return tables


def read_thermo(path: str) -> List[Table]:
    """Return the thermo tables of the LAMMPS log file at ``path``."""
    with open(path, encoding="utf-8", errors="replace") as handle:
        return parse_thermo(handle.read())


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", help="LAMMPS log file")
    parser.add_argument("--run", type=int, default=None, help="table index (default: list all)")
    parser.add_argument("--columns", nargs="*", default=None, help="columns to print")
    args = parser.parse_args(argv)

    tables = read_thermo(args.log)
    if args.run is None:
        for k, table in enumerate(tables):
            nrows = len(next(iter(table.values()))) if table else 0
            print(f"run {k}: {nrows} rows: {' '.join(table)}")
        return 0
    table = tables[args.run]
    columns = args.columns or list(table)
    print(" ".join(columns))
    for row in zip(*(table[c] for c in columns)):
        print(" ".join(f"{v:.16g}" for v in row))
    return 0


if __name__ == "__main__":
    sys.exit(main())
