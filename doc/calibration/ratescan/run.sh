#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# One run of the issue-28 rate scan: examples/fig6/in.fig6 -var mode full (calibrated set unless
# the arguments say otherwise; X from W + 4 to phi_end = 0.8, quadratic in t, over nsteps),
# 1 rank, nice 10, in its own folder ${RATESCAN_RUNS:-~/.cache/membrane/ratescan}/NAME, with
# restart checkpoints every 175000 steps (restart.a/restart.b; restart.end at the end).
#   sh doc/calibration/ratescan/run.sh NAME -var W 24 -var nsteps N -var membrane_gamma_t G ...
#   sh doc/calibration/ratescan/run.sh NAME --resume       go on from the newer whole checkpoint
#                                                          (python3 -m membrane.workflow.runs prepare: it
#                                                          also cuts the dumps before its step),
#                                                          same arguments, log.resumeK.lammps
# The run's arguments are kept in args.txt; cmd.txt gets each exact lmp command line, its start,
# end, exit code and wall time (s). RATESCAN_WAIT=1 runs it in the foreground.
set -e
root=$(cd "$(dirname "$0")/../../.." && pwd)
name=${1:?usage: run.sh NAME [-var NAME VALUE]... | run.sh NAME --resume}
shift
dir=${RATESCAN_RUNS:-$HOME/.cache/membrane/ratescan}/$name
LMP=${LMP:-$root/build/lmp}
if [ "${1:-}" = --resume ]; then
  [ -f "$dir/args.txt" ] || { echo "run.sh: no run in $dir" >&2; exit 1; }
  facts=$(PYTHONPATH="$root/tools" /usr/bin/python3 -m membrane.workflow.runs prepare "$dir")
  from=$(echo "$facts" | sed -n 's/.*resume=\([ab]\).*/\1/p')
  log=$(echo "$facts" | sed -n 's/.*log=\([^ ]*\).*/\1/p')
  echo "resuming: $facts" >> "$dir/cmd.txt"
  args="$(cat "$dir/args.txt") -var resume $from"
else
  [ ! -e "$dir/log.lammps" ] || { echo "run.sh: $dir holds a run already (use --resume)" >&2; exit 1; }
  mkdir -p "$dir"
  echo "$*" > "$dir/args.txt"
  args="$*"
  log=log.lammps
fi
cd "$dir"
cmd="$LMP -in $root/examples/fig6/in.fig6 -var mode full $args -var checkpoint ${RATESCAN_CHECKPOINT:-175000} -var membrane_dir $root/potentials -log $log"
echo "cmd: $cmd" >> cmd.txt
echo "start: $(date -u +%FT%TZ)" >> cmd.txt
job="t0=\$(date +%s); nice -n 10 $cmd > out.$log.txt 2>&1; rc=\$?; echo \"end: \$(date -u +%FT%TZ) rc \$rc wall_s \$((\$(date +%s) - t0))\" >> cmd.txt"
if [ "${RATESCAN_WAIT:-0}" = 1 ]; then   # in the foreground (a chain of runs: tethered24/run.sh)
  sh -c "$job"
  echo "run.sh: $name ended: $(tail -n 1 cmd.txt)"
else
  nohup sh -c "$job" > /dev/null 2>&1 &
  echo "run.sh: $name started in $dir (pid $!)"
fi
