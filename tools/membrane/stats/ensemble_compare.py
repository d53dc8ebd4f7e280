# SPDX-License-Identifier: GPL-2.0-only
"""Two ensembles of one figure side by side: is a change of the run (e.g. the beams' multiple
time stepping, ``-var membrane_beam_every 4``) inside the seed-to-seed spread of the reference?

Reads two ensemble JSONs of :mod:`membrane.stats.ensemble` (``figN.json``: per number the members'
``values``, in the order of ``ensemble.members``) and, for every number both have, gives

- each ensemble's mean and 95% CI of the mean (Student t, as :mod:`membrane.stats.ensemble`);
- ``inside``: whether the test ensemble's mean lies in the reference's 95% CI;
- ``welch_p``: the two-sided p of Welch's t test for equal means (no equal variances assumed);
- for the seeds both ran (matched by member name), the paired differences test − reference:
  their mean and the 95% CI of that mean (Student t on the differences; n ≥ 2).

A number is ``consistent`` when Welch's p ≥ 0.05 and, where there are paired seeds, the CI of
their mean difference contains 0: the test ensemble then cannot be told from the reference at
the 95% level with these seeds (which is not a proof of equality; the CI widths say how much
a difference could still hide).

Command line::

    python3 -m membrane.stats.ensemble_compare REF.json TEST.json [--json OUT.json]

prints a markdown table.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Dict, List, Optional, Sequence

import numpy as np
from scipy import stats

from ..io.output import run_cli
from .ensemble import mean_ci


def welch_p(a: Sequence[float], b: Sequence[float]) -> Optional[float]:
    """Two-sided p of Welch's t test (None with fewer than two values on a side, or no spread)."""
    if len(a) < 2 or len(b) < 2:
        return None
    if np.std(a, ddof=1) == 0.0 and np.std(b, ddof=1) == 0.0:
        return 1.0 if np.mean(a) == np.mean(b) else 0.0
    return float(stats.ttest_ind(a, b, equal_var=False).pvalue)


def paired(ref: dict, test: dict, name: str) -> Optional[Dict[str, object]]:
    """Mean and 95% CI of test − ref over the members both ensembles have (None if < 2)."""
    rm, tm = ref["ensemble"]["members"], test["ensemble"]["members"]
    rv, tv = ref["numbers"][name]["values"], test["numbers"][name]["values"]
    common = [m for m in tm if m in rm]
    if len(common) < 2:
        return None
    diffs = [tv[tm.index(m)] - rv[rm.index(m)] for m in common]
    out = mean_ci(diffs)
    out["members"] = common
    return out


def compare(ref: dict, test: dict) -> List[Dict[str, object]]:
    """One row per number that both ensembles have (see the module docstring)."""
    rows = []
    for name, r in ref["numbers"].items():
        if name not in test["numbers"]:
            continue
        t = test["numbers"][name]
        a, b = mean_ci(r["values"]), mean_ci(t["values"])
        p = welch_p(r["values"], t["values"])
        d = paired(ref, test, name)
        inside = a["ci"][0] <= b["value"] <= a["ci"][1]
        consistent = (p is None or p >= 0.05) and (d is None or d["ci"][0] <= 0.0 <= d["ci"][1])
        rows.append({"number": name, "ref": a, "test": b, "inside": inside, "welch_p": p,
                     "paired": d, "consistent": consistent})
    return rows


def _interval(x: Dict[str, object]) -> str:
    lo, hi = x["ci"]
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return "%.4g (n = %d)" % (x["value"], x["n"])
    return "%.4g [%.4g, %.4g] (n = %d)" % (x["value"], lo, hi, x["n"])


def markdown(rows: Sequence[Dict[str, object]], ref_name: str, test_name: str) -> str:
    lines = ["| number | %s | %s | test mean in ref CI | Welch p | paired test − ref | "
             "consistent |" % (ref_name, test_name), "|---|---|---|---|---|---|---|"]
    for r in rows:
        p = "—" if r["welch_p"] is None else "%.2f" % r["welch_p"]
        d = "—" if r["paired"] is None else _interval(r["paired"])
        lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            r["number"], _interval(r["ref"]), _interval(r["test"]),
            "yes" if r["inside"] else "no", p, d, "yes" if r["consistent"] else "**no**"))
    return "\n".join(lines)


def main(argv: List[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ref", help="the reference ensemble's figN.json")
    parser.add_argument("test", help="the test ensemble's figN.json")
    parser.add_argument("--ref-name", default="reference")
    parser.add_argument("--test-name", default="test")
    parser.add_argument("--json", default=None, help="also write the rows here")

    def body():
        with open(args.ref, encoding="utf-8") as handle:
            ref = json.load(handle)
        with open(args.test, encoding="utf-8") as handle:
            test = json.load(handle)
        rows = compare(ref, test)
        print(markdown(rows, args.ref_name, args.test_name))
        if args.json:
            with open(args.json, "w", encoding="utf-8") as handle:
                json.dump({"ref": args.ref, "test": args.test, "rows": rows}, handle, indent=1)

    args = parser.parse_args(argv)
    return run_cli(body)


if __name__ == "__main__":
    sys.exit(main())
