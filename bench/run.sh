#!/bin/sh
# Run every benchmark under bench/ against the build in $1 (default: build).
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
for bench in "$here"/bench_*.sh; do
  echo "== $(basename "$bench")"
  sh "$bench" "$build"
done
