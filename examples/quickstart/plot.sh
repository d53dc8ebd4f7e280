#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Plots of a quickstart run: F/(Y_s W) against (X - X_c)/X_c and phi (stiffness.png) and the
# energy balance (energy.png), from the log in folder $1 (default: this folder).
# W and Y_s are read from the log (the deck prints them).
set -e
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-.}
log="$out/log.lammps"
[ -f "$log" ] || { echo "plot.sh: no $log" >&2; exit 1; }
W=$(awk '/^variable +W index/ {w=$4} END {print w}' "$log")
Ys=$(awk '/^variable +membrane_Ys +index/ {y=$4} END {print y}' "$log")
export PYTHONPATH="$here/../../tools${PYTHONPATH:+:$PYTHONPATH}"
/usr/bin/python3 -m membrane.measures.stiffness --log "$log" "${W:-40}" --Ys "${Ys:-1e7}" --F f_favg \
  --out "$out" --name stiffness
/usr/bin/python3 -m membrane.measures.energy "$log" --Eb v_Eb --Es v_Es --Em v_Em --out "$out" --name energy
