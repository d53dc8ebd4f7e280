#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Instruction profile of the MEMBRANE styles with valgrind --tool=callgrind (instruction counts
# are stable on a loaded machine, unlike times), collected inside Verlet::run only (set-up and
# read_data excluded). Small cases: the crumple step mix on a W = 20
# sheet crumpled by bench/in.crumple.membrane (MEMBRANE and stock set-ups), the beam case on
# W = 20 and the contact case on 2000 spheres. Writes callgrind.out.* and the annotated
# top functions (*.txt) into the output directory.
# Usage: bench/profile.sh [build dir (default: build)] [output dir (default: a temp dir)]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
out=${2:-$(mktemp -d)}
mkdir -p "$out"
cd "$out"
lmp="$build/lmp"
W=${W:-20}
steps=${STEPS:-200}
# build/lmp is a wrapper script: profile the lmp it execs, with its plugin path
real=$(sed -n 's/^exec "\(.*\)" "\$@"$/\1/p' "$lmp")
[ -x "$real" ] || real=$lmp
LAMMPS_PLUGIN_PATH=$(cd "$build" && pwd)${LAMMPS_PLUGIN_PATH:+:$LAMMPS_PLUGIN_PATH}
export LAMMPS_PLUGIN_PATH
vg() {    # $1 = tag, rest = lmp arguments
  tag=$1; shift
  valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out.$tag" \
    --toggle-collect='LAMMPS_NS::Verlet::run(int)' --dump-instr=yes \
    "$real" -nocite -screen none -log "$out/log.$tag" -var bdir "$here" "$@" 2> "$out/vg.$tag"
  callgrind_annotate --inclusive=no "$out/callgrind.out.$tag" 2>/dev/null | head -60 > "$out/$tag.txt"
  callgrind_annotate --inclusive=yes "$out/callgrind.out.$tag" 2>/dev/null | head -60 > "$out/$tag.incl.txt"
  callgrind_annotate --auto=yes --show-percs=yes "$out/callgrind.out.$tag" 2>/dev/null > "$out/$tag.lines.txt" || \
    callgrind_annotate --auto=yes "$out/callgrind.out.$tag" > "$out/$tag.lines.txt" 2>/dev/null
}
"$lmp" -nocite -screen none -log "$out/log.prep" -in "$here/in.crumple.membrane" -var bdir "$here" \
  -var mode prep -var W "$W" -var nprep 1000 -var data "$out/crumple.data"
read -r X1 cx cy cz <<EOF
$(awk '/^CRUMPLE X1/ {print $3, $5, $6, $7}' "$out/log.prep")
EOF
X2=$(awk -v a="$X1" -v w="$W" -v n="$steps" 'BEGIN {print a - (w + 2 - a) * n / 1000}')
for setup in membrane stock; do
  vg "crumple_$setup" -in "$here/in.crumple.$setup" -var mode time -var data "$out/crumple.data" \
    -var steps "$steps" -var X1 "$X1" -var X2 "$X2" -var cx "$cx" -var cy "$cy" -var cz "$cz"
done
vg beam_membrane -in "$here/in.beam" -var W "$W" -var steps "$steps" -var style membrane
vg beam_bpm -in "$here/in.beam" -var W "$W" -var steps "$steps" -var style bpm
vg contact_membrane -in "$here/in.contact.membrane" -var natoms 2000 -var steps 100 -var law hertz
vg contact_granular -in "$here/in.contact.granular" -var natoms 2000 -var steps 100
echo "profiles in $out"
