# SPDX-License-Identifier: GPL-2.0-only
"""Reading a 100-frame W = 80 dump: the MEMBRANEDUMP reader against the old parser.

The old parser (``membrane.dumps.read_atom_dump`` at commit 3be7b78, taken from git) loads
every frame into memory; the new reader (``membrane.mda.universe``) streams them. Each task
runs in a fresh /usr/bin/python3 process: open the dump, then for every frame the mean of
c_bend and of the z positions. Measured: wall seconds of that work (imports excluded) and the
process's peak RSS (``ru_maxrss``, imports included; the RSS after the imports is given too).

    /usr/bin/python3 bench/bench_reader.py [--build build] [--keep DIR]

Prints one markdown row and writes bench/results_reader.json.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
OLD = "3be7b78"

TASK = r"""
import resource, sys, time
sys.path.insert(0, sys.argv[1])
which, dump = sys.argv[2], sys.argv[3]
import numpy as np
if which == "old":
    from membrane import dumps
else:
    from membrane import mda
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t0 = time.perf_counter()
out = []
if which == "old":
    for f in dumps.read_atom_dump(dump):
        out.append((f["c_bend"].mean(), f["z"].mean()))
else:
    u = mda.universe(dump, bond_cutoff=0.0)
    for ts in u.trajectory:
        out.append((ts.data["c_bend"].mean(), ts.data["positions64"][:, 2].mean()))
dt = time.perf_counter() - t0
print(dt, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, base, len(out), repr(out[-1]))
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--keep", default=None, help="folder for the dump (default: a temp)")
    args = parser.parse_args()
    work = pathlib.Path(args.keep or tempfile.mkdtemp(prefix="bench_reader."))
    work.mkdir(parents=True, exist_ok=True)
    if not (work / "dump.reader").is_file():
        subprocess.run([os.path.join(args.build, "lmp"), "-in", str(HERE / "in.reader"),
                        "-var", "membrane_dir", str(ROOT / "potentials"), "-log", "none"],
                       cwd=work, check=True, capture_output=True)
    old = work / "old"
    (old / "membrane").mkdir(parents=True, exist_ok=True)
    for name in ("__init__.py", "dumps.py", "thermo.py"):
        text = subprocess.run(["git", "-C", str(ROOT), "show", f"{OLD}:tools/membrane/{name}"],
                              check=True, capture_output=True, text=True).stdout
        (old / "membrane" / name).write_text(text)
    rows = {}
    for which, tools in (("old", old), ("new", ROOT / "tools")):
        proc = subprocess.run(["/usr/bin/python3", "-c", TASK, str(tools), which,
                               str(work / "dump.reader")], check=True, capture_output=True,
                              text=True)
        dt, rss, base, frames, last = proc.stdout.split(maxsplit=4)
        rows[which] = {"seconds": float(dt), "peak_rss_MB": int(rss) / 1024,
                       "rss_after_imports_MB": int(base) / 1024, "frames": int(frames),
                       "last": last.strip()}
    assert rows["old"]["last"] == rows["new"]["last"], rows
    size = (work / "dump.reader").stat().st_size / 2 ** 20
    result = {"dump_MB": size, **rows,
              "ratio_seconds": rows["new"]["seconds"] / rows["old"]["seconds"],
              "ratio_peak_rss": rows["new"]["peak_rss_MB"] / rows["old"]["peak_rss_MB"],
              "load": os.getloadavg()}
    (HERE / "results_reader.json").write_text(json.dumps(result, indent=2) + "\n")
    o, n = rows["old"], rows["new"]
    print(f"| dump reader, 100 frames W = 80 ({size:.0f} MB) | old parser (all frames in memory) "
          f"| - | {result['ratio_seconds']:.2f} in time ({n['seconds']:.1f} vs {o['seconds']:.1f} s), "
          f"{result['ratio_peak_rss']:.2f} in peak RSS ({n['peak_rss_MB']:.0f} vs "
          f"{o['peak_rss_MB']:.0f} MB; after imports {n['rss_after_imports_MB']:.0f} vs "
          f"{o['rss_after_imports_MB']:.0f}) |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
