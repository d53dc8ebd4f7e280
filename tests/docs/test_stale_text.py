# SPDX-License-Identifier: GPL-2.0-only
"""Statements about the committed runs that used to go stale (issue 29, item 6), read against
the runs' own records:

- README.md's Status says what exists and quotes no measured number (doc/REPRODUCTION.md has
  them): the only numbers it may hold are widths (W = 40) and figure numbers;
- every committed full run (examples/figN/results/full*/) ran with potentials/calibrated.membrane
  and its values of today (h, gamma_t, gamma_r), as potentials/README.md, doc/CALIBRATION.md and
  examples/README.md say: the logs' echoed include, bond_coeff and fix damp lines;
- every wall time ``N s wall on R rank(s)`` in examples/README.md and the remarks is one of the
  committed cmd.txt's (an ``ended, wall N s on R rank(s)`` line, or the time between two of its
  timestamped lines on the earlier line's ranks: a piece stopped and resumed), and a
  ``(C core-hours)`` after it is N R / 3600 to its digits.
"""

import datetime
import gzip
import re
import sys

import pytest

from conftest import SOURCE

sys.path.insert(0, str(SOURCE / "tools"))
EXAMPLES = SOURCE / "examples"
# wall times quoted of runs that are not committed (history), each with what it was
EARLIER = {(5295, 2): "fig6's full run with the calibrated set before h = 0.5 (h = d), replaced"}


def _section(text, title):
    start = text.index(f"## {title}\n")
    end = text.find("\n## ", start + 1)
    return text[start:end if end >= 0 else None]


def test_readme_status_quotes_no_measured_number():
    status = _section((SOURCE / "README.md").read_text(), "Status")
    rest = re.sub(r"W = \d+|figs?\. \d(?:[–-]\d)?|## Status", "", status)
    rest = re.sub(r"\[[^\]]*\]\([^)]*\)|`[^`]*`", "", rest)      # links and code: names
    assert not re.search(r"\d", rest), f"a number in README.md's Status: {rest!r}"


def _full_logs():
    return sorted(p for p in EXAMPLES.glob("fig*/results/full*/*.lammps.gz"))


def _calibrated():
    from membrane.io import params
    v = params.set_values(str(SOURCE / "potentials"), "calibrated")
    return {k: float(v[f"membrane_{k}"]) for k in ("h", "gamma_t", "gamma_r")}


@pytest.mark.parametrize("log", _full_logs(), ids=lambda p: str(p.relative_to(EXAMPLES)))
def test_committed_full_runs_used_the_calibrated_set(log):
    text = gzip.open(log, "rt", encoding="utf-8", errors="replace").read()
    want = _calibrated()
    assert re.search(r"^include\s+\S*/calibrated\.membrane\s*$", text, re.M), \
        f"{log.name}: no include of calibrated.membrane echoed"
    bonds = re.findall(r"^bond_coeff\s+\*\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s+"
                       r"([0-9.eE+-]+)\s*$", text, re.M)
    assert bonds and {float(b[3]) for b in bonds} == {want["h"]}, f"{log.name}: beams' h {bonds}"
    damp = re.findall(r"^fix\s+damp\s+all\s+membrane/damping\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s*$",
                      text, re.M)
    assert damp and {(float(a), float(b)) for a, b in damp} == \
        {(want["gamma_t"], want["gamma_r"])}, f"{log.name}: damping {damp}"


def _cmd_walls():
    """(seconds, ranks) of every committed results cmd.txt: its 'ended, wall' lines and the
    times between consecutive timestamped lines (on the earlier line's ranks)."""
    walls = set()
    stamp = re.compile(r"^(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\+00:00) (?:(\d+) rank\(s\))?")
    for cmd in EXAMPLES.glob("*/results/**/cmd.txt"):
        prev = None
        for line in cmd.read_text().splitlines():
            m = re.search(r"ended, wall (\d+) s on (\d+) rank", line)
            if m:
                walls.add((int(m.group(1)), int(m.group(2))))
            s = stamp.match(line)
            if not s:
                continue
            t = datetime.datetime.fromisoformat(s.group(1))
            if prev and prev[1]:
                walls.add((int((t - prev[0]).total_seconds()), prev[1]))
            prev = (t, int(s.group(2)) if s.group(2) else (prev[1] if prev else None))
    return walls


def _texts():
    return [EXAMPLES / "README.md"] + sorted(EXAMPLES.glob("*/remarks.md"))


WALL = re.compile(r"(\d+) s wall on (\d+) ranks?(?:\s+\((\d+\.\d+) core-hours\))?")


@pytest.mark.parametrize("path", _texts(), ids=lambda p: str(p.relative_to(EXAMPLES)))
def test_quoted_wall_times_are_the_cmd_txt_ones(path):
    walls = _cmd_walls()
    for m in WALL.finditer(path.read_text()):
        seconds, ranks = int(m.group(1)), int(m.group(2))
        assert (seconds, ranks) in walls or (seconds, ranks) in EARLIER, \
            f"{path.name}: '{m.group(0)}' is in no committed cmd.txt"
        if m.group(3):
            digits = len(m.group(3).split(".")[1])
            assert round(seconds * ranks / 3600.0, digits) == float(m.group(3)), \
                f"{path.name}: '{m.group(0)}': {seconds} s x {ranks} = " \
                f"{seconds * ranks / 3600.0:.3f} core-hours"


def test_the_wall_times_are_found():
    """The pattern finds the quoted wall times (a test that reads none checks nothing)."""
    found = [m.group(0) for p in _texts() for m in WALL.finditer(p.read_text())]
    assert len(found) >= 6, found
