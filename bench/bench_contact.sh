#!/bin/sh
# pair_style membrane/contact vs stock pair_style granular (hertz/material, tangential
# linear_nohistory 0 0, zero damping) on the same dense random packing of 2e4 spheres,
# 1 rank. Prints the "Pair" time of LAMMPS's timing breakdown for each and the ratio.
# Each is run REPEAT times (default 3), interleaved, and the smallest Pair time is kept,
# so that load from other processes on a shared machine disturbs the ratio less.
# Usage: bench/bench_contact.sh [build dir with lmp (default: build)] [steps] [natoms]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
steps=${2:-500}
natoms=${3:-20000}
lmp="$build/lmp"
[ -x "$lmp" ] || { echo "no $lmp: build the plugin first" >&2; exit 1; }
out=$(mktemp -d)    # keep the logs for inspection with KEEP_LOGS=1
[ -n "$KEEP_LOGS" ] && echo "logs in $out" || trap 'rm -rf "$out"' EXIT

pair_time() {    # $1 = log file: avg column of "Pair    | min | avg | max | ..."
  awk '/^Pair +\|/ {print $5; found=1} END {if (!found) exit 1}' "$1"
}
run() {    # $1 = tag, $2 = deck, rest = extra lmp arguments
  tag=$1 deck=$2
  shift 2
  "$lmp" -nocite -screen none -log "$out/log.$tag" -in "$here/$deck" -var bdir "$here" \
    -var steps "$steps" -var natoms "$natoms" "$@"
  pair_time "$out/log.$tag"
}

repeat=${REPEAT:-3}
minimum() { awk -v a="$1" -v b="$2" 'BEGIN {print (a == "" || b < a) ? b : a}'; }
t_granular= t_hertz= t_hooke=
i=0
while [ $i -lt "$repeat" ]; do
  t_granular=$(minimum "$t_granular" "$(run granular in.contact.granular)")
  t_hertz=$(minimum "$t_hertz" "$(run membrane_hertz in.contact.membrane -var law hertz)")
  t_hooke=$(minimum "$t_hooke" "$(run membrane_hooke in.contact.membrane -var law hooke)")
  i=$((i + 1))
done
calc() { awk "BEGIN {printf \"%.6g\", $1}"; }
atomsteps=$((natoms * steps))
printf '%-40s %10s %14s\n' "style ($natoms atoms, $steps steps, min of $repeat)" "Pair [s]" "ns/atom-step"
for pair in "granular hertz/material:$t_granular" "membrane/contact hertz:$t_hertz" \
            "membrane/contact hooke:$t_hooke"; do
  name=${pair%%:*} t=${pair##*:}
  printf '%-40s %10.4f %14.2f\n' "$name" "$t" "$(calc "$t * 1e9 / $atomsteps")"
done
printf 'ratio membrane/contact hertz / granular = %.3f (limit 0.8)\n' \
  "$(calc "$t_hertz / $t_granular")"
printf 'ratio membrane/contact hooke / granular = %.3f\n' "$(calc "$t_hooke / $t_granular")"
