#!/bin/sh
# SPDX-License-Identifier: GPL-2.0-only
# The W = 24 ensemble of the forces issue (issue 28, item 5) on potentials/calibrated-tethered:
# quasi-static crumples and dynamic ones at rates gamma_t * 700 / T = 5 and 50, three seeds,
# each run one folder ${TETHERED24_RUNS:-~/.cache/membrane/tethered24}/NAME made by
# doc/calibration/ratescan/run.sh in the foreground (1 rank, nice 10; args.txt, cmd.txt with the
# exact command and its wall time). A chain runs its runs one after the other and skips those
# whose cmd.txt has an end line, so it can be started again after an interruption (an unfinished
# run's folder must be removed first, or resumed with ratescan/run.sh NAME --resume).
#   sh doc/calibration/tethered24/run.sh qs    the quasi-static runs (stages of 4 % of X)
#   sh doc/calibration/tethered24/run.sh dyn   the dynamic runs (T = 70, then the T = 175 check)
#   sh doc/calibration/tethered24/run.sh low   the dynamic runs at rate 0.5 (T = 70)
set -e
here=$(cd "$(dirname "$0")" && pwd)
runs=${TETHERED24_RUNS:-$HOME/.cache/membrane/tethered24}
SET="-var W 24 -var membrane_potential calibrated-tethered"
QS="-var protocol quasistatic -var qs_step 0.04 -var qs_speed 0.5 -var qs_ftol 1.0 -var qs_maxrelax 400000"
T70="-var nsteps 1400000"      # T = 70 at dt 5e-5
T175="-var nsteps 3500000"     # T = 175
one() {   # NAME ARGS...
  name=$1
  shift
  if [ -f "$runs/$name/cmd.txt" ] && grep -q '^end:' "$runs/$name/cmd.txt"; then
    echo "tethered24: $name done already"
    return 0
  fi
  RATESCAN_RUNS=$runs RATESCAN_WAIT=1 sh "$here/../ratescan/run.sh" "$name" "$@"
}
case "${1:?usage: run.sh qs|dyn|low}" in
  qs)
    for seed in 4928459 1111 2222; do
      one "qs-s$seed" $SET $QS -var seed $seed
    done ;;
  dyn)
    for seed in 4928459 1111 2222; do
      one "r5-T70-s$seed" $SET $T70 -var membrane_gamma_t 0.5 -var membrane_gamma_r 0.05 -var seed $seed
      one "r50-T70-s$seed" $SET $T70 -var membrane_gamma_t 5.0 -var membrane_gamma_r 0.5 -var seed $seed
    done
    one "r5-T175-s4928459" $SET $T175 -var membrane_gamma_t 1.25 -var membrane_gamma_r 0.125 -var seed 4928459 ;;
  low)
    for seed in 4928459 1111 2222; do
      one "r0.5-T70-s$seed" $SET $T70 -var membrane_gamma_t 0.05 -var membrane_gamma_r 0.005 -var seed $seed
    done ;;
  *) echo "run.sh: qs, dyn or low" >&2; exit 1 ;;
esac
