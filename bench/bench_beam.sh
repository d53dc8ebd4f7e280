#!/bin/sh
# bond_style membrane/beam vs stock bond_style bpm/rotational on the identical W = 80 flat
# sheet (about 7.4e3 spheres, 2.2e4 bonds) after a small random deformation, 1 rank.
# Prints the "Bond" time of LAMMPS's timing breakdown for each, per bond and step, and the
# ratio (the target is at most 0.5). Each runs REPEAT times (default 3), interleaved; the
# smallest time is kept so that other load on a shared machine disturbs the ratio less.
# Usage: bench/bench_beam.sh [build dir with lmp (default: build)] [steps] [W]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
steps=${2:-1000}
W=${3:-80}
lmp="$build/lmp"
[ -x "$lmp" ] || { echo "no $lmp: build the plugin first" >&2; exit 1; }
out=$(mktemp -d)
[ -n "$KEEP_LOGS" ] && echo "logs in $out" || trap 'rm -rf "$out"' EXIT

bond_time() { awk '/^Bond +\|/ {t=$5; found=1} END {if (!found) exit 1; print t}' "$1"; }
run() {    # $1 = style
  "$lmp" -nocite -screen none -log "$out/log.$1" -in "$here/in.beam" -var bdir "$here" \
    -var steps "$steps" -var W "$W" -var style "$1"
  bond_time "$out/log.$1"
}
minimum() { awk -v a="$1" -v b="$2" 'BEGIN {print (a == "" || b < a) ? b : a}'; }
calc() { awk "BEGIN {printf \"%.6g\", $1}"; }

repeat=${REPEAT:-3}
t_beam= t_bpm=
i=0
while [ $i -lt "$repeat" ]; do
  t_bpm=$(minimum "$t_bpm" "$(run bpm)")
  t_beam=$(minimum "$t_beam" "$(run membrane)")
  i=$((i + 1))
done
bonds=$(awk '/^Added [0-9]+ bonds/ {n=$2} END {print n}' "$out/log.membrane")
atoms=$(awk '/Created [0-9]+ atoms/ {n=$2} END {print n}' "$out/log.membrane")
printf '%-34s %10s %14s\n' "style ($atoms atoms, $bonds bonds, $steps steps, min of $repeat)" "Bond [s]" "ns/bond-step"
for pair in "bpm/rotational:$t_bpm" "membrane/beam:$t_beam"; do
  name=${pair%%:*} t=${pair##*:}
  printf '%-34s %10.4f %14.2f\n' "$name" "$t" "$(calc "$t * 1e9 / ($bonds * $steps)")"
done
printf 'ratio membrane/beam / bpm/rotational = %.3f (limit 0.5)\n' "$(calc "$t_beam / $t_bpm")"
