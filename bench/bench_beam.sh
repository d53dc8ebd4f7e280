#!/bin/sh
# bond_style membrane/beam vs bpm/rotational on the deformed W = 80 sheet: the beam case of
# bench/bench.py alone (results in a temporary directory, printed).
# Usage: bench/bench_beam.sh [build dir (default: build)] [bench.py options]
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
[ $# -gt 0 ] && shift
exec /usr/bin/python3 "$here/bench.py" --build "$build" --only beam --out "$(mktemp -d)" "$@"
