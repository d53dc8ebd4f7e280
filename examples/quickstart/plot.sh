#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# Plots of a quickstart run: F/(Y_s W) against (X - X_c)/X_c and phi (stiffness.png) and the
# energy balance (energy.png), from the log in folder $1 (default: this folder).
# W and Y_s come from the run's parameter record (params.txt, else the log's record line:
# potentials/params.record, read by membrane.io.params).
set -e
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-.}
log="$out/log.lammps"
[ -f "$log" ] || { echo "plot.sh: no $log" >&2; exit 1; }
export PYTHONPATH="$here/../../tools${PYTHONPATH:+:$PYTHONPATH}"
W=$(/usr/bin/python3 -m membrane.io.params "$out" W)
Ys=$(/usr/bin/python3 -m membrane.io.params "$out" Ys)
dt=$(/usr/bin/python3 -m membrane.io.params "$out" dt)
/usr/bin/python3 -m membrane.measures.stiffness --log "$log" "$W" --Ys "$Ys" --F f_favg \
  --out "$out" --name stiffness
# the balance with all six energies (E_p: 0 for elastic beams), its residual relative to W_ext
# at every row with work (W_ext > 1 energy unit, as v_balance_rel of potentials/thermo.membrane);
# it prints "energy: max |W_ext - sum E|/W_ext = ... % at step ..." and energy.png's panel D says it
/usr/bin/python3 -m membrane.measures.energy "$log" --Eb v_Eb --Es v_Es --Em v_Em --Ep v_Ep \
  --floor 1 --dt "$dt" --out "$out" --name energy
