#!/bin/sh
# pair_style membrane/contact vs granular hertz/material and gran/hooke on the 2e4-sphere
# packing: the contact case of bench/bench.py alone (results in a temporary directory, printed).
# Usage: bench/bench_contact.sh [build dir (default: build)] [bench.py options]
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
[ $# -gt 0 ] && shift
exec /usr/bin/python3 "$here/bench.py" --build "$build" --only contact --out "$(mktemp -d)" "$@"
