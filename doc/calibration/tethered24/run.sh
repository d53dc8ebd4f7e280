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
one() {   # NAME ARGS...
  name=$1
  shift
  if [ -f "$runs/$name/cmd.txt" ] && grep -q '^end:' "$runs/$name/cmd.txt"; then
    echo "tethered24: $name done already"
    return 0
  fi
  RATESCAN_RUNS=$runs RATESCAN_WAIT=1 sh "$here/../ratescan/run.sh" "$name" "$@"
}
qs() {    # SEED: stages of 4 % of X
  one "qs-s$1" -var W 24 -var membrane_potential calibrated-tethered -var protocol quasistatic \
    -var qs_step 0.04 -var qs_speed 0.5 -var qs_ftol 1.0 -var qs_maxrelax 400000 -var seed "$1"
}
dyn() {   # NAME NSTEPS GAMMA_T GAMMA_R SEED (nsteps 1400000: T = 70 at dt 5e-5; 3500000: T = 175)
  one "$1" -var W 24 -var membrane_potential calibrated-tethered -var nsteps "$2" \
    -var membrane_gamma_t "$3" -var membrane_gamma_r "$4" -var seed "$5"
}
case "${1:?usage: run.sh qs|dyn|low}" in
  qs)
    for seed in 4928459 1111 2222; do qs "$seed"; done ;;
  dyn)
    for seed in 4928459 1111 2222; do
      dyn "r5-T70-s$seed" 1400000 0.5 0.05 "$seed"
      dyn "r50-T70-s$seed" 1400000 5.0 0.5 "$seed"
    done
    dyn r5-T175-s4928459 3500000 1.25 0.125 4928459 ;;
  low)
    for seed in 4928459 1111 2222; do dyn "r0.5-T70-s$seed" 1400000 0.05 0.005 "$seed"; done ;;
  *) echo "run.sh: qs, dyn or low" >&2; exit 1 ;;
esac
