# SPDX-License-Identifier: GPL-2.0-only
"""pyflakes (Debian's pyflakes3) over the Python of tools/, tests/ and bench/: no findings.

    check_python.py SOURCE_DIR [PYFLAKES]

Findings to be excused for a while are listed in KNOWN (none today), one entry per
finding (path and message, not line: a moved line stays excused, a new finding does not);
remove an entry when its finding is fixed (an entry that matches nothing fails too).
"""

import pathlib
import re
import subprocess
import sys

KNOWN: set = set()    # (path, message) of findings excused for now: none
DIRS = ["tools", "tests", "bench"]


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    pyflakes = sys.argv[2] if len(sys.argv) > 2 else "pyflakes3"
    files = sorted(str(p.relative_to(root)) for d in DIRS for p in (root / d).rglob("*.py"))
    proc = subprocess.run([pyflakes, *files], cwd=root, capture_output=True, text=True)
    findings, excused = [], set()
    for line in (proc.stdout + proc.stderr).splitlines():
        m = re.match(r"^(.*?):\d+:(?:\d+:)? (.*)$", line)
        key = (m.group(1), m.group(2)) if m else None
        if key in KNOWN:
            excused.add(key)
        else:
            findings.append(line)
    for line in findings:
        print(line)
    stale = sorted(KNOWN - excused)
    for path, message in stale:
        print(f"check_python: KNOWN entry no longer found, remove it: {path}: {message}")
    print(f"check_python: {len(files)} files, {len(findings)} finding(s), "
          f"{len(excused)} known (KNOWN in {pathlib.Path(__file__).name})")
    return 1 if findings or stale else 0


if __name__ == "__main__":
    sys.exit(main())
