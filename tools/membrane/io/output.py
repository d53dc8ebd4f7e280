# SPDX-License-Identifier: GPL-2.0-only
"""Shared helpers of the figure modules: output files (PNG + SVG + JSON) and command-line errors.

Every figure command writes ``<out>/<name>.png``, ``<out>/<name>.svg`` and ``<out>/<name>.json``.
The JSON has the keys ``figure``, ``inputs`` (file names, run size), ``numbers`` (each
``{"value", "ci", "paper", "unit", "note"}``, read by :mod:`membrane.workflow.report`), ``fits`` and
``notes``. Matplotlib is used with the Agg backend (no display needed).
"""

from __future__ import annotations

import json
import math
import os
import sys
from typing import Any, Callable, Dict, List, Optional, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

__all__ = ["plt", "save_figure", "write_json", "relative_paths", "number", "to_jsonable", "run_cli", "require_file"]


def require_file(path: str, what: str) -> str:
    """Return ``path`` if it is a file; otherwise a FileNotFoundError saying what was expected."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{what} not found: {path}")
    return path


def to_jsonable(value: Any) -> Any:
    """Numpy scalars and arrays, dataclasses with ``to_dict`` and non-finite floats to JSON."""
    if hasattr(value, "to_dict"):
        return to_jsonable(value.to_dict())
    if isinstance(value, dict):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return [to_jsonable(v) for v in value.tolist()]
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        value = float(value)
        return value if math.isfinite(value) else None
    return value


def number(value: Any, ci: Optional[Sequence[float]] = None, paper: Any = None,
           unit: str = "", note: str = "", bounds: Optional[Dict[str, str]] = None,
           determined: Optional[bool] = None, spans: Optional[Sequence[float]] = None,
           windows: Optional[Sequence] = None) -> Dict[str, Any]:
    """One entry of the ``numbers`` table: our value (with its 95% CI) next to the paper's.

    A fitted number also says whether the data decide it: ``bounds`` (the fit's parameters at
    a bound, name -> the bound) gives ``"at_bound"`` (and ``"bound"``, the names joined);
    ``determined`` (an exponent's window profile) gives ``"determined"``, with the ``"range"``
    it spans over the windows and the ``"windows"`` over which it is stable."""
    out = {"value": value, "ci": list(ci) if ci is not None else None, "paper": paper,
           "unit": unit, "note": note}
    if bounds is not None:
        out["at_bound"] = bool(bounds)
        if bounds:
            out["bound"] = "; ".join(f"{k} at {v}" for k, v in bounds.items())
    if determined is not None:
        out["determined"] = bool(determined)
        out["range"] = list(spans) if spans is not None else None
        if windows:
            out["windows"] = [list(w) for w in windows]
    return out


def finish_axes(ax, xlabel: str, ylabel: str, title: str, legend_size: float = 7) -> None:
    """Labels, title, a legend and a light log grid: the panels of the workflow plots."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=legend_size)
    ax.grid(True, which="both", alpha=0.3)


def save_figure(fig, out: str, name: str) -> List[str]:
    """Write ``fig`` as ``<out>/<name>.png`` and ``.svg``; return the two paths."""
    os.makedirs(out, exist_ok=True)
    paths = []
    for ext in ("png", "svg"):
        path = os.path.join(out, f"{name}.{ext}")
        fig.savefig(path, dpi=120 if ext == "png" else None)
        paths.append(path)
    plt.close(fig)
    return paths


def relative_paths(value: Any, base: str) -> Any:
    """Every path in ``value`` (nested dicts and lists of strings: absolute paths, and names of
    existing files relative to the working directory) made relative to the folder ``base``, so
    that a results file does not carry the machine's paths."""
    if isinstance(value, dict):
        return {k: relative_paths(v, base) for k, v in value.items()}
    if isinstance(value, list):
        return [relative_paths(v, base) for v in value]
    if isinstance(value, str) and (os.path.isabs(value) or os.path.isfile(value)):
        return os.path.relpath(os.path.abspath(value), os.path.abspath(base))
    return value


def write_json(data: Dict[str, Any], out: str, name: str) -> str:
    """Write ``data`` (made JSON-safe) to ``<out>/<name>.json``, with paths relative to ``out``;
    return the path."""
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, f"{name}.json")
    with open(path, "w", encoding="utf-8") as handle:
        json.dump(relative_paths(to_jsonable(data), out), handle, indent=2, sort_keys=False)
        handle.write("\n")
    return path


def run_cli(body: Callable[[], Any]) -> int:
    """Run a command's body; input errors become one ``error: ...`` line and exit status 2."""
    try:
        body()
    except (OSError, ValueError, KeyError) as err:
        text = err.args[0] if isinstance(err, KeyError) and err.args else err
        print(f"error: {text}", file=sys.stderr)
        return 2
    return 0
