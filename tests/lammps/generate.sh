#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Rewrite the results of one YAML file of this folder with LAMMPS's driver:
#   generate.sh DRIVER FILE.yaml      (cmake --build build --target lammps_generate[_<name>])
# The driver's -g writes the file's settings and the results of the current code to a new
# file; the comment lines above the file's first --- are kept. Run it only when a change of
# the physics is meant, and say in the commit why the numbers moved.
set -eu
driver=$1 yaml=$2
tmp=$(mktemp "${TMPDIR:-/tmp}/lammps_generate.XXXXXX")
trap 'rm -f "$tmp" "$tmp.new"' EXIT
"$driver" "$yaml" -g "$tmp"
[ -s "$tmp" ] || { echo "generate.sh: $driver wrote nothing for $yaml" >&2; exit 1; }
sed -n '/^---/q;p' "$yaml" > "$tmp.new"
cat "$tmp" >> "$tmp.new"
mv "$tmp.new" "$yaml"
