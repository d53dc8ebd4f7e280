#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Run every MEMBRANE benchmark against the build in $1 (default: build) and write
# bench/results.md and bench/results.json (the cases: bench/bench_cases.py, bench/bench_parallel.py).
#   bench/run.sh [build-dir] [bench.py options: --repeat N, --only CASES, --out DIR, --tiny]
# REPEAT (default 3) sets the repeats per set-up. Uses /usr/bin/python3 (its standard library,
# and numpy for the log reader membrane.io.thermo).
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=$here/../build
case "${1:-}" in
  ""|-*) ;;
  *) build=$1; shift ;;
esac
exec /usr/bin/python3 "$here/bench.py" --build "$build" "$@"
