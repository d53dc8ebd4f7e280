# SPDX-License-Identifier: GPL-2.0-only
"""The licence: LICENSE at the top is the GNU GPL version 2, and every source file says so.

    check_licence.py SOURCE_DIR

MEMBRANE is distributed under the GPL version 2 only, the licence of LAMMPS (its README:
"distributed freely under the terms of the GNU Public License (GPL) version 2", with no "or
any later version"; the plugin is loaded into LAMMPS and fix_nve_bpm_sphere_omp.cpp follows
LAMMPS's code). Source files are the C++ (.h, .cpp), Python (.py), shell (.sh and every file
that starts with #!) and CMake (CMakeLists.txt, .cmake) files of the tree, outside the
committed run outputs (examples/*/results) and build folders; each has the line
``SPDX-License-Identifier: GPL-2.0-only`` in a comment within its first LINES lines, and no
file names another licence with an SPDX line. Prints every finding; exit status 1 if any.
"""

import pathlib
import re
import subprocess
import sys

LICENCE = "GPL-2.0-only"
LINES = 3
SUFFIXES = {".h", ".cpp", ".py", ".sh", ".cmake"}
NAMES = {"CMakeLists.txt"}
SKIP = re.compile(r"^(examples/[^/]+/results/|build[^/]*/|\.venv/)")
TAG = re.compile(r"^\s*(?:#|//|/\*|\*)?\s*SPDX-License-Identifier:\s*(\S+)")


def files(root: pathlib.Path):
    """The files of the tree: those git knows (tracked, or untracked and not ignored), else
    every file below root."""
    try:
        out = subprocess.run(["git", "-C", str(root), "ls-files", "-co", "--exclude-standard"],
                             capture_output=True, text=True, check=True).stdout.splitlines()
    except (OSError, subprocess.CalledProcessError):
        out = [str(p.relative_to(root)) for p in root.rglob("*") if ".git" not in p.parts]
    return sorted(f for f in out if (root / f).is_file() and not SKIP.match(f))


def is_source(root: pathlib.Path, name: str) -> bool:
    path = root / name
    if path.suffix in SUFFIXES or path.name in NAMES:
        return True
    with open(path, "rb") as handle:
        return handle.read(2) == b"#!"


def check(root: pathlib.Path):
    findings, sources = [], [f for f in files(root) if is_source(root, f)]
    for name in sources:
        lines = (root / name).read_text(encoding="utf-8", errors="replace").splitlines()
        tags = [(k, m.group(1)) for k, line in enumerate(lines) if (m := TAG.match(line))]
        if not any(k < LINES and value == LICENCE for k, value in tags):
            findings.append(f"{name}: no 'SPDX-License-Identifier: {LICENCE}' in the first "
                            f"{LINES} lines")
        findings += [f"{name}:{k + 1}: SPDX licence {value}, not {LICENCE}"
                     for k, value in tags if value != LICENCE]
    licence = root / "LICENSE"
    head = licence.read_text(encoding="utf-8").split()[:6] if licence.is_file() else []
    if head != ["GNU", "GENERAL", "PUBLIC", "LICENSE", "Version", "2,"]:
        findings.append("LICENSE: missing, or not the GNU General Public License version 2")
    return findings, len(sources)


def main():
    findings, n = check(pathlib.Path(sys.argv[1]).resolve())
    print("\n".join(findings + [f"check_licence: {n} source files, {len(findings)} finding(s)"]))
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
